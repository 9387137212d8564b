//! The canonical layout of each grammar rule. Every function takes a pair of
//! its rule and the indentation of the line it starts on, and returns its lines:
//! the first without indentation (the caller places it), the others indented.

use pest::iterators::Pair;

use smallvec::smallvec;

use super::printer::{BODY, BRACES, Elems, Lines, List, PARENS, Printer, Seps, cols};
use crate::syntax::grammar::Rule;

/// How an element of a list is laid out at an indentation.
type Render = fn(&mut Printer, Pair<Rule>, usize) -> Lines;

/// A line made of `head` and a list: `head` + the list's first line, then the rest.
fn join(head: String, mut lines: Lines) -> Lines {
    lines[0] = head + &lines[0];
    lines
}

/// A `use`, `library`, `skill` or `primitive` item at the top level.
pub(super) fn item(p: &mut Printer, pair: Pair<Rule>) -> Lines {
    match pair.as_rule() {
        Rule::use_decl => {
            let path = pair.into_inner().nth(1).expect("use has a path");
            smallvec![format!("use {}", path.as_str())]
        }
        Rule::library_decl => smallvec!["library".to_string()],
        _ => decl(p, pair),
    }
}

/// `skill name : Type {` with one field per line, `}`.
fn decl(p: &mut Printer, pair: Pair<Rule>) -> Lines {
    let mut head = String::new();
    let mut body = None;
    for part in pair.into_inner() {
        match part.as_rule() {
            Rule::kw_skill | Rule::kw_primitive => head.push_str(part.as_str()),
            Rule::name => {
                head.push(' ');
                head.push_str(part.as_str());
            }
            Rule::skill_type => {
                head.push_str(" : ");
                head.push_str(part.as_str());
            }
            _ => body = Some(part),
        }
    }
    let body = body.expect("a declaration has a body");
    let (open, close) = p.range(&body);
    let fields: Elems = body.into_inner().collect();
    let seps: Seps = smallvec![" "; fields.len().saturating_sub(1)];
    head.push(' ');
    p.list(
        List {
            head: &head,
            brackets: (open, close - 1),
            elems: fields,
            at: (0, 0),
            shape: &BODY,
            seps: &seps,
        },
        field,
    )
}

/// A field of a declaration's body.
fn field(p: &mut Printer, pair: Pair<Rule>, indent: usize) -> Lines {
    let rule = pair.as_rule();
    let (start, end) = p.range(&pair);
    let mut inner = pair.into_inner();
    let kw = inner.next().expect("a field starts with its keyword");
    let head = kw.as_str().to_string();
    match rule {
        Rule::processor => {
            let e = inner.next().expect("processor: has an expression");
            smallvec![format!("processor: {}", proc_expr(e))]
        }
        Rule::exec => {
            let c = inner.next().expect("exec: has a call");
            join("exec: ".to_string(), call(p, c, indent + 6))
        }
        _ => {
            let elems: Elems = inner.collect();
            let (sep, render): (&str, Render) = match rule {
                Rule::params => (", ", |_, e, _| smallvec![param(e)]),
                Rule::children => (", ", call),
                _ => ("  ", condition),
            };
            let seps: Seps = smallvec![sep; elems.len().saturating_sub(1)];
            let open = p.bracket(start + head.len(), b'{');
            let col = indent + head.len() + 1;
            p.list(
                List {
                    head: &format!("{head} "),
                    brackets: (open, end - 1),
                    elems,
                    at: (indent, col),
                    shape: &BRACES,
                    seps: &seps,
                },
                render,
            )
        }
    }
}

/// `name: Type`, `name: Type("label")` or `name: literal`.
fn param(pair: Pair<Rule>) -> String {
    let mut inner = pair.into_inner();
    let name = inner.next().expect("a parameter has a name").as_str();
    let what = inner.next().expect("a parameter has a type or a value");
    let what = match what.as_rule() {
        Rule::object_type => {
            let mut parts = what.into_inner();
            let ty = parts.next().expect("an object type has a name").as_str();
            match parts.next() {
                Some(label) => format!("{ty}({})", label.as_str()),
                None => ty.to_string(),
            }
        }
        _ => value(what),
    };
    format!("{name}: {what}")
}

/// `not`* `name(args)`; after a comparator the arguments are separated by blanks,
/// as the paper writes `property(> gripper[ForceNorm] 10 N)`.
pub(super) fn condition(p: &mut Printer, pair: Pair<Rule>, indent: usize) -> Lines {
    let (start, end) = p.range(&pair);
    let mut head = String::new();
    let mut args = Elems::new();
    let mut name_end = start;
    for part in pair.into_inner() {
        match part.as_rule() {
            Rule::negation => head.push_str("not "),
            Rule::ident if args.is_empty() && name_end == start => {
                head.push_str(part.as_str());
                name_end = p.range(&part).1;
            }
            _ => args.push(part),
        }
    }
    let spaced = args
        .first()
        .is_some_and(|a| a.as_rule() == Rule::comparator);
    let seps: Seps = args
        .windows(2)
        .map(|w| {
            // A bare number then a name would read as a quantity with a unit.
            if spaced && !bare_number(&w[0]) {
                " "
            } else {
                ", "
            }
        })
        .collect();
    let open = p.bracket(name_end, b'(');
    let col = indent + cols(&head);
    p.list(
        List {
            head: &head,
            brackets: (open, end - 1),
            elems: args,
            at: (indent, col),
            shape: &PARENS,
            seps: &seps,
        },
        |_, a, _| smallvec![cond_arg(a)],
    )
}

fn cond_arg(pair: Pair<Rule>) -> String {
    match pair.as_rule() {
        Rule::value => value(pair),
        // Comparators, `object[Property]` and names are single tokens.
        _ => pair.as_str().to_string(),
    }
}

/// `Serial*`, `RetryOnFail(Serial*, 3)`: parentheses kept where written, even empty.
fn proc_expr(pair: Pair<Rule>) -> String {
    let text = pair.as_str();
    let mut inner = pair.into_inner();
    let name = inner.next().expect("a processor has a name").as_str();
    let rest = after_blanks(&text[name.len()..]);
    let args: Vec<String> = inner
        .map(|a| match a.as_rule() {
            Rule::proc_expr => proc_expr(a),
            _ => quantity(a),
        })
        .collect();
    if rest.starts_with('(') || !args.is_empty() {
        format!("{name}({})", args.join(", "))
    } else {
        name.to_string()
    }
}

/// `name` or `name(args)`: a child, or an `exec:` target.
pub(super) fn call(p: &mut Printer, pair: Pair<Rule>, indent: usize) -> Lines {
    let (start, end) = p.range(&pair);
    let mut inner = pair.into_inner();
    let name = inner.next().expect("a call has a name");
    let head = name.as_str();
    let args: Elems = inner.collect();
    if args.is_empty() {
        return smallvec![head.to_string()];
    }
    let open = p.bracket(start + head.len(), b'(');
    let seps: Seps = smallvec![", "; args.len() - 1];
    let col = indent + head.len();
    p.list(
        List {
            head,
            brackets: (open, end - 1),
            elems: args,
            at: (indent, col),
            shape: &PARENS,
            seps: &seps,
        },
        |_, a, _| smallvec![arg(a)],
    )
}

/// `name.axis: value` or a positional value.
fn arg(pair: Pair<Rule>) -> String {
    let mut out = String::with_capacity(pair.as_str().len() + 2);
    for part in pair.into_inner() {
        match part.as_rule() {
            Rule::arg_name => {
                out.push_str(part.as_str());
                out.push_str(": ");
            }
            Rule::value => out.push_str(&value(part)),
            _ => out.push_str(part.as_str()),
        }
    }
    out
}

/// A literal: `80 N`, `[0, 0, 0.2] m`, `"hole"`, `true`.
fn value(pair: Pair<Rule>) -> String {
    let v = pair.into_inner().next().expect("a value has one literal");
    match v.as_rule() {
        Rule::quantity => quantity(v),
        Rule::vector => {
            let mut items = Vec::new();
            let mut unit = None;
            for part in v.into_inner() {
                match part.as_rule() {
                    Rule::quantity => items.push(quantity(part)),
                    _ => unit = Some(part.as_str()),
                }
            }
            let list = format!("[{}]", items.join(", "));
            match unit {
                Some(u) => format!("{list} {u}"),
                None => list,
            }
        }
        _ => v.as_str().to_string(),
    }
}

/// A number as written, then its unit after one blank: `80 N`.
fn quantity(pair: Pair<Rule>) -> String {
    let mut parts = pair.into_inner();
    let number = parts.next().expect("a quantity has a number").as_str();
    match parts.next() {
        Some(unit) => {
            let unit = unit.as_str();
            let mut out = String::with_capacity(number.len() + 1 + unit.len());
            out.push_str(number);
            out.push(' ');
            out.push_str(unit);
            out
        }
        None => number.to_string(),
    }
}

/// Whether a condition argument is a number or vector without a unit: a name
/// right after it, with only a blank between, would be read as its unit.
fn bare_number(pair: &Pair<Rule>) -> bool {
    pair.as_rule() == Rule::value
        && pair.clone().into_inner().next().is_some_and(|v| {
            matches!(v.as_rule(), Rule::quantity | Rule::vector)
                && !v.into_inner().any(|part| part.as_rule() == Rule::unit)
        })
}

/// The text after leading blanks and comments.
fn after_blanks(mut text: &str) -> &str {
    loop {
        text = text.trim_start();
        match text.strip_prefix('#') {
            Some(rest) => text = rest.find('\n').map_or("", |i| &rest[i..]),
            None => return text,
        }
    }
}

//! Our pest → diagnostic adapter: the file, the position, and human names for what was expected.

use super::grammar::Rule;
use crate::code::Code;
use crate::diag::{Diagnostic, FileId, Span};

/// The words a declaration starts with: found where a syntax error is, the one before it is not closed.
const ITEM_STARTS: [&str; 4] = ["`skill`", "`primitive`", "`use`", "`library`"];

/// Adapts a pest error to a diagnostic with the file, the exact position and
/// human names for what was expected (pest's own miette support loses the file).
pub(super) fn pest_error(
    file: FileId,
    src: &str,
    base: usize,
    e: pest::error::Error<Rule>,
) -> Diagnostic {
    let expected = Expected::of(&e);
    let found = Found::at(src, base + expected.at);
    if (found.len == 0 || found.starts_item())
        && let Some(d) = unclosed_bracket(file, src, base, &found)
    {
        return d;
    }
    let names: Vec<&str> = expected.names.iter().map(String::as_str).collect();
    let expected_text = match names.as_slice() {
        [] => "something else".to_string(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} or {}", init.join(", "), last),
    };
    Diagnostic::error(
        Code::Syntax,
        format!("expected {expected_text}, found {}", found.text),
    )
    .label(
        Span::new(file, found.at, found.at + found.len),
        format!("expected {expected_text}"),
    )
    .help_opt(help(&found, &names))
}

/// What pest expected where it failed, by human names.
struct Expected {
    /// Where it failed, from the start of the item being parsed.
    at: usize,
    /// The names of what it expected there, sorted, each once.
    names: Vec<String>,
}

impl Expected {
    fn of(e: &pest::error::Error<Rule>) -> Expected {
        let attempts = e.parse_attempts();
        let at = match (&attempts, &e.location) {
            (Some(a), _) => a.max_position,
            (None, &pest::error::InputLocation::Pos(p)) => p,
            (None, &pest::error::InputLocation::Span((s, _))) => s,
        };
        let mut names: Vec<String> = Vec::new();
        if let Some(a) = &attempts {
            for t in a.expected_tokens() {
                let token = t.to_string();
                let name = token_name(&token);
                if !is_noise(&token, &name) {
                    names.push(name);
                }
            }
            for stack in a.call_stacks() {
                let rule = stack.deepest.get_rule().copied().or(stack.parent);
                if let Some(name) = rule.and_then(rule_name) {
                    names.push(name.to_string());
                }
            }
        }
        if names.is_empty()
            && let pest::error::ErrorVariant::ParsingError { positives, .. } = &e.variant
        {
            names.extend(
                positives
                    .iter()
                    .filter_map(|r| rule_name(*r))
                    .map(String::from),
            );
        }
        names.retain(|n| !n.is_empty());
        names.sort_unstable();
        names.dedup();
        Expected { at, names }
    }
}

/// Whether an expected token, called `name`, says too little to name in a message.
/// Literal tokens display as themselves; ranges and built-ins say little to a
/// user, but for `value_start`'s, whose ranges are named "a value".
fn is_noise(token: &str, name: &str) -> bool {
    let range = token.chars().count() == 4 && token.contains("..");
    matches!(token, " " | "\n" | "\t" | "\r" | "#" | "BUILTIN_RULE") || (range && name != "a value")
}

/// What is found where parsing failed: a word or one character, none at the end of the file.
struct Found {
    /// Its offset in the file.
    at: usize,
    /// Its length in bytes: 0 at the end of the file.
    len: usize,
    /// How a message names it: quoted, or "the end of the file".
    text: String,
}

impl Found {
    fn at(src: &str, at: usize) -> Found {
        let rest = &src[at..];
        let len = match rest.chars().next() {
            None => 0,
            Some(c) if c.is_alphanumeric() || c == '_' => rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(rest.len()),
            Some(c) => c.len_utf8(),
        };
        let text = if len == 0 {
            "the end of the file".to_string()
        } else {
            format!("`{}`", &rest[..len])
        };
        Found { at, len, text }
    }

    /// Whether it is the word a declaration starts with.
    fn starts_item(&self) -> bool {
        ITEM_STARTS.contains(&self.text.as_str())
    }
}

/// The help line of a syntax error: the likely fix for what was `found` where
/// the `expected` names were.
fn help(found: &Found, expected: &[&str]) -> Option<String> {
    let text = if found.len == 0 {
        "a block is not closed: each `{` needs its `}`, each `(` its `)`"
    } else if found.starts_item() {
        "the declaration before this one is not closed: its `{` needs a `}`"
    } else if expected.contains(&"`:`") {
        "a `:` goes between a name and what it is: `processor: Serial`, `gripper: Gripper`"
    } else if expected
        .contains(&"a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)")
    {
        "a skill's body holds only its fields; children go inside `children { ... }`"
    } else if expected.contains(&"`skill`, `primitive`, `use` or `library`") {
        "a file holds `skill` and `primitive` declarations, `use \"file.skill\"` and `library`"
    } else {
        return None;
    };
    Some(text.to_string())
}

/// At the end of the file or the start of the next declaration, the error of a
/// bracket left open before it, if one is: reported at the bracket, which is
/// where the fix goes.
fn unclosed_bracket(file: FileId, src: &str, base: usize, found: &Found) -> Option<Diagnostic> {
    let (o, misplaced) = super::unclosed::unclosed(src, base, found.at)?;
    let bracket = &src[o..=o];
    let close = match bracket {
        "{" => "}",
        "(" => ")",
        _ => "]",
    };
    let here = if found.len == 0 {
        "the file ends here"
    } else {
        "the next declaration starts here"
    };
    let help = if misplaced {
        format!(
            "add its `{close}`: the `{close}` below it, at another indentation, closed the outer block instead"
        )
    } else {
        format!("add a `{close}` where the block it opens ends")
    };
    Some(
        Diagnostic::error(Code::Syntax, format!("this `{bracket}` is not closed"))
            .label(
                Span::new(file, o, o + 1),
                format!("this `{bracket}` has no `{close}`"),
            )
            .label(Span::new(file, found.at, found.at + found.len), here)
            .help(help),
    )
}

/// What an expected literal token is called in messages: structural tokens as
/// themselves, the rest by what they begin; empty for tokens that only continue a word.
pub(super) fn token_name(token: &str) -> String {
    match token {
        // `_` only continues a word; `nan` and `inf` are parsed only to be refused.
        "_" | "NAN" | "INF" | "INFINITY" => String::new(),
        "!=" | "<=" | "<" | "=" | ">=" | ">" => "a comparison operator".into(),
        // The ranges are `value_start`'s.
        "\"" | "+" | "-" | "[" | "true" | "false" | "\"..\"" | "[..[" => "a value".into(),
        "children" | "exec" | "params" | "post" | "pre" | "processor" => {
            "a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)".into()
        }
        "library" | "primitive" | "skill" | "use" => {
            "`skill`, `primitive`, `use` or `library`".into()
        }
        other => format!("`{other}`"),
    }
}

/// What a rule is called in messages; `None` for rules that only make noise there.
pub(super) fn rule_name(rule: Rule) -> Option<&'static str> {
    Some(match rule {
        Rule::EOI => "the end of the file",
        Rule::use_decl | Rule::library_decl | Rule::skill | Rule::primitive => {
            "`skill`, `primitive`, `use` or `library`"
        }
        Rule::kw_use | Rule::kw_library | Rule::kw_skill | Rule::kw_primitive => {
            "`skill`, `primitive`, `use` or `library`"
        }
        Rule::name | Rule::ident => "a name",
        Rule::skill_type => "a type",
        Rule::body => "`{`",
        Rule::params
        | Rule::pre
        | Rule::post
        | Rule::processor
        | Rule::children
        | Rule::exec
        | Rule::kw_params
        | Rule::kw_pre
        | Rule::kw_post
        | Rule::kw_processor
        | Rule::kw_children
        | Rule::kw_exec => "a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)",
        Rule::param => "a parameter (`name: Type` or `name: value`)",
        Rule::object_type => "an object type",
        Rule::condition | Rule::negation => "a condition",
        Rule::comparator => "a comparison operator",
        Rule::access => "`object[Property]`",
        Rule::proc_expr | Rule::proc_name => "a processor",
        Rule::call => "a skill or primitive",
        Rule::arg | Rule::arg_name => "an argument",
        Rule::value | Rule::quantity | Rule::number => "a value",
        Rule::vector => "a vector",
        Rule::unit | Rule::unit_factor => "a unit",
        Rule::string | Rule::string_body => "a string",
        Rule::boolean => "`true` or `false`",
        _ => return None,
    })
}

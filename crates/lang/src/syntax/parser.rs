//! The pest parser over `grammar/skill.pest`, its error adapter, and the AST builder.
//!
//! Naming rule: every `build_*` function turns one pest pair of the rule of the
//! same name into one AST node. A file is parsed one item at a time, so that
//! after a syntax error the parser resumes at the next top-level item and one
//! run reports every broken skill.

use pest::Parser as _;
use pest::iterators::Pair;

use super::ast::*;
use crate::diag::{Diagnostic, FileId, Span};
use crate::units::{self, Dim};

#[derive(pest_derive::Parser)]
#[grammar = "../../../grammar/skill.pest"]
struct SkillParser;

/// Deeper bracket nesting than this is refused before parsing: no real skill
/// nests so deep, and the limit keeps the recursive parser far from the stack's end.
pub const MAX_NESTING: usize = 64;

/// Parses one file's text into its AST and the syntax errors found.
pub fn parse(file: FileId, src: &str) -> (File, Vec<Diagnostic>) {
    if let Some(d) = check_nesting(file, src) {
        return (File::default(), vec![d]);
    }
    // A large file is parsed in two halves, split where a top-level item starts, on
    // two threads. Should either half fail, the whole file is parsed again in one
    // piece, so that diagnostics never depend on where the split fell.
    if src.len() >= PARALLEL_BYTES
        && let Some(mid) = resync(src, src.len() / 2)
    {
        let (a, b) = std::thread::scope(|s| {
            let second = s.spawn(|| parse_range(file, src, mid, src.len()));
            (parse_range(file, src, 0, mid), second.join())
        });
        if let (a, Ok(b)) = (a, b)
            && a.1.is_empty()
            && b.1.is_empty()
            && b.0.library.is_none()
        {
            let (mut ast, other) = (a.0, b.0);
            ast.uses.extend(other.uses);
            ast.decls.extend(other.decls);
            return (ast, Vec::new());
        }
    }
    parse_range(file, src, 0, src.len())
}

/// Files from this size on are parsed on two threads.
const PARALLEL_BYTES: usize = 1 << 20;

/// Parses the items of `src[start..end]`; spans are offsets in `src`.
fn parse_range(file: FileId, src: &str, start: usize, end: usize) -> (File, Vec<Diagnostic>) {
    let mut ast = File::default();
    let mut diags = Vec::new();
    let mut pos = start;
    let src = &src[..end];
    loop {
        match SkillParser::parse(Rule::step, &src[pos..]) {
            Ok(mut pairs) => {
                let step = pairs.next().expect("the step rule always yields one pair");
                let end = pos + step.as_span().end();
                let mut b = Builder {
                    file,
                    base: pos,
                    diags: &mut diags,
                };
                let mut at_end = true;
                for item in step.into_inner() {
                    at_end = false;
                    match item.as_rule() {
                        Rule::use_decl => ast.uses.push(b.build_use(item)),
                        Rule::library_decl => {
                            let span = b.span(&item);
                            if let Some(first) = ast.library {
                                b.diags.push(
                                    Diagnostic::warning(
                                        "repeated-library",
                                        "`library` is written twice",
                                    )
                                    .label(span, "written again here")
                                    .label(first, "first written here")
                                    .help("remove one of them"),
                                );
                            }
                            ast.library.get_or_insert(span);
                        }
                        Rule::skill | Rule::primitive => ast.decls.push(b.build_decl(item)),
                        Rule::EOI => at_end = true,
                        _ => unreachable!("step yields an item or EOI"),
                    }
                }
                if at_end || end == pos {
                    break;
                }
                pos = end;
            }
            Err(e) => {
                // Detailed attempts (which tokens were expected where) cost time, so they
                // are only recorded when parsing the failed item again.
                pest::set_error_detail(true);
                let detailed = SkillParser::parse(Rule::step, &src[pos..]).err();
                pest::set_error_detail(false);
                let d = pest_error(file, src, pos, detailed.unwrap_or(e));
                let failed_at = d.primary().map_or(pos, |l| l.span.start as usize);
                diags.push(d);
                match resync(src, failed_at.max(pos + 1)) {
                    Some(next) => pos = next,
                    None => break,
                }
            }
        }
    }
    (ast, diags)
}

/// Refuses nesting deeper than [`MAX_NESTING`], outside comments and strings.
fn check_nesting(file: FileId, src: &str) -> Option<Diagnostic> {
    let bytes = src.as_bytes();
    let mut depth = 0usize;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'#' => {
                while i < bytes.len() && bytes[i] != b'\n' {
                    i += 1;
                }
            }
            b'"' => {
                i += 1;
                while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
                    i += if bytes[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    return Some(
                        Diagnostic::error(
                            "too-deep",
                            format!("brackets nest more than {MAX_NESTING} levels deep"),
                        )
                        .label(Span::new(file, i, i + 1), format!("level {depth} opens here"))
                        .help("a tree gets its depth from children that name other skills, not from nested brackets"),
                    );
                }
            }
            b')' | b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
        i += 1;
    }
    None
}

/// The start of the next line, from `from` on, that begins a top-level item.
fn resync(src: &str, from: usize) -> Option<usize> {
    let mut at = from.min(src.len());
    while !src.is_char_boundary(at) {
        at += 1;
    }
    let mut first = at == 0 || src.as_bytes().get(at - 1) == Some(&b'\n');
    loop {
        if !first {
            at += src[at..].find('\n')? + 1;
        }
        first = false;
        let rest = &src[at..];
        let word_end = rest
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        if matches!(&rest[..word_end], "skill" | "primitive" | "use" | "library") {
            return Some(at);
        }
    }
}

/// Adapts a pest error to a diagnostic with the file, the exact position and
/// human names for what was expected (pest's own miette support loses the file).
fn pest_error(file: FileId, src: &str, base: usize, e: pest::error::Error<Rule>) -> Diagnostic {
    let attempts = e.parse_attempts();
    let at = base
        + match (&attempts, e.location) {
            (Some(a), _) => a.max_position,
            (None, pest::error::InputLocation::Pos(p)) => p,
            (None, pest::error::InputLocation::Span((s, _))) => s,
        };
    let rest = &src[at..];
    let found_len = match rest.chars().next() {
        None => 0,
        Some(c) if c.is_alphanumeric() || c == '_' => rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len()),
        Some(c) => c.len_utf8(),
    };
    let found = if found_len == 0 {
        "the end of the file".to_string()
    } else {
        format!("`{}`", &rest[..found_len])
    };
    let mut owned: Vec<String> = Vec::new();
    if let Some(a) = &attempts {
        for t in a.expected_tokens() {
            // Literal tokens display as themselves; ranges and built-ins say little to a user.
            let token = t.to_string();
            let noise = matches!(
                token.as_str(),
                " " | "\n" | "\t" | "\r" | "#" | "BUILTIN_RULE"
            ) || (token.chars().count() == 4 && token.contains(".."));
            if !noise {
                owned.push(token_name(&token));
            }
        }
        for stack in a.call_stacks() {
            let rule = stack.deepest.get_rule().copied().or(stack.parent);
            if let Some(name) = rule.and_then(rule_name) {
                owned.push(name.to_string());
            }
        }
    }
    if owned.is_empty()
        && let pest::error::ErrorVariant::ParsingError { positives, .. } = &e.variant
    {
        owned.extend(
            positives
                .iter()
                .filter_map(|r| rule_name(*r))
                .map(String::from),
        );
    }
    owned.retain(|n| !n.is_empty());
    owned.sort_unstable();
    owned.dedup();
    let expected: Vec<&str> = owned.iter().map(String::as_str).collect();
    let expected_text = match expected.as_slice() {
        [] => "something else".to_string(),
        [one] => one.to_string(),
        [init @ .., last] => format!("{} or {}", init.join(", "), last),
    };
    let help = if found_len == 0 {
        Some("a block is not closed: each `{` needs its `}`, each `(` its `)`".to_string())
    } else if ["`skill`", "`primitive`", "`use`", "`library`"].contains(&found.as_str()) {
        Some("the declaration before this one is not closed: its `{` needs a `}`".to_string())
    } else if expected.contains(&"`:`") {
        Some(
            "a `:` goes between a name and what it is: `processor: Serial`, `gripper: Gripper`"
                .to_string(),
        )
    } else if expected
        .contains(&"a field (`params`, `pre`, `post`, `processor`, `children`, `exec`)")
    {
        Some(
            "a skill's body holds only its fields; children go inside `children { ... }`"
                .to_string(),
        )
    } else if expected.contains(&"`skill`, `primitive`, `use` or `library`") {
        Some(
            "a file holds `skill` and `primitive` declarations, `use \"file.skill\"` and `library`"
                .to_string(),
        )
    } else {
        None
    };
    Diagnostic::error("syntax", format!("expected {expected_text}, found {found}"))
        .label(
            Span::new(file, at, at + found_len),
            format!("expected {expected_text}"),
        )
        .help_opt(help)
}

/// What an expected literal token is called in messages: structural tokens as
/// themselves, the rest by what they begin; empty for tokens that only continue a word.
fn token_name(token: &str) -> String {
    match token {
        "_" => String::new(),
        "!=" | "<=" | "<" | "=" | ">=" | ">" => "a comparison operator".into(),
        "\"" | "+" | "-" | "[" | "true" | "false" => "a value".into(),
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
fn rule_name(rule: Rule) -> Option<&'static str> {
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

/// Builds AST nodes from the pairs of one item; `base` is the item's offset in the file.
struct Builder<'d> {
    file: FileId,
    base: usize,
    diags: &'d mut Vec<Diagnostic>,
}

impl Builder<'_> {
    fn span(&self, pair: &Pair<Rule>) -> Span {
        let s = pair.as_span();
        let len = match pair.as_rule() {
            // Rules that end in an optional part also take the blanks and comments
            // before it when it is absent; the span should not.
            Rule::proc_expr
            | Rule::call
            | Rule::object_type
            | Rule::vector
            | Rule::param
            | Rule::arg => significant_len(pair.as_str()),
            _ => s.end() - s.start(),
        };
        Span::new(
            self.file,
            self.base + s.start(),
            self.base + s.start() + len,
        )
    }

    fn build_ident(&self, pair: Pair<Rule>) -> Ident {
        Ident {
            span: self.span(&pair),
            text: pair.as_str().into(),
        }
    }

    fn build_use(&mut self, pair: Pair<Rule>) -> Use {
        let span = self.span(&pair);
        let string = pair.into_inner().nth(1).expect("use has a string");
        Use {
            path: self.build_string(string).text,
            span,
        }
    }

    fn build_decl(&mut self, pair: Pair<Rule>) -> Decl {
        let kind = if pair.as_rule() == Rule::skill {
            DeclKind::Skill
        } else {
            DeclKind::Primitive
        };
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let keyword = self.span(&inner.next().expect("keyword"));
        let name = self.build_ident(inner.next().expect("name"));
        let mut decl = Decl {
            kind,
            name,
            ty: None,
            params: Vec::new(),
            pre: Vec::new(),
            post: Vec::new(),
            processor: None,
            children: None,
            exec: None,
            keyword,
            span,
        };
        let mut seen: Vec<(Rule, Span)> = Vec::new();
        for part in inner {
            match part.as_rule() {
                Rule::skill_type => decl.ty = Some(self.build_ident(part)),
                Rule::body => {
                    for field in part.into_inner() {
                        let rule = field.as_rule();
                        let mut parts = field.clone().into_inner();
                        let kw = self.span(&parts.next().expect("field keyword"));
                        if let Some((_, first)) = seen.iter().find(|(r, _)| *r == rule) {
                            self.diags.push(
                                Diagnostic::error(
                                    "duplicate-field",
                                    format!(
                                        "`{}` is given twice in `{}`",
                                        field_name(rule),
                                        decl.name.text
                                    ),
                                )
                                .label(kw, "given again here")
                                .label(*first, "first given here")
                                .help("merge the two into one"),
                            );
                            continue;
                        }
                        seen.push((rule, kw));
                        match rule {
                            Rule::params => {
                                decl.params = parts.map(|p| self.build_param(p)).collect()
                            }
                            Rule::pre => {
                                decl.pre = parts.map(|p| self.build_condition(p)).collect()
                            }
                            Rule::post => {
                                decl.post = parts.map(|p| self.build_condition(p)).collect()
                            }
                            Rule::processor => {
                                decl.processor =
                                    Some(self.build_proc_expr(parts.next().expect("proc")))
                            }
                            Rule::children => {
                                decl.children = Some(parts.map(|p| self.build_call(p)).collect())
                            }
                            Rule::exec => {
                                decl.exec = Some(self.build_call(parts.next().expect("call")))
                            }
                            _ => unreachable!("body holds fields only"),
                        }
                    }
                }
                _ => unreachable!("a declaration holds a type and a body"),
            }
        }
        decl
    }

    fn build_param(&mut self, pair: Pair<Rule>) -> Param {
        let mut inner = pair.into_inner();
        let name = self.build_ident(inner.next().expect("param name"));
        let what = inner.next().expect("param kind");
        let kind = match what.as_rule() {
            Rule::value => ParamKind::Value(self.build_value(what)),
            Rule::object_type => {
                let mut parts = what.into_inner();
                let ty = self.build_ident(parts.next().expect("type"));
                let label = parts.next().map(|s| self.build_string(s));
                ParamKind::Object { ty, label }
            }
            _ => unreachable!("a parameter is a value or an object type"),
        };
        Param { name, kind }
    }

    fn build_condition(&mut self, pair: Pair<Rule>) -> Condition {
        let span = self.span(&pair);
        let mut negations = 0;
        let mut name = None;
        let mut args = Vec::new();
        for part in pair.into_inner() {
            match part.as_rule() {
                Rule::negation => negations += 1,
                Rule::ident if name.is_none() => name = Some(self.build_ident(part)),
                Rule::ident => args.push(CondArg::Name(self.build_ident(part))),
                Rule::comparator => args.push(CondArg::Comparator {
                    op: part.as_str().to_string(),
                    span: self.span(&part),
                }),
                Rule::access => {
                    let span = self.span(&part);
                    let mut ids = part.into_inner();
                    let object = self.build_ident(ids.next().expect("object"));
                    let property = self.build_ident(ids.next().expect("property"));
                    args.push(CondArg::Access {
                        object,
                        property,
                        span,
                    });
                }
                Rule::value => args.push(CondArg::Value(self.build_value(part))),
                _ => unreachable!("condition parts"),
            }
        }
        Condition {
            negations,
            name: name.expect("a condition has a name"),
            args,
            span,
        }
    }

    fn build_proc_expr(&mut self, pair: Pair<Rule>) -> ProcExpr {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = self.build_ident(inner.next().expect("processor name"));
        let has_parens = span.end > name.span.end;
        let mut args = Vec::new();
        for part in inner {
            match part.as_rule() {
                Rule::number => {
                    let span = self.span(&part);
                    let value = self.build_number(part.as_str(), span);
                    args.push(ProcArg::Number { value, span });
                }
                Rule::proc_expr => args.push(ProcArg::Proc(self.build_proc_expr(part))),
                _ => unreachable!("processor arguments"),
            }
        }
        ProcExpr {
            name,
            args: (has_parens || !args.is_empty()).then_some(args),
            span,
        }
    }

    fn build_call(&mut self, pair: Pair<Rule>) -> Call {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = self.build_ident(inner.next().expect("call name"));
        let args = inner.map(|a| self.build_arg(a)).collect();
        Call { name, args, span }
    }

    fn build_arg(&mut self, pair: Pair<Rule>) -> Arg {
        let span = self.span(&pair);
        let mut name = None;
        let mut value = None;
        for part in pair.into_inner() {
            match part.as_rule() {
                Rule::arg_name => name = Some(self.build_ident(part)),
                Rule::value => value = Some(ArgValue::Value(self.build_value(part))),
                Rule::ident => value = Some(ArgValue::Name(self.build_ident(part))),
                _ => unreachable!("argument parts"),
            }
        }
        Arg {
            name,
            value: value.expect("an argument has a value"),
            span,
        }
    }

    fn build_value(&mut self, pair: Pair<Rule>) -> Value {
        let inner = pair.into_inner().next().expect("value kind");
        let span = self.span(&inner);
        match inner.as_rule() {
            Rule::quantity => Value::Quantity(self.build_quantity(inner)),
            Rule::vector => {
                let mut items = Vec::new();
                let mut unit = None;
                for part in inner.into_inner() {
                    match part.as_rule() {
                        Rule::quantity => items.push(self.build_quantity(part)),
                        Rule::unit => unit = Some(part),
                        _ => unreachable!("vector parts"),
                    }
                }
                if let Some(unit) = unit {
                    let unit_span = self.span(&unit);
                    let (factor, dim) = self.build_unit(unit);
                    for q in &mut items {
                        if q.dim.is_some() {
                            self.diags.push(
                                Diagnostic::error(
                                    "unit-twice",
                                    "this element has a unit, and so has the vector",
                                )
                                .label(q.span, "unit here")
                                .label(unit_span, "and here")
                                .help("give the unit once, after the `]`, or on every element"),
                            );
                        }
                        q.value *= factor;
                        q.dim = dim;
                    }
                }
                if items.len() != 3 {
                    self.diags.push(
                        Diagnostic::error(
                            "vector-size",
                            format!("a vector has 3 elements, this one has {}", items.len()),
                        )
                        .label(span, "not a 3-vector")
                        .help("write x, y and z: `[0, 0, 0.2] m`"),
                    );
                }
                Value::Vector { items, span }
            }
            Rule::string => Value::Str(self.build_string(inner)),
            Rule::boolean => Value::Bool {
                value: inner.as_str() == "true",
                span,
            },
            _ => unreachable!("value kinds"),
        }
    }

    fn build_quantity(&mut self, pair: Pair<Rule>) -> Quantity {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let number = inner.next().expect("number");
        let mut value = self.build_number(number.as_str(), self.span(&number));
        let mut dim = None;
        if let Some(unit) = inner.next() {
            let (factor, d) = self.build_unit(unit);
            value *= factor;
            dim = d;
        }
        Quantity { value, dim, span }
    }

    fn build_number(&mut self, text: &str, span: Span) -> f64 {
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => v,
            _ => {
                self.diags.push(
                    Diagnostic::error(
                        "number-range",
                        "this number is too large for a 64-bit float",
                    )
                    .label(span, "out of range")
                    .help("numbers must be finite; use a unit prefix for large values"),
                );
                0.0
            }
        }
    }

    /// The unit's factor to SI and its dimension; an unknown unit is reported and read as SI.
    fn build_unit(&mut self, pair: Pair<Rule>) -> (f64, Option<Dim>) {
        let span = self.span(&pair);
        match units::parse_unit(pair.as_str()) {
            Ok((f, d)) => (f, Some(d)),
            Err(e) => {
                let at = Span::new(
                    self.file,
                    span.start as usize + e.start,
                    span.start as usize + e.end,
                );
                let suggestion = crate::suggest::closest(&e.word, units::unit_names());
                self.diags.push(
                    Diagnostic::error("unknown-unit", format!("unknown unit `{}`", e.word))
                        .label(at, "not a unit")
                        .help(match suggestion {
                            Some(s) => format!("did you mean `{s}`?"),
                            None => format!(
                                "known units: {}",
                                units::unit_names().collect::<Vec<_>>().join(", ")
                            ),
                        }),
                );
                (1.0, None)
            }
        }
    }

    fn build_string(&mut self, pair: Pair<Rule>) -> Str {
        let span = self.span(&pair);
        let body = pair.into_inner().next().expect("string body");
        let raw = body.as_str();
        let mut text = String::with_capacity(raw.len());
        let mut chars = raw.char_indices();
        while let Some((i, c)) = chars.next() {
            if c != '\\' {
                text.push(c);
                continue;
            }
            match chars.next() {
                Some((_, 'n')) => text.push('\n'),
                Some((_, 't')) => text.push('\t'),
                Some((_, '"')) => text.push('"'),
                Some((_, '\\')) => text.push('\\'),
                Some((_, other)) => {
                    let start = self.base + body.as_span().start() + i;
                    self.diags.push(
                        Diagnostic::error("bad-escape", format!("unknown escape `\\{other}`"))
                            .label(
                                Span::new(self.file, start, start + 1 + other.len_utf8()),
                                "not an escape",
                            )
                            .help("the escapes are \\n, \\t, \\\" and \\\\"),
                    );
                }
                None => {}
            }
        }
        Str { text, span }
    }
}

/// The length of `text` without its trailing blanks and comments.
fn significant_len(text: &str) -> usize {
    let (mut end, mut in_string, mut in_comment, mut escaped) = (0, false, false, false);
    for (i, c) in text.char_indices() {
        if in_comment {
            in_comment = c != '\n';
            continue;
        }
        if in_string {
            if escaped {
                escaped = false;
            } else if c == '\\' {
                escaped = true;
            } else if c == '"' {
                in_string = false;
            }
        } else if c == '#' {
            in_comment = true;
            continue;
        } else if c == '"' {
            in_string = true;
        } else if c.is_whitespace() {
            continue;
        }
        end = i + c.len_utf8();
    }
    end
}

fn field_name(rule: Rule) -> &'static str {
    match rule {
        Rule::params => "params",
        Rule::pre => "pre",
        Rule::post => "post",
        Rule::processor => "processor",
        Rule::children => "children",
        Rule::exec => "exec",
        _ => "field",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parsing_in_two_halves_gives_the_one_piece_result() {
        let mut src = String::new();
        let mut i = 0;
        while src.len() < 2 * PARALLEL_BYTES {
            src.push_str(&format!(
                "skill s{i} : T {{ params {{ g: Gripper }} pre {{ isGrounded(g) }} children {{ ConfigMotion(k.z: {i} N/m), Wait(1 s) }} }}\n"
            ));
            i += 1;
        }
        let (whole, d1) = parse_range(FileId(0), &src, 0, src.len());
        let (halves, d2) = parse(FileId(0), &src);
        assert!(d1.is_empty() && d2.is_empty());
        assert_eq!(whole, halves);
        let last = halves.decls.last().unwrap();
        assert_eq!(last.name.text, format!("s{}", i - 1));
        assert_eq!(
            &src[last.name.span.range()],
            last.name.text.as_str(),
            "spans stay file offsets"
        );
    }
}

//! The AST builder: pest pairs into [`File`]s with spans; numbers and units resolved to SI.

use pest::iterators::Pair;

use super::ast::*;
use super::grammar::Rule;
use crate::code::Code;
use crate::diag::{Diagnostic, FileId, Span};
use crate::vocab::units::{self, Dim};

/// Builds AST nodes from the pairs of one item; `base` is the item's offset in the file.
pub(super) struct Builder<'d> {
    pub(super) file: FileId,
    pub(super) base: usize,
    pub(super) diags: &'d mut Vec<Diagnostic>,
}

impl Builder<'_> {
    pub(super) fn span(&self, pair: &Pair<Rule>) -> Span {
        let s = pair.as_span();
        let len = pair_len(pair);
        Span::new(
            self.file,
            self.base + s.start(),
            self.base + s.start() + len,
        )
    }

    pub(super) fn build_ident(&self, pair: Pair<Rule>) -> Ident {
        Ident {
            span: self.span(&pair),
            text: pair.as_str().into(),
        }
    }

    pub(super) fn build_use(&mut self, pair: Pair<Rule>) -> Use {
        let span = self.span(&pair);
        let string = pair.into_inner().nth(1).expect("use has a string");
        Use {
            path: self.build_string(string).text,
            span,
        }
    }

    pub(super) fn build_decl(&mut self, pair: Pair<Rule>) -> Decl {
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
                                    Code::DuplicateField,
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
                                decl.params = parts.map(|p| self.build_param(p)).collect();
                            }
                            Rule::pre => {
                                decl.pre = parts.map(|p| self.build_condition(p)).collect();
                            }
                            Rule::post => {
                                decl.post = parts.map(|p| self.build_condition(p)).collect();
                            }
                            Rule::processor => {
                                decl.processor =
                                    Some(self.build_proc_expr(parts.next().expect("proc")));
                            }
                            Rule::children => {
                                decl.children = Some(parts.map(|p| self.build_call(p)).collect());
                            }
                            Rule::exec => {
                                decl.exec = Some(self.build_call(parts.next().expect("call")));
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

    pub(super) fn build_param(&mut self, pair: Pair<Rule>) -> Param {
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

    pub(super) fn build_condition(&mut self, pair: Pair<Rule>) -> Condition {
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

    pub(super) fn build_proc_expr(&mut self, pair: Pair<Rule>) -> ProcExpr {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = self.build_ident(inner.next().expect("processor name"));
        let has_parens = span.end > name.span.end;
        let mut args = Vec::new();
        for part in inner {
            match part.as_rule() {
                Rule::quantity => {
                    let q = self.build_quantity(part);
                    args.push(ProcArg::Number {
                        value: q.value,
                        dim: q.dim,
                        span: q.span,
                    });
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

    pub(super) fn build_call(&mut self, pair: Pair<Rule>) -> Call {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = self.build_ident(inner.next().expect("call name"));
        let args = inner.map(|a| self.build_arg(a)).collect();
        Call { name, args, span }
    }

    pub(super) fn build_arg(&mut self, pair: Pair<Rule>) -> Arg {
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

    pub(super) fn build_value(&mut self, pair: Pair<Rule>) -> Value {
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
                    let (factor, dim, unknown) = self.build_unit(unit);
                    for q in &mut items {
                        if q.dim.is_some() {
                            self.diags.push(
                                Diagnostic::error(
                                    Code::UnitTwice,
                                    "this element has a unit, and so has the vector",
                                )
                                .label(q.span, "unit here")
                                .label(unit_span, "and here")
                                .help("give the unit once, after the `]`, or on every element"),
                            );
                        }
                        q.value *= factor;
                        q.dim = dim;
                        q.unknown_unit.clone_from(&unknown);
                    }
                }
                if items.len() != 3 {
                    self.diags.push(
                        Diagnostic::error(
                            Code::VectorSize,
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

    pub(super) fn build_quantity(&mut self, pair: Pair<Rule>) -> Quantity {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let number = inner.next().expect("number");
        let mut value = if number.as_rule() == Rule::non_finite {
            self.diags.push(
                Diagnostic::error(
                    Code::NumberRange,
                    format!("`{}` is not a finite number", number.as_str()),
                )
                .label(self.span(&number), "not finite")
                .help("every number in a skill is finite: write the value, with a unit prefix if it is large"),
            );
            0.0
        } else {
            self.build_number(number.as_str(), self.span(&number))
        };
        let (mut dim, mut unknown_unit) = (None, None);
        if let Some(unit) = inner.next() {
            let (factor, d, unknown) = self.build_unit(unit);
            value *= factor;
            (dim, unknown_unit) = (d, unknown);
        }
        Quantity {
            value,
            dim,
            unknown_unit,
            span,
        }
    }

    pub(super) fn build_number(&mut self, text: &str, span: Span) -> f64 {
        match text.parse::<f64>() {
            Ok(v) if v.is_finite() => v,
            _ => {
                self.diags.push(
                    Diagnostic::error(
                        Code::NumberRange,
                        "this number is too large for a 64-bit float",
                    )
                    .label(span, "out of range")
                    .help("numbers must be finite; use a unit prefix for large values"),
                );
                0.0
            }
        }
    }

    /// The unit's factor to SI and its dimension; an unknown unit is reported, read
    /// as SI and returned (the word that is not a unit), for the checker to word its help.
    pub(super) fn build_unit(&mut self, pair: Pair<Rule>) -> (f64, Option<Dim>, Option<Ident>) {
        let span = self.span(&pair);
        match units::parse_unit(pair.as_str()) {
            Ok((f, d)) => (f, Some(d), None),
            Err(e) => {
                let at = Span::new(
                    self.file,
                    span.start as usize + e.start,
                    span.start as usize + e.end,
                );
                self.diags.push(
                    Diagnostic::error(Code::UnknownUnit, format!("unknown unit `{}`", e.word))
                        .label(at, "not a unit")
                        .help(crate::suggest::unit_help(&e.word, None)),
                );
                let word = Ident {
                    text: e.word.as_str().into(),
                    span: at,
                };
                (1.0, None, Some(word))
            }
        }
    }

    pub(super) fn build_string(&mut self, pair: Pair<Rule>) -> Str {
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
                        Diagnostic::error(Code::BadEscape, format!("unknown escape `\\{other}`"))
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
/// A pair's length without the blanks and comments that rules ending in an
/// optional part take before it when it is absent (a `value` may end in a vector).
pub(super) fn pair_len(pair: &Pair<Rule>) -> usize {
    match pair.as_rule() {
        Rule::processor
        | Rule::exec
        | Rule::proc_expr
        | Rule::call
        | Rule::object_type
        | Rule::vector
        | Rule::param
        | Rule::arg
        | Rule::value => significant_len(pair.as_str()),
        _ => pair.as_span().end() - pair.as_span().start(),
    }
}

pub(super) fn significant_len(text: &str) -> usize {
    // Without a comment, what ends the text is blanks only (its strings are closed).
    if !text.contains('#') {
        return text.trim_end().len();
    }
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

pub(super) fn field_name(rule: Rule) -> &'static str {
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

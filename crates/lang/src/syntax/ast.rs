//! The syntax tree of a skill file, as written: names are not yet resolved.
//!
//! Every node keeps its span; spans compare equal, so trees compare by structure.

use crate::diag::Span;
use crate::units::Dim;

/// A name and where it was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    /// Inline up to 24 bytes: names rarely allocate.
    pub text: compact_str::CompactString,
    pub span: Span,
}

/// One parsed file.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct File {
    pub uses: Vec<Use>,
    /// Where `library` was written, if it was.
    pub library: Option<Span>,
    pub decls: Vec<Decl>,
}

/// `use "path"`.
#[derive(Clone, Debug, PartialEq)]
pub struct Use {
    pub path: String,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeclKind {
    Skill,
    Primitive,
}

/// A `skill` or `primitive` declaration with its fields.
#[derive(Clone, Debug, PartialEq)]
pub struct Decl {
    pub kind: DeclKind,
    pub name: Ident,
    pub ty: Option<Ident>,
    pub params: Vec<Param>,
    pub pre: Vec<Condition>,
    pub post: Vec<Condition>,
    pub processor: Option<ProcExpr>,
    pub children: Option<Vec<Call>>,
    pub exec: Option<Call>,
    /// The keyword's span, for messages about the whole declaration.
    pub keyword: Span,
    pub span: Span,
}

/// `name: Type`, `name: Type("label")` or `name: literal`.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    pub name: Ident,
    pub kind: ParamKind,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ParamKind {
    Object { ty: Ident, label: Option<Str> },
    Value(Value),
}

/// A string literal with escapes resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Str {
    pub text: String,
    pub span: Span,
}

/// A literal.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Quantity(Quantity),
    Vector { items: Vec<Quantity>, span: Span },
    Str(Str),
    Bool { value: bool, span: Span },
}

impl Value {
    pub fn span(&self) -> Span {
        match self {
            Value::Quantity(q) => q.span,
            Value::Vector { span, .. } | Value::Bool { span, .. } => *span,
            Value::Str(s) => s.span,
        }
    }
}

/// A number in SI with the dimension its unit gave, or none for a bare number.
#[derive(Clone, Debug, PartialEq)]
pub struct Quantity {
    pub value: f64,
    pub dim: Option<Dim>,
    pub span: Span,
}

/// `not`* `name(args)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// How many `not`s precede it; the condition is negated when this is odd.
    pub negations: u32,
    pub name: Ident,
    pub args: Vec<CondArg>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum CondArg {
    Comparator {
        op: String,
        span: Span,
    },
    Access {
        object: Ident,
        property: Ident,
        span: Span,
    },
    Value(Value),
    Name(Ident),
}

impl CondArg {
    pub fn span(&self) -> Span {
        match self {
            CondArg::Comparator { span, .. } | CondArg::Access { span, .. } => *span,
            CondArg::Value(v) => v.span(),
            CondArg::Name(i) => i.span,
        }
    }
}

/// `Serial*` or `RetryOnFail(Serial*, 3)`.
#[derive(Clone, Debug, PartialEq)]
pub struct ProcExpr {
    pub name: Ident,
    /// `None` without parentheses; `Some(vec![])` for `Name()`.
    pub args: Option<Vec<ProcArg>>,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ProcArg {
    Proc(ProcExpr),
    Number { value: f64, span: Span },
}

/// A child or an `exec:` target: `name` or `name(args)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Call {
    pub name: Ident,
    pub args: Vec<Arg>,
    pub span: Span,
}

/// `name.axis: value` or a positional value.
#[derive(Clone, Debug, PartialEq)]
pub struct Arg {
    pub name: Option<Ident>,
    pub value: ArgValue,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ArgValue {
    Value(Value),
    /// A parameter of the enclosing skill.
    Name(Ident),
}

impl ArgValue {
    pub fn span(&self) -> Span {
        match self {
            ArgValue::Value(v) => v.span(),
            ArgValue::Name(i) => i.span,
        }
    }
}

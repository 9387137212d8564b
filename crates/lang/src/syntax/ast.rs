//! The syntax tree of a skill file, as written: names are not yet resolved.
//!
//! Every node keeps its span; spans compare equal, so trees compare by structure.

use crate::diag::Span;
use crate::vocab::units::Dim;

/// A name and where it was written.
#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    /// Inline up to 24 bytes: names rarely allocate.
    pub text: compact_str::CompactString,
    pub(crate) span: Span,
}

/// One parsed file.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct File {
    /// Its `use "file.skill"` lines, in order.
    pub uses: Vec<Use>,
    /// Where `library` was written, if it was.
    pub library: Option<Span>,
    /// Its declarations, in order.
    pub decls: Vec<Decl>,
    /// The names of the declarations that did not parse (their syntax errors
    /// reported): they are declared, so their uses are no further error.
    pub broken: Vec<Ident>,
}

/// `use "path"`.
#[derive(Clone, Debug, PartialEq)]
pub struct Use {
    /// The path as written, relative to the using file.
    pub path: String,
    pub(crate) span: Span,
}

/// What a declaration declares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DeclKind {
    /// `skill`: a compound skill (processor and children) or a primitive in the paper's form.
    Skill,
    /// `primitive`: a primitive linked to a built-in with `exec:`.
    Primitive,
}

/// A `skill` or `primitive` declaration with its fields.
#[derive(Clone, Debug, PartialEq)]
pub struct Decl {
    /// `skill` or `primitive`.
    pub kind: DeclKind,
    /// Its name.
    pub name: Ident,
    /// The paper's `type` field.
    pub ty: Option<Ident>,
    /// The `params` field.
    pub params: Vec<Param>,
    /// The `pre` field.
    pub pre: Vec<Condition>,
    /// The `post` field.
    pub post: Vec<Condition>,
    /// The `processor` field.
    pub processor: Option<ProcExpr>,
    /// The `children` field.
    pub children: Option<Vec<Call>>,
    /// The `exec` field of a primitive.
    pub exec: Option<Call>,
    /// The keyword's span, for messages about the whole declaration.
    pub(crate) keyword: Span,
    pub(crate) span: Span,
}

/// `name: Type`, `name: Type("label")` or `name: literal`.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// Its name.
    pub name: Ident,
    /// An object of a type, or a value with its default.
    pub kind: ParamKind,
}

/// What a parameter is.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamKind {
    /// An object of a world type.
    Object {
        /// The world type its object must have.
        ty: Ident,
        /// The label it must carry, if written: `Cylinder("hole")`.
        label: Option<Str>,
    },
    /// A value: its default.
    Value(Value),
}

/// A string literal with escapes resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct Str {
    /// The text, escapes resolved.
    pub text: String,
    pub(crate) span: Span,
}

/// A literal.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number, with its unit resolved.
    Quantity(Quantity),
    /// A 3-vector `[x, y, z]`.
    Vector {
        /// The components.
        items: Vec<Quantity>,
        /// Where it was written.
        span: Span,
    },
    /// A string.
    Str(Str),
    /// `true` or `false`.
    Bool {
        /// The value.
        value: bool,
        /// Where it was written.
        span: Span,
    },
}

impl Value {
    /// Where the literal was written.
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
    /// The value in SI.
    pub value: f64,
    /// The dimension of its unit, if it had one.
    pub dim: Option<Dim>,
    /// A unit that is not one (the loader reported it): the checker words its
    /// help for the dimension the quantity's place expects.
    pub(crate) unknown_unit: Option<Ident>,
    pub(crate) span: Span,
}

/// `not`* `name(args)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Condition {
    /// How many `not`s precede it; the condition is negated when this is odd.
    pub negations: u32,
    /// The condition's name: `isType`, `property`, `relation`, ...
    pub name: Ident,
    /// Its arguments.
    pub args: Vec<CondArg>,
    /// Where it was written.
    pub span: Span,
}

/// An argument of a condition.
#[derive(Clone, Debug, PartialEq)]
pub enum CondArg {
    /// A comparator: `==`, `<`, ...
    Comparator {
        /// The operator.
        op: String,
        /// Where it was written.
        span: Span,
    },
    /// `object[property]`.
    Access {
        /// The object parameter.
        object: Ident,
        /// The property.
        property: Ident,
        /// Where it was written.
        span: Span,
    },
    /// A literal.
    Value(Value),
    /// A name: a parameter, a type, a relation.
    Name(Ident),
}

impl CondArg {
    /// Where the argument was written.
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
    /// The processor's name.
    pub name: Ident,
    /// `None` without parentheses; `Some(vec![])` for `Name()`.
    pub args: Option<Vec<ProcArg>>,
    pub(crate) span: Span,
}

/// An argument of a processor.
#[derive(Clone, Debug, PartialEq)]
pub enum ProcArg {
    /// A processor (`RetryOnFail(Serial*, 3)`).
    Proc(ProcExpr),
    /// A number (a retry count).
    Number {
        /// The value, in SI.
        value: f64,
        /// The dimension of its unit, if it had one (`5 s`).
        dim: Option<Dim>,
        /// Where it was written.
        span: Span,
    },
}

/// A child or an `exec:` target: `name` or `name(args)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Call {
    /// The callee's name.
    pub name: Ident,
    /// Its arguments.
    pub args: Vec<Arg>,
    pub(crate) span: Span,
}

/// `name.axis: value` or a positional value.
#[derive(Clone, Debug, PartialEq)]
pub struct Arg {
    /// `name.axis:`, absent for a positional value.
    pub name: Option<Ident>,
    /// The value.
    pub value: ArgValue,
    pub(crate) span: Span,
}

/// What an argument's value is.
#[derive(Clone, Debug, PartialEq)]
pub enum ArgValue {
    /// A literal.
    Value(Value),
    /// A parameter of the enclosing skill.
    Name(Ident),
}

impl ArgValue {
    /// Where the value was written.
    pub fn span(&self) -> Span {
        match self {
            ArgValue::Value(v) => v.span(),
            ArgValue::Name(i) => i.span,
        }
    }
}

/// Where each node was written, for tools that point into the text (the language server).
macro_rules! spanned {
    ($($t:ty),*) => {$(
        impl $t {
            /// Where it was written.
            pub fn span(&self) -> Span {
                self.span
            }
        }
    )*};
}
spanned!(Ident, Use, Str, Quantity, ProcExpr, Call, Arg);

impl Decl {
    /// Where the whole declaration was written, keyword to closing brace.
    pub fn span(&self) -> Span {
        self.span
    }
}

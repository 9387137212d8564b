//! The checked skill set: names resolved to indices, units to SI, every reference valid.
//!
//! This is what the executor, the enumerator and the tree drawer consume; it can
//! only be built by [`super::check`], so holding one means the input was valid.

use crate::allen::{Allen, Axis};
use crate::diag::Span;
use crate::params::MgParam;
use crate::units::Dim;

/// Index of a skill in [`Program::skills`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct SkillId(pub u32);

/// Index of a parameter in its skill's [`Skill::params`].
pub type ParamIdx = usize;

#[derive(Debug)]
pub struct Program {
    pub skills: Vec<Skill>,
    /// `None` for a library.
    pub root: Option<SkillId>,
    pub library: bool,
}

impl Program {
    pub fn skill(&self, id: SkillId) -> &Skill {
        &self.skills[id.0 as usize]
    }
    pub fn find(&self, name: &str) -> Option<SkillId> {
        self.skills
            .iter()
            .position(|s| s.name == name)
            .map(|i| SkillId(i as u32))
    }
}

#[derive(Debug)]
pub struct Skill {
    pub name: String,
    pub ty: Option<String>,
    /// The span of the name in the declaration.
    pub span: Span,
    pub params: Vec<Param>,
    pub pre: Vec<Condition>,
    pub post: Vec<Condition>,
    pub body: SkillBody,
}

#[derive(Debug)]
pub enum SkillBody {
    Compound {
        processor: Processor,
        children: Vec<Child>,
    },
    /// A declared primitive: its built-in function, with its arguments.
    Primitive(Builtin),
}

#[derive(Debug)]
pub struct Param {
    pub name: String,
    pub kind: ParamType,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ParamType {
    /// Grounds in a world object of this type (and label, if given).
    Object {
        ty: String,
        label: Option<String>,
    },
    Value(Literal),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Literal {
    /// In SI; `dim` is `None` for a bare number.
    Number {
        value: f64,
        dim: Option<Dim>,
    },
    Vector {
        value: [f64; 3],
        dim: Option<Dim>,
    },
    Str(String),
    Bool(bool),
}

impl Literal {
    pub fn dim(&self) -> Option<Dim> {
        match self {
            Literal::Number { dim, .. } | Literal::Vector { dim, .. } => *dim,
            _ => None,
        }
    }
}

#[derive(Debug)]
pub struct Condition {
    pub kind: CondKind,
    pub negated: bool,
    pub span: Span,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cmp {
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl Cmp {
    pub fn parse(op: &str) -> Option<Cmp> {
        Some(match op {
            "=" => Cmp::Eq,
            "!=" => Cmp::Ne,
            "<" => Cmp::Lt,
            "<=" => Cmp::Le,
            ">" => Cmp::Gt,
            ">=" => Cmp::Ge,
            _ => return None,
        })
    }
}

#[derive(Debug)]
pub enum CondKind {
    IsType {
        x: ParamIdx,
        ty: String,
    },
    IsGrounded {
        x: ParamIdx,
    },
    HasProperty {
        x: ParamIdx,
        property: String,
    },
    Property {
        op: Cmp,
        x: ParamIdx,
        property: String,
        value: Literal,
    },
    Relation {
        dst: ParamIdx,
        relation: Relation,
        src: ParamIdx,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// `relation(dst, Rk, src)`: src's interval on axis k stands in R to dst's.
    Allen(Allen, Axis),
    /// dst contains src in the scene graph.
    Contain,
    /// dst has src as a part.
    HasA,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Processor {
    Serial {
        memory: bool,
    },
    Selector {
        memory: bool,
    },
    ParallelFf,
    ParallelFs,
    /// The paper's cooperative parallel.
    Parallel,
    NoFail(Box<Processor>),
    RetryOnFail(Box<Processor>, u32),
}

impl Processor {
    /// The name as written in skill files.
    pub fn name(&self) -> String {
        match self {
            Processor::Serial { memory } => format!("Serial{}", if *memory { "*" } else { "" }),
            Processor::Selector { memory } => format!("Selector{}", if *memory { "*" } else { "" }),
            Processor::ParallelFf => "ParallelFf".into(),
            Processor::ParallelFs => "ParallelFs".into(),
            Processor::Parallel => "Parallel".into(),
            Processor::NoFail(p) => format!("NoFail({})", p.name()),
            Processor::RetryOnFail(p, n) => format!("RetryOnFail({}, {n})", p.name()),
        }
    }
}

#[derive(Debug)]
pub enum Child {
    Skill {
        id: SkillId,
        bindings: Vec<Binding>,
        span: Span,
    },
    Builtin(Builtin),
}

impl Child {
    pub fn span(&self) -> Span {
        match self {
            Child::Skill { span, .. } => *span,
            Child::Builtin(b) => b.span,
        }
    }
}

/// `child(param: value)`: the child's parameter reads the parent's key or a literal.
#[derive(Debug)]
pub struct Binding {
    pub param: ParamIdx,
    pub value: Operand,
}

/// A value known statically, or read from a parameter of the enclosing skill at tick time.
#[derive(Debug, Clone, PartialEq)]
pub enum Operand {
    Literal(Literal),
    Param(ParamIdx),
}

/// A use of a built-in primitive.
#[derive(Debug)]
pub struct Builtin {
    pub kind: BuiltinKind,
    pub span: Span,
}

#[derive(Debug)]
pub enum BuiltinKind {
    ConfigMotion(Vec<Setting>),
    MotionCtrl,
    Wait(Operand),
}

impl BuiltinKind {
    pub fn name(&self) -> &'static str {
        match self {
            BuiltinKind::ConfigMotion(_) => "ConfigMotion",
            BuiltinKind::MotionCtrl => "MotionCtrl",
            BuiltinKind::Wait(_) => "Wait",
        }
    }
}

/// One MG parameter set by a `ConfigMotion`: all axes (`axis: None`) or one.
#[derive(Debug, Clone)]
pub struct Setting {
    pub param: MgParam,
    pub axis: Option<u8>,
    pub value: Operand,
    pub span: Span,
}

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

/// A checked program: every skill of the entry file and the files it uses, resolved.
#[derive(Debug)]
pub struct Program {
    /// The skills, indexed by [`SkillId`].
    pub skills: Vec<Skill>,
    /// `None` for a library.
    pub root: Option<SkillId>,
    /// The entry file is marked `library`: it has no root by design.
    pub library: bool,
}

impl Program {
    /// The skill with this id.
    pub fn skill(&self, id: SkillId) -> &Skill {
        &self.skills[id.0 as usize]
    }
    /// The skill with this name, if any.
    pub fn find(&self, name: &str) -> Option<SkillId> {
        self.skills
            .iter()
            .position(|s| s.name == name)
            .map(|i| SkillId(i as u32))
    }
}

/// One resolved skill: the paper's type, name, params, pre/post conditions, and body.
#[derive(Debug)]
pub struct Skill {
    /// Its name, unique in the program.
    pub name: String,
    /// The paper's `type` field, if written.
    pub ty: Option<String>,
    /// The span of the name in the declaration.
    pub span: Span,
    /// Its parameters, in declaration order; conditions and bindings refer to them by index.
    pub params: Vec<Param>,
    /// Pre-conditions: all must hold for the skill to start (otherwise it is skipped).
    pub pre: Vec<Condition>,
    /// Post-conditions: all must hold for its success to count.
    pub post: Vec<Condition>,
    /// A processor over children, or a primitive.
    pub body: SkillBody,
}

impl Skill {
    /// The built-ins it runs itself: a primitive's function, or a compound's built-in children.
    pub fn builtins(&self) -> Vec<&Builtin> {
        match &self.body {
            SkillBody::Primitive(b) => vec![b],
            SkillBody::Compound { children, .. } => children
                .iter()
                .filter_map(|c| match c {
                    Child::Builtin(b) => Some(b),
                    Child::Skill { .. } => None,
                })
                .collect(),
        }
    }
}

/// What a skill does.
#[derive(Debug)]
pub enum SkillBody {
    /// A compound skill: a processor over its children.
    Compound {
        /// How the children are ticked.
        processor: Processor,
        /// The children, in order.
        children: Vec<Child>,
    },
    /// A declared primitive: its built-in function, with its arguments.
    Primitive(Builtin),
}

/// One parameter of a skill.
#[derive(Debug)]
pub struct Param {
    /// Its name, unique in the skill.
    pub name: String,
    /// Its type: an object of a world type, or a value.
    pub kind: ParamType,
    /// Where it was declared.
    pub span: Span,
}

/// A parameter's type.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamType {
    /// Grounds in a world object of this type (and label, if given).
    Object {
        /// The world type its object must have.
        ty: String,
        /// A label the grounding object must carry (`Cylinder("hole")`).
        label: Option<String>,
    },
    /// A value parameter, with its default.
    Value(Literal),
}

/// A literal value, in SI.
#[derive(Debug, Clone, PartialEq)]
pub enum Literal {
    /// In SI; `dim` is `None` for a bare number.
    Number {
        /// The value in SI units.
        value: f64,
        /// Its dimension, if it carried a unit.
        dim: Option<Dim>,
    },
    /// A 3-vector.
    Vector {
        /// The components in SI units.
        value: [f64; 3],
        /// Their dimension, if they carried a unit.
        dim: Option<Dim>,
    },
    /// A string.
    Str(String),
    /// A boolean.
    Bool(bool),
}

impl Literal {
    /// The literal's dimension, for numbers and vectors.
    pub fn dim(&self) -> Option<Dim> {
        match self {
            Literal::Number { dim, .. } | Literal::Vector { dim, .. } => *dim,
            _ => None,
        }
    }
}

/// One pre- or post-condition.
#[derive(Debug)]
pub struct Condition {
    /// What it tests.
    pub kind: CondKind,
    /// Written with `!`: the test must be false.
    pub negated: bool,
    /// Where it was written.
    pub span: Span,
}

/// A comparison of a property condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cmp {
    /// `==`
    Eq,
    /// `!=`
    Ne,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl Cmp {
    /// The operator that spells it: the inverse of [`Cmp::parse`].
    pub fn symbol(self) -> &'static str {
        match self {
            Cmp::Eq => "=",
            Cmp::Ne => "!=",
            Cmp::Lt => "<",
            Cmp::Le => "<=",
            Cmp::Gt => ">",
            Cmp::Ge => ">=",
        }
    }

    /// The comparison an operator spells, if any.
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

/// What a condition tests.
#[derive(Debug)]
pub enum CondKind {
    /// `isType(x, Type)`: the object is of the type.
    IsType {
        /// The object parameter.
        x: ParamIdx,
        /// The type.
        ty: String,
    },
    /// `isGrounded(x)`: the parameter is bound to a world object.
    IsGrounded {
        /// The object parameter.
        x: ParamIdx,
    },
    /// `hasProperty(x, p)`: the object declares the property.
    HasProperty {
        /// The object parameter.
        x: ParamIdx,
        /// The property's name.
        property: String,
    },
    /// `property(x[p] op v)`: a property compared with a value.
    Property {
        /// The comparison.
        op: Cmp,
        /// The object parameter.
        x: ParamIdx,
        /// The property's name.
        property: String,
        /// The value compared with, in SI.
        value: Literal,
    },
    /// `relation(dst, R, src)`: a spatial relation between two objects.
    Relation {
        /// The object the relation is stated of.
        dst: ParamIdx,
        /// The relation.
        relation: Relation,
        /// The object it is relative to.
        src: ParamIdx,
    },
}

/// A spatial relation of a condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Relation {
    /// `relation(dst, Rk, src)`: src's interval on axis k stands in R to dst's.
    Allen(Allen, Axis),
    /// dst contains src in the scene graph.
    Contain,
    /// dst has src as a part.
    HasA,
}

/// A compound skill's processor (paper Sec. III-C).
#[derive(Debug, Clone, PartialEq)]
pub enum Processor {
    /// `Serial` (`->`), or `Serial*` with memory.
    Serial {
        /// With memory: a child that succeeded is not ticked again.
        memory: bool,
    },
    /// `Selector` (`?`), or `Selector*` with memory.
    Selector {
        /// With memory: a child that failed is not ticked again.
        memory: bool,
    },
    /// `ParallelFf`: every child ticks; fails on the first failure, succeeds when all have.
    ParallelFf,
    /// `ParallelFs`: every child ticks; succeeds on the first success, fails when all have.
    ParallelFs,
    /// The paper's cooperative parallel.
    Parallel,
    /// `NoFail(p)`: `p`, with failure turned into success.
    NoFail(Box<Processor>),
    /// `RetryOnFail(p, n)`: `p`, restarted after a failure, up to `n` tries.
    RetryOnFail(Box<Processor>, u32),
    /// `Timeout(p, d)`: `p`, failed and halted once `d` seconds have passed since it started.
    Timeout(Box<Processor>, f64),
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
            Processor::Timeout(p, d) => format!("Timeout({}, {d} s)", p.name()),
        }
    }
}

/// A child of a compound skill.
#[derive(Debug)]
pub enum Child {
    /// A use of a skill, with its parameters bound.
    Skill {
        /// The skill used.
        id: SkillId,
        /// How its parameters are bound.
        bindings: Vec<Binding>,
        /// Where it is used.
        span: Span,
    },
    /// A built-in primitive.
    Builtin(Builtin),
}

impl Child {
    /// Where the child was written.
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
    /// The callee's parameter, by index.
    pub param: ParamIdx,
    /// Its value: a literal, or a parameter of the caller.
    pub value: Operand,
}

/// A value known statically, or read from a parameter of the enclosing skill at tick time.
#[derive(Debug, Clone, PartialEq)]
pub enum Operand {
    /// A literal value.
    Literal(Literal),
    /// A parameter of the enclosing skill, by index.
    Param(ParamIdx),
}

/// A use of a built-in primitive.
#[derive(Debug)]
pub struct Builtin {
    /// Which primitive, with its arguments.
    pub kind: BuiltinKind,
    /// Where it was written.
    pub span: Span,
}

/// The registered primitives.
#[derive(Debug)]
pub enum BuiltinKind {
    /// `ConfigMotion(...)`: a contribution to the motion generator's configuration.
    ConfigMotion(Vec<Setting>),
    /// `MotionCtrl`: runs the motion generator with the superposed configuration.
    MotionCtrl,
    /// `Wait(d)`: waits `d` seconds of simulated time.
    Wait(Operand),
}

impl BuiltinKind {
    /// The primitive's name as written in skill files.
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
    /// The Table I parameter.
    pub param: MgParam,
    /// The axis (0, 1, 2 for x, y, z), or none for the whole vector.
    pub axis: Option<u8>,
    /// The value: a literal or a parameter of the skill.
    pub value: Operand,
    pub(crate) span: Span,
}

impl Setting {
    /// Where it was written: `c_F.z: -80 N`.
    pub fn span(&self) -> Span {
        self.span
    }
}

//! Every diagnostic's code: `ebt::CODE` in rendered diagnostics and in JSON, one variant each.

use std::fmt;

/// The code of a diagnostic; each variant says when it is given.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Code {
    /// A processor or primitive given the wrong number of children or arguments.
    Arity,
    /// A world body with an unknown kind or impossible dimensions.
    BadBody,
    /// A contact monitor that does not name two bodies.
    BadContact,
    /// A string literal with an unknown escape.
    BadEscape,
    /// A script event that is neither a disturbance nor a sensed value.
    BadEvent,
    /// An object id below -1.
    BadId,
    /// A joint with a missing or impossible field.
    BadJoint,
    /// A random value whose range is not `[lo, hi]` with lo <= hi.
    BadRandom,
    /// A scene-graph relation other than `contain` or `hasA`.
    BadRelation,
    /// A `--set KEY=VALUE` that cannot be applied.
    BadSet,
    /// A body shape the runtimes do not know.
    BadShape,
    /// A binding whose value has another type than the parameter.
    BindingType,
    /// One blackboard key carried with two types.
    BlackboardType,
    /// A skill declared with the name of a built-in primitive.
    BuiltinName,
    /// A condition given arguments of the wrong kind or number.
    ConditionArg,
    /// An object condition applied to a value parameter.
    ConditionOnValue,
    /// A skill that uses itself, directly or through others.
    Cycle,
    /// A quantity of the wrong dimension (a length where a force is due).
    Dimension,
    /// A field written twice in one declaration.
    DuplicateField,
    /// Two world objects with the same id.
    DuplicateId,
    /// Two parameters of one skill with the same name.
    DuplicateParam,
    /// Two skills with the same name.
    DuplicateSkill,
    /// A world value declared twice.
    DuplicateValue,
    /// A perception error on an object that has no body, carries none, and is not the goal's target.
    ErrorMovesNothing,
    /// An `exec` field in a compound skill.
    ExecInSkill,
    /// A primitive whose `exec` is not a built-in.
    ExecNotBuiltin,
    /// An object parameter that no world object grounds, or several do.
    Grounding,
    /// A parameter value outside what the motion generator accepts.
    ImpossibleValue,
    /// A joint axis that is not a non-zero vector.
    JointAxis,
    /// A joint between objects that do not both have bodies.
    JointBody,
    /// The world names an end effector that is not one of its objects.
    MissingEe,
    /// A reference to an object the world does not have.
    MissingObject,
    /// An object whose parent is not an object of the world.
    MissingParent,
    /// A vector whose elements carry different dimensions.
    MixedUnits,
    /// An axis given to a parameter that has none.
    NoAxes,
    /// A compound skill without children.
    NoChildren,
    /// A primitive without an `exec`.
    NoExec,
    /// ConfigMotion contributions with no MotionCtrl to run them.
    NoMotionCtrl,
    /// A file with no root skill, and not a library.
    NoRoot,
    /// NaN or infinity where a physical value is due.
    NotFinite,
    /// A value that must be positive (or not negative) and is not.
    NotPositive,
    /// A file that is not UTF-8 text.
    NotUtf8,
    /// A number outside the range its field allows.
    NumberRange,
    /// World objects that are their own ancestors.
    ParentCycle,
    /// A positional argument where a skill call needs `name: value`.
    PositionalBinding,
    /// A positional argument to ConfigMotion.
    PositionalConfig,
    /// A field a primitive may not have (children, processor).
    PrimitiveField,
    /// A processor argument of the wrong kind.
    ProcessorArg,
    /// A controller rate that is not a whole multiple of the tick rate.
    Rates,
    /// A `library` marker written twice.
    RepeatedLibrary,
    /// A RetryOnFail count that is not a positive whole number.
    RetryCount,
    /// A ConfigMotion parameter set twice in one call.
    SetTwice,
    /// A constant force or torque above the limit the motion generator saturates at.
    ForceLimit,
    /// Two children of one parallel that each are, or hold below them, a `MotionCtrl`.
    TwoMotionCtrl,
    /// A file with several candidate roots and no `--skill`.
    SeveralRoots,
    /// Text the grammar does not accept.
    Syntax,
    /// A `Timeout` whose duration is missing, zero or negative.
    TimeoutDuration,
    /// Brackets nested deeper than the parser allows.
    TooDeep,
    /// A file larger than the size limit.
    TooLarge,
    /// A number with two units.
    UnitTwice,
    /// A named argument the callee does not have.
    UnknownArg,
    /// An axis other than x, y, z (or roll, pitch, yaw).
    UnknownAxis,
    /// A child that names no skill and no built-in.
    UnknownChild,
    /// A condition form the language does not have.
    UnknownCondition,
    /// A compared property no runtime senses (and, with a world, no object declares).
    UnknownProperty,
    /// A ConfigMotion parameter not in Table I.
    UnknownConfig,
    /// A `robot.constants` rule other than `override` or `sum`.
    UnknownConstantRule,
    /// A name that is not a parameter of the skill.
    UnknownParam,
    /// A processor the language does not have.
    UnknownProcessor,
    /// An Allen relation name that does not exist.
    UnknownRelation,
    /// A `--skill` that names no skill of the file.
    UnknownRoot,
    /// A unit the language does not know.
    UnknownUnit,
    /// A skill the root never reaches.
    Unreachable,
    /// A file that cannot be read.
    Unreadable,
    /// A value of the wrong kind (a string where a number is due).
    ValueKind,
    /// A vector with other than three elements.
    VectorSize,
    /// A world file that is not valid YAML or has unknown keys.
    WorldFile,
    /// A world value that is not a number or a quantity.
    WorldValue,
}

impl Code {
    /// The code as written after `ebt::`.
    pub fn as_str(self) -> &'static str {
        match self {
            Code::Arity => "arity",
            Code::BadBody => "bad-body",
            Code::BadContact => "bad-contact",
            Code::BadEscape => "bad-escape",
            Code::BadEvent => "bad-event",
            Code::BadId => "bad-id",
            Code::BadJoint => "bad-joint",
            Code::BadRandom => "bad-random",
            Code::BadRelation => "bad-relation",
            Code::BadSet => "bad-set",
            Code::BadShape => "bad-shape",
            Code::BindingType => "binding-type",
            Code::BlackboardType => "blackboard-type",
            Code::BuiltinName => "builtin-name",
            Code::ConditionArg => "condition-arg",
            Code::ConditionOnValue => "condition-on-value",
            Code::Cycle => "cycle",
            Code::Dimension => "dimension",
            Code::DuplicateField => "duplicate-field",
            Code::DuplicateId => "duplicate-id",
            Code::DuplicateParam => "duplicate-param",
            Code::DuplicateSkill => "duplicate-skill",
            Code::DuplicateValue => "duplicate-value",
            Code::ErrorMovesNothing => "error-moves-nothing",
            Code::ExecInSkill => "exec-in-skill",
            Code::ExecNotBuiltin => "exec-not-builtin",
            Code::Grounding => "grounding",
            Code::ImpossibleValue => "impossible-value",
            Code::JointAxis => "joint-axis",
            Code::JointBody => "joint-body",
            Code::MissingEe => "missing-ee",
            Code::MissingObject => "missing-object",
            Code::MissingParent => "missing-parent",
            Code::MixedUnits => "mixed-units",
            Code::NoAxes => "no-axes",
            Code::NoChildren => "no-children",
            Code::NoExec => "no-exec",
            Code::NoMotionCtrl => "no-motion-ctrl",
            Code::NoRoot => "no-root",
            Code::NotFinite => "not-finite",
            Code::NotPositive => "not-positive",
            Code::NotUtf8 => "not-utf8",
            Code::NumberRange => "number-range",
            Code::ParentCycle => "parent-cycle",
            Code::PositionalBinding => "positional-binding",
            Code::PositionalConfig => "positional-config",
            Code::PrimitiveField => "primitive-field",
            Code::ProcessorArg => "processor-arg",
            Code::Rates => "rates",
            Code::RepeatedLibrary => "repeated-library",
            Code::RetryCount => "retry-count",
            Code::SetTwice => "set-twice",
            Code::SeveralRoots => "several-roots",
            Code::Syntax => "syntax",
            Code::TimeoutDuration => "timeout-duration",
            Code::TooDeep => "too-deep",
            Code::TooLarge => "too-large",
            Code::UnitTwice => "unit-twice",
            Code::UnknownArg => "unknown-arg",
            Code::UnknownAxis => "unknown-axis",
            Code::UnknownChild => "unknown-child",
            Code::UnknownCondition => "unknown-condition",
            Code::ForceLimit => "force-limit",
            Code::TwoMotionCtrl => "two-motion-ctrl",
            Code::UnknownProperty => "unknown-property",
            Code::UnknownConfig => "unknown-config",
            Code::UnknownConstantRule => "unknown-constant-rule",
            Code::UnknownParam => "unknown-param",
            Code::UnknownProcessor => "unknown-processor",
            Code::UnknownRelation => "unknown-relation",
            Code::UnknownRoot => "unknown-root",
            Code::UnknownUnit => "unknown-unit",
            Code::Unreachable => "unreachable",
            Code::Unreadable => "unreadable",
            Code::ValueKind => "value-kind",
            Code::VectorSize => "vector-size",
            Code::WorldFile => "world-file",
            Code::WorldValue => "world-value",
        }
    }
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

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
    /// A `Timeout` over a subtree that never runs past the tick it starts: it cannot fire.
    TimeoutNeverFires,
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

/// `Code::as_str` from the table of each code's name: one line a code, however many.
macro_rules! names {
    ($($code:ident => $name:literal,)*) => {
        impl Code {
            /// The code as written after `ebt::`.
            pub fn as_str(self) -> &'static str {
                match self {
                    $(Code::$code => $name,)*
                }
            }
        }
    };
}

names! {
    Arity => "arity",
    BadBody => "bad-body",
    BadContact => "bad-contact",
    BadEscape => "bad-escape",
    BadEvent => "bad-event",
    BadId => "bad-id",
    BadJoint => "bad-joint",
    BadRandom => "bad-random",
    BadRelation => "bad-relation",
    BadSet => "bad-set",
    BadShape => "bad-shape",
    BindingType => "binding-type",
    BlackboardType => "blackboard-type",
    BuiltinName => "builtin-name",
    ConditionArg => "condition-arg",
    ConditionOnValue => "condition-on-value",
    Cycle => "cycle",
    Dimension => "dimension",
    DuplicateField => "duplicate-field",
    DuplicateId => "duplicate-id",
    DuplicateParam => "duplicate-param",
    DuplicateSkill => "duplicate-skill",
    DuplicateValue => "duplicate-value",
    ErrorMovesNothing => "error-moves-nothing",
    ExecInSkill => "exec-in-skill",
    ExecNotBuiltin => "exec-not-builtin",
    Grounding => "grounding",
    ImpossibleValue => "impossible-value",
    JointAxis => "joint-axis",
    JointBody => "joint-body",
    MissingEe => "missing-ee",
    MissingObject => "missing-object",
    MissingParent => "missing-parent",
    MixedUnits => "mixed-units",
    NoAxes => "no-axes",
    NoChildren => "no-children",
    NoExec => "no-exec",
    NoMotionCtrl => "no-motion-ctrl",
    NoRoot => "no-root",
    NotFinite => "not-finite",
    NotPositive => "not-positive",
    NotUtf8 => "not-utf8",
    NumberRange => "number-range",
    ParentCycle => "parent-cycle",
    PositionalBinding => "positional-binding",
    PositionalConfig => "positional-config",
    PrimitiveField => "primitive-field",
    ProcessorArg => "processor-arg",
    Rates => "rates",
    RepeatedLibrary => "repeated-library",
    RetryCount => "retry-count",
    SetTwice => "set-twice",
    SeveralRoots => "several-roots",
    Syntax => "syntax",
    TimeoutDuration => "timeout-duration",
    TimeoutNeverFires => "timeout-never-fires",
    TooDeep => "too-deep",
    TooLarge => "too-large",
    UnitTwice => "unit-twice",
    UnknownArg => "unknown-arg",
    UnknownAxis => "unknown-axis",
    UnknownChild => "unknown-child",
    UnknownCondition => "unknown-condition",
    ForceLimit => "force-limit",
    TwoMotionCtrl => "two-motion-ctrl",
    UnknownProperty => "unknown-property",
    UnknownConfig => "unknown-config",
    UnknownConstantRule => "unknown-constant-rule",
    UnknownParam => "unknown-param",
    UnknownProcessor => "unknown-processor",
    UnknownRelation => "unknown-relation",
    UnknownRoot => "unknown-root",
    UnknownUnit => "unknown-unit",
    Unreachable => "unreachable",
    Unreadable => "unreadable",
    ValueKind => "value-kind",
    VectorSize => "vector-size",
    WorldFile => "world-file",
    WorldValue => "world-value",
}

impl fmt::Display for Code {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

//! Table I: the parameters of the motion generator that `ConfigMotion` may set.

use crate::units::Dim;

/// One parameter of Table I (plus `stop`, which asks the MG to stop at its goal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MgParam {
    GoalPosition,
    GoalAttitude,
    Offset,
    AttitudeOffset,
    Stiffness,
    AngularStiffness,
    WeightCompensation,
    ForceAmplitude,
    ForceFrequency,
    ForcePhase,
    ForceConstant,
    TorqueAmplitude,
    TorqueFrequency,
    TorquePhase,
    TorqueConstant,
    MaxVelocity,
    MaxAngularVelocity,
    MaxAcceleration,
    MaxAngularAcceleration,
    Stop,
}

/// How a parameter's value is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamShape {
    /// Three components, settable one axis at a time (`k.z`) or all at once.
    PerAxis,
    /// An attitude as roll, pitch, yaw; set whole.
    Attitude,
    Scalar,
    Flag,
}

/// Which values make physical sense.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    Any,
    NonNegative,
    Positive,
}

pub struct ParamInfo {
    pub param: MgParam,
    /// The name in skill files, after Table I (`c_F` for c_Fi).
    pub name: &'static str,
    pub dim: Dim,
    pub shape: ParamShape,
    pub bound: Bound,
    /// Whether an object parameter may give the value (its position or attitude).
    pub from_object: bool,
    pub meaning: &'static str,
}

const fn p(
    param: MgParam,
    name: &'static str,
    dim: Dim,
    shape: ParamShape,
    bound: Bound,
    from_object: bool,
    meaning: &'static str,
) -> ParamInfo {
    ParamInfo {
        param,
        name,
        dim,
        shape,
        bound,
        from_object,
        meaning,
    }
}

use Bound::*;
use MgParam::*;
use ParamShape::*;

pub const TABLE: &[ParamInfo] = &[
    p(
        GoalPosition,
        "x_g",
        Dim::LENGTH,
        PerAxis,
        Any,
        true,
        "goal position",
    ),
    p(
        GoalAttitude,
        "q_g",
        Dim::ANGLE,
        Attitude,
        Any,
        true,
        "goal attitude (roll, pitch, yaw)",
    ),
    p(
        Offset,
        "x_off",
        Dim::LENGTH,
        PerAxis,
        Any,
        false,
        "offset over the goal position",
    ),
    p(
        AttitudeOffset,
        "q_off",
        Dim::ANGLE,
        Attitude,
        Any,
        false,
        "offset over the goal attitude",
    ),
    p(
        Stiffness,
        "k",
        Dim::STIFFNESS,
        PerAxis,
        NonNegative,
        false,
        "linear stiffness",
    ),
    p(
        AngularStiffness,
        "kappa",
        Dim::ANGULAR_STIFFNESS,
        PerAxis,
        NonNegative,
        false,
        "angular stiffness",
    ),
    p(
        WeightCompensation,
        "F_w",
        Dim::FORCE,
        PerAxis,
        Any,
        false,
        "feed-forward weight compensation",
    ),
    p(
        ForceAmplitude,
        "A_F",
        Dim::FORCE,
        PerAxis,
        Any,
        false,
        "force oscillation amplitude",
    ),
    p(
        ForceFrequency,
        "f_F",
        Dim::FREQUENCY,
        PerAxis,
        NonNegative,
        false,
        "force oscillation frequency",
    ),
    p(
        ForcePhase,
        "phi_F",
        Dim::ANGLE,
        PerAxis,
        Any,
        false,
        "force oscillation phase",
    ),
    p(
        ForceConstant,
        "c_F",
        Dim::FORCE,
        PerAxis,
        Any,
        false,
        "constant force component",
    ),
    p(
        TorqueAmplitude,
        "A_T",
        Dim::TORQUE,
        PerAxis,
        Any,
        false,
        "torque oscillation amplitude",
    ),
    p(
        TorqueFrequency,
        "f_T",
        Dim::FREQUENCY,
        PerAxis,
        NonNegative,
        false,
        "torque oscillation frequency",
    ),
    p(
        TorquePhase,
        "phi_T",
        Dim::ANGLE,
        PerAxis,
        Any,
        false,
        "torque oscillation phase",
    ),
    p(
        TorqueConstant,
        "c_T",
        Dim::TORQUE,
        PerAxis,
        Any,
        false,
        "constant torque component",
    ),
    p(
        MaxVelocity,
        "v_max",
        Dim::VELOCITY,
        Scalar,
        Positive,
        false,
        "maximum linear velocity",
    ),
    p(
        MaxAngularVelocity,
        "omega_max",
        Dim::ANGULAR_VELOCITY,
        Scalar,
        Positive,
        false,
        "maximum angular velocity",
    ),
    p(
        MaxAcceleration,
        "a_max",
        Dim::ACCELERATION,
        Scalar,
        Positive,
        false,
        "maximum linear acceleration",
    ),
    p(
        MaxAngularAcceleration,
        "alpha_max",
        Dim::ANGULAR_ACCELERATION,
        Scalar,
        Positive,
        false,
        "maximum angular acceleration",
    ),
    p(
        Stop,
        "stop",
        Dim::NONE,
        Flag,
        Any,
        false,
        "stop at the goal: MotionCtrl succeeds once settled",
    ),
];

pub fn info(param: MgParam) -> &'static ParamInfo {
    TABLE
        .iter()
        .find(|i| i.param == param)
        .expect("every MgParam has a row in TABLE")
}

pub fn by_name(name: &str) -> Option<&'static ParamInfo> {
    TABLE.iter().find(|i| i.name == name)
}

/// Reads an axis suffix: `x`, `y`, `z` or the paper's indices `1`, `2`, `3`.
pub fn axis_index(s: &str) -> Option<u8> {
    match s {
        "x" | "1" => Some(0),
        "y" | "2" => Some(1),
        "z" | "3" => Some(2),
        _ => None,
    }
}

//! Table I: the parameters of the motion generator that `ConfigMotion` may set.

use crate::units::Dim;

/// One parameter of Table I (plus `stop`, which asks the MG to stop at its goal).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MgParam {
    /// `x_g`: the goal position.
    GoalPosition,
    /// `q_g`: the goal attitude.
    GoalAttitude,
    /// `x_off`: an offset over the goal position.
    Offset,
    /// `q_off`: an offset over the goal attitude.
    AttitudeOffset,
    /// `k`: translational stiffness.
    Stiffness,
    /// `kappa`: rotational stiffness.
    AngularStiffness,
    /// `F_w`: weight compensation.
    WeightCompensation,
    /// `A_F`: amplitude of the force excitation.
    ForceAmplitude,
    /// `f_F`: frequency of the force excitation.
    ForceFrequency,
    /// `phi_F`: phase of the force excitation.
    ForcePhase,
    /// `c_F`: constant force.
    ForceConstant,
    /// `A_T`: amplitude of the torque excitation.
    TorqueAmplitude,
    /// `f_T`: frequency of the torque excitation.
    TorqueFrequency,
    /// `phi_T`: phase of the torque excitation.
    TorquePhase,
    /// `c_T`: constant torque.
    TorqueConstant,
    /// `v_max`: speed limit.
    MaxVelocity,
    /// `omega_max`: angular speed limit.
    MaxAngularVelocity,
    /// `a_max`: acceleration limit.
    MaxAcceleration,
    /// `alpha_max`: angular acceleration limit.
    MaxAngularAcceleration,
    /// `stop`: stop at the goal (MotionCtrl succeeds once settled).
    Stop,
}

/// How a parameter's value is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamShape {
    /// Three components, settable one axis at a time (`k.z`) or all at once.
    PerAxis,
    /// An attitude as roll, pitch, yaw; set whole.
    Attitude,
    /// One number.
    Scalar,
    /// `true` or `false`.
    Flag,
}

/// Which values make physical sense.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Bound {
    /// Any value.
    Any,
    /// At least zero.
    NonNegative,
    /// Greater than zero.
    Positive,
}

/// What the checker knows of one parameter.
pub struct ParamInfo {
    pub(crate) param: MgParam,
    /// The name in skill files, after Table I (`c_F` for c_Fi).
    pub name: &'static str,
    pub(crate) dim: Dim,
    /// How its value is written.
    pub shape: ParamShape,
    pub(crate) bound: Bound,
    /// Whether an object parameter may give the value (its position or attitude).
    pub(crate) from_object: bool,
    pub(crate) meaning: &'static str,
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

/// Table I, one row per parameter.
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

/// The row of a parameter.
pub fn info(param: MgParam) -> &'static ParamInfo {
    TABLE
        .iter()
        .find(|i| i.param == param)
        .expect("every MgParam has a row in TABLE")
}

impl ParamInfo {
    /// The parameter.
    pub fn param(&self) -> MgParam {
        self.param
    }
    /// What it does, after Table I.
    pub fn meaning(&self) -> &'static str {
        self.meaning
    }

    /// Its dimension (`N/m` for `k`).
    pub fn dim(&self) -> Dim {
        self.dim
    }
}

/// The row of a parameter by its name in skill files (`k`, `c_F`), if any.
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

//! Properties that the runtime writes into the world model every tick.
//!
//! Conditions may compare any property an object has; these are the ones whose
//! dimension is known, so that `property(> gripper[ForceNorm] 10 m)` is refused.

use crate::units::Dim;

/// A property the runtime senses on the end effector.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sensed {
    /// Norm of the sensed contact force (N).
    ForceNorm,
    /// sqrt(|F|^2 + |T|^2) of the sensed wrench, force in N and torque in N m.
    WrenchNorm,
    /// Norm of the sensed contact torque (N m).
    TorqueNorm,
    /// Norm of the linear velocity (m/s).
    Speed,
}

/// (property, name, dimension, meaning).
pub const SENSED: &[(Sensed, &str, Dim, &str)] = &[
    (
        Sensed::ForceNorm,
        "ForceNorm",
        Dim::FORCE,
        "norm of the sensed contact force",
    ),
    (
        Sensed::WrenchNorm,
        "WrenchNorm",
        Dim::FORCE,
        "norm of the sensed wrench, sqrt(|F|^2 + |T|^2)",
    ),
    (
        Sensed::TorqueNorm,
        "TorqueNorm",
        Dim::TORQUE,
        "norm of the sensed contact torque",
    ),
    (
        Sensed::Speed,
        "Speed",
        Dim::VELOCITY,
        "norm of the end effector's linear velocity",
    ),
];

/// The sensed property of this name, if any.
pub fn parse(name: &str) -> Option<Sensed> {
    SENSED.iter().find(|s| s.1 == name).map(|s| s.0)
}

/// The dimension of a sensed property, if `name` is one.
pub fn dimension(name: &str) -> Option<Dim> {
    SENSED.iter().find(|s| s.1 == name).map(|s| s.2)
}

/// The name a condition writes a sensed property with (`ForceNorm`).
pub fn name(what: Sensed) -> &'static str {
    SENSED
        .iter()
        .find(|(s, ..)| *s == what)
        .map_or("?", |(_, n, ..)| n)
}

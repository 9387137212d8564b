//! Properties that the runtime writes into the world model every tick.
//!
//! Conditions may compare any property an object has; these are the ones whose
//! dimension is known, so that `property(> gripper[ForceNorm] 10 m)` is refused.

use crate::units::Dim;

/// (name, dimension, meaning).
pub const SENSED: &[(&str, Dim, &str)] = &[
    ("ForceNorm", Dim::FORCE, "norm of the sensed contact force"),
    (
        "WrenchNorm",
        Dim::FORCE,
        "norm of the sensed wrench (force part, as in the paper)",
    ),
    (
        "TorqueNorm",
        Dim::TORQUE,
        "norm of the sensed contact torque",
    ),
    (
        "Speed",
        Dim::VELOCITY,
        "norm of the object's linear velocity",
    ),
];

/// The dimension of a sensed property, if `name` is one.
pub fn dimension(name: &str) -> Option<Dim> {
    SENSED
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(_, d, _)| *d)
}

//! What the world file scripts over time: disturbances and sensed values, under every runtime.

use nalgebra::Vector3;

/// Something the world file scripts over time, applied under every runtime.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptEvent {
    /// When it starts (s).
    pub at: f64,
    /// When it ends (s).
    pub until: f64,
    /// What happens.
    pub what: ScriptKind,
}

/// What a script event does.
#[derive(Clone, Debug, PartialEq)]
pub enum ScriptKind {
    /// A disturbance wrench on the end effector (F_d in the MG's equation).
    Disturbance {
        /// The force (N).
        force: Vector3<f64>,
        /// The torque (N m).
        torque: Vector3<f64>,
    },
    /// A sensed property forced to a value.
    Sensed {
        /// The object, by index.
        object: usize,
        /// The property's name.
        property: String,
        /// The value it reads (SI).
        value: f64,
    },
}

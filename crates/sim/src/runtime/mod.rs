//! Runtimes: what moves the end effector under the motion generator's command.
//!
//! The executor knows nothing of physics; a runtime integrates one controller
//! step at a time and reports what the robot senses. `free` integrates the MG
//! in free space with the world file's scripted disturbances; `rapier` simulates
//! contacts, joints and the true poses of the scene.

pub mod convert;
pub mod free;
pub mod rapier;

use nalgebra::Vector3;

use ebt_motion::generator::{Command, EeState};

/// What the robot senses after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensing {
    pub ee: EeState,
    /// The external (contact or disturbance) force and torque on the end effector.
    pub force: Vector3<f64>,
    pub torque: Vector3<f64>,
}

pub trait Runtime {
    /// The end effector's state before the first step.
    fn start(&self) -> EeState;
    /// Advances one controller step of `dt` seconds under `cmd`, with the scripted
    /// disturbance wrench `(f_d, t_d)` acting on the end effector.
    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing;
    /// When each of the world's contact monitors first touched (none without contacts).
    fn touched(&self) -> &[Option<f64>] {
        &[]
    }
}

//! Runtimes: what moves the end effector under the motion generator's command.
//!
//! The executor knows nothing of physics; a runtime integrates one controller
//! step at a time and reports what the robot senses. `free` integrates the MG
//! in free space with the world file's scripted disturbances; `rapier` simulates
//! contacts, joints and the true poses of the scene.

mod bore;
mod convert;
mod free;
mod fresh_contacts;
mod rapier;
mod scene_error;

pub use free::Free;
pub use rapier::Rapier;
pub use scene_error::SceneError;

use nalgebra::{Isometry3, Vector3};

use ebt_world::World;

use ebt_motion::{Command, Config, EeState};

/// What the robot senses after a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sensing {
    pub(crate) ee: EeState,
    /// The external (contact or disturbance) force and torque on the end effector.
    pub(crate) force: Vector3<f64>,
    pub(crate) torque: Vector3<f64>,
}

impl Sensing {
    /// The end effector's state and the external force and torque on it: what a
    /// runtime outside this crate (a robot bridge) returns from [`Runtime::step`].
    pub fn new(ee: EeState, force: Vector3<f64>, torque: Vector3<f64>) -> Sensing {
        Sensing { ee, force, torque }
    }
}

/// What moves the end effector: a physics engine, free-space integration, or a robot.
pub trait Runtime {
    /// The end effector's state before the first step.
    fn start(&self) -> EeState;
    /// Hears the configuration in force after each tick, before its steps: a robot
    /// bridge sends its set-points from it; a simulation needs only the command.
    fn configure(&mut self, cfg: &Config) {
        let _ = cfg;
    }
    /// Advances one controller step of `dt` seconds under `cmd`, with the scripted
    /// disturbance wrench `(f_d, t_d)` acting on the end effector.
    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing;
    /// Whether every moving body is at rest: the end effector and, with physics, every
    /// dynamic body, below `REST_SPEED` and `REST_SPIN`.
    fn at_rest(&self) -> bool;
    /// The true pose of an object with a body (its own, its carrier's or the end
    /// effector's); none for a region or an object without one.
    fn pose_of(&self, object: usize) -> Option<Isometry3<f64>>;
    /// When each of the world's contact monitors first touched (none without contacts).
    fn touched(&self) -> &[Option<f64>] {
        &[]
    }
}

/// Below this speed a body is at rest (m/s).
const REST_SPEED: f64 = 1e-5;
/// Below this angular speed a body is at rest (rad/s).
const REST_SPIN: f64 = 1e-4;

/// The runtimes a run may choose: one name per runtime, for the command line and sweeps.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum RuntimeKind {
    /// Contact physics (rapier3d-f64): the MG drives a body that holds the workpiece.
    #[default]
    Rapier,
    /// The motion generator in free space, without contacts (the world's script acts under both runtimes).
    Free,
}

impl RuntimeKind {
    /// Every runtime, the default first: what a caller other than the command line
    /// (the Python bindings) lists and parses names from.
    pub const ALL: [RuntimeKind; 2] = [RuntimeKind::Rapier, RuntimeKind::Free];

    /// The runtime called `name` ([`RuntimeKind::name`]).
    pub fn from_name(name: &str) -> Option<RuntimeKind> {
        RuntimeKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// The name the command line and the JSON outputs use.
    pub fn name(self) -> &'static str {
        match self {
            RuntimeKind::Rapier => "rapier",
            RuntimeKind::Free => "free",
        }
    }

    /// Builds this runtime for `world`: every runtime needs the end effector it
    /// drives (the free one would start at the origin without it).
    pub fn build(self, world: &World) -> Result<Box<dyn Runtime>, SceneError> {
        world.ee.ok_or(SceneError::NoEndEffector)?;
        Ok(match self {
            RuntimeKind::Free => Box::new(Free::new(world)),
            RuntimeKind::Rapier => Box::new(Rapier::new(world)?),
        })
    }
}

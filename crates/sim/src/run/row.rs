//! One row of the trace: what a tick saw and decided.

use nalgebra::Vector3;

use crate::runtime::Runtime;
use ebt_exec::Executor;
use ebt_lang::sensed::Sensed;
use ebt_motion::{Config, EeState};
use ebt_world::{State, World};

/// One row of the trace: the state at a tick, and the contributions in force after it.
pub struct Row<'a> {
    /// Simulated time (s).
    pub t: f64,
    /// The end effector's state.
    pub ee: &'a EeState,
    /// The sensed force on it (N).
    pub force: &'a Vector3<f64>,
    /// The sensed torque on it (N m).
    pub torque: &'a Vector3<f64>,
    /// The paths of the contributions in force, joined by `;`.
    pub active: &'a str,
    /// The tree after the tick: each node's path and what it returned
    /// ([`Executor::last_status`]).
    pub tree: &'a Executor,
    /// The motion generator's configuration in force after the tick.
    pub config: &'a Config,
    /// The world the run is in.
    pub world: &'a World,
    /// The believed poses and sensed values the tick read.
    pub state: &'a State,
    /// The runtime, for the true poses of the bodies ([`Runtime::pose_of`]).
    pub runtime: &'a dyn Runtime,
}

impl Row<'_> {
    /// The end effector's `ForceNorm` as the tree sensed it in this tick: the
    /// measured force's norm, unless the world's script sets it. What the trace's
    /// `force_norm` writes, so that it shows what a condition compared.
    pub fn force_norm(&self) -> f64 {
        match self.world.ee {
            Some(ee) => self.state.sensed(self.world, ee, Sensed::ForceNorm),
            None => self.force.norm(),
        }
    }
}

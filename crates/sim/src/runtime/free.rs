//! The contact-free runtime: the MG's dynamics in free space, plus the world file's
//! scripted disturbances, so that trees are tested deterministically without physics.

use nalgebra::Vector3;

use super::{Runtime, Sensing};
use ebt_motion::{self, Command, EeState};
use ebt_world::{Robot, World};

/// The contact-free runtime: the motion generator integrated in free space, disturbances and sensed values from the world's script.
pub struct Free {
    robot: Robot,
    state: EeState,
}

impl Free {
    /// Starts with the end effector at its believed pose in `world`, at rest.
    pub fn new(world: &World) -> Free {
        let mut poses = Vec::new();
        world.poses(None, &mut poses);
        let pose = world
            .ee
            .map(|e| poses[e])
            .unwrap_or_else(nalgebra::Isometry3::identity);
        Free {
            robot: world.robot.clone(),
            state: EeState {
                x: pose.translation.vector,
                v: Vector3::zeros(),
                q: pose.rotation,
                w: Vector3::zeros(),
            },
        }
    }
}

impl Runtime for Free {
    fn start(&self) -> EeState {
        self.state
    }

    fn at_rest(&self) -> bool {
        self.state.v.norm() < super::REST_SPEED && self.state.w.norm() < super::REST_SPIN
    }

    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing {
        ebt_motion::integrate(&mut self.state, cmd, &self.robot, f_d, t_d, dt);
        Sensing {
            ee: self.state,
            force: *f_d,
            torque: *t_d,
        }
    }
}

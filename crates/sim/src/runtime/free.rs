//! The contact-free runtime: the MG's dynamics in free space, plus the world file's
//! scripted disturbances, so that trees are tested deterministically without physics.

use nalgebra::{Isometry3, Vector3};

use super::{Runtime, Sensing};
use ebt_motion::{self, Command, EeState};
use ebt_world::{Robot, World};

/// The contact-free runtime: the motion generator integrated in free space, disturbances and sensed values from the world's script.
pub struct Free {
    robot: Robot,
    state: EeState,
    /// Each object with a body: its true pose, in the end effector's frame for what
    /// the end effector carries (`true`), else in the world's (nothing else moves).
    bodies: Vec<Option<(bool, Isometry3<f64>)>>,
}

impl Free {
    /// Starts with the end effector at its believed pose in `world`, at rest.
    pub fn new(world: &World) -> Free {
        let mut poses = Vec::new();
        world.poses(None, &mut poses);
        let pose = world
            .ee
            .map(|e| poses[e])
            .unwrap_or_else(Isometry3::identity);
        let truth = world.true_poses();
        let ee_true = world.ee.map_or_else(Isometry3::identity, |e| truth[e]);
        let bodies = world
            .objects
            .iter()
            .enumerate()
            .map(
                |(i, o)| match (o.body.is_some() || Some(i) == world.ee, world.carried(i)) {
                    (false, _) => None,
                    (true, true) => Some((true, ee_true.inverse() * truth[i])),
                    (true, false) => Some((false, truth[i])),
                },
            )
            .collect();
        Free {
            bodies,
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
    fn pose_of(&self, object: usize) -> Option<Isometry3<f64>> {
        let (carried, pose) = (*self.bodies.get(object)?)?;
        Some(if carried {
            Isometry3::from_parts(self.state.x.into(), self.state.q) * pose
        } else {
            pose
        })
    }

    fn start(&self) -> EeState {
        self.state
    }

    fn at_rest(&self) -> bool {
        self.state.v.norm() < super::REST_SPEED && self.state.w.norm() < super::REST_SPIN
    }

    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing {
        ebt_motion::integrate(&mut self.state, cmd, &self.robot.impedance(), f_d, t_d, dt);
        Sensing {
            ee: self.state,
            force: *f_d,
            torque: *t_d,
        }
    }
}

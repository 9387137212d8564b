//! The world model as it stands in one tick.

use nalgebra::{Isometry3, Vector3};

use super::boxes::aabb;
use super::world::World;

/// The world model as it stands in one tick: believed poses and boxes, and the
/// sensed values the runtime wrote. Only the end effector's subtree moves.
#[derive(Clone, Debug)]
pub struct State {
    /// Believed pose of every object.
    pub poses: Vec<Isometry3<f64>>,
    /// Believed axis-aligned box of every object.
    pub boxes: Vec<[(f64, f64); 3]>,
    /// Sensed contact force and torque on the end effector, and its velocity.
    pub force: Vector3<f64>,
    /// Sensed torque on the end effector (N m).
    pub torque: Vector3<f64>,
    /// The end effector's velocity (m/s).
    pub velocity: Vector3<f64>,
    /// Sensed values the script forces this tick: (object, property, value).
    pub forced: Vec<(usize, ebt_lang::sensed::Sensed, f64)>,
    moving: Vec<usize>,
}

impl State {
    /// The state at the start of a run: the believed poses, nothing sensed.
    pub fn new(world: &World) -> State {
        let mut poses = Vec::new();
        world.poses(None, &mut poses);
        let boxes = poses
            .iter()
            .zip(&world.objects)
            .map(|(p, o)| aabb(p, &o.size))
            .collect();
        let moving = world
            .order()
            .iter()
            .copied()
            .filter(|&i| world.carried(i))
            .collect();
        State {
            poses,
            boxes,
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
            velocity: Vector3::zeros(),
            forced: Vec::with_capacity(world.script.len()),
            moving,
        }
    }

    /// Moves the end effector (and what it holds) to `ee_pose`.
    pub fn move_ee(&mut self, world: &World, ee_pose: Isometry3<f64>) {
        for &i in &self.moving {
            let o = &world.objects[i];
            self.poses[i] = if Some(i) == world.ee {
                ee_pose
            } else {
                self.poses[o
                    .parent
                    .expect("a moving object below the end effector has a parent")]
                    * o.pose.iso()
            };
            self.boxes[i] = aabb(&self.poses[i], &o.size);
        }
    }

    /// The value of a sensed property of `object`: forced by the script, or measured
    /// (on the end effector and what it holds; 0 elsewhere).
    pub fn sensed(&self, world: &World, object: usize, what: ebt_lang::sensed::Sensed) -> f64 {
        use ebt_lang::sensed::Sensed;
        if let Some(&(_, _, v)) = self
            .forced
            .iter()
            .find(|(o, p, _)| *o == object && *p == what)
        {
            return v;
        }
        if !self.moving.contains(&object) && Some(object) != world.ee {
            return 0.0;
        }
        match what {
            Sensed::ForceNorm => self.force.norm(),
            Sensed::TorqueNorm => self.torque.norm(),
            Sensed::WrenchNorm => (self.force.norm_squared() + self.torque.norm_squared()).sqrt(),
            Sensed::Speed => self.velocity.norm(),
        }
    }
}

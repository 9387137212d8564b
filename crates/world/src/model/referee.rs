//! The experiment's referee: a goal judged against the world's truth after the run.

use nalgebra::Isometry3;

use super::goal::{Goal, Verdict};
use super::world::World;

impl Goal {
    /// Judges the end effector's true pose against the target's true pose. This is
    /// the experiment's referee, outside the tree: no skill or condition reads it.
    pub fn judge(&self, world: &World, ee: &Isometry3<f64>) -> Verdict {
        let target = world.true_poses()[self.target];
        let rel = target
            .inverse_transform_point(&ee.translation.vector.into())
            .coords;
        let radial = rel.x.hypot(rel.y);
        Verdict {
            depth: rel.z,
            radial,
            met: rel.z.abs() <= self.depth && radial <= self.radial,
        }
    }
}

//! Where an object stands relative to its parent.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// A pose relative to the parent's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position in the parent's frame (m).
    pub position: Vector3<f64>,
    /// Orientation in the parent's frame.
    pub orientation: UnitQuaternion<f64>,
}

impl Pose {
    /// The pose as an isometry.
    pub fn iso(&self) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::from(self.position), self.orientation)
    }
}

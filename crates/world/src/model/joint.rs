//! Joints between bodies, for a swinging part such as a piston rod.

use nalgebra::Vector3;

/// How a joint moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointKind {
    /// A hinge about `axis`.
    Revolute,
    /// A ball joint.
    Spherical,
}

/// A joint between two bodies, for a swinging part such as a piston rod.
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// Hinge or ball.
    pub kind: JointKind,
    /// The parent body's object, by index.
    pub parent: usize,
    /// The child body's object, by index.
    pub child: usize,
    /// The pivot, in the parent object's frame.
    pub anchor: Vector3<f64>,
    /// The hinge axis, in the parent object's frame.
    pub axis: Vector3<f64>,
    /// Pin friction, as a velocity-target motor's factor (N m s/rad).
    pub friction: f64,
    /// Initial swing: the child oscillates as `swing cos(w t + phase)` about the
    /// pivot, `w` its natural frequency (rad).
    pub swing: f64,
    /// Phase of the initial swing (rad).
    pub phase: f64,
}

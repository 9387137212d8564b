//! What the motion generator needs to know of a robot: the end effector's
//! apparent mass and inertia, its default stiffnesses and its limits.

use nalgebra::Vector3;

/// The robot as the impedance law sees it: `m` and the rotational `m`, the
/// default stiffnesses, and the speed and acceleration limits from which the
/// damping and the force limit follow. A world's robot produces one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impedance {
    /// Apparent end-effector mass m (kg).
    pub mass: f64,
    /// Apparent rotational inertia (kg m^2), the rotational m.
    pub inertia: f64,
    /// Default speed limit (m/s).
    pub v_max: f64,
    /// Default acceleration limit (m/s^2).
    pub a_max: f64,
    /// Default angular speed limit (rad/s).
    pub omega_max: f64,
    /// Default angular acceleration limit (rad/s^2).
    pub alpha_max: f64,
    /// Default linear stiffness per axis (N/m).
    pub stiffness: Vector3<f64>,
    /// Default angular stiffness per axis (N m/rad).
    pub angular_stiffness: Vector3<f64>,
}

//! A jointed part set swinging at the start (`swing` in the world file).

use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use rapier3d_f64::prelude::*;

use super::super::convert;

/// Sets a jointed body swinging as `swing cos(w t + phase)` about the pivot, `w` the
/// natural frequency of the physical pendulum its mass properties make.
pub(super) fn start_swing(
    pw: &mut PhysicsWorld,
    body: RigidBodyHandle,
    pivot: &Vector3<f64>,
    axis: &Vector3<f64>,
    swing: f64,
    phase: f64,
) {
    let b = &mut pw.bodies[body];
    let mp = b.mass_properties().local_mprops;
    let pose0 = convert::na_pose(b.position());
    let com = pose0 * nalgebra::Point3::from(convert::na_vec(mp.local_com));
    let r = com.coords - pivot;
    let perp = r - axis * axis.dot(&r);
    let i_com = convert::na_mat(&mp.reconstruct_inertia_matrix());
    let a_local = pose0.rotation.inverse() * axis;
    let i_pivot = a_local.dot(&(i_com * a_local)) + mp.mass() * perp.norm_squared();
    // Gravity's lever is the pivot-to-centre offset across the axis, in the horizontal.
    let g = Vector3::new(0.0, 0.0, -9.81);
    let lever = (perp.cross(&g)).norm() / 9.81;
    let w = (mp.mass() * 9.81 * lever / i_pivot.max(1e-12)).sqrt();
    let (theta, omega) = (swing * phase.cos(), -swing * w * phase.sin());
    let turn = UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(*axis), theta);
    let about = nalgebra::Translation3::from(*pivot);
    let pose = about
        * Isometry3::from_parts(nalgebra::Translation3::identity(), turn)
        * about.inverse()
        * pose0;
    let com1 = pose * nalgebra::Point3::from(convert::na_vec(mp.local_com));
    let wv = axis * omega;
    b.set_position(convert::pose(&pose), true);
    b.set_angvel(convert::vec(&wv), true);
    b.set_linvel(convert::vec(&wv.cross(&(com1.coords - pivot))), true);
}

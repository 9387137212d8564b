//! The one place where nalgebra (the project's math) meets glam (rapier's, since 0.32).

use nalgebra::{Isometry3, Matrix3, UnitQuaternion, Vector3};
use rapier3d_f64::math::{Matrix, Pose, Rotation, Vector};

pub(super) fn vec(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

pub(super) fn na_vec(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

pub(super) fn pose(p: &Isometry3<f64>) -> Pose {
    (*p).into()
}

pub(super) fn na_rot(r: &Rotation) -> UnitQuaternion<f64> {
    (*r).into()
}

pub(super) fn na_pose(p: &Pose) -> Isometry3<f64> {
    (*p).into()
}

pub(super) fn na_mat(m: &Matrix) -> Matrix3<f64> {
    (*m).into()
}

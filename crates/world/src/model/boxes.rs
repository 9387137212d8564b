//! Axis-aligned boxes of cuboids and the Allen relations between them.

use nalgebra::{Isometry3, Vector3};

use ebt_lang::allen::{Allen, Axis};

/// The axis-aligned box of an object's cuboid at `pose`: per axis (min, max).
pub fn aabb(pose: &Isometry3<f64>, size: &Vector3<f64>) -> [(f64, f64); 3] {
    let r = pose.rotation.to_rotation_matrix();
    let half = size / 2.0;
    let mut out = [(0.0, 0.0); 3];
    for (k, slot) in out.iter_mut().enumerate() {
        // The half-extent of a rotated box on axis k is sum_j |R_kj| h_j.
        let ext: f64 = (0..3).map(|j| r[(k, j)].abs() * half[j]).sum();
        let c = pose.translation.vector[k];
        *slot = (c - ext, c + ext);
    }
    out
}

/// `relation(dst, Rk, src)`: src's interval on axis k stands in R to dst's.
pub fn allen_holds(
    rel: Allen,
    axis: Axis,
    dst: &[(f64, f64); 3],
    src: &[(f64, f64); 3],
    tol: f64,
) -> bool {
    Allen::between(src[axis.index()], dst[axis.index()], tol) == rel
}

//! The world's joints between bodies, and what hangs on them from the end effector.

use nalgebra::{Isometry3, Point3};
use rapier3d_f64::prelude::*;

use super::super::SceneError;
use super::super::convert;
use super::swing::start_swing;
use ebt_world::{Joint, JointKind, World};

/// Each object's body and its pose in that body's frame.
type Handles = [Option<(RigidBodyHandle, Isometry3<f64>)>];

/// Inserts every joint of the world, and sets swinging those that start to swing.
pub(super) fn insert(
    pw: &mut PhysicsWorld,
    world: &World,
    truth: &[Isometry3<f64>],
    handles: &Handles,
) -> Result<(), SceneError> {
    for j in &world.joints {
        let (Some((b1, in1)), Some((b2, in2))) = (handles[j.parent], handles[j.child]) else {
            return Err(SceneError::JointNeedsBodies {
                parent: world.objects[j.parent].name.clone(),
                child: world.objects[j.child].name.clone(),
            });
        };
        // The pivot and the axis, in each body's own frame.
        let pivot = truth[j.parent] * Point3::from(j.anchor);
        let a1 = in1 * Point3::from(j.anchor);
        let a2 = (truth[j.child] * in2).inverse() * pivot;
        let axis_world = truth[j.parent].rotation * j.axis;
        let axis1 = in1.rotation * j.axis;
        let axis2 = (truth[j.child] * in2).rotation.inverse() * axis_world;
        let joint = joint(j, (&a1, &a2), (&axis1, &axis2));
        pw.insert_impulse_joint(b1, b2, joint);
        if j.swing != 0.0 {
            start_swing(pw, b2, &pivot.coords, &axis_world, j.swing, j.phase);
        }
    }
    Ok(())
}

/// The rapier joint of `j`, from its anchors and axes in each body's frame.
fn joint(
    j: &Joint,
    (a1, a2): (&Point3<f64>, &Point3<f64>),
    (axis1, axis2): (&nalgebra::Vector3<f64>, &nalgebra::Vector3<f64>),
) -> GenericJoint {
    match j.kind {
        JointKind::Revolute => {
            let mut b = RevoluteJointBuilder::new(convert::vec(axis1))
                .local_anchor1(convert::vec(&a1.coords))
                .local_anchor2(convert::vec(&a2.coords))
                .contacts_enabled(false);
            if j.friction > 0.0 {
                // Pin friction: a force-based motor holding zero speed, a torque -c w.
                b = b
                    .motor_model(MotorModel::ForceBased)
                    .motor_velocity(0.0, j.friction);
            }
            let mut g: GenericJoint = b.build().into();
            g.set_local_axis2(convert::vec(axis2));
            g
        }
        JointKind::Spherical => SphericalJointBuilder::new()
            .local_anchor1(convert::vec(&a1.coords))
            .local_anchor2(convert::vec(&a2.coords))
            .contacts_enabled(false)
            .build()
            .into(),
    }
}

/// The bodies the end effector holds (itself first, then whatever hangs on joints
/// from it, transitively) and the mass of those on joints: the payload.
pub(super) fn payload(
    pw: &PhysicsWorld,
    world: &World,
    handles: &Handles,
    ee: RigidBodyHandle,
) -> (Vec<RigidBodyHandle>, f64) {
    let mut held = vec![ee];
    let mut payload = 0.0;
    for _ in 0..world.joints.len() {
        for j in &world.joints {
            if let (Some((p, _)), Some((c, _))) = (handles[j.parent], handles[j.child])
                && held.contains(&p)
                && !held.contains(&c)
            {
                held.push(c);
                payload += pw.bodies[c].mass();
            }
        }
    }
    (held, payload)
}

//! The motion generator's damping as a joint the solver treats implicitly.

use rapier3d_f64::prelude::*;

/// The MG's damper: a joint from the ground to the end effector's centre of mass with
/// every axis free and a force-based velocity motor (target 0) on each, whose factor
/// `step` sets to `b` and `beta`: the motor's force is `-b v`, solved implicitly.
pub(super) fn damper(com: Vector) -> GenericJoint {
    let mut joint = GenericJointBuilder::new(JointAxesMask::empty())
        .local_anchor2(com)
        .contacts_enabled(false)
        .build();
    for axis in AXES {
        joint.set_motor_model(axis, MotorModel::ForceBased);
        joint.set_motor_velocity(axis, 0.0, 0.0);
    }
    joint
}

/// The damper's axes: three linear, then three angular.
pub(super) const AXES: [JointAxis; 6] = [
    JointAxis::LinX,
    JointAxis::LinY,
    JointAxis::LinZ,
    JointAxis::AngX,
    JointAxis::AngY,
    JointAxis::AngZ,
];

//! The contact runtime: rapier3d-f64. The motion generator's wrench drives a
//! dynamic end-effector body that carries the grasped workpiece; fixed bodies,
//! boxes, spheres, cylinders, capsules and a chamfered bore make the scene.
//!
//! Only this module reads the world's truth (`World::true_poses`). The sensed
//! force is the full external force on the end effector, recovered from its
//! motion (`m dv/dt + b dx/dt - F_cmd`), which counts every contact, friction
//! included, and nothing stale; it is averaged over 50 ms as a force sensor
//! with a low-pass filter would be.
//!
//! The MG's damping `-b v` is a velocity motor (target 0, force-based, factor `b`)
//! on a joint with every axis free between the ground and the end effector, so the
//! solver applies it implicitly in every substep, together with the contacts.
//! Rapier's own `linear_damping` would not do: it scales the velocity once, after
//! the substeps have integrated the positions with the undamped velocities, so the
//! body moved `1 + 0.625 b dt / m` times as far as its velocity said (+31 % at
//! b = 1000 N s/m, m = 2 kg, dt = 1 ms) and crept under `v_max -> 0`.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use rapier3d_f64::prelude::*;

use super::convert;
use super::{Runtime, SceneError, Sensing};
use ebt_motion::{Command, EeState};
use ebt_world::{BodyKind, Robot, Shape as WShape, World};

/// Wedges of a bore's ring by default: polygon chords tangent to the hole's circle,
/// so the hole is `r (1/cos(pi/N) - 1)` wider at the corners (0.5 % of r at 32).
const BORE_WEDGES: usize = 32;
/// Steps the sensed force is averaged over (at 1 kHz: 50 ms).
const FORCE_WINDOW: usize = 50;

/// A body others ride on: its handle, its kind (none for the end effector), its pose.
type Carrier = (RigidBodyHandle, Option<BodyKind>, Isometry3<f64>);

/// The contact runtime: a rapier3d-f64 scene of the world's bodies, the end effector driven by the motion generator's wrench.
pub struct Rapier {
    world: PhysicsWorld,
    /// Each object's body and its pose in that body's frame (rigid parts ride on
    /// their carrier's body), for objects with a body.
    bodies: Vec<Option<(RigidBodyHandle, Isometry3<f64>)>>,
    ee: RigidBodyHandle,
    /// The joint whose velocity motors are the MG's damping.
    damper: ImpulseJointHandle,
    /// The damping the motors apply now: (b, beta); none before the first step.
    damping: Option<(f64, f64)>,
    robot: Robot,
    v_prev: Vector3<f64>,
    w_prev: Vector3<f64>,
    x_prev: Vector3<f64>,
    q_prev: UnitQuaternion<f64>,
    window: Vec<(Vector3<f64>, Vector3<f64>)>,
    next: usize,
    /// The robot's payload compensation: the weight of what swings on the end effector's
    /// joints, carried like the grasped parts' (a tared force sensor does not see it).
    payload: Vector3<f64>,
    /// Each object's collider, for the world's contact monitors.
    colliders: Vec<Option<ColliderHandle>>,
    /// The first time each monitored pair touched.
    touched: Vec<Option<f64>>,
    monitors: Vec<(usize, usize)>,
    t: f64,
}

fn shape_of(
    name: &str,
    shape: WShape,
    size: &Vector3<f64>,
    body: &ebt_world::Body,
) -> Result<Vec<(Isometry3<f64>, SharedShape)>, SceneError> {
    let half = size / 2.0;
    let upright = Isometry3::rotation(Vector3::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0));
    let radius = body.radius.unwrap_or(half.x.min(half.y));
    let height = body.height.unwrap_or(size.z);
    Ok(match shape {
        WShape::Box => vec![(
            Isometry3::identity(),
            SharedShape::cuboid(half.x, half.y, half.z),
        )],
        WShape::Sphere => vec![(Isometry3::identity(), SharedShape::ball(radius))],
        // Rapier's cylinders and capsules stand on y; ours on z. A rounded edge
        // keeps the outer radius and height: the inner cylinder shrinks by it.
        WShape::Cylinder => match body.edge_radius.filter(|e| *e > 0.0) {
            Some(e) if e < radius && 2.0 * e < height => vec![(
                upright,
                SharedShape::round_cylinder(height / 2.0 - e, radius - e, e),
            )],
            Some(e) => {
                return Err(SceneError::EdgeDoesNotFit {
                    object: name.to_string(),
                    edge: e,
                    radius,
                    height,
                });
            }
            None => vec![(upright, SharedShape::cylinder(height / 2.0, radius))],
        },
        WShape::Capsule => vec![(
            Isometry3::identity(),
            SharedShape::capsule_z((height / 2.0 - radius).max(0.0), radius),
        )],
        WShape::Bore => bore(
            name,
            size,
            radius,
            height,
            body.chamfer.unwrap_or(0.0),
            body.segments.unwrap_or(BORE_WEDGES),
        )?,
    })
}

/// A block with a vertical cylindrical hole of `radius` and `depth` from its top:
/// a solid slab under the hole and a ring of convex wedges around it, each wedge
/// carrying its share of the 45-degree chamfer at the rim.
fn bore(
    name: &str,
    size: &Vector3<f64>,
    radius: f64,
    depth: f64,
    chamfer: f64,
    wedges: usize,
) -> Result<Vec<(Isometry3<f64>, SharedShape)>, SceneError> {
    let half = size / 2.0;
    let outer = half.x.min(half.y);
    if radius + chamfer >= outer || depth > size.z || depth <= chamfer {
        return Err(SceneError::BoreDoesNotFit {
            object: name.to_string(),
            radius,
            chamfer,
            depth,
        });
    }
    let mut parts = Vec::new();
    let slab = size.z - depth;
    if slab > 0.0 {
        parts.push((
            Isometry3::translation(0.0, 0.0, -half.z + slab / 2.0),
            SharedShape::cuboid(half.x, half.y, slab / 2.0),
        ));
    }
    let (z0, z1) = (half.z - depth, half.z);
    for i in 0..wedges {
        let (a0, a1) = (i as f64, (i + 1) as f64);
        let mut pts = Vec::new();
        for a in [a0, a1] {
            let t = a * std::f64::consts::TAU / wedges as f64;
            let (c, s) = (t.cos(), t.sin());
            // The inner corners lie on the circle that the chords' midpoints touch
            // at `radius`: the hole is nowhere narrower than written.
            let inner = radius / (std::f64::consts::PI / wedges as f64).cos();
            for (r, z) in [
                (inner, z0),
                (inner, z1 - chamfer),
                (inner + chamfer, z1),
                (outer, z0),
                (outer, z1),
            ] {
                pts.push(Vector::new(r * c, r * s, z));
            }
        }
        let hull = SharedShape::convex_hull(&pts).ok_or_else(|| SceneError::DegenerateWedge {
            object: name.to_string(),
        })?;
        parts.push((Isometry3::identity(), hull));
    }
    // The corners of the block outside the ring's circle.
    for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
        let c = outer * std::f64::consts::FRAC_1_SQRT_2;
        let (hx, hy) = ((half.x - c) / 2.0, (half.y - c) / 2.0);
        if hx > 0.0 && hy > 0.0 {
            parts.push((
                Isometry3::translation(sx * (c + hx), sy * (c + hy), (z0 + z1) / 2.0),
                SharedShape::cuboid(hx, hy, depth / 2.0),
            ));
        }
    }
    Ok(parts)
}

/// One collider from the parts of a shape, placed at `at` in its body's frame. A
/// pair's friction is the smaller coefficient: an oiled piston slides on a dry deck.
fn collider(
    parts: Vec<(Isometry3<f64>, SharedShape)>,
    at: &Isometry3<f64>,
    friction: f64,
) -> ColliderBuilder {
    let c = if let [(p, s)] = parts.as_slice() {
        ColliderBuilder::new(s.clone()).position(convert::pose(&(at * p)))
    } else {
        ColliderBuilder::compound(
            parts
                .into_iter()
                .map(|(p, s)| (convert::pose(&p), s))
                .collect(),
        )
        .position(convert::pose(at))
    };
    c.friction(friction)
        .friction_combine_rule(CoefficientCombineRule::Min)
}

impl Rapier {
    /// Builds the scene from the world's *true* poses; fails on a body it cannot model.
    pub fn new(world: &World) -> Result<Rapier, SceneError> {
        let ee_obj = world.ee.ok_or(SceneError::NoEndEffector)?;
        let truth = world.true_poses();
        let mut pw = PhysicsWorld::new();
        // Contacts found afresh each step: parry's reuse tolerance (1 mm) is larger
        // than the bore's clearance and chamfer (fresh_contacts.rs).
        pw.narrow_phase
            .set_query_dispatcher(super::fresh_contacts::FreshContacts);
        pw.gravity = Vector::new(0.0, 0.0, -9.81);
        let p = &mut pw.integration_parameters;
        p.dt = 1.0 / world.robot.controller_rate;
        // Tight fits (rapier-notes.md): stiff contacts, small prediction distance, no recycling.
        p.contact_softness = SpringCoefficients::new(500.0, 10.0);
        p.static_contact_softness = SpringCoefficients::new(1000.0, 10.0);
        p.contact_recycling = false;
        p.normalized_prediction_distance = 0.0005 / p.length_unit.max(1e-9);
        p.normalized_max_corrective_velocity = 0.1;
        p.num_solver_iterations = 4;
        // Full Coulomb friction (two tangent constraints per contact point): the
        // default `Simplified` model (one per four contacts, plus a twist) lets a
        // piston held by static friction creep about 10 um/s toward its lateral set
        // point, so a stuck trial never comes to rest (docs/reproduction.md).
        p.friction_model = FrictionModel::Coulomb;
        let robot = world.robot.clone();
        let ee_pose = truth[ee_obj];
        // The end effector: the MG's apparent mass and inertia; the robot carries its weight.
        let ee = pw.insert_body(
            RigidBodyBuilder::dynamic()
                .pose(convert::pose(&ee_pose))
                .gravity_scale(0.0)
                .can_sleep(false)
                .additional_mass_properties(MassProperties::new(
                    Vector::ZERO,
                    robot.mass,
                    Vector::splat(robot.inertia),
                )),
        );
        // Each body rides on a carrier: the end effector for what it holds (massless
        // there, the MG's apparent mass stands for the arm and the grasp), a parent
        // body of the same kind for a rigid part of it (a rod's big end), else its own.
        // A joint's child always gets a body of its own.
        let jointed: Vec<usize> = world.joints.iter().map(|j| j.child).collect();
        let n = world.objects.len();
        let mut handles: Vec<Option<(RigidBodyHandle, Isometry3<f64>)>> = vec![None; n];
        // The carrier each object passes to its children: (body, its kind, its pose; None for the EE).
        let mut carrier: Vec<Option<Carrier>> = vec![None; n];
        let mut colliders = vec![None; n];
        for &i in world.order() {
            let o = &world.objects[i];
            let inherited = o
                .parent
                .and_then(|p| carrier[p])
                .filter(|_| !jointed.contains(&i));
            if i == ee_obj {
                carrier[i] = Some((ee, None, ee_pose));
            }
            let Some(body) = &o.body else {
                if carrier[i].is_none() {
                    carrier[i] = inherited;
                }
                continue;
            };
            let parts = shape_of(&o.name, body.shape, &o.size, body)?;
            match inherited {
                Some((h, kind, at)) if i != ee_obj && kind.is_none_or(|k| k == body.kind) => {
                    let local = at.inverse() * truth[i];
                    let c = collider(parts, &local, body.friction);
                    let c = if kind.is_none() {
                        c.density(0.0)
                    } else {
                        c.mass(body.mass)
                    };
                    colliders[i] = Some(pw.insert_collider(c, Some(h)));
                    handles[i] = Some((h, local));
                    carrier[i] = Some((h, kind, at));
                }
                _ => {
                    let c = collider(parts, &Isometry3::identity(), body.friction);
                    let b = match body.kind {
                        BodyKind::Fixed => RigidBodyBuilder::fixed(),
                        BodyKind::Dynamic => RigidBodyBuilder::dynamic().can_sleep(false),
                    };
                    let h = pw.insert_body(b.pose(convert::pose(&truth[i])));
                    colliders[i] = Some(pw.insert_collider(c.mass(body.mass), Some(h)));
                    handles[i] = Some((h, Isometry3::identity()));
                    carrier[i] = Some((h, Some(body.kind), truth[i]));
                }
            }
        }
        for j in &world.joints {
            let (Some((b1, in1)), Some((b2, in2))) = (handles[j.parent], handles[j.child]) else {
                return Err(SceneError::JointNeedsBodies {
                    parent: world.objects[j.parent].name.clone(),
                    child: world.objects[j.child].name.clone(),
                });
            };
            // The pivot and the axis, in each body's own frame.
            let pivot = truth[j.parent] * nalgebra::Point3::from(j.anchor);
            let a1 = in1 * nalgebra::Point3::from(j.anchor);
            let a2 = (truth[j.child] * in2).inverse() * pivot;
            let axis_world = truth[j.parent].rotation * j.axis;
            let axis1 = in1.rotation * j.axis;
            let axis2 = (truth[j.child] * in2).rotation.inverse() * axis_world;
            let joint: GenericJoint = match j.kind {
                ebt_world::JointKind::Revolute => {
                    let mut b = RevoluteJointBuilder::new(convert::vec(&axis1))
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
                    g.set_local_axis2(convert::vec(&axis2));
                    g
                }
                ebt_world::JointKind::Spherical => SphericalJointBuilder::new()
                    .local_anchor1(convert::vec(&a1.coords))
                    .local_anchor2(convert::vec(&a2.coords))
                    .contacts_enabled(false)
                    .build()
                    .into(),
            };
            pw.insert_impulse_joint(b1, b2, joint);
            if j.swing != 0.0 {
                start_swing(&mut pw, b2, &pivot.coords, &axis_world, j.swing, j.phase);
            }
        }
        // Whatever hangs on joints from the end effector, transitively, is payload.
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
        if let Some((part, body)) = start_overlap(&pw, world, &colliders, &handles, &held) {
            return Err(SceneError::StartsInside { part, body });
        }
        let ground = pw.insert_body(RigidBodyBuilder::fixed());
        let com = pw.bodies[ee].mass_properties().local_mprops.local_com;
        let damper = pw.insert_impulse_joint(ground, ee, damper(com));
        Ok(Rapier {
            world: pw,
            bodies: handles,
            ee,
            damper,
            damping: None,
            robot,
            v_prev: Vector3::zeros(),
            w_prev: Vector3::zeros(),
            x_prev: ee_pose.translation.vector,
            q_prev: ee_pose.rotation,
            window: vec![(Vector3::zeros(), Vector3::zeros()); FORCE_WINDOW],
            next: 0,
            payload: Vector3::new(0.0, 0.0, payload * 9.81),
            colliders,
            touched: vec![None; world.monitors.len()],
            monitors: world.monitors.iter().map(|m| (m.a, m.b)).collect(),
            t: 0.0,
        })
    }
}

/// The MG's damper: a joint from the ground to the end effector's centre of mass with
/// every axis free and a force-based velocity motor (target 0) on each, whose factor
/// `step` sets to `b` and `beta`: the motor's force is `-b v`, solved implicitly.
fn damper(com: Vector) -> GenericJoint {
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
const AXES: [JointAxis; 6] = [
    JointAxis::LinX,
    JointAxis::LinY,
    JointAxis::LinZ,
    JointAxis::AngX,
    JointAxis::AngY,
    JointAxis::AngZ,
];

/// Sets a jointed body swinging as `swing cos(w t + phase)` about the pivot, `w` the
/// natural frequency of the physical pendulum its mass properties make.
fn start_swing(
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

impl Runtime for Rapier {
    fn pose_of(&self, object: usize) -> Option<Isometry3<f64>> {
        let (h, local) = (*self.bodies.get(object)?)?;
        Some(convert::na_pose(self.world.bodies[h].position()) * local)
    }

    fn touched(&self) -> &[Option<f64>] {
        &self.touched
    }

    fn at_rest(&self) -> bool {
        self.world.bodies.iter().all(|(_, b)| {
            !b.is_dynamic()
                || (b.linvel().length() < super::REST_SPEED
                    && b.angvel().length() < super::REST_SPIN)
        })
    }

    fn start(&self) -> EeState {
        let b = &self.world.bodies[self.ee];
        EeState {
            x: convert::na_vec(b.translation()),
            v: Vector3::zeros(),
            q: convert::na_rot(b.rotation()),
            w: Vector3::zeros(),
        }
    }

    fn step(&mut self, cmd: &Command, f_d: &Vector3<f64>, t_d: &Vector3<f64>, dt: f64) -> Sensing {
        let (m, inertia) = (self.robot.mass, self.robot.inertia);
        let applied = cmd.force + f_d;
        let torque = cmd.torque + t_d;
        {
            let b = &mut self.world.bodies[self.ee];
            b.reset_forces(true);
            b.reset_torques(true);
            b.add_force(convert::vec(&(applied + self.payload)), true);
            b.add_torque(convert::vec(&torque), true);
        }
        let damping = (cmd.damping, cmd.angular_damping);
        // Touching a joint rebuilds the solver's joint graph: only when the damping changes.
        if self.damping != Some(damping)
            && let Some(joint) = self.world.impulse_joints.get_mut(self.damper, true)
        {
            for (i, axis) in AXES.into_iter().enumerate() {
                let factor = if i < 3 { damping.0 } else { damping.1 };
                joint.data.set_motor_velocity(axis, 0.0, factor);
            }
            self.damping = Some(damping);
        }
        self.world.integration_parameters.dt = dt;
        self.world.step();
        self.t += dt;
        for (k, &(a, b)) in self.monitors.iter().enumerate() {
            if self.touched[k].is_none()
                && let (Some(ca), Some(cb)) = (self.colliders[a], self.colliders[b])
                && self
                    .world
                    .contact_pair(ca, cb)
                    .is_some_and(ContactPair::has_any_active_contact)
            {
                self.touched[k] = Some(self.t);
            }
        }
        let b = &self.world.bodies[self.ee];
        let v = convert::na_vec(b.linvel());
        let w = convert::na_vec(b.angvel());
        let (x, q) = (
            convert::na_vec(b.translation()),
            convert::na_rot(b.rotation()),
        );
        // The external wrench that made the motion differ from the commanded one. The
        // damper's impulse over the step is b times the displacement, since each
        // substep moves the body by its damped velocity.
        let moved = (x - self.x_prev) / dt;
        let turned = (q * self.q_prev.inverse()).scaled_axis() / dt;
        let force = m * (v - self.v_prev) / dt + cmd.damping * moved - applied + f_d;
        let tau = inertia * (w - self.w_prev) / dt + cmd.angular_damping * turned - torque + t_d;
        self.v_prev = v;
        self.w_prev = w;
        self.x_prev = x;
        self.q_prev = q;
        self.window[self.next] = (force, tau);
        self.next = (self.next + 1) % FORCE_WINDOW;
        let n = FORCE_WINDOW as f64;
        let (sf, st) = self
            .window
            .iter()
            .fold((Vector3::zeros(), Vector3::zeros()), |(a, b), (f, t)| {
                (a + f, b + t)
            });
        Sensing {
            ee: EeState { x, v, q, w },
            force: sf / n,
            torque: st / n,
        }
    }
}

/// How deep a held part may start in another body: contact tolerance, not an overlap.
const START_PENETRATION: f64 = 1e-4;

/// The first part the end effector holds (rigidly or on joints) that starts inside
/// another body, and that body: such a start is pushed apart by the solver in its
/// first steps (a gripper set below the table fell 7 m), not simulated.
fn start_overlap(
    pw: &PhysicsWorld,
    world: &World,
    colliders: &[Option<ColliderHandle>],
    handles: &[Option<(RigidBodyHandle, Isometry3<f64>)>],
    held: &[RigidBodyHandle],
) -> Option<(String, String)> {
    let on_ee = |i: usize| handles[i].is_some_and(|(h, _)| held.contains(&h));
    // Collider poses are synchronised with their bodies in the first step: compose them here.
    let placed = |c: &Collider| match (c.parent(), c.position_wrt_parent()) {
        (Some(h), Some(rel)) => *pw.bodies[h].position() * *rel,
        _ => *c.position(),
    };
    for (i, ci) in colliders.iter().enumerate() {
        let Some(ci) = ci.filter(|_| on_ee(i)) else {
            continue;
        };
        for (j, cj) in colliders.iter().enumerate() {
            let Some(cj) = cj.filter(|_| !on_ee(j)) else {
                continue;
            };
            let (a, b) = (&pw.colliders[ci], &pw.colliders[cj]);
            let inside = parts(&placed(a), a.shape()).iter().any(|(pa, sa)| {
                parts(&placed(b), b.shape())
                    .iter()
                    .any(|(pb, sb)| penetrates(pa, &**sa, pb, &**sb))
            });
            if inside {
                return Some((world.objects[i].name.clone(), world.objects[j].name.clone()));
            }
        }
    }
    None
}

/// A shape's convex parts with their world poses (a compound's pieces, or the shape itself).
fn parts<'s>(at: &Pose, shape: &'s dyn Shape) -> Vec<(Pose, &'s dyn Shape)> {
    match shape.as_compound() {
        Some(c) => c.shapes().iter().map(|(p, s)| (*at * *p, &**s)).collect(),
        None => vec![(*at, shape)],
    }
}

/// Whether two convex shapes overlap by more than contact tolerance.
fn penetrates(pa: &Pose, a: &dyn Shape, pb: &Pose, b: &dyn Shape) -> bool {
    match rapier3d_f64::parry::query::contact(pa, a, pb, b, 0.0) {
        Ok(Some(c)) => c.dist < -START_PENETRATION,
        // A deep overlap can defeat the penetration query; the boolean test still sees it.
        _ => rapier3d_f64::parry::query::intersection_test(pa, a, pb, b)
            .is_ok_and(|hit| hit.intersecting),
    }
}

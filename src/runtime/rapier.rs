//! The contact runtime: rapier3d-f64. The motion generator's wrench drives a
//! dynamic end-effector body that carries the grasped workpiece; fixed bodies,
//! boxes, spheres, cylinders, capsules and a chamfered bore make the scene.
//!
//! Only this module reads the world's truth (`World::true_poses`). The sensed
//! force is the full external force on the end effector, recovered from its
//! motion (`m dv/dt + b v - F_cmd`), which counts every contact, friction
//! included, and nothing stale; it is averaged over 50 ms as a force sensor
//! with a low-pass filter would be.

use nalgebra::{Isometry3, Vector3};
use rapier3d_f64::prelude::*;

use super::convert;
use super::{Runtime, Sensing};
use crate::motion::mg::{Command, EeState};
use crate::world::{BodyKind, Robot, Shape as WShape, World};

/// Wedges of a bore's ring: the chord of each leaves the hole `r (1 - cos(pi/N))` narrower.
const BORE_WEDGES: usize = 32;
/// Steps the sensed force is averaged over (at 1 kHz: 50 ms).
const FORCE_WINDOW: usize = 50;

pub struct Rapier {
    world: PhysicsWorld,
    /// Each object's body, if it has one of its own (not grasped).
    bodies: Vec<Option<RigidBodyHandle>>,
    ee: RigidBodyHandle,
    robot: Robot,
    v_prev: Vector3<f64>,
    w_prev: Vector3<f64>,
    window: Vec<(Vector3<f64>, Vector3<f64>)>,
    next: usize,
}

fn shape_of(
    name: &str,
    shape: WShape,
    size: &Vector3<f64>,
    body: &crate::world::Body,
) -> Result<Vec<(Isometry3<f64>, SharedShape)>, String> {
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
        // Rapier's cylinders and capsules stand on y; ours on z.
        WShape::Cylinder => vec![(upright, SharedShape::cylinder(height / 2.0, radius))],
        WShape::Capsule => vec![(
            Isometry3::identity(),
            SharedShape::capsule_z((height / 2.0 - radius).max(0.0), radius),
        )],
        WShape::Bore => bore(name, size, radius, height, body.chamfer.unwrap_or(0.0))?,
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
) -> Result<Vec<(Isometry3<f64>, SharedShape)>, String> {
    let half = size / 2.0;
    let outer = half.x.min(half.y);
    if radius + chamfer >= outer || depth > size.z || depth <= chamfer {
        return Err(format!(
            "`{name}`'s bore (radius {radius} m, chamfer {chamfer} m, depth {depth} m) does not fit its block"
        ));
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
    for i in 0..BORE_WEDGES {
        let (a0, a1) = (i as f64, (i + 1) as f64);
        let mut pts = Vec::new();
        for a in [a0, a1] {
            let t = a * std::f64::consts::TAU / BORE_WEDGES as f64;
            let (c, s) = (t.cos(), t.sin());
            for (r, z) in [
                (radius, z0),
                (radius, z1 - chamfer),
                (radius + chamfer, z1),
                (outer, z0),
                (outer, z1),
            ] {
                pts.push(Vector::new(r * c, r * s, z));
            }
        }
        let hull = SharedShape::convex_hull(&pts)
            .ok_or_else(|| format!("`{name}`'s bore wedge is degenerate"))?;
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

/// One collider from the parts of a shape, placed at `at` in its body's frame.
fn collider(parts: Vec<(Isometry3<f64>, SharedShape)>, at: &Isometry3<f64>) -> ColliderBuilder {
    if parts.len() == 1 {
        let (p, s) = parts.into_iter().next().expect("one part");
        ColliderBuilder::new(s).position(convert::pose(&(at * p)))
    } else {
        ColliderBuilder::compound(
            parts
                .into_iter()
                .map(|(p, s)| (convert::pose(&p), s))
                .collect(),
        )
        .position(convert::pose(at))
    }
}

impl Rapier {
    /// Builds the scene from the world's *true* poses; fails on a body it cannot model.
    pub fn new(world: &World) -> Result<Rapier, String> {
        let ee_obj = world.ee.ok_or(
            "the contact runtime needs `robot.ee`: the object the motion generator drives",
        )?;
        let truth = world.true_poses();
        let mut pw = PhysicsWorld::new();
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
        // Grasped: the end effector's subtree, but for parts that hang on a joint.
        let jointed: Vec<usize> = world.joints.iter().map(|j| j.child).collect();
        let moving = |o: usize| {
            let mut at = Some(o);
            while let Some(a) = at {
                if jointed.contains(&a) {
                    return false;
                }
                if a == ee_obj {
                    return true;
                }
                at = world.objects[a].parent;
            }
            false
        };
        let mut handles: Vec<Option<(RigidBodyHandle, Isometry3<f64>)>> =
            vec![None; world.objects.len()];
        for (i, o) in world.objects.iter().enumerate() {
            let Some(body) = &o.body else { continue };
            let parts = shape_of(&o.name, body.shape, &o.size, body)?;
            if moving(i) {
                // Grasped: rigidly on the end effector, its mass part of the MG's apparent mass.
                let local = ee_pose.inverse() * truth[i];
                let c = collider(parts, &local).friction(body.friction).density(0.0);
                pw.insert_collider(c, Some(ee));
                handles[i] = Some((ee, local));
            } else {
                let c = collider(parts, &Isometry3::identity()).friction(body.friction);
                let b = match body.kind {
                    BodyKind::Fixed => RigidBodyBuilder::fixed(),
                    BodyKind::Dynamic => RigidBodyBuilder::dynamic().can_sleep(false),
                };
                let h = pw.insert_body(b.pose(convert::pose(&truth[i])));
                pw.insert_collider(c.mass(body.mass), Some(h));
                handles[i] = Some((h, Isometry3::identity()));
            }
        }
        for j in &world.joints {
            let (Some((b1, in1)), Some((b2, in2))) = (handles[j.parent], handles[j.child]) else {
                return Err(format!(
                    "the joint between `{}` and `{}` needs both bodies",
                    world.objects[j.parent].name, world.objects[j.child].name
                ));
            };
            // The pivot and the axis, in each body's own frame.
            let pivot = truth[j.parent] * nalgebra::Point3::from(j.anchor);
            let a1 = in1 * nalgebra::Point3::from(j.anchor);
            let a2 = (truth[j.child] * in2).inverse() * pivot;
            let axis_world = truth[j.parent].rotation * j.axis;
            let axis1 = in1.rotation * j.axis;
            let axis2 = (truth[j.child] * in2).rotation.inverse() * axis_world;
            let joint: GenericJoint = match j.kind {
                crate::world::JointKind::Revolute => {
                    let mut b = RevoluteJointBuilder::new(convert::vec(&axis1))
                        .local_anchor1(convert::vec(&a1.coords))
                        .local_anchor2(convert::vec(&a2.coords))
                        .contacts_enabled(false);
                    if j.friction > 0.0 {
                        // Pin friction: a motor holding zero speed with this factor.
                        b = b.motor_velocity(0.0, j.friction);
                    }
                    let mut g: GenericJoint = b.build().into();
                    g.set_local_axis2(convert::vec(&axis2));
                    g
                }
                crate::world::JointKind::Spherical => SphericalJointBuilder::new()
                    .local_anchor1(convert::vec(&a1.coords))
                    .local_anchor2(convert::vec(&a2.coords))
                    .contacts_enabled(false)
                    .build()
                    .into(),
            };
            pw.insert_impulse_joint(b1, b2, joint);
        }
        let bodies = handles
            .iter()
            .map(|h| h.filter(|(b, _)| *b != ee).map(|(b, _)| b))
            .collect();
        Ok(Rapier {
            world: pw,
            bodies,
            ee,
            robot,
            v_prev: Vector3::zeros(),
            w_prev: Vector3::zeros(),
            window: vec![(Vector3::zeros(), Vector3::zeros()); FORCE_WINDOW],
            next: 0,
        })
    }
}

impl Rapier {
    /// The true pose of an object that has a body of its own (for tests and plots).
    pub fn pose_of(&self, object: usize) -> Option<Isometry3<f64>> {
        let h = (*self.bodies.get(object)?)?;
        let b = &self.world.bodies[h];
        Some(Isometry3::from_parts(
            nalgebra::Translation3::from(convert::na_vec(b.translation())),
            convert::na_rot(b.rotation()),
        ))
    }
}

impl Runtime for Rapier {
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
            b.add_force(convert::vec(&applied), true);
            b.add_torque(convert::vec(&torque), true);
            // Rapier's damping is implicit, v /= 1 + dt c: with c = b/m it is the MG's b v.
            b.set_linear_damping(cmd.damping / m);
            b.set_angular_damping(cmd.angular_damping / inertia);
        }
        self.world.integration_parameters.dt = dt;
        self.world.step();
        let b = &self.world.bodies[self.ee];
        let v = convert::na_vec(b.linvel());
        let w = convert::na_vec(b.angvel());
        // The external wrench that made the motion differ from the commanded one.
        let force = m * (v - self.v_prev) / dt + cmd.damping * v - applied + f_d;
        let tau = inertia * (w - self.w_prev) / dt + cmd.angular_damping * w - torque + t_d;
        self.v_prev = v;
        self.w_prev = w;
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
            ee: EeState {
                x: convert::na_vec(b.translation()),
                v,
                q: convert::na_rot(b.rotation()),
                w,
            },
            force: sf / n,
            torque: st / n,
        }
    }
}

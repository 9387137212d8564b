//! MCAP traces for Foxglove and Rerun, written with the Foxglove SDK: protobuf
//! messages on ROS-like topics, logged at simulated time (t = 0 is the epoch).

use std::fs::File;
use std::io::BufWriter;
use std::sync::Arc;

use foxglove::messages::{
    Color, CubePrimitive, CylinderPrimitive, FrameTransform, FrameTransforms, Pose, PoseInFrame,
    Quaternion, SceneEntity, SceneUpdate, SpherePrimitive, Timestamp, Vector3 as FVec,
};
use foxglove::{Channel, Context, McapWriterHandle};
use nalgebra::{Isometry3, UnitQuaternion, Vector3};

use ebt_exec::Reading;
use ebt_sim::Row;
use ebt_world::{Object, Shape, World};

/// The frame every pose is given in.
const WORLD: &str = "world";

/// `/ee/wrench`: the sensed force (N) and torque (N m) on the end effector, world
/// frame, and the `ForceNorm` the tree sensed (the CSV's `force_norm`).
#[derive(foxglove::Encode)]
struct Wrench {
    force: Xyz,
    torque: Xyz,
    force_norm: f64,
}

/// `/ee/twist`: the end effector's linear (m/s) and angular (rad/s) velocity.
#[derive(foxglove::Encode)]
struct Twist {
    linear: Xyz,
    angular: Xyz,
}

/// A 3-vector of SI values.
#[derive(foxglove::Encode)]
struct Xyz {
    x: f64,
    y: f64,
    z: f64,
}

/// A term of an excitation: `amplitude sin(2 pi frequency t + phase)` along `axis`.
#[derive(foxglove::Encode)]
struct Excitation {
    axis: String,
    amplitude: f64,
    frequency: f64,
    phase: f64,
}

/// `/mg/config`: the superposed Table I configuration in force after the tick.
#[derive(foxglove::Encode)]
struct MotionConfig {
    x_g: Xyz,
    q_g: Wxyz,
    x_off: Xyz,
    q_off: Wxyz,
    k: Xyz,
    kappa: Xyz,
    c_f: Xyz,
    c_t: Xyz,
    force_excitation: Vec<Excitation>,
    torque_excitation: Vec<Excitation>,
    v_max: f64,
    a_max: f64,
    f_max: f64,
    b: f64,
    stop: bool,
}

/// A unit quaternion.
#[derive(foxglove::Encode)]
struct Wxyz {
    w: f64,
    x: f64,
    y: f64,
    z: f64,
}

/// A value a false condition compared (SI).
#[derive(foxglove::Encode)]
struct Compared {
    name: String,
    value: f64,
    unit: String,
}

/// One node instance in a tick.
#[derive(foxglove::Encode)]
struct NodeStatus {
    path: String,
    /// `idle`, `running`, `success`, `failure` or `skipped`.
    status: String,
    /// For a skipped or failed node whose own test decided: the condition, as written.
    condition: String,
    /// And the comparison in words.
    explanation: String,
    values: Vec<Compared>,
}

/// `/tree/status`: every node instance, in preorder.
#[derive(foxglove::Encode)]
struct TreeStatus {
    nodes: Vec<NodeStatus>,
}

/// An MCAP trace being written.
pub struct McapTrace {
    // Dropping the context's last channel before the writer would lose nothing, but
    // keeping it makes the ownership plain.
    _context: Arc<Context>,
    writer: McapWriterHandle<BufWriter<File>>,
    tf: Channel<FrameTransforms>,
    pose: Channel<PoseInFrame>,
    wrench: Channel<Wrench>,
    twist: Channel<Twist>,
    config: Channel<MotionConfig>,
    status: Channel<TreeStatus>,
    scene: Channel<SceneUpdate>,
    first: bool,
    /// The true poses the world file gives, which believed frames are compared with.
    truth: Vec<Isometry3<f64>>,
}

/// Why an MCAP trace could not be written.
pub type McapError = foxglove::FoxgloveError;

impl McapTrace {
    /// Starts a trace in `file`.
    pub fn new(file: File) -> Result<McapTrace, McapError> {
        let context = Context::new();
        let writer = context.mcap_writer().create(BufWriter::new(file))?;
        Ok(McapTrace {
            tf: context.channel_builder("/tf").build(),
            pose: context.channel_builder("/ee/pose").build(),
            wrench: context.channel_builder("/ee/wrench").build(),
            twist: context.channel_builder("/ee/twist").build(),
            config: context.channel_builder("/mg/config").build(),
            status: context.channel_builder("/tree/status").build(),
            scene: context.channel_builder("/scene").build(),
            _context: context,
            writer,
            first: true,
            truth: Vec::new(),
        })
    }

    /// Logs one tick; the first also logs the scene.
    pub fn row(&mut self, r: &Row) {
        let ns = (r.t * 1e9).round().max(0.0) as u64;
        let stamp = Some(Timestamp::new(
            (ns / 1_000_000_000) as u32,
            (ns % 1_000_000_000) as u32,
        ));
        let ee = Isometry3::from_parts(r.ee.x.into(), r.ee.q);
        if self.first {
            // Only what the end effector carries moves in the belief.
            self.truth = r.world.true_poses();
        }
        let transforms = self.transforms(r, stamp, &ee);
        if self.first {
            self.first = false;
            // The scene's shapes ride on their objects' frames: logged once.
            self.scene.log_with_time(&scene(r.world, stamp), ns);
        }
        self.tf.log_with_time(&FrameTransforms { transforms }, ns);
        self.pose.log_with_time(
            &PoseInFrame {
                timestamp: stamp,
                frame_id: WORLD.into(),
                pose: Some(pose(&ee)),
            },
            ns,
        );
        self.wrench.log_with_time(
            &Wrench {
                force: xyz(r.force),
                torque: xyz(r.torque),
                force_norm: r.force_norm(),
            },
            ns,
        );
        self.twist.log_with_time(
            &Twist {
                linear: xyz(&r.ee.v),
                angular: xyz(&r.ee.w),
            },
            ns,
        );
        self.config.log_with_time(&motion_config(r), ns);
        self.status.log_with_time(&tree_status(r), ns);
    }

    /// Each object's true frame (the end effector's from `ee` when the runtime has
    /// none), and its believed frame where the belief differs from the world file.
    fn transforms(
        &self,
        r: &Row,
        stamp: Option<Timestamp>,
        ee: &Isometry3<f64>,
    ) -> Vec<FrameTransform> {
        let mut transforms = Vec::new();
        for (i, o) in r.world.objects.iter().enumerate() {
            let true_pose = r
                .runtime
                .pose_of(i)
                .or((Some(i) == r.world.ee).then_some(*ee));
            if let Some(p) = true_pose {
                transforms.push(transform(stamp, &o.name, &p));
            }
            // Where the robot believes an object is, where that is not where it is.
            let believed = &r.state.poses[i];
            let off = self.truth[i].inverse() * believed;
            if off.translation.vector.norm() > 1e-12 || off.rotation.angle() > 1e-12 {
                transforms.push(transform(stamp, &format!("{}/believed", o.name), believed));
            }
        }
        transforms
    }

    /// Writes the summary and closes the file.
    pub fn finish(self) -> Result<(), McapError> {
        self.writer.close().map(|_| ())
    }
}

/// `/mg/config`: the tick's superposed configuration, with the damping and force
/// limit it gives the robot.
fn motion_config(r: &Row) -> MotionConfig {
    let c = r.config;
    let (b, f_max) = c.damping(&r.world.robot.impedance());
    let excitation = |o: &[ebt_motion::Oscillation]| {
        o.iter()
            .map(|o| Excitation {
                axis: ["x", "y", "z"][o.axis.min(2)].into(),
                amplitude: o.amplitude,
                frequency: o.frequency,
                phase: o.phase,
            })
            .collect()
    };
    MotionConfig {
        x_g: xyz(&c.x_g),
        q_g: wxyz(&c.q_g),
        x_off: xyz(&c.x_off),
        q_off: wxyz(&c.q_off),
        k: xyz(&c.k),
        kappa: xyz(&c.kappa),
        c_f: xyz(&c.c_f),
        c_t: xyz(&c.c_t),
        force_excitation: excitation(&c.force_osc),
        torque_excitation: excitation(&c.torque_osc),
        v_max: c.v_max,
        a_max: c.a_max,
        f_max,
        b,
        stop: c.stop,
    }
}

/// `/tree/status`: every node instance's status after the tick, and for one a
/// condition decided, the condition and the values it compared.
fn tree_status(r: &Row) -> TreeStatus {
    let nodes = r
        .tree
        .tree()
        .iter()
        .map(|(i, n)| {
            let why = r.tree.why(i, r.world, r.state);
            NodeStatus {
                path: n.path.clone(),
                status: ebt_exec::Status::name(r.tree.last_status(i)).into(),
                condition: why
                    .as_ref()
                    .and_then(|w| w.condition.clone())
                    .unwrap_or_default(),
                explanation: why.as_ref().map(|w| w.phrase.clone()).unwrap_or_default(),
                values: why.map(|w| compared(&w.values)).unwrap_or_default(),
            }
        })
        .collect();
    TreeStatus { nodes }
}

fn compared(values: &[Reading]) -> Vec<Compared> {
    let num = |name: String, value: f64, unit: &str| Compared {
        name,
        value,
        unit: unit.into(),
    };
    let mut out = Vec::new();
    for v in values {
        match v {
            Reading::Interval {
                object,
                axis,
                from,
                to,
            } => {
                out.push(num(format!("{object}.{axis}.from"), *from, "m"));
                out.push(num(format!("{object}.{axis}.to"), *to, "m"));
            }
            Reading::Sensed {
                object,
                property,
                value,
                op,
                limit,
                unit,
            } => {
                out.push(num(format!("{object}[{property}]"), *value, unit));
                out.push(num(format!("limit {op}"), *limit, unit));
            }
            Reading::Measured {
                quantity,
                value,
                bound,
            } => {
                out.push(num(quantity.to_string(), *value, "m"));
                out.push(num(format!("{quantity} bound"), *bound, "m"));
            }
        }
    }
    out
}

fn xyz(v: &Vector3<f64>) -> Xyz {
    Xyz {
        x: v.x,
        y: v.y,
        z: v.z,
    }
}

fn wxyz(q: &UnitQuaternion<f64>) -> Wxyz {
    Wxyz {
        w: q.w,
        x: q.i,
        y: q.j,
        z: q.k,
    }
}

fn fvec(x: f64, y: f64, z: f64) -> Option<FVec> {
    Some(FVec { x, y, z })
}

fn pose(p: &Isometry3<f64>) -> Pose {
    let (t, q) = (p.translation.vector, p.rotation);
    Pose {
        position: fvec(t.x, t.y, t.z),
        orientation: Some(Quaternion {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        }),
    }
}

fn transform(stamp: Option<Timestamp>, child: &str, p: &Isometry3<f64>) -> FrameTransform {
    let Pose {
        position,
        orientation,
    } = pose(p);
    FrameTransform {
        timestamp: stamp,
        parent_frame_id: WORLD.into(),
        child_frame_id: child.into(),
        translation: position,
        rotation: orientation,
    }
}

/// The world's bodies as primitives on their objects' frames (which `/tf` moves).
fn scene(world: &World, stamp: Option<Timestamp>) -> SceneUpdate {
    let entities = world
        .objects
        .iter()
        .enumerate()
        .filter_map(|(i, o)| {
            let body = o.body.as_ref()?;
            let mut e = SceneEntity {
                timestamp: stamp,
                frame_id: o.name.clone(),
                id: o.name.clone(),
                frame_locked: true,
                ..Default::default()
            };
            let color = color(i, body.kind == ebt_world::BodyKind::Fixed);
            primitives(o, body, color, &mut e);
            Some(e)
        })
        .collect();
    SceneUpdate {
        deletions: Vec::new(),
        entities,
    }
}

fn color(i: usize, fixed: bool) -> Option<Color> {
    const MOVING: [(f64, f64, f64); 4] = [
        (0.90, 0.45, 0.10),
        (0.20, 0.55, 0.85),
        (0.30, 0.70, 0.30),
        (0.75, 0.30, 0.60),
    ];
    let (r, g, b) = if fixed {
        (0.6, 0.6, 0.62)
    } else {
        MOVING[i % MOVING.len()]
    };
    Some(Color { r, g, b, a: 0.85 })
}

/// Adds `o`'s shape to `e`, in the object's frame (the shapes rapier simulates, drawn
/// with the primitives a viewer has: a capsule as a cylinder and two spheres, a bore as
/// its slab and four walls around the hole, with the hole itself dark).
fn primitives(o: &Object, body: &ebt_world::Body, color: Option<Color>, e: &mut SceneEntity) {
    let s = o.size;
    let radius = body.radius.unwrap_or(s.x.min(s.y) / 2.0);
    let height = body.height.unwrap_or(s.z);
    let at = |x, y, z| {
        Some(Pose {
            position: fvec(x, y, z),
            orientation: Some(Quaternion {
                x: 0.0,
                y: 0.0,
                z: 0.0,
                w: 1.0,
            }),
        })
    };
    let cube = |x, y, z, sx, sy, sz| CubePrimitive {
        pose: at(x, y, z),
        size: fvec(sx, sy, sz),
        color,
    };
    let cylinder = |z, r: f64, h, color| CylinderPrimitive {
        pose: at(0.0, 0.0, z),
        size: fvec(2.0 * r, 2.0 * r, h),
        bottom_scale: 1.0,
        top_scale: 1.0,
        color,
    };
    let sphere = |z, r: f64| SpherePrimitive {
        pose: at(0.0, 0.0, z),
        size: fvec(2.0 * r, 2.0 * r, 2.0 * r),
        color,
    };
    match body.shape {
        Shape::Box => e.cubes.push(cube(0.0, 0.0, 0.0, s.x, s.y, s.z)),
        Shape::Sphere => e.spheres.push(sphere(0.0, radius)),
        Shape::Cylinder => e.cylinders.push(cylinder(0.0, radius, height, color)),
        Shape::Capsule => {
            let straight = (height - 2.0 * radius).max(0.0);
            e.cylinders.push(cylinder(0.0, radius, straight, color));
            e.spheres.push(sphere(straight / 2.0, radius));
            e.spheres.push(sphere(-straight / 2.0, radius));
        }
        Shape::Bore => {
            let slab = s.z - height;
            if slab > 0.0 {
                e.cubes
                    .push(cube(0.0, 0.0, -s.z / 2.0 + slab / 2.0, s.x, s.y, slab));
            }
            let zc = s.z / 2.0 - height / 2.0;
            let side = (s.x / 2.0 - radius).max(0.0);
            let end = (s.y / 2.0 - radius).max(0.0);
            for sign in [-1.0, 1.0] {
                let x = sign * (radius + side / 2.0);
                e.cubes.push(cube(x, 0.0, zc, side, s.y, height));
                let y = sign * (radius + end / 2.0);
                e.cubes.push(cube(0.0, y, zc, 2.0 * radius, end, height));
            }
            let dark = Some(Color {
                r: 0.1,
                g: 0.1,
                b: 0.12,
                a: 0.6,
            });
            e.cylinders.push(cylinder(zc, radius, height, dark));
        }
    }
}

//! The world model (paper Sec. III-A.2): a scene graph of objects with poses,
//! cuboids, properties and sensed values; and the physical description the
//! runtimes simulate.
//!
//! Skills and conditions read the *belief* (the poses written in the file);
//! only a physics runtime reads the *truth*, the belief composed with each
//! object's perception error.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use ebt_lang::Span;
use ebt_lang::allen::{Allen, Axis};

/// A pose relative to the parent's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position in the parent's frame (m).
    pub position: Vector3<f64>,
    /// Orientation in the parent's frame.
    pub orientation: UnitQuaternion<f64>,
}

impl Pose {
    /// The pose as an isometry.
    pub fn iso(&self) -> Isometry3<f64> {
        Isometry3::from_parts(Translation3::from(self.position), self.orientation)
    }
}

/// The scene-graph edge from an object's parent to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Edge {
    /// The parent contains the object (a bore in a block, a piston in a gripper).
    Contain,
    /// The object is a part of the parent (a gripper of a robot).
    HasA,
}

/// A value of a static property.
#[derive(Clone, Debug, PartialEq)]
pub enum PropValue {
    /// A number (SI).
    Num(f64),
    /// A flag.
    Bool(bool),
    /// A word.
    Text(String),
}

/// How a body moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyKind {
    /// It never moves (the block, the deck).
    Fixed,
    /// Contacts, gravity and joints move it (the rod).
    Dynamic,
}

/// A body's collision shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// A box of the object's size.
    Box,
    /// A sphere.
    Sphere,
    /// A cylinder standing on z.
    Cylinder,
    /// A capsule standing on z.
    Capsule,
    /// A block with a cylindrical hole.
    Bore,
}

/// What the contact runtime simulates of an object; objects without one are regions.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    /// Fixed or dynamic.
    pub kind: BodyKind,
    /// Its shape.
    pub shape: Shape,
    /// Mass (kg).
    pub mass: f64,
    /// Friction coefficient.
    pub friction: f64,
    /// Radius of a sphere, cylinder or capsule (m); default: half the smaller of x and y.
    pub radius: Option<f64>,
    /// Height of a cylinder or capsule (m); default: the object's z size.
    pub height: Option<f64>,
    /// A bore's 45-degree chamfer at its rim (m).
    pub chamfer: Option<f64>,
    /// A cylinder's rounded edge (m): its border radius, within `radius`.
    pub edge_radius: Option<f64>,
    /// A bore's wedges around its hole (default 32).
    pub segments: Option<usize>,
}

/// One object of the scene graph.
#[derive(Clone, Debug)]
pub struct Object {
    /// The key in the world file; `--set` and `parent:` use it.
    pub name: String,
    /// -1 for an abstract object, 0 and more for an instantiated one.
    pub id: i64,
    /// Its world type (`Cylinder`), which `isType` and grounding test.
    pub ty: String,
    /// Its label, which a parameter's `Type("label")` asks for.
    pub label: String,
    /// Its parent in the scene graph, by index.
    pub parent: Option<usize>,
    /// How it hangs from its parent.
    pub edge: Edge,
    /// Believed pose relative to the parent.
    pub pose: Pose,
    /// Perception error: the true pose is `pose` followed by `error`. Only physics reads it.
    pub error: Pose,
    /// Full extents of the object's cuboid, in its own frame.
    pub size: Vector3<f64>,
    /// Its physical body, for the contact runtime.
    pub body: Option<Body>,
    /// Its static properties.
    pub properties: Vec<(String, PropValue)>,
    /// Where the file declares it.
    pub span: Option<Span>,
}

/// The robot and the motion generator's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Robot {
    /// Apparent end-effector mass m (kg).
    pub mass: f64,
    /// Apparent rotational inertia (kg m^2), the rotational m.
    pub inertia: f64,
    /// Speed limit (m/s).
    pub v_max: f64,
    /// Acceleration limit (m/s^2).
    pub a_max: f64,
    /// Angular speed limit (rad/s).
    pub omega_max: f64,
    /// Angular acceleration limit (rad/s^2).
    pub alpha_max: f64,
    /// Default linear stiffness per axis (N/m).
    pub stiffness: Vector3<f64>,
    /// Default angular stiffness per axis (N m/rad).
    pub angular_stiffness: Vector3<f64>,
    /// Ticks of the tree per second (the paper: 20 Hz).
    pub tick_rate: f64,
    /// Steps of the motion controller per second (a whole multiple of the tick rate).
    pub controller_rate: f64,
    /// Below this speed the end effector has settled...
    pub settle_speed: f64,
    /// ...once it has stayed below it this long (s).
    pub settle_time: f64,
    /// Simulated seconds after which a run times out.
    pub max_time: f64,
    /// Allen endpoints closer than this are equal (m).
    pub tolerance: f64,
    /// How the contributions' constant force and torque combine.
    pub constants: ConstantRule,
}

/// How the constant components `c_F` and `c_T` of several contributions combine.
/// Everything else a contribution sets overrides in tick order, and oscillation
/// terms always sum.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ConstantRule {
    /// The later contribution's value wins (a retreat's `c_F.z: 0 N` cancels a push).
    #[default]
    Override,
    /// The values sum, as the paper's eq. 5 writes the excitation.
    Sum,
}

impl Default for Robot {
    /// Settings of the paper's piston insertion (docs/world.md justifies them).
    fn default() -> Robot {
        Robot {
            mass: 2.0,
            inertia: 0.05,
            v_max: 0.6,
            a_max: 100.0,
            omega_max: 1.5,
            alpha_max: 20.0,
            stiffness: Vector3::new(1000.0, 1000.0, 1000.0),
            angular_stiffness: Vector3::new(0.5, 0.5, 0.5),
            tick_rate: 20.0,
            controller_rate: 1000.0,
            settle_speed: 0.005,
            settle_time: 0.2,
            max_time: 60.0,
            tolerance: 0.001,
            constants: ConstantRule::Override,
        }
    }
}

/// Something the world file scripts over time, for the contact-free runtime.
#[derive(Clone, Debug, PartialEq)]
pub struct ScriptEvent {
    /// When it starts (s).
    pub at: f64,
    /// When it ends (s).
    pub until: f64,
    /// What happens.
    pub what: ScriptKind,
}

/// What a script event does.
#[derive(Clone, Debug, PartialEq)]
pub enum ScriptKind {
    /// A disturbance wrench on the end effector (F_d in the MG's equation).
    Disturbance {
        /// The force (N).
        force: Vector3<f64>,
        /// The torque (N m).
        torque: Vector3<f64>,
    },
    /// A sensed property forced to a value.
    Sensed {
        /// The object, by index.
        object: usize,
        /// The property's name.
        property: String,
        /// The value it reads (SI).
        value: f64,
    },
}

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

/// Success in physical terms: the end effector's true pose at the target's true
/// pose, within `depth` along the target's z and `radial` across it (m).
#[derive(Clone, Debug, PartialEq)]
pub struct Goal {
    /// The object the end effector must reach, by index.
    pub target: usize,
    pub(crate) depth: f64,
    pub(crate) radial: f64,
}

/// The referee's reading of a goal: how far the end effector truly is from it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    /// Along the target's z, positive above it (m).
    pub depth: f64,
    /// Across the target's z axis (m).
    pub radial: f64,
    /// Whether both `depth` and `radial` are within the goal's bounds.
    pub met: bool,
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(
            f,
            "{:.2} mm {} the seat depth, {:.2} mm off the axis",
            self.depth.abs() * 1000.0,
            if self.depth >= 0.0 { "above" } else { "below" },
            self.radial * 1000.0
        )
    }
}

impl Goal {
    /// The most the end effector may be from the seat depth and off the axis (m).
    pub fn bounds(&self) -> (f64, f64) {
        (self.depth, self.radial)
    }

    /// Judges the end effector's true pose against the target's true pose. This is
    /// the experiment's referee, outside the tree: no skill or condition reads it.
    pub fn judge(&self, world: &World, ee: &Isometry3<f64>) -> Verdict {
        let target = world.true_poses()[self.target];
        let rel = target
            .inverse_transform_point(&ee.translation.vector.into())
            .coords;
        let radial = rel.x.hypot(rel.y);
        Verdict {
            depth: rel.z,
            radial,
            met: rel.z.abs() <= self.depth && radial <= self.radial,
        }
    }
}

/// A pair of bodies whose first contact a run records.
#[derive(Clone, Debug, PartialEq)]
pub struct Monitor {
    /// The monitor's name.
    pub name: String,
    /// One object of the pair, by index.
    pub a: usize,
    /// The other.
    pub b: usize,
}

/// A loaded, valid world.
#[derive(Clone, Debug)]
pub struct World {
    /// The objects, in file order.
    pub objects: Vec<Object>,
    /// The robot and its motion generator's limits.
    pub robot: Robot,
    /// The object the motion generator drives; its subtree moves with it.
    pub ee: Option<usize>,
    /// The free runtime's script.
    pub script: Vec<ScriptEvent>,
    /// Named values for the physics (`misalignment`, ...).
    pub(crate) values: Vec<(String, f64)>,
    /// Joints between bodies.
    pub joints: Vec<Joint>,
    /// The referee of a run, if the world has one.
    pub goal: Option<Goal>,
    /// Contact monitors: pairs whose first touch a run reports.
    pub monitors: Vec<Monitor>,
    /// Values of skills' ConfigMotion settings replaced from the command line
    /// (`--set skill.push.c_F.z=-60N`), for experiments over a skill's literal.
    pub skill_settings: Vec<crate::SkillSetting>,
    /// Objects ordered parents first.
    order: Vec<usize>,
}

impl World {
    /// A world of these objects; the scene graph's order and the value table are derived.
    pub fn new(
        objects: Vec<Object>,
        robot: Robot,
        ee: Option<usize>,
        script: Vec<ScriptEvent>,
        values: Vec<(String, f64)>,
    ) -> World {
        let mut order = Vec::with_capacity(objects.len());
        let mut placed = vec![false; objects.len()];
        // Parents first; the loader has refused cycles, the bound guards the loop anyway.
        for _ in 0..=objects.len() {
            for (i, o) in objects.iter().enumerate() {
                if !placed[i] && o.parent.is_none_or(|p| placed[p]) {
                    placed[i] = true;
                    order.push(i);
                }
            }
        }
        World {
            objects,
            robot,
            ee,
            script,
            values,
            joints: Vec::new(),
            goal: None,
            monitors: Vec::new(),
            skill_settings: Vec::new(),
            order,
        }
    }

    /// The object with this name, by index.
    pub fn find(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }

    /// The value with this name (`values` and drawn `random` ones), in SI.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|(k, _)| k == name).map(|(_, v)| *v)
    }

    /// Objects a skill parameter of type `ty` (and label) can ground in.
    pub fn candidates<'a>(
        &'a self,
        ty: &'a str,
        label: Option<&'a str>,
    ) -> impl Iterator<Item = usize> + 'a {
        self.objects
            .iter()
            .enumerate()
            .filter(move |(_, o)| o.ty == ty && label.is_none_or(|l| o.label == l || o.name == l))
            .map(|(i, _)| i)
    }

    /// Whether object `i` is the end effector or hangs below it: it moves with it.
    pub fn carried(&self, mut i: usize) -> bool {
        loop {
            if Some(i) == self.ee {
                return true;
            }
            match self.objects[i].parent {
                Some(p) => i = p,
                None => return false,
            }
        }
    }

    /// Whether `a` is an ancestor of `b` through edges of kind `edge` only.
    pub fn related(&self, a: usize, edge: Edge, b: usize) -> bool {
        let mut at = b;
        while let Some(p) = self.objects[at].parent {
            if self.objects[at].edge != edge {
                return false;
            }
            if p == a {
                return true;
            }
            at = p;
        }
        false
    }

    /// World-frame believed poses of every object, with the end effector at `ee_pose`.
    pub fn poses(&self, ee_pose: Option<Isometry3<f64>>, out: &mut Vec<Isometry3<f64>>) {
        out.clear();
        out.resize(self.objects.len(), Isometry3::identity());
        for &i in &self.order {
            let o = &self.objects[i];
            out[i] = match (Some(i) == self.ee, ee_pose) {
                (true, Some(p)) => p,
                _ => match o.parent {
                    Some(p) => out[p] * o.pose.iso(),
                    None => o.pose.iso(),
                },
            };
        }
    }

    /// True world-frame poses: each object's believed pose followed by its perception error.
    /// Only a physics runtime may call this.
    pub fn true_poses(&self) -> Vec<Isometry3<f64>> {
        let mut out = vec![Isometry3::identity(); self.objects.len()];
        for &i in &self.order {
            let o = &self.objects[i];
            let local = o.pose.iso() * o.error.iso();
            out[i] = match o.parent {
                Some(p) => out[p] * local,
                None => local,
            };
        }
        out
    }

    /// Topological order of objects, parents first.
    pub fn order(&self) -> &[usize] {
        &self.order
    }
}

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

/// The world model as it stands in one tick: believed poses and boxes, and the
/// sensed values the runtime wrote. Only the end effector's subtree moves.
#[derive(Clone, Debug)]
pub struct State {
    /// Believed pose of every object.
    pub poses: Vec<Isometry3<f64>>,
    /// Believed axis-aligned box of every object.
    pub boxes: Vec<[(f64, f64); 3]>,
    /// Sensed contact force and torque on the end effector, and its velocity.
    pub force: Vector3<f64>,
    /// Sensed torque on the end effector (N m).
    pub torque: Vector3<f64>,
    /// The end effector's velocity (m/s).
    pub velocity: Vector3<f64>,
    /// Sensed values the script forces this tick: (object, property, value).
    pub forced: Vec<(usize, ebt_lang::sensed::Sensed, f64)>,
    moving: Vec<usize>,
}

impl State {
    /// The state at the start of a run: the believed poses, nothing sensed.
    pub fn new(world: &World) -> State {
        let mut poses = Vec::new();
        world.poses(None, &mut poses);
        let boxes = poses
            .iter()
            .zip(&world.objects)
            .map(|(p, o)| aabb(p, &o.size))
            .collect();
        let moving = world
            .order()
            .iter()
            .copied()
            .filter(|&i| world.carried(i))
            .collect();
        State {
            poses,
            boxes,
            force: Vector3::zeros(),
            torque: Vector3::zeros(),
            velocity: Vector3::zeros(),
            forced: Vec::with_capacity(world.script.len()),
            moving,
        }
    }

    /// Moves the end effector (and what it holds) to `ee_pose`.
    pub fn move_ee(&mut self, world: &World, ee_pose: Isometry3<f64>) {
        for &i in &self.moving {
            let o = &world.objects[i];
            self.poses[i] = if Some(i) == world.ee {
                ee_pose
            } else {
                self.poses[o
                    .parent
                    .expect("a moving object below the end effector has a parent")]
                    * o.pose.iso()
            };
            self.boxes[i] = aabb(&self.poses[i], &o.size);
        }
    }

    /// The value of a sensed property of `object`: forced by the script, or measured
    /// (on the end effector and what it holds; 0 elsewhere).
    pub fn sensed(&self, world: &World, object: usize, what: ebt_lang::sensed::Sensed) -> f64 {
        use ebt_lang::sensed::Sensed;
        if let Some(&(_, _, v)) = self
            .forced
            .iter()
            .find(|(o, p, _)| *o == object && *p == what)
        {
            return v;
        }
        if !self.moving.contains(&object) && Some(object) != world.ee {
            return 0.0;
        }
        match what {
            Sensed::ForceNorm => self.force.norm(),
            Sensed::TorqueNorm => self.torque.norm(),
            Sensed::WrenchNorm => (self.force.norm_squared() + self.torque.norm_squared()).sqrt(),
            Sensed::Speed => self.velocity.norm(),
        }
    }
}

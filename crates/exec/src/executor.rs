//! The instance tree and its state: nodes, guards, the blackboard, and the executor that ticks them.

use nalgebra::Vector3;

use ebt_lang::allen::{Allen, Axis};
use ebt_lang::params::MgParam;
use ebt_lang::sensed::Sensed;
use ebt_lang::{Cmp, Processor};
use ebt_motion::{Config, EeState, Oscillation};
use ebt_world::{ConstantRule, State, World};

/// What a node returns to its parent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// It did what it does.
    Success,
    /// It could not.
    Failure,
    /// It is still at work; tick it again.
    Running,
    /// The skill's pre-conditions did not hold when it was visited: it did nothing.
    Skipped,
}

/// A blackboard slot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum BlackboardValue {
    /// No value yet.
    Unset,
    /// A number (SI).
    Num(f64),
    /// A 3-vector (SI).
    Vec3([f64; 3]),
    /// A flag.
    Bool(bool),
    /// A string, by its index in the executor's string table.
    Str(u32),
    /// A world object, by index.
    Object(usize),
}

/// A value a primitive reads: fixed, or a blackboard slot read at tick time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Input {
    /// A fixed number (SI).
    Num(f64),
    /// A fixed 3-vector (SI).
    Vec3([f64; 3]),
    /// A fixed flag.
    Bool(bool),
    /// The blackboard slot to read at tick time.
    Slot(u32),
}

/// One Table I setting of a `ConfigMotion` instance.
#[derive(Clone, Copy, Debug)]
pub struct ResolvedSetting {
    /// The Table I parameter.
    pub param: MgParam,
    /// The axis (0, 1, 2), or none for the whole vector.
    pub axis: Option<u8>,
    /// The value.
    pub value: Input,
}

/// What a node is.
#[derive(Clone, Debug)]
pub enum NodeKind {
    /// A compound skill: its processor (an index in [`Executor::procs`]) over its children.
    Compound(u32),
    /// A built-in `ConfigMotion`: its settings, in order.
    Config(Vec<ResolvedSetting>),
    /// A built-in `MotionCtrl`.
    MotionCtrl,
    /// A built-in `Wait`: its duration (s).
    Wait(Input),
}

/// A condition with its objects resolved to blackboard slots.
#[derive(Clone, Debug)]
pub enum Test {
    /// A fact that cannot change during a run (type, grounding, static property, scene graph).
    Fixed(bool),
    /// A sensed property compared with a value.
    Sensed {
        /// The blackboard slot of the object.
        slot: u32,
        /// The property.
        what: Sensed,
        /// The comparison.
        op: Cmp,
        /// The value compared with (SI).
        value: f64,
    },
    /// An Allen relation on one axis between two objects' boxes.
    Allen {
        /// The slot of the object the relation is stated of.
        dst: u32,
        /// The relation.
        rel: Allen,
        /// The axis.
        axis: Axis,
        /// The slot of the object it is relative to.
        src: u32,
    },
    /// A fact of the grounding, by index, while the tree is built; replaced by `Fixed` before it runs.
    Pending(u32),
}

/// A pre- or post-condition of an instance.
#[derive(Clone, Debug)]
pub struct Guard {
    /// What it tests.
    pub cond: Test,
    /// Written with `!`.
    pub negated: bool,
    /// The condition as the skill writes it, with its parameters' names (for explanations).
    pub text: String,
}

/// A node of the instance tree.
#[derive(Clone, Debug)]
pub struct Node {
    /// What the node is.
    pub kind: NodeKind,
    /// The node's path in the tree, for traces: `insert_piston/behaviours/shake/ConfigMotion`.
    pub path: String,
    pub(crate) children: std::ops::Range<u32>,
    /// Its pre-conditions.
    pub pre: Vec<Guard>,
    /// Its post-conditions.
    pub post: Vec<Guard>,
    /// Blackboard assignments made when the node is ticked: (slot, value).
    pub(crate) assign: Vec<(u32, BlackboardValue)>,
    /// The node after this one's subtree in preorder.
    pub(crate) end: u32,
}

/// What decided a node's last failure or skip, when the node itself did (not a child).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) enum Blame {
    /// Nothing of its own: a child decided, or it did not fail.
    #[default]
    None,
    /// Its pre-condition of this index was false.
    Pre(u32),
    /// Its post-condition of this index was false.
    Post(u32),
    /// Its `Timeout` processor's duration (s) passed.
    Timeout(f64),
}

/// Per-node state that changes as the tree runs.
#[derive(Clone, Debug, Default)]
pub struct NodeMemory {
    /// Whether each node was running at the end of the last tick.
    pub running: Vec<bool>,
    /// The child a memory processor resumes at.
    pub(crate) index: Vec<u32>,
    /// Children of a `ParallelFf` that already succeeded.
    pub(crate) done: Vec<bool>,
    pub(crate) tries: Vec<u32>,
    /// When each `Wait` started; when `MotionCtrl` settled (NaN: not settled).
    pub(crate) started: Vec<f64>,
    /// The last tick each `ConfigMotion` contributed in.
    pub(crate) alive: Vec<u64>,
    /// Each node's last visit: the tick and what it returned.
    pub(crate) visited: Vec<(u64, Status)>,
    /// What decided each node's last failure or skip, where the node itself did.
    pub(crate) blame: Vec<Blame>,
}

/// An expanded, grounded tree, ready to tick.
#[derive(Clone, Debug)]
pub struct Executor {
    /// The instances, in preorder.
    pub nodes: Vec<Node>,
    /// The processors of compound nodes, shared between runs of the same program.
    pub procs: std::rc::Rc<[Processor]>,
    pub(crate) children: Vec<u32>,
    /// State that changes as the tree runs.
    pub mem: NodeMemory,
    /// The blackboard, one slot per key.
    pub blackboard: Vec<BlackboardValue>,
    /// Blackboard keys, by slot.
    pub keys: Vec<String>,
    /// `ConfigMotion` instances alive at the end of the last tick, in tick order.
    pub active: Vec<u32>,
    /// Ticks so far.
    pub tick_count: u64,
    /// The configuration the motion generator ran during the last tick.
    pub(crate) stopping: bool,
    pub(crate) tolerance: f64,
    /// How many times each node was ticked (for benchmarks and tests).
    pub counts: Vec<u64>,
}

/// What a tick needs from outside the tree.
pub struct TickInput<'a> {
    /// The world, for object facts.
    pub world: &'a World,
    /// The sensed state and believed poses.
    pub state: &'a State,
    /// The end effector's state.
    pub ee: &'a EeState,
    /// Simulated time at this tick.
    pub t: f64,
    /// Seconds between ticks.
    pub tick_period: f64,
    /// Speed below which the end effector counts as settled (m/s).
    pub settle_speed: f64,
    /// How long the end effector must stay below `settle_speed` to have settled (s).
    pub settle_time: f64,
}

impl Executor {
    /// The superposed configuration of the alive contributions over `base`, in tick
    /// order: a parameter set twice takes the later value (constant wrenches included,
    /// so a retreat can cancel a push, unless the world's `robot.constants` is `sum`:
    /// then they add, as eq. 5 writes them); each contribution's oscillation is a term
    /// of its own, and the terms sum.
    pub fn merge(&mut self, base: &Config, ctx: &TickInput, out: &mut Config) {
        out.reset_to(base);
        for &n in &self.active {
            let NodeKind::Config(settings) = &self.nodes[n as usize].kind else {
                continue;
            };
            merge_one(settings, &self.blackboard, ctx, out);
        }
        self.stopping = out.stop;
    }

    /// The paths of the contributions alive now, joined by `;`.
    pub fn active_paths(&self, out: &mut String) {
        out.clear();
        for (i, &n) in self.active.iter().enumerate() {
            if i > 0 {
                out.push(';');
            }
            out.push_str(&self.nodes[n as usize].path);
        }
    }

    /// Whether a status may change with time alone: a running `Wait` or `Timeout`, or
    /// a `MotionCtrl` counting its settle time. Without one, a tree whose inputs stay
    /// the same gives the same statuses tick after tick.
    pub fn clocked(&self) -> bool {
        fn timed(p: &Processor) -> bool {
            match p {
                Processor::Timeout(..) => true,
                Processor::NoFail(inner) | Processor::RetryOnFail(inner, _) => timed(inner),
                _ => false,
            }
        }
        self.nodes.iter().enumerate().any(|(i, n)| match &n.kind {
            NodeKind::Wait(_) => self.mem.running[i],
            NodeKind::MotionCtrl => !self.mem.started[i].is_nan(),
            NodeKind::Compound(p) => self.mem.running[i] && timed(&self.procs[*p as usize]),
            _ => false,
        })
    }

    /// What node `n` returned in the last tick, or `None` if it was not visited (idle).
    pub fn last_status(&self, n: usize) -> Option<Status> {
        let (tick, status) = self.mem.visited[n];
        (tick == self.tick_count && tick > 0).then_some(status)
    }

    /// The children of node `n`, by index.
    pub fn children(&self, n: u32) -> &[u32] {
        let r = &self.nodes[n as usize].children;
        &self.children[r.start as usize..r.end as usize]
    }
}

pub(crate) fn num(v: Input, bb: &[BlackboardValue]) -> Option<f64> {
    match v {
        Input::Num(x) => Some(x),
        Input::Bool(b) => Some(if b { 1.0 } else { 0.0 }),
        Input::Slot(s) => match bb[s as usize] {
            BlackboardValue::Num(x) => Some(x),
            BlackboardValue::Bool(b) => Some(if b { 1.0 } else { 0.0 }),
            _ => None,
        },
        Input::Vec3(_) => None,
    }
}

fn vec3(v: Input, bb: &[BlackboardValue]) -> Option<Vector3<f64>> {
    match v {
        Input::Vec3(x) => Some(Vector3::from(x)),
        Input::Slot(s) => match bb[s as usize] {
            BlackboardValue::Vec3(x) => Some(Vector3::from(x)),
            _ => None,
        },
        _ => None,
    }
}

fn object(v: Input, bb: &[BlackboardValue]) -> Option<usize> {
    match v {
        Input::Slot(s) => match bb[s as usize] {
            BlackboardValue::Object(o) => Some(o),
            _ => None,
        },
        _ => None,
    }
}

/// Applies one contribution's settings to the configuration being merged.
fn merge_one(
    settings: &[ResolvedSetting],
    bb: &[BlackboardValue],
    ctx: &TickInput,
    out: &mut Config,
) {
    // This contribution's excitation, per axis: amplitude, frequency, phase.
    let mut force = [(0.0, 0.0, 0.0); 3];
    let mut torque = [(0.0, 0.0, 0.0); 3];
    for s in settings {
        let axis = s.axis.map(|a| a as usize);
        let each = |f: &mut dyn FnMut(usize, f64)| {
            if let Some(x) = num(s.value, bb) {
                match axis {
                    Some(a) => f(a, x),
                    None => (0..3).for_each(|a| f(a, x)),
                }
            } else if let Some(v) = vec3(s.value, bb) {
                (0..3).for_each(|a| f(a, v[a]));
            }
        };
        match s.param {
            MgParam::GoalPosition if let (None, Some(o)) = (s.axis, object(s.value, bb)) => {
                out.x_g = ctx.state.poses[o].translation.vector;
            }
            MgParam::GoalAttitude => match object(s.value, bb) {
                Some(o) => out.q_g = ctx.state.poses[o].rotation,
                None => {
                    if let Some(v) = vec3(s.value, bb) {
                        out.q_g = nalgebra::UnitQuaternion::from_euler_angles(v.x, v.y, v.z);
                    }
                }
            },
            MgParam::AttitudeOffset => {
                if let Some(v) = vec3(s.value, bb) {
                    out.q_off = nalgebra::UnitQuaternion::from_euler_angles(v.x, v.y, v.z);
                }
            }
            MgParam::ForceAmplitude => each(&mut |a, x| force[a].0 = x),
            MgParam::ForceFrequency => each(&mut |a, x| force[a].1 = x),
            MgParam::ForcePhase => each(&mut |a, x| force[a].2 = x),
            MgParam::TorqueAmplitude => each(&mut |a, x| torque[a].0 = x),
            MgParam::TorqueFrequency => each(&mut |a, x| torque[a].1 = x),
            MgParam::TorquePhase => each(&mut |a, x| torque[a].2 = x),
            p @ (MgParam::ForceConstant | MgParam::TorqueConstant)
                if ctx.world.robot.constants == ConstantRule::Sum =>
            {
                let c = if p == MgParam::ForceConstant {
                    &mut out.c_f
                } else {
                    &mut out.c_t
                };
                each(&mut |a, x| c[a] += x);
            }
            p => each(&mut |a, x| {
                out.set(
                    p,
                    if matches!(
                        p,
                        MgParam::MaxVelocity
                            | MgParam::MaxAngularVelocity
                            | MgParam::MaxAcceleration
                            | MgParam::MaxAngularAcceleration
                            | MgParam::Stop
                    ) {
                        None
                    } else {
                        Some(a)
                    },
                    x,
                );
            }),
        }
    }
    for (axis, &(amplitude, frequency, phase)) in force.iter().enumerate() {
        if amplitude != 0.0 {
            out.force_osc.push(Oscillation {
                axis,
                amplitude,
                frequency,
                phase,
            });
        }
    }
    for (axis, &(amplitude, frequency, phase)) in torque.iter().enumerate() {
        if amplitude != 0.0 {
            out.torque_osc.push(Oscillation {
                axis,
                amplitude,
                frequency,
                phase,
            });
        }
    }
}

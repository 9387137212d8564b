//! The families of contributions a tree can have in force, pruned of contradictory guards, and each set described.


use std::collections::HashMap;

use serde::Serialize;

use ebt_lang::allen::Allen;
use ebt_lang::{Cmp, Processor};
use ebt_exec::{Test, Guard, Executor, NodeKind};
use ebt_world::World;
use crate::safety;
use crate::zdd::{EMPTY, Id, UNIT, Zdd};

/// The families of one node: the contributions possible in a tick in which it
/// ends running or successful (`ok`) or failing (`fail`), and whether it may be
/// skipped (its pre-conditions fail, contributing nothing).
#[derive(Clone, Copy, Debug)]
struct Family {
    ok: Id,
    fail: Id,
    skip: bool,
}

/// Sets ruled out: those holding a leaf of `a` and a leaf of `b`, and why.
#[derive(Clone, Debug)]
pub struct Pruned {
    pub a: Vec<u32>,
    pub b: Vec<u32>,
    pub why: String,
}

/// The analysis of one tree.
pub struct Analysis {
    pub zdd: Zdd,
    /// Every set that can be in force in one tick.
    pub all: Id,
    pub pruned: Vec<Pruned>,
    /// `ConfigMotion` instances by node index.
    pub leaves: Vec<u32>,
}

/// Whether node `n` can still be running at the end of a tick.
fn can_run(ex: &Executor, n: usize, memo: &mut [Option<bool>]) -> bool {
    if let Some(b) = memo[n] {
        return b;
    }
    let own = match &ex.nodes[n].kind {
        NodeKind::Wait(_) | NodeKind::MotionCtrl => true,
        NodeKind::Config(_) => false,
        NodeKind::Compound(p) => matches!(&ex.procs[*p as usize], Processor::RetryOnFail(..)),
    };
    let r = own
        || ex
            .children(n as u32)
            .iter()
            .any(|&c| can_run(ex, c as usize, memo));
    memo[n] = Some(r);
    r
}

/// Whether a processor keeps finished children's contributions while it runs.
fn holds(p: &Processor) -> bool {
    match p {
        Processor::Serial { memory: true } | Processor::ParallelFf => true,
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) => holds(p),
        _ => false,
    }
}

fn may_fail(conds: &[Guard]) -> bool {
    conds
        .iter()
        .any(|c| !matches!(c.cond, Test::Fixed(b) if b != c.negated))
}

fn never_holds(conds: &[Guard]) -> bool {
    conds
        .iter()
        .any(|c| matches!(c.cond, Test::Fixed(b) if b == c.negated))
}

/// Builds the families bottom-up (children come after parents in preorder).
pub fn analyse(ex: &Executor, world: Option<&World>) -> Analysis {
    let n = ex.nodes.len();
    let mut z = Zdd::new();
    let mut fam = vec![
        Family {
            ok: UNIT,
            fail: EMPTY,
            skip: false
        };
        n
    ];
    for i in (0..n).rev() {
        let node = &ex.nodes[i];
        let kids: Vec<Family> = ex
            .children(i as u32)
            .iter()
            .map(|&c| fam[c as usize])
            .collect();
        let body = match &node.kind {
            NodeKind::Config(_) => Family {
                ok: z.single(i as u32),
                fail: EMPTY,
                skip: false,
            },
            NodeKind::Wait(_) | NodeKind::MotionCtrl => Family {
                ok: UNIT,
                fail: EMPTY,
                skip: false,
            },
            NodeKind::Compound(p) => processor(&mut z, &ex.procs[*p as usize], &kids),
        };
        let mut f = body;
        if may_fail(&node.post) {
            f.fail = z.union(f.fail, f.ok);
        }
        if never_holds(&node.pre) {
            f = Family {
                ok: EMPTY,
                fail: EMPTY,
                skip: true,
            };
        } else if may_fail(&node.pre) {
            f.skip = true;
        }
        fam[i] = f;
    }
    let root = fam[0];
    let mut all = z.union(root.ok, root.fail);
    if root.skip {
        all = z.union(all, UNIT);
    }
    let leaves: Vec<u32> = (0..n as u32)
        .filter(|&i| matches!(ex.nodes[i as usize].kind, NodeKind::Config(_)))
        .collect();
    let pruned = contradictions(ex, world, &leaves);
    for p in &pruned {
        all = z.without_cross(all, &p.a, &p.b);
    }
    Analysis {
        zdd: z,
        all,
        pruned,
        leaves,
    }
}

/// `Serial` and `Selector` count skipped as failed.
fn fail_or_skip(z: &mut Zdd, f: Family) -> Id {
    if f.skip {
        z.union(f.fail, UNIT)
    } else {
        f.fail
    }
}

/// The families of a processor over its children's. Every fold runs from the last
/// child to the first, so that each join puts a child's family (smaller
/// variables) in front of the rest's, which costs the child's size only: linear
/// in the tree, where a left-to-right fold would be quadratic.
fn processor(z: &mut Zdd, p: &Processor, kids: &[Family]) -> Family {
    match p {
        Processor::Serial { .. } => {
            // ok: children 1..j all ticked without failing, for some j;
            // fail: children 1..j-1 succeeded (or are held) and child j failed.
            let (mut ok, mut fail) = (EMPTY, EMPTY);
            for k in kids.iter().rev() {
                let rest = z.union(UNIT, ok);
                ok = z.join(k.ok, rest);
                let f = fail_or_skip(z, *k);
                let on = z.join(k.ok, fail);
                fail = z.union(f, on);
            }
            if kids.is_empty() {
                ok = UNIT;
            }
            Family {
                ok,
                fail,
                skip: false,
            }
        }
        Processor::Selector { .. } => {
            // ok: children 1..j-1 failed and child j did not; fail: all failed.
            let (mut ok, mut fail) = (EMPTY, UNIT);
            for k in kids.iter().rev() {
                let f = fail_or_skip(z, *k);
                let on = z.join(f, ok);
                ok = z.union(k.ok, on);
                fail = z.join(f, fail);
            }
            Family {
                ok,
                fail,
                skip: false,
            }
        }
        Processor::Parallel | Processor::ParallelFf => {
            // ok: every child ran (or, for the cooperative parallel, was skipped);
            // fail: children 1..j-1 went on and child j failed, so later ones were not ticked.
            let coop = matches!(p, Processor::Parallel);
            let (mut ok, mut fail) = (UNIT, EMPTY);
            let mut all_skip = coop;
            for k in kids.iter().rev() {
                let fails = if coop { k.fail } else { fail_or_skip(z, *k) };
                let goes = if coop && k.skip {
                    z.union(k.ok, UNIT)
                } else {
                    k.ok
                };
                let on = z.join(goes, fail);
                fail = z.union(fails, on);
                ok = z.join(goes, ok);
                all_skip &= k.skip;
            }
            Family {
                ok,
                fail,
                skip: all_skip && !kids.is_empty(),
            }
        }
        Processor::ParallelFs => {
            // Children 1..j ticked, for some j, each ending any way.
            let mut any = EMPTY;
            for k in kids.iter().rev() {
                let f = fail_or_skip(z, *k);
                let either = z.union(k.ok, f);
                let rest = z.union(UNIT, any);
                any = z.join(either, rest);
            }
            Family {
                ok: any,
                fail: any,
                skip: false,
            }
        }
        Processor::NoFail(inner) => {
            let f = processor(z, inner, kids);
            Family {
                ok: z.union(f.ok, f.fail),
                fail: EMPTY,
                skip: f.skip,
            }
        }
        Processor::RetryOnFail(inner, _) => {
            let f = processor(z, inner, kids);
            Family {
                ok: z.union(f.ok, f.fail),
                fail: f.fail,
                skip: f.skip,
            }
        }
    }
}

/// The pre-conditions that must hold in any tick a leaf contributes: those of its
/// ancestors that cannot be running (so they were visited afresh that tick) and
/// that no running memory processor above them can hold.
fn guards<'e>(ex: &'e Executor, parent: &[u32], running: &[bool], leaf: u32) -> Vec<&'e Guard> {
    let mut chain = Vec::new();
    let mut at = leaf;
    while at != u32::MAX {
        chain.push(at);
        at = parent[at as usize];
    }
    // From the root down: once a running memory processor is passed, nothing below counts.
    let mut out = Vec::new();
    for &a in chain.iter().rev() {
        let node = &ex.nodes[a as usize];
        if !running[a as usize] {
            out.extend(node.pre.iter());
        }
        if let NodeKind::Compound(p) = &node.kind
            && running[a as usize]
            && holds(&ex.procs[*p as usize])
        {
            out.clear();
            break;
        }
    }
    out
}

/// The interval of values `x OP v` allows (negated when `neg`), as (low, low open, high, high open).
fn interval(op: Cmp, v: f64, neg: bool) -> Option<(f64, bool, f64, bool)> {
    let op = if neg {
        match op {
            Cmp::Gt => Cmp::Le,
            Cmp::Ge => Cmp::Lt,
            Cmp::Lt => Cmp::Ge,
            Cmp::Le => Cmp::Gt,
            Cmp::Eq => Cmp::Ne,
            Cmp::Ne => Cmp::Eq,
        }
    } else {
        op
    };
    Some(match op {
        Cmp::Gt => (v, true, f64::INFINITY, false),
        Cmp::Ge => (v, false, f64::INFINITY, false),
        Cmp::Lt => (f64::NEG_INFINITY, false, v, true),
        Cmp::Le => (f64::NEG_INFINITY, false, v, false),
        Cmp::Eq => (v, false, v, false),
        Cmp::Ne => return None,
    })
}

fn disjoint(a: (f64, bool, f64, bool), b: (f64, bool, f64, bool)) -> bool {
    let (lo, lo_open) = if a.0 > b.0 || (a.0 == b.0 && a.1) {
        (a.0, a.1)
    } else {
        (b.0, b.1)
    };
    let (hi, hi_open) = if a.2 < b.2 || (a.2 == b.2 && a.3) {
        (a.2, a.3)
    } else {
        (b.2, b.3)
    };
    lo > hi || (lo == hi && (lo_open || hi_open))
}

/// Why two guards cannot hold in one tick, if they cannot.
fn contradiction(ex: &Executor, geo: &Geometry, a: &Guard, b: &Guard) -> Option<String> {
    let key = |s: u32| ex.keys.get(s as usize).cloned().unwrap_or_default();
    match (&a.cond, &b.cond) {
        (
            Test::Sensed {
                slot: s1,
                what: w1,
                op: o1,
                value: v1,
            },
            Test::Sensed {
                slot: s2,
                what: w2,
                op: o2,
                value: v2,
            },
        ) if s1 == s2 && w1 == w2 => {
            let (i1, i2) = (
                interval(*o1, *v1, a.negated)?,
                interval(*o2, *v2, b.negated)?,
            );
            disjoint(i1, i2).then(|| {
                format!(
                    "{}[{w1:?}] cannot be {}{o1:?} {v1} and {}{o2:?} {v2} at once",
                    key(*s1),
                    if a.negated { "not " } else { "" },
                    if b.negated { "not " } else { "" }
                )
            })
        }
        (
            Test::Allen {
                dst: d1,
                rel: r1,
                axis: x1,
                src: s1,
            },
            Test::Allen {
                dst: d2,
                rel: r2,
                axis: x2,
                src: s2,
            },
        ) if s1 == s2 && x1 == x2 => {
            if d1 == d2 {
                // Exactly one of the 13 relations holds between two intervals.
                return match (a.negated, b.negated) {
                    (false, false) if r1 != r2 => Some(format!(
                        "{} cannot be both {} and {} {} on {}",
                        key(*s1),
                        r1.describe(),
                        r2.describe(),
                        key(*d1),
                        x1.name()
                    )),
                    (false, true) | (true, false) if r1 == r2 => Some(format!(
                        "{} {} {} on {} both holds and does not",
                        key(*s1),
                        r1.describe(),
                        key(*d1),
                        x1.name()
                    )),
                    _ => None,
                };
            }
            // Two static zones disjoint on the axis cannot both contain the same object.
            let (w, state) = (geo.world?, geo.state?);
            let (ebt_exec::BlackboardValue::Object(o1), ebt_exec::BlackboardValue::Object(o2)) =
                (ex.blackboard[*d1 as usize], ex.blackboard[*d2 as usize])
            else {
                return None;
            };
            if a.negated || b.negated || *r1 != Allen::During || *r2 != Allen::During {
                return None;
            }
            let moving = |o: usize| {
                w.ee.is_some_and(|ee| {
                    o == ee
                        || w.related(ee, ebt_world::Edge::Contain, o)
                        || w.related(ee, ebt_world::Edge::HasA, o)
                })
            };
            if moving(o1) || moving(o2) {
                return None;
            }
            let (i1, i2) = (state.boxes[o1][x1.index()], state.boxes[o2][x1.index()]);
            (i1.1 <= i2.0 || i2.1 <= i1.0).then(|| {
                format!(
                    "{} cannot be during {} ({:.3}..{:.3} m) and during {} ({:.3}..{:.3} m) on {}: they are disjoint",
                    key(*s1),
                    key(*d1),
                    i1.0,
                    i1.1,
                    key(*d2),
                    i2.0,
                    i2.1,
                    x1.name()
                )
            })
        }
        _ => None,
    }
}

/// Classes of leaves (same guards) whose guards contradict each other.
fn contradictions(ex: &Executor, world: Option<&World>, leaves: &[u32]) -> Vec<Pruned> {
    let n = ex.nodes.len();
    let mut parent = vec![u32::MAX; n];
    for i in 0..n as u32 {
        for &c in ex.children(i) {
            parent[c as usize] = i;
        }
    }
    let mut memo = vec![None; n];
    let running: Vec<bool> = (0..n).map(|i| can_run(ex, i, &mut memo)).collect();
    let state = world.map(ebt_world::State::new);
    let ctx = Geometry {
        world,
        state: state.as_ref(),
    };
    let mut classes: Vec<(Vec<&Guard>, Vec<u32>)> = Vec::new();
    let mut index: HashMap<String, usize> = HashMap::new();
    for &l in leaves {
        let g = guards(ex, &parent, &running, l);
        if g.is_empty() {
            continue;
        }
        let key = format!("{g:?}");
        match index.get(&key) {
            Some(&i) => classes[i].1.push(l),
            None => {
                index.insert(key, classes.len());
                classes.push((g, vec![l]));
            }
        }
    }
    let mut out = Vec::new();
    for (i, (ga, la)) in classes.iter().enumerate() {
        for (gb, lb) in &classes[i + 1..] {
            let why = ga
                .iter()
                .find_map(|ca| gb.iter().find_map(|cb| contradiction(ex, &ctx, ca, cb)));
            if let Some(why) = why {
                out.push(Pruned {
                    a: la.clone(),
                    b: lb.clone(),
                    why,
                });
            }
        }
        // Two leaves of one class share their guards, which cannot contradict themselves.
    }
    out
}

/// What geometric pruning reads: the world's believed boxes at the start.
struct Geometry<'w> {
    world: Option<&'w World>,
    state: Option<&'w ebt_world::State>,
}

/// A world with one object per object parameter, named like it, for analysing a
/// tree without a world file: conditions keep their structure, geometry is unknown.
pub fn stand_in_world(program: &ebt_lang::Program) -> World {
    use ebt_world::{Edge, Object, Pose, Robot};
    let mut objects: Vec<Object> = Vec::new();
    for s in &program.skills {
        for p in &s.params {
            if let ebt_lang::ParamType::Object { ty, label } = &p.kind {
                if objects.iter().any(|o| o.name == p.name) {
                    continue;
                }
                objects.push(Object {
                    name: p.name.clone(),
                    id: objects.len() as i64,
                    ty: ty.clone(),
                    label: label.clone().unwrap_or_else(|| p.name.clone()),
                    parent: None,
                    edge: Edge::Contain,
                    pose: Pose {
                        position: nalgebra::Vector3::zeros(),
                        orientation: nalgebra::UnitQuaternion::identity(),
                    },
                    error: Pose {
                        position: nalgebra::Vector3::zeros(),
                        orientation: nalgebra::UnitQuaternion::identity(),
                    },
                    size: nalgebra::Vector3::zeros(),
                    body: None,
                    properties: Vec::new(),
                    span: None,
                });
            }
        }
    }
    World::new(objects, Robot::default(), None, Vec::new(), Vec::new())
}

/// One combination, described: its members, merged configuration, overlaps and verdicts.
pub struct Combination {
    /// The members' paths, in tick order.
    pub active: Vec<String>,
    /// The configuration the motion generator would run with these in force.
    pub config: MergedConfig,
    /// Parameters set by more than one member.
    pub overlaps: Vec<Overlap>,
    /// What is unsafe about the configuration (empty: safe).
    pub violations: Vec<safety::Violation>,
}

/// The merged configuration of a combination, in SI units, as tools read it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MergedConfig {
    /// Goal position (m).
    pub x_g: [f64; 3],
    /// Goal offset (m).
    pub x_off: [f64; 3],
    /// Translational stiffness (N/m).
    pub k: [f64; 3],
    /// Rotational stiffness (N m/rad).
    pub kappa: [f64; 3],
    /// Force weights.
    #[serde(rename = "F_w")]
    pub f_w: [f64; 3],
    /// Constant force (N).
    #[serde(rename = "c_F")]
    pub c_f: [f64; 3],
    /// Constant torque (N m).
    #[serde(rename = "c_T")]
    pub c_t: [f64; 3],
    /// The force excitation's terms.
    pub force_oscillations: Vec<OscillationReport>,
    /// How many torque excitation terms there are.
    pub torque_oscillations: usize,
    /// Speed limit (m/s).
    pub v_max: f64,
    /// Acceleration limit (m/s^2).
    pub a_max: f64,
    /// Angular speed limit (rad/s).
    pub omega_max: f64,
    /// Angular acceleration limit (rad/s^2).
    pub alpha_max: f64,
    /// Derived damping (N s/m).
    pub b: f64,
    /// Derived force limit (N).
    #[serde(rename = "F_max")]
    pub f_max: f64,
    /// The motion generator is told to stop.
    pub stop: bool,
}

/// One term of an excitation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OscillationReport {
    /// `x`, `y` or `z`.
    pub axis: &'static str,
    /// Amplitude (N).
    pub amplitude: f64,
    /// Frequency (Hz).
    pub frequency: f64,
    /// Phase (rad).
    pub phase: f64,
}

/// A parameter that two or more members of a combination set.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Overlap {
    /// The parameter and axis, `k.z`.
    pub parameter: String,
    /// The members that set it, in tick order.
    pub set_by: Vec<String>,
    /// The member whose value is in force (none where the terms sum).
    pub winner: Option<String>,
    /// How the values combine.
    pub rule: &'static str,
}

/// Describes the set `members` (node indices in tick order).
pub fn describe(
    ex: &mut Executor,
    world: &World,
    deltas: &HashMap<u32, safety::Delta>,
    members: &[u32],
) -> Combination {
    use ebt_motion::{Config, EeState};
    use ebt_lang::params;
    let state = ebt_world::State::new(world);
    let start = world
        .ee
        .map(|e| state.poses[e])
        .unwrap_or_else(nalgebra::Isometry3::identity);
    let ee = EeState {
        x: start.translation.vector,
        v: nalgebra::Vector3::zeros(),
        q: start.rotation,
        w: nalgebra::Vector3::zeros(),
    };
    let ctx = ebt_exec::TickInput {
        world,
        state: &state,
        ee: &ee,
        t: 0.0,
        tick_period: 1.0 / world.robot.tick_rate,
        settle_speed: world.robot.settle_speed,
        settle_time: world.robot.settle_time,
    };
    let base = Config::defaults(&world.robot, ee.x, ee.q);
    let mut cfg = base.clone();
    ex.active.clear();
    ex.active.extend_from_slice(members);
    ex.merge(&base, &ctx, &mut cfg);
    let (b, f_max) = cfg.damping(&world.robot);
    let v3 = |v: &nalgebra::Vector3<f64>| [v.x, v.y, v.z];
    let force_oscillations = cfg
        .force_osc
        .iter()
        .map(|o| OscillationReport {
            axis: ["x", "y", "z"][o.axis],
            amplitude: o.amplitude,
            frequency: o.frequency,
            phase: o.phase,
        })
        .collect();
    let config = MergedConfig {
        x_g: v3(&cfg.x_g),
        x_off: v3(&cfg.x_off),
        k: v3(&cfg.k),
        kappa: v3(&cfg.kappa),
        f_w: v3(&cfg.f_w),
        c_f: v3(&cfg.c_f),
        c_t: v3(&cfg.c_t),
        force_oscillations,
        torque_oscillations: cfg.torque_osc.len(),
        v_max: cfg.v_max,
        a_max: cfg.a_max,
        omega_max: cfg.omega_max,
        alpha_max: cfg.alpha_max,
        b,
        f_max,
        stop: cfg.stop,
    };
    // Who sets what: a parameter set by two members is an overlap.
    let mut setters: Vec<(String, Vec<String>)> = Vec::new();
    for &m in members {
        let NodeKind::Config(settings) = &ex.nodes[m as usize].kind else {
            continue;
        };
        for s in settings {
            let name = params::info(s.param).name;
            let axes: Vec<String> = match s.axis {
                Some(a) => vec![format!("{name}.{}", ["x", "y", "z"][a as usize])],
                None if params::info(s.param).shape == params::ParamShape::PerAxis => ["x", "y", "z"]
                    .iter()
                    .map(|a| format!("{name}.{a}"))
                    .collect(),
                None => vec![name.to_string()],
            };
            for a in axes {
                match setters.iter_mut().find(|(n, _)| *n == a) {
                    Some((_, who)) => who.push(ex.nodes[m as usize].path.clone()),
                    None => setters.push((a, vec![ex.nodes[m as usize].path.clone()])),
                }
            }
        }
    }
    let summed = |p: &str| {
        ["A_F", "f_F", "phi_F", "A_T", "f_T", "phi_T"]
            .iter()
            .any(|o| p.starts_with(&format!("{o}.")))
    };
    let overlaps = setters
        .into_iter()
        .filter(|(_, who)| who.len() > 1)
        .map(|(p, who)| {
            let sums = summed(&p);
            Overlap {
                rule: if sums {
                    "summed: each member's oscillation is a term of its own"
                } else {
                    "the later in tick order wins"
                },
                winner: if sums { None } else { who.last().cloned() },
                parameter: p,
                set_by: who,
            }
        })
        .collect();
    let violations = safety::check(&safety::merge(members, deltas), &world.robot);
    Combination {
        active: members
            .iter()
            .map(|&m| ex.nodes[m as usize].path.clone())
            .collect(),
        config,
        overlaps,
        violations,
    }
}

//! Pruning: pairs of members whose guards cannot hold in one tick (disjoint intervals, zones apart).

use std::collections::HashMap;

use ebt_exec::{BlackboardValue, Executor, Guard, NodeId, NodeKind, Test};
use ebt_lang::allen::{Allen, Axis};
use ebt_lang::{Cmp, Processor};
use ebt_world::World;

/// The pre-conditions that must hold in any tick a leaf contributes: those of its
/// ancestors that cannot be running (so they were visited afresh that tick) and
/// that no running memory processor above them can hold.
pub(crate) fn guards<'e>(
    ex: &'e Executor,
    parent: &[Option<NodeId>],
    running: &[bool],
    leaf: NodeId,
) -> Vec<&'e Guard> {
    let tree = ex.tree();
    let mut chain = Vec::new();
    let mut at = Some(leaf);
    while let Some(a) = at {
        chain.push(a);
        at = parent[a.index()];
    }
    // From the root down: once a running memory processor is passed, nothing below counts.
    let mut out = Vec::new();
    for &a in chain.iter().rev() {
        let node = tree.node(a);
        if !running[a.index()] {
            out.extend(node.pre.iter());
        }
        if let NodeKind::Compound(p) = &node.kind
            && running[a.index()]
            && holds(tree.processor(*p))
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
    match (&a.cond, &b.cond) {
        (Test::Sensed { .. }, Test::Sensed { .. }) => sensed_apart(ex, a, b),
        (Test::Allen { .. }, Test::Allen { .. }) => {
            let (p, q) = (Relation::of(a)?, Relation::of(b)?);
            if p.src != q.src || p.axis != q.axis {
                return None;
            }
            if p.dst == q.dst {
                one_relation(ex, &p, &q)
            } else {
                zones_apart(ex, geo, &p, &q)
            }
        }
        _ => None,
    }
}

/// The name of blackboard slot `s`, for the reasons given.
fn key(ex: &Executor, s: u32) -> String {
    ex.tree()
        .keys()
        .get(s as usize)
        .cloned()
        .unwrap_or_default()
}

/// Two comparisons of one sensed property of one object whose intervals are disjoint.
fn sensed_apart(ex: &Executor, a: &Guard, b: &Guard) -> Option<String> {
    let (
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
    ) = (&a.cond, &b.cond)
    else {
        return None;
    };
    if s1 != s2 || w1 != w2 {
        return None;
    }
    let (i1, i2) = (
        interval(*o1, *v1, a.negated)?,
        interval(*o2, *v2, b.negated)?,
    );
    disjoint(i1, i2).then(|| {
        format!(
            "{}[{w1:?}] cannot be {}{o1:?} {v1} and {}{o2:?} {v2} at once",
            key(ex, *s1),
            if a.negated { "not " } else { "" },
            if b.negated { "not " } else { "" }
        )
    })
}

/// An Allen test's parts, with its guard's negation.
struct Relation {
    dst: u32,
    rel: Allen,
    axis: Axis,
    src: u32,
    negated: bool,
}

impl Relation {
    /// The relation guard `g` tests, if it tests one.
    fn of(g: &Guard) -> Option<Relation> {
        let Test::Allen {
            dst,
            rel,
            axis,
            src,
        } = g.cond
        else {
            return None;
        };
        Some(Relation {
            dst,
            rel,
            axis,
            src,
            negated: g.negated,
        })
    }
}

/// Two relations between the same two intervals: exactly one of the 13 holds.
fn one_relation(ex: &Executor, p: &Relation, q: &Relation) -> Option<String> {
    let (src, dst, axis) = (key(ex, p.src), key(ex, p.dst), p.axis.name());
    match (p.negated, q.negated) {
        (false, false) if p.rel != q.rel => Some(format!(
            "{src} cannot be both {} and {} {dst} on {axis}",
            p.rel.describe(),
            q.rel.describe(),
        )),
        (false, true) | (true, false) if p.rel == q.rel => Some(format!(
            "{src} {} {dst} on {axis} both holds and does not",
            p.rel.describe(),
        )),
        _ => None,
    }
}

/// Two static zones disjoint on the axis cannot both contain the same object.
fn zones_apart(ex: &Executor, geo: &Geometry, p: &Relation, q: &Relation) -> Option<String> {
    let (w, state) = (geo.world?, geo.state?);
    let bb = ex.blackboard();
    let (BlackboardValue::Object(o1), BlackboardValue::Object(o2)) =
        (bb[p.dst as usize], bb[q.dst as usize])
    else {
        return None;
    };
    if p.negated || q.negated || p.rel != Allen::During || q.rel != Allen::During {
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
    let k = p.axis.index();
    let (i1, i2) = (state.boxes[o1][k], state.boxes[o2][k]);
    (i1.1 <= i2.0 || i2.1 <= i1.0).then(|| {
        format!(
            "{} cannot be during {} ({:.3}..{:.3} m) and during {} ({:.3}..{:.3} m) on {}: they are disjoint",
            key(ex, p.src),
            key(ex, p.dst),
            i1.0,
            i1.1,
            key(ex, q.dst),
            i2.0,
            i2.1,
            p.axis.name()
        )
    })
}

/// Classes of leaves (same guards) whose guards contradict each other.
pub(crate) fn contradictions(
    ex: &Executor,
    world: Option<&World>,
    leaves: &[NodeId],
) -> Vec<Pruned> {
    let tree = ex.tree();
    let mut parent = vec![None; tree.len()];
    for i in tree.ids() {
        for &c in tree.children(i) {
            parent[c.index()] = Some(i);
        }
    }
    let mut memo = vec![None; tree.len()];
    let running: Vec<bool> = tree.ids().map(|i| can_run(ex, i, &mut memo)).collect();
    let state = world.map(ebt_world::State::new);
    let ctx = Geometry {
        world,
        state: state.as_ref(),
    };
    let mut classes: Vec<(Vec<&Guard>, Vec<NodeId>)> = Vec::new();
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

/// Sets ruled out: those holding a leaf of `a` and a leaf of `b`, and why.
#[derive(Clone, Debug)]
pub struct Pruned {
    /// The first member's nodes.
    pub a: Vec<NodeId>,
    /// The second member's nodes.
    pub b: Vec<NodeId>,
    /// Why their guards cannot hold together.
    pub why: String,
}

/// Whether node `n` can still be running at the end of a tick.
pub(crate) fn can_run(ex: &Executor, n: NodeId, memo: &mut [Option<bool>]) -> bool {
    if let Some(b) = memo[n.index()] {
        return b;
    }
    let tree = ex.tree();
    let own = match &tree.node(n).kind {
        NodeKind::Wait(_) | NodeKind::MotionCtrl => true,
        NodeKind::Config(_) => false,
        NodeKind::Compound(p) => matches!(tree.processor(*p), Processor::RetryOnFail(..)),
    };
    let r = own || tree.children(n).iter().any(|&c| can_run(ex, c, memo));
    memo[n.index()] = Some(r);
    r
}

/// Whether a processor keeps finished children's contributions while it runs.
pub(crate) fn holds(p: &Processor) -> bool {
    match p {
        Processor::Serial { memory: true } | Processor::ParallelFf => true,
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) | Processor::Timeout(p, _) => holds(p),
        _ => false,
    }
}

//! Pruning: pairs of members whose guards cannot hold in one tick (disjoint intervals, zones apart).

use std::collections::HashMap;

use ebt_exec::{Executor, Guard, NodeKind, Test};
use ebt_lang::allen::Allen;
use ebt_lang::{Cmp, Processor};
use ebt_world::World;

/// The pre-conditions that must hold in any tick a leaf contributes: those of its
/// ancestors that cannot be running (so they were visited afresh that tick) and
/// that no running memory processor above them can hold.
pub(crate) fn guards<'e>(
    ex: &'e Executor,
    parent: &[u32],
    running: &[bool],
    leaf: u32,
) -> Vec<&'e Guard> {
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
pub(crate) fn contradictions(ex: &Executor, world: Option<&World>, leaves: &[u32]) -> Vec<Pruned> {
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

/// Sets ruled out: those holding a leaf of `a` and a leaf of `b`, and why.
#[derive(Clone, Debug)]
pub struct Pruned {
    /// The first member's nodes.
    pub a: Vec<u32>,
    /// The second member's nodes.
    pub b: Vec<u32>,
    /// Why their guards cannot hold together.
    pub why: String,
}

/// Whether node `n` can still be running at the end of a tick.
pub(crate) fn can_run(ex: &Executor, n: usize, memo: &mut [Option<bool>]) -> bool {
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
pub(crate) fn holds(p: &Processor) -> bool {
    match p {
        Processor::Serial { memory: true } | Processor::ParallelFf => true,
        Processor::NoFail(p) | Processor::RetryOnFail(p, _) | Processor::Timeout(p, _) => holds(p),
        _ => false,
    }
}

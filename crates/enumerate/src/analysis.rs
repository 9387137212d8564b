//! The families of contributions a tree can have in force, pruned of contradictory guards, and each set described.

use crate::prune::{Pruned, contradictions};
use crate::zdd::{EMPTY, Id, UNIT, Zdd};
use ebt_exec::{Executor, Guard, NodeId, NodeKind, Test, Tree};
use ebt_lang::Processor;
use ebt_world::World;

/// The families of one node: the contributions possible in a tick in which it
/// ends running or successful (`ok`) or failing (`fail`), and whether it may be
/// skipped (its pre-conditions fail, contributing nothing).
#[derive(Clone, Copy, Debug)]
struct Family {
    ok: Id,
    fail: Id,
    skip: bool,
}

/// The analysis of one tree.
pub struct Analysis {
    /// The decision diagram holding the families.
    pub zdd: Zdd,
    /// Every set that can be in force in one tick.
    pub all: Id,
    /// Pairs of members that never run together, and why.
    pub pruned: Vec<Pruned>,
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
    let tree = ex.tree();
    let mut z = Zdd::new();
    let mut fam = vec![
        Family {
            ok: UNIT,
            fail: EMPTY,
            skip: false
        };
        tree.len()
    ];
    for n in tree.ids().rev() {
        fam[n.index()] = family(&mut z, tree, n, &fam);
    }
    let root = fam[NodeId::ROOT.index()];
    let mut all = z.union(root.ok, root.fail);
    if root.skip {
        all = z.union(all, UNIT);
    }
    let leaves: Vec<NodeId> = tree
        .iter()
        .filter(|(_, node)| matches!(node.kind, NodeKind::Config(_)))
        .map(|(n, _)| n)
        .collect();
    let pruned = contradictions(ex, world, &leaves);
    for p in &pruned {
        all = z.without_cross(all, &p.a, &p.b);
    }
    Analysis {
        zdd: z,
        all,
        pruned,
    }
}

/// The family of node `n` from its children's (in `fam`, filled for every later
/// node): what its kind or processor allows, then what its guards add.
fn family(z: &mut Zdd, tree: &Tree, n: NodeId, fam: &[Family]) -> Family {
    let node = tree.node(n);
    let kids: Vec<Family> = tree.children(n).iter().map(|&c| fam[c.index()]).collect();
    let mut f = match &node.kind {
        NodeKind::Config(_) => Family {
            ok: z.single(n),
            fail: EMPTY,
            skip: false,
        },
        NodeKind::Wait(_) | NodeKind::MotionCtrl => Family {
            ok: UNIT,
            fail: EMPTY,
            skip: false,
        },
        NodeKind::Compound(p) => processor(z, tree.processor(*p), &kids),
    };
    // A post-condition that may be false turns any success into a failure.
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
    f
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
        Processor::Serial { .. } => serial(z, kids),
        Processor::Selector { .. } => selector(z, kids),
        Processor::Parallel => parallel(z, kids, true),
        Processor::ParallelFf => parallel(z, kids, false),
        Processor::ParallelFs => parallel_fs(z, kids),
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
        Processor::Timeout(inner, _) => {
            // As `p`, and it may fail at any tick without ticking `p`: nothing in force then.
            let f = processor(z, inner, kids);
            Family {
                ok: f.ok,
                fail: z.union(f.fail, UNIT),
                skip: f.skip,
            }
        }
    }
}

/// `Serial`: ok when children 1..j all ticked without failing, for some j; fail
/// when children 1..j-1 succeeded (or are held) and child j failed.
fn serial(z: &mut Zdd, kids: &[Family]) -> Family {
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

/// `Selector`: ok when children 1..j-1 failed and child j did not; fail when all failed.
fn selector(z: &mut Zdd, kids: &[Family]) -> Family {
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

/// `Parallel` (`coop`) and `ParallelFf`: ok when every child ran (or, for the
/// cooperative parallel, was skipped); fail when children 1..j-1 went on and
/// child j failed, so later ones were not ticked.
fn parallel(z: &mut Zdd, kids: &[Family], coop: bool) -> Family {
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

/// `ParallelFs`: children 1..j ticked, for some j, each ending any way.
fn parallel_fs(z: &mut Zdd, kids: &[Family]) -> Family {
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

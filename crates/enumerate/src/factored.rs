//! Judging every set of a family without listing it, in time that follows the
//! tree's structure: the distribution of merged safety states over a ZDD's sets
//! is kept as a product of independent factors, one per group of parameters that
//! some contribution sets together.
//!
//! Forty optional branches on forty different parameters have 2^40 sets and up to
//! 2^22 distinct merged states, but their distribution is a product of 22
//! two-state factors. A verdict needs only its own parameters: the force group
//! (k, c_F, A_F), the torque group (kappa, c_T, A_T) and the limits (v_max, a_max,
//! omega_max, alpha_max), which both others read. So the summary is a sum over
//! the limits' states of products of per-group counts (docs/enumerate.md).

use std::collections::HashMap;
use std::rc::Rc;

use ebt_exec::NodeId;
use ebt_world::Robot;

use crate::safety::{Delta, Merged, Summary, Violation, check};
use crate::zdd::{EMPTY, Id, UNIT, Zdd};

/// Dimensions of a merged state as bits: slots 0-15, force amplitudes 16-18,
/// torque amplitudes 19-21.
type Mask = u32;

const FORCE: Mask = 0b111 | 0b111 << 6 | 0b111 << 16;
const TORQUE: Mask = 0b111 << 3 | 0b111 << 9 | 0b111 << 19;
const LIMITS: Mask = 0b1111 << 12;
const GROUPS: [Mask; 3] = [FORCE, TORQUE, LIMITS];

/// The kinds of violation, as bits of a verdict.
const KINDS: [&str; 4] = [
    "above-robot-limit",
    "free-drift",
    "saturation",
    "under-damped",
];

/// The distribution of the states of some dimensions over a family's sets.
#[derive(Clone, Debug, PartialEq)]
struct Factor {
    mask: Mask,
    dist: HashMap<Merged, u128>,
}

/// `mult` times the product of independent factors over disjoint dimensions;
/// `mult == 0` is the empty family.
#[derive(Clone, Debug)]
struct Product {
    mult: u128,
    factors: Vec<Rc<Factor>>,
}

/// Counts states made, to give up past the budget.
struct Budget {
    left: usize,
}

impl Budget {
    fn spend(&mut self, n: usize) -> Option<()> {
        self.left = self.left.checked_sub(n)?;
        Some(())
    }
}

fn unit_factor() -> Factor {
    Factor {
        mask: 0,
        dist: HashMap::from([(Merged::default(), 1)]),
    }
}

fn delta_mask(d: &Delta) -> Mask {
    let mut m = 0;
    for &(s, _) in &d.sets {
        m |= 1 << s;
    }
    for a in 0..3 {
        if d.amp_f[a] != 0.0 {
            m |= 1 << (16 + a);
        }
        if d.amp_t[a] != 0.0 {
            m |= 1 << (19 + a);
        }
    }
    m
}

/// The joint distribution of independent factors.
fn joint(factors: &[&Factor], budget: &mut Budget) -> Option<Factor> {
    let mut out = unit_factor();
    for f in factors {
        let mut dist = HashMap::with_capacity(out.dist.len() * f.dist.len());
        budget.spend(out.dist.len() * f.dist.len())?;
        for (a, ca) in &out.dist {
            for (b, cb) in &f.dist {
                let e = dist.entry(a.overlay(b, f.mask)).or_insert(0u128);
                *e = e.saturating_add(ca.saturating_mul(*cb));
            }
        }
        out = Factor {
            mask: out.mask | f.mask,
            dist,
        };
    }
    Some(out)
}

/// `m1 a + m2 b`, states by state.
fn add(a: &Factor, m1: u128, b: &Factor, m2: u128, budget: &mut Budget) -> Option<Factor> {
    budget.spend(a.dist.len() + b.dist.len())?;
    let mut dist: HashMap<Merged, u128> = HashMap::with_capacity(a.dist.len() + b.dist.len());
    for (f, m) in [(a, m1), (b, m2)] {
        for (s, c) in &f.dist {
            let e = dist.entry(s.clone()).or_insert(0);
            *e = e.saturating_add(c.saturating_mul(m));
        }
    }
    Some(Factor {
        mask: a.mask | b.mask,
        dist,
    })
}

/// Every set of `p` with contribution `d` added before its members.
fn shift(p: &Product, d: &Delta, budget: &mut Budget) -> Option<Product> {
    let dm = delta_mask(d);
    if dm == 0 || p.mult == 0 {
        return Some(p.clone());
    }
    let (touched, rest): (Vec<_>, Vec<_>) = p.factors.iter().partition(|f| f.mask & dm != 0);
    let touched: Vec<&Factor> = touched.iter().map(|f| &***f).collect();
    let j = joint(&touched, budget)?;
    budget.spend(j.dist.len())?;
    let mut dist: HashMap<Merged, u128> = HashMap::with_capacity(j.dist.len());
    for (s, c) in &j.dist {
        let e = dist.entry(s.add_earlier(d)).or_insert(0);
        *e = e.saturating_add(*c);
    }
    let mut factors: Vec<Rc<Factor>> = rest.into_iter().cloned().collect();
    factors.push(Rc::new(Factor {
        mask: j.mask | dm,
        dist,
    }));
    Some(Product {
        mult: p.mult,
        factors,
    })
}

/// The factors of `p` inside each part, as one factor per part (unit where none).
fn by_part(p: &Product, parts: &[Mask], budget: &mut Budget) -> Option<Vec<Rc<Factor>>> {
    parts
        .iter()
        .map(|&part| {
            let inside: Vec<&Rc<Factor>> =
                p.factors.iter().filter(|f| f.mask & part != 0).collect();
            match inside.as_slice() {
                [one] => Some(Rc::clone(one)),
                _ => {
                    let fs: Vec<&Factor> = inside.iter().map(|f| &***f).collect();
                    joint(&fs, budget).map(Rc::new)
                }
            }
        })
        .collect()
}

/// The union of two families' distributions (they have no set in common).
fn sum(p1: &Product, p2: &Product, budget: &mut Budget) -> Option<Product> {
    if p1.mult == 0 {
        return Some(p2.clone());
    }
    if p2.mult == 0 {
        return Some(p1.clone());
    }
    // Parts: the finest partition both products' factors respect.
    let mut parts: Vec<Mask> = Vec::new();
    for f in p1.factors.iter().chain(&p2.factors) {
        let mut m = f.mask;
        parts.retain(|&q| {
            let overlaps = q & m != 0;
            if overlaps {
                m |= q;
            }
            !overlaps
        });
        parts.push(m);
    }
    let a = by_part(p1, &parts, budget)?;
    let b = by_part(p2, &parts, budget)?;
    let differ: Vec<usize> = (0..parts.len())
        .filter(|&i| !(Rc::ptr_eq(&a[i], &b[i]) || a[i].dist == b[i].dist))
        .collect();
    match differ.as_slice() {
        [] => Some(Product {
            mult: p1.mult.saturating_add(p2.mult),
            factors: a,
        }),
        &[j] => {
            let (m1, m2, mult) = if p1.mult == p2.mult {
                (1, 1, p1.mult)
            } else {
                (p1.mult, p2.mult, 1)
            };
            let mut factors = a.clone();
            factors[j] = Rc::new(add(&a[j], m1, &b[j], m2, budget)?);
            Some(Product { mult, factors })
        }
        _ => {
            let fa: Vec<&Factor> = a.iter().map(|f| &**f).collect();
            let fb: Vec<&Factor> = b.iter().map(|f| &**f).collect();
            let (ja, jb) = (joint(&fa, budget)?, joint(&fb, budget)?);
            Some(Product {
                mult: 1,
                factors: vec![Rc::new(add(&ja, p1.mult, &jb, p2.mult, budget)?)],
            })
        }
    }
}

/// The group whose parameters a violation reads (the limits are read by all).
fn group_of(v: &Violation) -> Mask {
    match v {
        Violation::UnderDamped { what, .. } if what.starts_with("kappa") => TORQUE,
        Violation::UnderDamped { .. } | Violation::FreeDrift { .. } => FORCE,
        Violation::Saturation { what, .. } if *what == "torque" => TORQUE,
        Violation::Saturation { .. } => FORCE,
        Violation::AboveRobot { .. } => LIMITS,
    }
}

/// A violation's kind as its bit of a verdict: its index in [`KINDS`].
fn kind_bit(v: &Violation) -> u8 {
    match v {
        Violation::AboveRobot { .. } => 1 << 0,
        Violation::FreeDrift { .. } => 1 << 1,
        Violation::Saturation { .. } => 1 << 2,
        Violation::UnderDamped { .. } => 1 << 3,
    }
}

/// The kinds of the violations of `m` that belong to the groups in `groups`.
fn verdict(m: &Merged, robot: &Robot, groups: Mask) -> u8 {
    check(m, robot)
        .iter()
        .filter(|v| group_of(v) & groups != 0)
        .fold(0, |bits, v| bits | kind_bit(v))
}

/// How many states of `f` (over `groups`, on top of `base`) have each verdict.
fn verdicts(f: &Factor, base: &Merged, robot: &Robot, groups: Mask) -> [u128; 16] {
    let mut h = [0u128; 16];
    for (s, c) in &f.dist {
        let v = verdict(&base.overlay(s, f.mask), robot, groups) as usize;
        h[v] = h[v].saturating_add(*c);
    }
    h
}

/// Independent verdict histograms combined: a set's verdict is the union of its parts'.
fn either(a: &[u128; 16], b: &[u128; 16]) -> [u128; 16] {
    let mut h = [0u128; 16];
    for (i, x) in a.iter().enumerate().filter(|(_, x)| **x > 0) {
        for (j, y) in b.iter().enumerate().filter(|(_, y)| **y > 0) {
            h[i | j] = h[i | j].saturating_add(x.saturating_mul(*y));
        }
    }
    h
}

/// The distribution of merged states over the family `f`, as a product.
fn distribution(
    z: &Zdd,
    f: Id,
    deltas: &HashMap<NodeId, Delta>,
    budget: &mut Budget,
) -> Option<Product> {
    let mut memo: HashMap<Id, Product> = HashMap::new();
    // Post-order over the ZDD without recursion: (node, children done).
    let mut stack = vec![(f, false)];
    while let Some((id, ready)) = stack.pop() {
        if memo.contains_key(&id) {
            continue;
        }
        let Some((v, lo, hi)) = z.parts(id) else {
            debug_assert!(id == UNIT || id == EMPTY);
            let mult = u128::from(id == UNIT);
            memo.insert(
                id,
                Product {
                    mult,
                    factors: Vec::new(),
                },
            );
            continue;
        };
        if !ready {
            stack.push((id, true));
            stack.push((lo, false));
            stack.push((hi, false));
            continue;
        }
        let with = shift(&memo[&hi], &deltas[&v], budget)?;
        let here = sum(&memo[&lo], &with, budget)?;
        memo.insert(id, here);
    }
    memo.remove(&f)
}

/// Judges every set of `f` without listing them; `None` when more than `budget`
/// states would be needed.
pub fn summarise(
    z: &Zdd,
    f: Id,
    deltas: &HashMap<NodeId, Delta>,
    robot: &Robot,
    budget: usize,
) -> Option<Summary> {
    let mut budget = Budget { left: budget };
    let p = distribution(z, f, deltas, &mut budget)?;
    // Clusters of groups that some factor couples; the limits alone, or everything together.
    let mut clusters: Vec<Mask> = GROUPS.to_vec();
    for fac in &p.factors {
        let touched: Mask = clusters
            .iter()
            .filter(|c| **c & fac.mask != 0)
            .fold(0, |m, c| m | c);
        clusters.retain(|c| *c & touched == 0);
        clusters.push(touched);
    }
    clusters.retain(|c| *c != 0);
    if clusters.iter().any(|c| *c & LIMITS != 0 && *c != LIMITS) {
        clusters = vec![FORCE | TORQUE | LIMITS];
    }
    let joint_of = |c: Mask, budget: &mut Budget| {
        let fs: Vec<&Factor> = p
            .factors
            .iter()
            .filter(|f| f.mask & c != 0)
            .map(|f| &**f)
            .collect();
        joint(&fs, budget)
    };
    let mut total = [0u128; 16];
    if clusters.len() == 1 {
        let all = joint_of(clusters[0], &mut budget)?;
        total = verdicts(&all, &Merged::default(), robot, clusters[0]);
    } else {
        let limits = joint_of(LIMITS, &mut budget)?;
        let others: Vec<(Mask, Factor)> = clusters
            .iter()
            .filter(|c| **c != LIMITS)
            .map(|&c| Some((c, joint_of(c, &mut budget)?)))
            .collect::<Option<_>>()?;
        for (l, cl) in &limits.dist {
            let own = verdict(l, robot, LIMITS) as usize;
            let mut h = [0u128; 16];
            h[own] = *cl;
            for (c, fac) in &others {
                budget.spend(fac.dist.len())?;
                h = either(&h, &verdicts(fac, l, robot, *c));
            }
            for (t, x) in total.iter_mut().zip(h) {
                *t = t.saturating_add(x);
            }
        }
    }
    let mut s = Summary::default();
    for (bits, n) in total.iter().enumerate().skip(1) {
        let n = n.saturating_mul(p.mult);
        s.unsafe_sets = s.unsafe_sets.saturating_add(n);
        for (k, name) in KINDS.iter().enumerate() {
            if bits & 1 << k != 0 {
                match s.by_kind.iter_mut().find(|(m, _)| m == name) {
                    Some((_, c)) => *c = c.saturating_add(n),
                    None => s.by_kind.push((name, n)),
                }
            }
        }
    }
    s.by_kind.sort_unstable();
    s.by_kind.retain(|(_, n)| *n > 0);
    Some(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The factored count and the state-by-state count of the same tree.
    fn both(src: &str) -> (Option<Summary>, Option<Summary>) {
        let checked = ebt_lang::check_bytes("t.skill", src.as_bytes(), &Default::default());
        assert!(checked.is_valid(), "{:?}", checked.diags);
        let root = checked.program.root.unwrap();
        let world = crate::stand_in_world(&checked.program);
        let ex = ebt_exec::build(&checked.program, root, &world).unwrap();
        let an = crate::analyse(&ex, None);
        let deltas = crate::safety::deltas(&ex);
        (
            summarise(&an.zdd, an.all, &deltas, &world.robot, 2_000_000),
            crate::safety::summarise_joint(&an.zdd, an.all, &deltas, &world.robot, 2_000_000),
        )
    }

    fn branches(processor: &str, settings: &[&str]) -> String {
        let mut s =
            format!("skill root {{ params {{ g: Gripper }} processor: {processor} children {{ ");
        for i in 0..settings.len() {
            s.push_str(&format!("b{i}, "));
        }
        s.push_str("MotionCtrl } }\n");
        for (i, set) in settings.iter().enumerate() {
            s.push_str(&format!(
                "skill b{i} {{ params {{ g: Gripper }} pre {{ property(> g[ForceNorm] {i} N) }} children {{ ConfigMotion({set}) }} }}\n"
            ));
        }
        s
    }

    const POOL: [&str; 16] = [
        "k.z: 0 N/m",
        "k.z: 900 N/m",
        "c_F.z: -40 N",
        "c_F.z: -90 N",
        "A_F.x: 30 N",
        "A_F.x: 60 N",
        "v_max: 0.05 m/s",
        "a_max: 400 m/s^2",
        "kappa.x: 90 N*m/rad",
        "c_T.y: 2 N*m",
        "A_T.z: 1 N*m",
        "alpha_max: 5 rad/s^2",
        "k.x: 0 N/m, c_F.x: 0 N",
        "k.y: 200000 N/m",
        "x_g.x: 1 m",
        "c_F.x: 80 N, kappa.z: 0.1 N*m/rad",
    ];

    #[test]
    fn each_kind_has_its_bit() {
        let all = [
            Violation::AboveRobot {
                what: "v_max",
                value: 1.0,
                limit: 0.5,
            },
            Violation::FreeDrift { axis: "z" },
            Violation::Saturation {
                what: "force",
                peak: 2.0,
                limit: 1.0,
            },
            Violation::UnderDamped {
                what: "k.z".into(),
                k: 2.0,
                bound: 1.0,
            },
        ];
        for v in &all {
            let bit = kind_bit(v).trailing_zeros() as usize;
            assert_eq!(KINDS[bit], v.kind());
        }
    }

    #[test]
    fn the_factored_count_is_the_state_by_state_count() {
        // Deterministic mixes of the pool: shared, disjoint and coupling settings, under
        // each processor; every count must equal the joint one exactly.
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        for trial in 0..60 {
            let n = 3 + trial % 9;
            let picks: Vec<&str> = (0..n)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    POOL[(seed >> 33) as usize % POOL.len()]
                })
                .collect();
            let processor = [
                "Parallel",
                "Serial*",
                "Selector",
                "ParallelFf",
                "Timeout(Parallel, 1 s)",
            ][trial % 5];
            let (f, j) = both(&branches(processor, &picks));
            let (f, j) = (f.unwrap(), j.unwrap());
            assert_eq!(
                (f.unsafe_sets, &f.by_kind),
                (j.unsafe_sets, &j.by_kind),
                "{processor} over {picks:?}"
            );
        }
    }

    #[test]
    fn disjoint_branches_factor_exactly() {
        // Branches on different parameters, some irrelevant to safety (goals, frequencies).
        let settings: Vec<String> = (0..40)
            .map(|i| match i % 8 {
                0 => format!("x_g.x: {i} cm"),
                1 => format!("f_F.y: {} Hz", i + 1),
                _ => POOL[i % POOL.len()].to_string(),
            })
            .collect();
        let refs: Vec<&str> = settings.iter().map(String::as_str).collect();
        let (f, j) = both(&branches("Parallel", &refs[..16]));
        let (f, j) = (f.expect("factored"), j.expect("joint"));
        assert_eq!((f.unsafe_sets, &f.by_kind), (j.unsafe_sets, &j.by_kind));
    }
}

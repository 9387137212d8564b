//! Safety verdicts on a merged configuration, and their count over a whole family.
//!
//! A set's verdict depends on the winners of a few parameters (stiffnesses,
//! constant wrenches, limits) and on the sums of oscillation amplitudes; those
//! make a small abstract state, which a dynamic programme over the ZDD carries,
//! so that 2^40 sets are judged without listing them.

use std::collections::HashMap;

use serde::Serialize;

#[cfg(test)]
use super::zdd::{EMPTY, Id, UNIT, Zdd};
use ebt_exec::{BlackboardValue, Executor, Input, NodeId, NodeKind};
use ebt_lang::params::MgParam;
use ebt_world::Robot;

/// Slots of the abstract state: k (0-2), kappa (3-5), c_F (6-8), c_T (9-11),
/// v_max, a_max, omega_max, alpha_max (12-15).
const SLOTS: usize = 16;

/// What one contribution sets of the safety-relevant parameters.
#[derive(Clone, Debug, Default)]
pub struct Delta {
    pub(crate) sets: Vec<(usize, f64)>,
    pub(crate) amp_f: [f64; 3],
    pub(crate) amp_t: [f64; 3],
}

/// The safety-relevant part of a merged configuration (values by their bits, so it hashes).
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub(crate) struct Merged {
    slots: [Option<u64>; SLOTS],
    amp_f: [u64; 3],
    amp_t: [u64; 3],
}

impl Merged {
    /// Adds a contribution that comes *before* everything already merged: it sets
    /// only what later ones did not, and its oscillations add.
    pub(crate) fn add_earlier(&self, d: &Delta) -> Merged {
        let mut m = self.clone();
        for &(s, v) in &d.sets {
            m.slots[s].get_or_insert(v.to_bits());
        }
        for a in 0..3 {
            m.amp_f[a] = (f64::from_bits(m.amp_f[a]) + d.amp_f[a]).to_bits();
            m.amp_t[a] = (f64::from_bits(m.amp_t[a]) + d.amp_t[a]).to_bits();
        }
        m
    }

    /// This state with `other`'s values on the dimensions of `mask` (slots 0-15,
    /// force amplitudes 16-18, torque amplitudes 19-21).
    pub(crate) fn overlay(&self, other: &Merged, mask: u32) -> Merged {
        let mut m = self.clone();
        for s in 0..SLOTS {
            if mask & 1 << s != 0 {
                m.slots[s] = other.slots[s];
            }
        }
        for a in 0..3 {
            if mask & 1 << (16 + a) != 0 {
                m.amp_f[a] = other.amp_f[a];
            }
            if mask & 1 << (19 + a) != 0 {
                m.amp_t[a] = other.amp_t[a];
            }
        }
        m
    }

    fn get(&self, s: usize, default: f64) -> f64 {
        self.slots[s].map_or(default, f64::from_bits)
    }
}

/// What makes a merged configuration unsafe.
#[derive(Clone, Debug, PartialEq)]
pub enum Violation {
    /// `k >= b^2 / 4m`: the axis oscillates.
    UnderDamped {
        /// The stiffness, `k.x` ...
        what: String,
        /// Its value.
        k: f64,
        /// The critical stiffness b^2/4m.
        bound: f64,
    },
    /// Constant plus oscillation amplitudes exceed the saturation limit.
    Saturation {
        /// The wrench component.
        what: &'static str,
        /// Its peak: constant plus amplitudes.
        peak: f64,
        /// The saturation limit.
        limit: f64,
    },
    /// Neither stiffness nor force on the axis.
    FreeDrift {
        /// The axis.
        axis: &'static str,
    },
    /// A limit set above the robot's.
    AboveRobot {
        /// The limit parameter.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The robot's.
        limit: f64,
    },
}

impl Violation {
    /// The kind's name in reports: `under-damped`, `saturation`, ...
    pub fn kind(&self) -> &'static str {
        match self {
            Violation::UnderDamped { .. } => "under-damped",
            Violation::Saturation { .. } => "saturation",
            Violation::FreeDrift { .. } => "free-drift",
            Violation::AboveRobot { .. } => "above-robot-limit",
        }
    }

    /// The verdict in one sentence.
    pub fn describe(&self) -> String {
        match self {
            Violation::UnderDamped { what, k, bound } => {
                format!("under-damped {what}: {k} >= b^2/4m = {bound:.1}")
            }
            Violation::Saturation { what, peak, limit } => {
                format!("saturation: {what} up to {peak:.1} over the limit {limit:.1}")
            }
            Violation::FreeDrift { axis } => {
                format!("free drift on {axis}: no stiffness, no force")
            }
            Violation::AboveRobot { what, value, limit } => {
                format!("{what} {value} above the robot's {limit}")
            }
        }
    }

    /// The verdict as tools read it (`--format json`).
    pub fn report(&self) -> ViolationReport {
        let detail = match self {
            Violation::UnderDamped { what, k, bound } => ViolationDetail::UnderDamped {
                parameter: what.clone(),
                value: *k,
                bound: *bound,
            },
            Violation::Saturation { what, peak, limit } => ViolationDetail::Saturation {
                wrench: what,
                peak: *peak,
                limit: *limit,
            },
            Violation::FreeDrift { axis } => ViolationDetail::FreeDrift { axis },
            Violation::AboveRobot { what, value, limit } => ViolationDetail::AboveRobotLimit {
                parameter: what.to_string(),
                value: *value,
                limit: *limit,
            },
        };
        ViolationReport {
            detail,
            message: self.describe(),
        }
    }
}

/// A [`Violation`] as tools read it: its kind and numbers, and the sentence.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ViolationReport {
    /// The kind and the numbers compared.
    #[serde(flatten)]
    pub(crate) detail: ViolationDetail,
    /// What [`Violation::describe`] says.
    pub(crate) message: String,
}

/// The numbers behind a violation, tagged by `kind`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ViolationDetail {
    /// `k >= b^2 / 4m` on one axis.
    UnderDamped {
        /// The stiffness, `k.x` ...
        parameter: String,
        /// Its value.
        value: f64,
        /// The critical stiffness.
        bound: f64,
    },
    /// A wrench that exceeds the saturation limit.
    Saturation {
        /// The wrench component.
        wrench: &'static str,
        /// Its peak.
        peak: f64,
        /// The limit.
        limit: f64,
    },
    /// No stiffness and no force on an axis.
    FreeDrift {
        /// The axis.
        axis: &'static str,
    },
    /// A limit above the robot's.
    AboveRobotLimit {
        /// The limit parameter.
        parameter: String,
        /// Its value.
        value: f64,
        /// The robot's.
        limit: f64,
    },
}

/// The verdicts on one merged configuration.
pub(crate) fn check(m: &Merged, robot: &Robot) -> Vec<Violation> {
    let mut out = Vec::new();
    let v_max = m.get(12, robot.v_max);
    let a_max = m.get(13, robot.a_max);
    let omega_max = m.get(14, robot.omega_max);
    let alpha_max = m.get(15, robot.alpha_max);
    let b = robot.mass * a_max / (2.0 * v_max);
    let b_rot = robot.inertia * alpha_max / (2.0 * omega_max);
    let (bound, bound_rot) = (
        b * b / (4.0 * robot.mass),
        b_rot * b_rot / (4.0 * robot.inertia),
    );
    let axes = ["x", "y", "z"];
    for (a, axis) in axes.iter().enumerate() {
        let k = m.get(a, robot.stiffness[a]);
        if k >= bound {
            out.push(Violation::UnderDamped {
                what: format!("k.{axis}"),
                k,
                bound,
            });
        }
        let kappa = m.get(3 + a, robot.angular_stiffness[a]);
        if kappa >= bound_rot {
            out.push(Violation::UnderDamped {
                what: format!("kappa.{axis}"),
                k: kappa,
                bound: bound_rot,
            });
        }
        let (c, amp) = (m.get(6 + a, 0.0), f64::from_bits(m.amp_f[a]));
        if k == 0.0 && c == 0.0 && amp == 0.0 {
            out.push(Violation::FreeDrift { axis });
        }
    }
    let peak = |base: usize, amps: &[u64; 3]| -> f64 {
        (0..3)
            .map(|a| (m.get(base + a, 0.0).abs() + f64::from_bits(amps[a])).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let (f_peak, f_max) = (peak(6, &m.amp_f), robot.mass * a_max / 2.0);
    if f_peak > f_max {
        out.push(Violation::Saturation {
            what: "force",
            peak: f_peak,
            limit: f_max,
        });
    }
    let (t_peak, t_max) = (peak(9, &m.amp_t), robot.inertia * alpha_max / 2.0);
    if t_peak > t_max {
        out.push(Violation::Saturation {
            what: "torque",
            peak: t_peak,
            limit: t_max,
        });
    }
    for (s, what, limit) in [
        (12, "v_max", robot.v_max),
        (13, "a_max", robot.a_max),
        (14, "omega_max", robot.omega_max),
        (15, "alpha_max", robot.alpha_max),
    ] {
        let v = m.get(s, limit);
        if v > limit {
            out.push(Violation::AboveRobot {
                what,
                value: v,
                limit,
            });
        }
    }
    out
}

fn value(v: Input, bb: &[BlackboardValue]) -> Option<[f64; 3]> {
    let from = |s: BlackboardValue| match s {
        BlackboardValue::Num(x) => Some([x; 3]),
        BlackboardValue::Vec3(x) => Some(x),
        BlackboardValue::Bool(b) => Some([if b { 1.0 } else { 0.0 }; 3]),
        _ => None,
    };
    match v {
        Input::Num(x) => Some([x; 3]),
        Input::Vec3(x) => Some(x),
        Input::Bool(b) => from(BlackboardValue::Bool(b)),
        Input::Slot(s) => from(bb[s as usize]),
    }
}

/// What each `ConfigMotion` instance sets, with blackboard values as they start.
pub fn deltas(ex: &Executor) -> HashMap<NodeId, Delta> {
    let mut out = HashMap::new();
    for (i, n) in ex.tree().iter() {
        let NodeKind::Config(settings) = &n.kind else {
            continue;
        };
        let mut d = Delta::default();
        for s in settings {
            let Some(v) = value(s.value, ex.blackboard()) else {
                continue;
            };
            let axes: Vec<usize> = match s.axis {
                Some(a) => vec![a as usize],
                None => vec![0, 1, 2],
            };
            let base = match s.param {
                MgParam::Stiffness => Some(0),
                MgParam::AngularStiffness => Some(3),
                MgParam::ForceConstant => Some(6),
                MgParam::TorqueConstant => Some(9),
                _ => None,
            };
            match (base, s.param) {
                (Some(b), _) => axes.iter().for_each(|&a| d.sets.push((b + a, v[a]))),
                (None, MgParam::MaxVelocity) => d.sets.push((12, v[0])),
                (None, MgParam::MaxAcceleration) => d.sets.push((13, v[0])),
                (None, MgParam::MaxAngularVelocity) => d.sets.push((14, v[0])),
                (None, MgParam::MaxAngularAcceleration) => d.sets.push((15, v[0])),
                (None, MgParam::ForceAmplitude) => {
                    axes.iter().for_each(|&a| d.amp_f[a] = v[a].abs());
                }
                (None, MgParam::TorqueAmplitude) => {
                    axes.iter().for_each(|&a| d.amp_t[a] = v[a].abs());
                }
                _ => {}
            }
        }
        out.insert(i, d);
    }
    out
}

/// The merged state of one set (its members in tick order).
pub(crate) fn merge(set: &[NodeId], deltas: &HashMap<NodeId, Delta>) -> Merged {
    set.iter()
        .rev()
        .fold(Merged::default(), |m, v| m.add_earlier(&deltas[v]))
}

/// Counts over a whole family: how many sets are unsafe, by kind of violation.
#[derive(Clone, Debug, Default)]
pub struct Summary {
    /// How many sets are unsafe.
    pub unsafe_sets: u128,
    /// How many have each kind of violation, by kind.
    pub by_kind: Vec<(&'static str, u128)>,
}

/// The same count over the joint distribution, state by state: the reference the
/// factored count is tested against.
#[cfg(test)]
pub(crate) fn summarise_joint(
    z: &Zdd,
    f: Id,
    deltas: &HashMap<NodeId, Delta>,
    robot: &Robot,
    budget: usize,
) -> Option<Summary> {
    let mut memo: HashMap<Id, HashMap<Merged, u128>> = HashMap::new();
    let mut states = 0usize;
    // Post-order over the ZDD without recursion: (node, children done).
    let mut stack = vec![(f, false)];
    while let Some((id, ready)) = stack.pop() {
        if memo.contains_key(&id) {
            continue;
        }
        let Some((v, lo, hi)) = z.parts(id) else {
            let mut m = HashMap::new();
            if id == UNIT {
                m.insert(Merged::default(), 1);
            }
            debug_assert!(id == UNIT || id == EMPTY);
            memo.insert(id, m);
            continue;
        };
        if !ready {
            stack.push((id, true));
            stack.push((lo, false));
            stack.push((hi, false));
            continue;
        }
        let mut here = memo[&lo].clone();
        let d = &deltas[&v];
        for (m, c) in &memo[&hi] {
            let e = here.entry(m.add_earlier(d)).or_insert(0);
            *e = e.saturating_add(*c);
        }
        states += here.len();
        if states > budget {
            return None;
        }
        memo.insert(id, here);
    }
    let mut s = Summary {
        ..Default::default()
    };
    let mut kinds: Vec<(&'static str, u128)> = Vec::new();
    for (m, c) in &memo[&f] {
        let v = check(m, robot);
        if v.is_empty() {
            continue;
        }
        s.unsafe_sets = s.unsafe_sets.saturating_add(*c);
        let mut seen: Vec<&'static str> = v.iter().map(Violation::kind).collect();
        seen.sort_unstable();
        seen.dedup();
        for k in seen {
            match kinds.iter_mut().find(|(n, _)| *n == k) {
                Some((_, n)) => *n = n.saturating_add(*c),
                None => kinds.push((k, *c)),
            }
        }
    }
    kinds.sort();
    s.by_kind = kinds;
    Some(s)
}

//! What runs and sweeps report to tools (`--format json`); `ebt curve` reads a
//! [`SweepResult`] back with the same types.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::run::{Outcome, Report};
use crate::runtime::RuntimeKind;
use crate::sweep::Bin;

/// One run, as `ebt run --format json` prints it.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    /// `success`, `failure` or `timeout`.
    pub(crate) outcome: Outcome,
    /// Why, in words.
    pub(crate) reason: String,
    /// Simulated seconds.
    pub(crate) sim_time: f64,
    /// Ticks of the tree.
    pub(crate) ticks: u64,
    /// The end effector's final position (m).
    pub(crate) final_position: [f64; 3],
    /// The largest sensed force norm (N).
    pub(crate) max_force: f64,
    /// The referee's measurement, where the world has a goal.
    pub(crate) goal: Option<GoalSummary>,
    /// Each contact monitor: when its pair first touched (s), or null.
    pub(crate) contacts: BTreeMap<String, Option<f64>>,
    /// The runtime's name.
    pub(crate) runtime: &'static str,
    /// The seed of the world's random values.
    pub(crate) seed: u64,
}

/// The goal's verdict in a [`RunSummary`].
#[derive(Clone, Debug, Serialize)]
pub struct GoalSummary {
    /// How deep the target went (m).
    pub(crate) depth: f64,
    /// How far off the axis (m).
    pub(crate) radial: f64,
    /// Whether both are within the goal's bounds.
    pub(crate) met: bool,
}

impl RunSummary {
    /// Summarises `report` of a run on `runtime` with world seed `seed`.
    pub fn new(report: &Report, runtime: RuntimeKind, seed: u64) -> RunSummary {
        let p = report.final_position;
        RunSummary {
            outcome: report.outcome,
            reason: report.reason.clone(),
            sim_time: report.sim_time,
            ticks: report.ticks,
            final_position: [p.x, p.y, p.z],
            max_force: report.max_force,
            goal: report.goal.map(|v| GoalSummary {
                depth: v.depth,
                radial: v.radial,
                met: v.met,
            }),
            contacts: report.contacts.iter().cloned().collect(),
            runtime: runtime.name(),
            seed,
        }
    }
}

/// A sweep, as `ebt sweep --format json` prints it and `ebt curve` reads it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepResult {
    /// The varied world key.
    #[serde(default)]
    pub key: String,
    /// The skill file, as given.
    #[serde(default)]
    pub file: String,
    /// The world file, as given.
    #[serde(default)]
    pub world: String,
    /// The sweep's seed.
    #[serde(default)]
    pub seed: u64,
    /// Trials per bin.
    #[serde(default)]
    pub trials: usize,
    /// The bins, in order.
    pub bins: Vec<BinResult>,
}

/// One bin of a [`SweepResult`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BinResult {
    /// Lower edge.
    pub from: f64,
    /// Upper edge.
    pub to: f64,
    /// Trials run.
    pub trials: usize,
    /// Trials that succeeded (root and goal).
    pub successes: usize,
    /// Trials that timed out.
    #[serde(default)]
    pub(crate) timeouts: usize,
    /// Per contact monitor: trials in which the pair touched, and how many of those succeeded.
    #[serde(default)]
    pub contacts: BTreeMap<String, ContactCount>,
    /// The trials that did not succeed, replayable.
    #[serde(default)]
    pub(crate) failures: Vec<FailureResult>,
}

/// A contact monitor's counts in one bin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ContactCount {
    /// Trials in which the pair touched.
    pub trials: usize,
    /// Of those, trials that succeeded.
    pub(crate) successes: usize,
}

/// A trial that did not succeed: `ebt run --seed SEED --set KEY=VALUE` replays it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FailureResult {
    /// The varied value.
    pub(crate) value: f64,
    /// The world's seed.
    pub(crate) seed: u64,
    /// `failure` or `timeout`.
    pub(crate) outcome: Outcome,
    /// Why.
    pub(crate) reason: String,
}

impl BinResult {
    /// The result of a bin the sweep counted.
    pub fn new(b: &Bin) -> BinResult {
        BinResult {
            from: b.from,
            to: b.to,
            trials: b.trials,
            successes: b.successes,
            timeouts: b.timeouts,
            contacts: b
                .contacts
                .iter()
                .map(|(n, touched, ok)| {
                    (
                        n.clone(),
                        ContactCount {
                            trials: *touched,
                            successes: *ok,
                        },
                    )
                })
                .collect(),
            failures: b
                .failures
                .iter()
                .map(|f| FailureResult {
                    value: f.value,
                    seed: f.seed,
                    outcome: f.outcome,
                    reason: f.reason.clone(),
                })
                .collect(),
        }
    }
}

//! What runs and sweeps report to tools (`--format json`); `ebt curve` reads a
//! [`SweepResult`] back with the same types.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::run::{Outcome, Report};
use crate::runtime::RuntimeKind;

/// One run, as `ebt run --format json` prints it.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    /// `success`, `failure` or `timeout`.
    pub outcome: Outcome,
    /// Why, in words.
    pub reason: String,
    /// Simulated seconds.
    pub sim_time: f64,
    /// Ticks of the tree.
    pub ticks: u64,
    /// The end effector's final position (m).
    pub final_position: [f64; 3],
    /// The largest sensed force norm (N).
    pub max_force: f64,
    /// The referee's measurement, where the world has a goal.
    pub goal: Option<GoalSummary>,
    /// Each contact monitor: when its pair first touched (s), or null.
    pub contacts: BTreeMap<String, Option<f64>>,
    /// The runtime's name.
    pub runtime: &'static str,
    /// The seed of the world's random values.
    pub seed: u64,
}

/// The goal's verdict in a [`RunSummary`].
#[derive(Clone, Debug, Serialize)]
pub struct GoalSummary {
    /// How deep the target went (m).
    pub depth: f64,
    /// How far off the axis (m).
    pub radial: f64,
    /// Whether both are within the goal's bounds.
    pub met: bool,
}

impl RunSummary {
    /// Summarises `report` of a run on `runtime` with world seed `seed`.
    pub fn new(report: &Report, runtime: RuntimeKind, seed: u64) -> RunSummary {
        let p = report.final_position;
        // Times are whole ticks or controller steps; nanoseconds drop the float noise
        // (`6.6000000000000005`) without losing a step.
        let time = |t: f64| (t * 1e9).round() / 1e9;
        RunSummary {
            outcome: report.outcome,
            reason: report.reason.clone(),
            sim_time: time(report.sim_time),
            ticks: report.ticks,
            final_position: [p.x, p.y, p.z],
            max_force: report.max_force,
            goal: report.goal.map(|v| GoalSummary {
                depth: v.depth,
                radial: v.radial,
                met: v.met,
            }),
            contacts: report
                .contacts
                .iter()
                .map(|(n, t)| (n.clone(), t.map(time)))
                .collect(),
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
    /// In a shard's partial result: which shard, of which sweep.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<ShardInfo>,
}

/// Which part of which sweep a partial result holds (`ebt sweep --shard I/N`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct ShardInfo {
    /// This shard: it ran the trials whose global index k has k mod `count` = `index`.
    pub index: u64,
    /// How many shards the sweep has.
    pub count: u64,
    /// A hash of the skill files' contents (the entry file and those it uses).
    pub file_hash: String,
    /// A hash of the world file's contents and the overrides.
    pub world_hash: String,
    /// The shard-local trial indices done, as `[from, to)` ranges: all of them once the
    /// shard has finished, fewer in a checkpoint of an interrupted one.
    #[serde(default)]
    pub done: Vec<[u64; 2]>,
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
    pub timeouts: usize,
    /// Of the time-outs, those that ended early at a fixed point (`ebt_sim::run`).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub at_rest: usize,
    /// Per contact monitor: trials in which the pair touched, and how many of those succeeded.
    #[serde(default)]
    pub contacts: BTreeMap<String, ContactCount>,
    /// The trials that did not succeed, replayable: those with the lowest trial
    /// indices, at most 1000.
    #[serde(default)]
    pub failures: Vec<FailureResult>,
    /// Failures left out of `failures`.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub failures_omitted: usize,
}

/// A contact monitor's counts in one bin.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ContactCount {
    /// Trials in which the pair touched.
    pub trials: usize,
    /// Of those, trials that succeeded.
    pub successes: usize,
}

/// A trial that did not succeed: `ebt run --seed SEED --set KEY=VALUE` replays it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FailureResult {
    /// The varied value.
    pub value: f64,
    /// The world's seed; a JSON string, since common JSON readers round integers above 2^53.
    #[serde(with = "seed_text")]
    pub seed: u64,
    /// `failure` or `timeout`.
    pub outcome: Outcome,
    /// Why.
    pub reason: String,
    /// Its global trial index (bin * trials + index in the bin), in a shard's
    /// partial result only: merging orders failures by it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trial: Option<u64>,
}

fn is_zero(n: &usize) -> bool {
    *n == 0
}

/// A 64-bit seed as a JSON string (JavaScript, jq and Python's float-based readers
/// round integers above 2^53, and a rounded seed replays another run); read back
/// from a string or, as older files have it, a number.
mod seed_text {
    use serde::{Deserialize, Deserializer, Serializer};

    pub(super) fn serialize<S: Serializer>(seed: &u64, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(seed)
    }

    #[derive(Deserialize)]
    #[serde(untagged)]
    enum Written {
        Number(u64),
        Text(String),
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
        match Written::deserialize(d)? {
            Written::Number(n) => Ok(n),
            Written::Text(t) => t.parse().map_err(serde::de::Error::custom),
        }
    }
}

//! A sweep's result, as `ebt sweep --format json` prints it and `ebt curve`,
//! `ebt map` and `ebt merge` read it back. One varied key keeps the published
//! shape (`key`, `bins` with `from`/`to`, failures with `value`); two or more are
//! a grid (`keys`, `cells` with `bins: {KEY: [from, to]}`, failures with `values`).
//! The JSON shapes live in `sweep_json.rs`.

use std::collections::BTreeMap;

use crate::record::Record;
use crate::run::Outcome;

/// A sweep over one key or a grid of several.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepResult {
    /// The varied world keys, in `--vary` order (empty only in files that predate the field).
    pub keys: Vec<String>,
    /// The skill file, as given.
    pub file: String,
    /// The world file, as given.
    pub world: String,
    /// The sweep's seed.
    pub seed: u64,
    /// Trials per cell.
    pub trials: usize,
    /// The cells, the first key's bins varying slowest.
    pub cells: Vec<CellResult>,
    /// In a shard's partial result: which shard, of which sweep.
    pub shard: Option<ShardInfo>,
}

/// Which part of which sweep a partial result holds (`ebt sweep --shard I/N`).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ShardInfo {
    /// This shard: it ran the trials whose global index k has k mod `count` = `index`.
    pub index: u64,
    /// How many shards the sweep has.
    pub count: u64,
    /// A hash of the skill files' contents (the entry file and those it uses).
    pub file_hash: String,
    /// A hash of the world file's contents.
    pub world_hash: String,
    /// The shard-local trial indices done, as `[from, to)` ranges: all of them once the
    /// shard has finished, fewer in a checkpoint of an interrupted one.
    #[serde(default)]
    pub done: Vec<[u64; 2]>,
    /// The rest of what can change an outcome (absent in files of older versions,
    /// which cannot be verified).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub identity: Option<SweepIdentity>,
    /// What each of its trials gave: the counts are recomputed from it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub record: Option<Record>,
}

/// What a shard records of its sweep besides the fields every result has (keys,
/// seed, trials) and the content hashes of [`ShardInfo`].
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepIdentity {
    /// The version of ebt that ran it.
    pub ebt: String,
    /// The root skill.
    pub skill: String,
    /// The `--set` overrides, in order.
    pub sets: Vec<String>,
    /// Each varied key's bin edges (SI), in `--vary` order.
    pub bins: Vec<Vec<f64>>,
    /// `--max-time` in seconds, if given (else the world's `robot.max_time`).
    pub max_time: Option<f64>,
    /// The runtime's name (`--runtime`).
    pub runtime: String,
    /// Whether a trial at a fixed point or a cycle ends early (`--no-early-end` turns it off).
    pub early_end: bool,
}

/// One cell of a [`SweepResult`]: a bin of each varied key.
#[derive(Clone, Debug, PartialEq)]
pub struct CellResult {
    /// Per key, the bin `[from, to)`.
    pub bounds: Vec<[f64; 2]>,
    /// Trials run.
    pub trials: usize,
    /// Trials that succeeded (root and goal).
    pub successes: usize,
    /// Trials that timed out.
    pub timeouts: usize,
    /// Of the time-outs, those that ended early at a fixed point or a cycle (`ebt_sim::run`).
    pub at_rest: usize,
    /// Per contact monitor: trials in which the pair touched, and how many of those succeeded.
    pub contacts: BTreeMap<String, ContactCount>,
    /// The trials that did not succeed, replayable: those with the lowest trial
    /// indices, at most [`FAILURES_KEPT`](crate::FAILURES_KEPT).
    pub failures: Vec<FailureResult>,
    /// Failures left out of `failures`.
    pub failures_omitted: usize,
}

impl CellResult {
    /// A cell with no trial counted.
    pub fn empty(bounds: Vec<[f64; 2]>) -> CellResult {
        CellResult {
            bounds,
            trials: 0,
            successes: 0,
            timeouts: 0,
            at_rest: 0,
            contacts: BTreeMap::new(),
            failures: Vec::new(),
            failures_omitted: 0,
        }
    }
}

/// A contact monitor's counts in one cell.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct ContactCount {
    /// Trials in which the pair touched.
    pub trials: usize,
    /// Of those, trials that succeeded.
    pub successes: usize,
}

/// A trial that did not succeed: `ebt run --seed SEED --set KEY=VALUE...` replays it.
#[derive(Clone, Debug, PartialEq)]
pub struct FailureResult {
    /// The varied values, one per key.
    pub values: Vec<f64>,
    /// The world's seed.
    pub seed: u64,
    /// `failure` or `timeout`.
    pub outcome: Outcome,
    /// Why.
    pub reason: String,
    /// Its global trial index (cell * trials + index in the cell), in a shard's
    /// partial result only: merging orders failures by it.
    pub trial: Option<u64>,
}

//! What each trial of a shard gave, in shard-local order: the record a shard's
//! counts are recomputed from when it is merged or resumed, so that they are
//! never taken on trust. One letter per trial and per contact monitor, stored as
//! runs (`runs.rs`): its size follows the runs of equal outcomes, not the trial count.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::done::Done;
use crate::run::{Outcome, Report};
use crate::runs::Runs;

/// A trial not run (yet).
pub(crate) const NOT_RUN: u8 = b'.';
/// A success.
pub(crate) const SUCCESS: u8 = b'S';
/// A failure.
pub(crate) const FAILURE: u8 = b'F';
/// A time-out simulated to its end.
pub(crate) const TIMEOUT: u8 = b'T';
/// A time-out that ended early at a fixed point or a cycle.
pub(crate) const AT_REST: u8 = b'R';

/// Per shard-local trial: its outcome and, per contact monitor, whether the pair touched.
///
/// In a shard's JSON: `{"outcomes": ["3S", "T", "96."], "touched": {NAME: ["2.", "1", "97."]}}`.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Record {
    /// `.` not run, `S` success, `F` failure, `T` time-out, `R` time-out ended at rest.
    pub(crate) outcomes: Runs,
    /// Per contact monitor: `.` not run, `1` the pair touched, `0` it did not.
    #[serde(default)]
    pub(crate) touched: BTreeMap<String, Runs>,
}

impl Record {
    /// No trial of a shard of `len` trials run yet.
    pub(crate) fn new(len: u64) -> Record {
        Record {
            outcomes: Runs::filled(len, NOT_RUN),
            touched: BTreeMap::new(),
        }
    }

    /// How many trials the record covers.
    pub(crate) fn len(&self) -> u64 {
        self.outcomes.len()
    }

    /// Records what shard-local trial `j` gave.
    pub(crate) fn set(&mut self, j: u64, report: &Report) {
        let len = self.outcomes.len();
        if j >= len {
            return;
        }
        let letter = match report.outcome {
            Outcome::Success => SUCCESS,
            Outcome::Failure => FAILURE,
            Outcome::Timeout if report.at_rest_from.is_some() => AT_REST,
            Outcome::Timeout => TIMEOUT,
        };
        self.outcomes.set(j, letter);
        for (name, when) in &report.contacts {
            let column =
                (self.touched.entry(name.clone())).or_insert_with(|| Runs::filled(len, NOT_RUN));
            column.set(j, if when.is_some() { b'1' } else { b'0' });
        }
    }

    /// The trials it records as run.
    pub(crate) fn done(&self) -> Done {
        let mut done = Done::default();
        for (from, to, o) in self.outcomes.spans() {
            if o != NOT_RUN {
                done.push(from, to);
            }
        }
        done
    }
}

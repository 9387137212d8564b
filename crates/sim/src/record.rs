//! What each trial of a shard gave, in shard-local order: the record a shard's
//! counts are recomputed from when it is merged or resumed, so that they are
//! never taken on trust. One byte per trial and per contact monitor.

use std::collections::BTreeMap;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::done::Done;
use crate::run::{Outcome, Report};

/// A trial not run (yet).
pub(crate) const NOT_RUN: u8 = b'.';
/// A success.
pub(crate) const SUCCESS: u8 = b'S';
/// A failure.
pub(crate) const FAILURE: u8 = b'F';
/// A time-out simulated to its end.
pub(crate) const TIMEOUT: u8 = b'T';
/// A time-out that ended early at a fixed point.
pub(crate) const AT_REST: u8 = b'R';

/// Per shard-local trial: its outcome and, per contact monitor, whether the pair touched.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Record {
    /// `.` not run, `S` success, `F` failure, `T` time-out, `R` time-out ended at rest.
    pub(crate) outcomes: Vec<u8>,
    /// Per contact monitor: `.` not run, `1` the pair touched, `0` it did not.
    pub(crate) touched: BTreeMap<String, Vec<u8>>,
}

impl Record {
    /// No trial of a shard of `len` trials run yet.
    pub(crate) fn new(len: usize) -> Record {
        Record {
            outcomes: vec![NOT_RUN; len],
            touched: BTreeMap::new(),
        }
    }

    /// How many trials the record covers.
    pub(crate) fn len(&self) -> usize {
        self.outcomes.len()
    }

    /// Records what shard-local trial `j` gave.
    pub(crate) fn set(&mut self, j: usize, report: &Report) {
        let len = self.outcomes.len();
        let Some(slot) = self.outcomes.get_mut(j) else {
            return;
        };
        *slot = match report.outcome {
            Outcome::Success => SUCCESS,
            Outcome::Failure => FAILURE,
            Outcome::Timeout if report.at_rest_from.is_some() => AT_REST,
            Outcome::Timeout => TIMEOUT,
        };
        for (name, when) in &report.contacts {
            if !self.touched.contains_key(name) {
                self.touched.insert(name.clone(), vec![NOT_RUN; len]);
            }
            if let Some(column) = self.touched.get_mut(name) {
                column[j] = if when.is_some() { b'1' } else { b'0' };
            }
        }
    }

    /// The trials it records as run.
    pub(crate) fn done(&self) -> Done {
        let mut done = Done::default();
        for (j, &o) in self.outcomes.iter().enumerate() {
            if o != NOT_RUN {
                done.insert(j as u64);
            }
        }
        done
    }
}

/// The record in a shard's JSON: `{"outcomes": "STTR.", "touched": {NAME: "0110."}}`.
#[derive(Serialize, Deserialize)]
struct RecordJson {
    outcomes: String,
    #[serde(default)]
    touched: BTreeMap<String, String>,
}

/// Bytes the record wrote as text (or read from it): text again.
fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

impl Serialize for Record {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        RecordJson {
            outcomes: text(&self.outcomes),
            touched: (self.touched.iter())
                .map(|(name, column)| (name.clone(), text(column)))
                .collect(),
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Record {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let j = RecordJson::deserialize(d)?;
        Ok(Record {
            outcomes: j.outcomes.into_bytes(),
            touched: (j.touched.into_iter())
                .map(|(name, column)| (name, column.into_bytes()))
                .collect(),
        })
    }
}

//! Counting trials into bins as they finish, in any order, in memory that does not
//! grow with the trial count: counts, contact counts, and the failures with the
//! lowest trial indices (capped): any split of the trials, merged, gives the same.

use std::collections::BTreeMap;

use crate::reports::{BinResult, FailureResult};
use crate::run::{Outcome, Report};

/// Failures kept per bin; the rest are counted in `failures_omitted`.
pub const FAILURES_KEPT: usize = 1000;

/// One finished trial, for counting.
pub(crate) struct Trial<'r> {
    /// Its global index: bin * trials + its index in the bin.
    pub(crate) index: u64,
    pub(crate) bin: usize,
    pub(crate) value: f64,
    pub(crate) seed: u64,
    pub(crate) report: &'r Report,
}

/// Per-bin counts of some trials.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tally {
    pub(crate) bins: Vec<BinResult>,
}

impl Tally {
    /// No trial counted yet, over the bins of `edges`.
    pub(crate) fn new(edges: &[f64]) -> Tally {
        Tally {
            bins: edges
                .windows(2)
                .map(|w| BinResult {
                    from: w[0],
                    to: w[1],
                    trials: 0,
                    successes: 0,
                    timeouts: 0,
                    at_rest: 0,
                    contacts: BTreeMap::new(),
                    failures: Vec::new(),
                    failures_omitted: 0,
                })
                .collect(),
        }
    }

    /// Counting on from a checkpoint's bins.
    pub(crate) fn resume(bins: Vec<BinResult>) -> Tally {
        Tally { bins }
    }

    /// The bins as counted so far, failures in trial order with their indices.
    pub(crate) fn snapshot(&self) -> Vec<BinResult> {
        self.clone().finish(true)
    }

    pub(crate) fn add(&mut self, t: &Trial) {
        let bin = &mut self.bins[t.bin];
        let r = t.report;
        let ok = r.outcome == Outcome::Success;
        bin.trials += 1;
        bin.successes += usize::from(ok);
        bin.timeouts += usize::from(r.outcome == Outcome::Timeout);
        bin.at_rest += usize::from(r.at_rest_from.is_some());
        if !ok {
            bin.failures.push(FailureResult {
                value: t.value,
                seed: t.seed,
                outcome: r.outcome,
                reason: r.reason.clone(),
                trial: Some(t.index),
            });
            cap(bin);
        }
        for (name, when) in &r.contacts {
            let count = bin.contacts.entry(name.clone()).or_default();
            if when.is_some() {
                count.trials += 1;
                count.successes += usize::from(ok);
            }
        }
    }

    /// The bins, failures in trial order; `keep_index` keeps each failure's trial
    /// index (a shard's partial result needs it to be merged).
    pub(crate) fn finish(mut self, keep_index: bool) -> Vec<BinResult> {
        cap_final(&mut self.bins);
        for b in &mut self.bins {
            if !keep_index {
                b.failures.iter_mut().for_each(|f| f.trial = None);
            }
        }
        self.bins
    }
}

/// Keeps the failures with the lowest trial indices: the same ones whatever the order
/// trials finish in, or the shards they ran in.
fn cap(bin: &mut BinResult) {
    if bin.failures.len() > 2 * FAILURES_KEPT {
        bin.failures.sort_by_key(|f| f.trial);
        bin.failures_omitted += bin.failures.len() - FAILURES_KEPT;
        bin.failures.truncate(FAILURES_KEPT);
    }
}

/// The final cap, once every trial is counted.
pub(crate) fn cap_final(bins: &mut [BinResult]) {
    for b in bins {
        b.failures.sort_by_key(|f| f.trial);
        if b.failures.len() > FAILURES_KEPT {
            b.failures_omitted += b.failures.len() - FAILURES_KEPT;
            b.failures.truncate(FAILURES_KEPT);
        }
    }
}

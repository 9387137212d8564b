//! Counting trials into cells as they finish, in any order, in memory that does not
//! grow with the trial count: counts, contact counts, and the failures with the
//! lowest trial indices (capped): any split of the trials, merged, gives the same.

use crate::run::{Outcome, Report};
use crate::sweep_result::{CellResult, FailureResult};

/// Failures kept per bin; the rest are counted in `failures_omitted`.
pub const FAILURES_KEPT: usize = 1000;

/// One finished trial of a sweep: what it was given and how it went.
pub struct Trial<'r> {
    /// Its global index: cell * trials + its index in the cell.
    pub index: u64,
    /// Its cell (its bin, for one key), from 0.
    pub cell: usize,
    /// Its drawn value of each varied key, in SI, in the order of the axes.
    pub values: Vec<f64>,
    /// The seed of its world's random values: `ebt run --seed` replays it.
    pub seed: u64,
    /// How its run went.
    pub report: &'r Report,
}

/// Per-cell counts of some trials.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tally {
    pub(crate) cells: Vec<CellResult>,
}

impl Tally {
    /// No trial counted yet, over cells with these bounds.
    pub(crate) fn new(bounds: Vec<Vec<[f64; 2]>>) -> Tally {
        Tally {
            cells: bounds.into_iter().map(CellResult::empty).collect(),
        }
    }

    /// Counting on from a checkpoint's cells.
    pub(crate) fn resume(cells: Vec<CellResult>) -> Tally {
        Tally { cells }
    }

    /// The cells as counted so far, failures in trial order with their indices.
    pub(crate) fn snapshot(&self) -> Vec<CellResult> {
        self.clone().finish(true)
    }

    pub(crate) fn add(&mut self, t: &Trial) {
        let bin = &mut self.cells[t.cell];
        let r = t.report;
        let ok = r.outcome == Outcome::Success;
        bin.trials += 1;
        bin.successes += usize::from(ok);
        bin.timeouts += usize::from(r.outcome == Outcome::Timeout);
        bin.at_rest += usize::from(r.at_rest_from.is_some());
        if !ok {
            bin.failures.push(FailureResult {
                values: t.values.clone(),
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

    /// The cells, failures in trial order; `keep_index` keeps each failure's trial
    /// index (a shard's partial result needs it to be merged).
    pub(crate) fn finish(mut self, keep_index: bool) -> Vec<CellResult> {
        cap_final(&mut self.cells);
        for b in &mut self.cells {
            if !keep_index {
                b.failures.iter_mut().for_each(|f| f.trial = None);
            }
        }
        self.cells
    }
}

/// Keeps the failures with the lowest trial indices: the same ones whatever the order
/// trials finish in, or the shards they ran in.
fn cap(bin: &mut CellResult) {
    if bin.failures.len() > 2 * FAILURES_KEPT {
        bin.failures.sort_by_key(|f| f.trial);
        bin.failures_omitted += bin.failures.len() - FAILURES_KEPT;
        bin.failures.truncate(FAILURES_KEPT);
    }
}

/// The final cap, once every trial is counted.
pub(crate) fn cap_final(bins: &mut [CellResult]) {
    for b in bins {
        b.failures.sort_by_key(|f| f.trial);
        if b.failures.len() > FAILURES_KEPT {
            b.failures_omitted += b.failures.len() - FAILURES_KEPT;
            b.failures.truncate(FAILURES_KEPT);
        }
    }
}

//! A shard's partial result checked against itself: its counts and its failures
//! recomputed from its trials' outcomes, its `done` ranges against the trials
//! those record. What cannot be proven is refused (`merge`) or run again (`--resume`).

use crate::done::Done;
use crate::record::{AT_REST, FAILURE, NOT_RUN, Record, SUCCESS, TIMEOUT};
use crate::run::Outcome;
use crate::shard::Shard;
use crate::sweep::{Axis, cell_bounds, trial_seed, trial_values};
use crate::sweep_result::{CellResult, SweepResult};
use crate::tally::FAILURES_KEPT;
use crate::untrusted::{CellName, Count, Untrusted};

/// A partial result whose counts its record proves.
pub(crate) struct Verified<'a> {
    /// Its shard.
    pub(crate) shard: Shard,
    /// What its trials gave.
    pub(crate) record: &'a Record,
}

/// Checks a shard's result against its own record: the shape (shard, cells, the
/// record's length and letters), then every cell's counts and failures. Its
/// `done` ranges are left to [`check_done`]. The caller has checked that the
/// result has a shard, an identity and a record.
pub(crate) fn verify(r: &SweepResult) -> Result<Verified<'_>, Untrusted> {
    let info = r.shard.as_ref().ok_or(Untrusted::Unverifiable)?;
    let (Some(id), Some(record)) = (&info.identity, &info.record) else {
        return Err(Untrusted::Unverifiable);
    };
    let shard = Shard {
        index: info.index,
        count: info.count,
    };
    if shard.index >= shard.count {
        return Err(Untrusted::ShardIndex(shard));
    }
    if r.trials == 0 {
        return Err(Untrusted::NoTrials);
    }
    check_cells(r, &id.bins)?;
    let total = (r.cells.len() as u64)
        .checked_mul(r.trials as u64)
        .ok_or(Untrusted::Overflow)?;
    let len = shard.len(total);
    if record.len() != len {
        return Err(Untrusted::RecordLength {
            has: record.len(),
            shard,
            len,
        });
    }
    check_letters(record, shard)?;
    let v = Verified { shard, record };
    let recounted = recount(r, &v);
    let grid = r.keys.len() != 1;
    for (index, (cell, again)) in r.cells.iter().zip(&recounted).enumerate() {
        let name = CellName { index, grid };
        possible(name, cell, r.trials)?;
        same_counts(name, cell, &again.counts)?;
        failures(r, index, name, again)?;
    }
    Ok(v)
}

/// The cells are the grid of the keys' bins, one count set each.
fn check_cells(r: &SweepResult, bins: &[Vec<f64>]) -> Result<(), Untrusted> {
    let ok_edges = bins.len() == r.keys.len()
        && bins
            .iter()
            .all(|e| e.len() >= 2 && e.windows(2).all(|w| w[0] < w[1]));
    if !ok_edges {
        return Err(Untrusted::Cells);
    }
    let axes: Vec<Axis> = (r.keys.iter().zip(bins))
        .map(|(key, edges)| Axis {
            key: key.clone(),
            edges: edges.clone(),
        })
        .collect();
    // Bounded by the file's size: a grid of more cells than the file holds is refused unbuilt.
    let cells: u64 = bins
        .iter()
        .try_fold(1u64, |n, e| n.checked_mul(e.len() as u64 - 1))
        .ok_or(Untrusted::Cells)?;
    if cells != r.cells.len() as u64
        || !r
            .cells
            .iter()
            .map(|c| &c.bounds)
            .eq(cell_bounds(&axes).iter())
    {
        return Err(Untrusted::Cells);
    }
    Ok(())
}

/// Every outcome is a letter of the record, and every contact column has a digit
/// exactly where a trial ran.
fn check_letters(record: &Record, shard: Shard) -> Result<(), Untrusted> {
    if let Some((j, _, byte)) = (record.outcomes.spans())
        .find(|(_, _, o)| ![NOT_RUN, SUCCESS, FAILURE, TIMEOUT, AT_REST].contains(o))
    {
        return Err(Untrusted::BadOutcome {
            trial: shard.nth(j),
            byte,
        });
    }
    for (name, column) in &record.touched {
        let bad = |trial| Untrusted::BadContact {
            name: name.clone(),
            trial,
        };
        if column.len() != record.len() {
            return Err(bad(None));
        }
        if let Some((j, ..)) = column.zip(&record.outcomes).find(|&(_, _, c, o)| match c {
            NOT_RUN => o != NOT_RUN,
            b'0' | b'1' => o == NOT_RUN,
            _ => true,
        }) {
            return Err(bad(Some(shard.nth(j))));
        }
    }
    Ok(())
}

/// A cell as the record gives it.
struct Recounted {
    /// Its counts (no failures listed).
    counts: CellResult,
    /// Its unsuccessful trials.
    unsuccessful: usize,
    /// The first [`FAILURES_KEPT`] of them: global index and outcome.
    lowest: Vec<(u64, u8)>,
}

/// Each cell as the record gives it, run by run: the work follows the record's
/// runs and cells, not its trial count.
fn recount(r: &SweepResult, v: &Verified) -> Vec<Recounted> {
    let mut cells: Vec<Recounted> = (r.cells.iter())
        .map(|c| Recounted {
            counts: CellResult::empty(c.bounds.clone()),
            unsuccessful: 0,
            lowest: Vec::new(),
        })
        .collect();
    let per_cell = r.trials as u64;
    for (from, to, o) in v.record.outcomes.spans().filter(|s| s.2 != NOT_RUN) {
        for_cells(v.shard, per_cell, from, to, |c, a, b| {
            let Some(again) = cells.get_mut(c) else {
                return;
            };
            let n = (b - a) as usize;
            let ok = o == SUCCESS;
            if !ok {
                again.unsuccessful += n;
                let room = FAILURES_KEPT.saturating_sub(again.lowest.len()) as u64;
                again
                    .lowest
                    .extend((a..b.min(a + room)).map(|j| (v.shard.nth(j), o)));
            }
            let cell = &mut again.counts;
            cell.trials += n;
            cell.successes += if ok { n } else { 0 };
            cell.timeouts += if o == TIMEOUT || o == AT_REST { n } else { 0 };
            cell.at_rest += if o == AT_REST { n } else { 0 };
        });
    }
    for (name, column) in &v.record.touched {
        for again in &mut cells {
            if again.counts.trials > 0 {
                again.counts.contacts.entry(name.clone()).or_default();
            }
        }
        for (from, to, touched, o) in column.zip(&v.record.outcomes) {
            if touched != b'1' {
                continue;
            }
            for_cells(v.shard, per_cell, from, to, |c, a, b| {
                if let Some(count) = cells
                    .get_mut(c)
                    .and_then(|again| again.counts.contacts.get_mut(name))
                {
                    count.trials += (b - a) as usize;
                    count.successes += if o == SUCCESS { (b - a) as usize } else { 0 };
                }
            });
        }
    }
    cells
}

/// Splits the shard-local trials `from..to` by the cell each is in: `f(cell, a, b)`
/// for each piece `a..b`, in order.
fn for_cells(shard: Shard, per_cell: u64, from: u64, to: u64, mut f: impl FnMut(usize, u64, u64)) {
    let mut j = from;
    while j < to {
        let cell = shard.nth(j) / per_cell;
        // The first trial of the shard in the next cell.
        let next = ((cell + 1) * per_cell)
            .saturating_sub(shard.index)
            .div_ceil(shard.count);
        let b = next.clamp(j + 1, to);
        f(cell as usize, j, b);
        j = b;
    }
}

/// Refuses a count larger than what it is part of.
fn possible(cell: CellName, c: &CellResult, per_cell: usize) -> Result<(), Untrusted> {
    if c.trials > per_cell {
        return Err(Untrusted::TooManyTrials {
            cell,
            trials: c.trials,
            per_cell,
        });
    }
    let unsuccessful = c.trials.saturating_sub(c.successes);
    let mut parts = vec![
        (Count::Successes, c.successes, Count::Trials, c.trials),
        (
            Count::Timeouts,
            c.timeouts,
            Count::Unsuccessful,
            unsuccessful,
        ),
        (Count::AtRest, c.at_rest, Count::Timeouts, c.timeouts),
    ];
    for (m, n) in &c.contacts {
        let touched = Count::Touched(m.clone());
        let wins = Count::TouchedSuccesses(m.clone());
        parts.push((touched.clone(), n.trials, Count::Trials, c.trials));
        parts.push((wins.clone(), n.successes, touched, n.trials));
        parts.push((wins, n.successes, Count::Successes, c.successes));
    }
    match parts.into_iter().find(|(_, n, _, of)| n > of) {
        Some((count, n, among, of)) => Err(Untrusted::Impossible {
            cell,
            count,
            n,
            among,
            of,
        }),
        None => Ok(()),
    }
}

/// Refuses counts other than those the outcomes give.
fn same_counts(cell: CellName, c: &CellResult, again: &CellResult) -> Result<(), Untrusted> {
    let mut pairs = vec![
        (Count::Trials, c.trials, again.trials),
        (Count::Successes, c.successes, again.successes),
        (Count::Timeouts, c.timeouts, again.timeouts),
        (Count::AtRest, c.at_rest, again.at_rest),
    ];
    if let Some(name) = (c.contacts.keys())
        .zip(again.contacts.keys())
        .find(|(a, b)| a != b)
        .map(|(a, _)| a)
        .or_else(|| c.contacts.keys().nth(again.contacts.len()))
        .or_else(|| again.contacts.keys().nth(c.contacts.len()))
    {
        return Err(Untrusted::Monitor {
            cell,
            name: name.clone(),
        });
    }
    for ((name, a), b) in c.contacts.iter().zip(again.contacts.values()) {
        pairs.push((Count::Touched(name.clone()), a.trials, b.trials));
        pairs.push((
            Count::TouchedSuccesses(name.clone()),
            a.successes,
            b.successes,
        ));
    }
    match pairs.into_iter().find(|(_, a, b)| a != b) {
        Some((count, stored, recounted)) => Err(Untrusted::Recount {
            cell,
            count,
            stored,
            recounted,
        }),
        None => Ok(()),
    }
}

/// Refuses failures other than the cell's unsuccessful trials with the lowest
/// indices (at most [`FAILURES_KEPT`]), each with its outcome, seed and values.
fn failures(
    r: &SweepResult,
    index: usize,
    cell: CellName,
    again: &Recounted,
) -> Result<(), Untrusted> {
    let c = &r.cells[index];
    let first = index as u64 * r.trials as u64;
    let kept = again.lowest.len();
    if c.failures.len() != kept || c.failures_omitted != again.unsuccessful - kept {
        return Err(Untrusted::FailureCount {
            cell,
            listed: c.failures.len(),
            omitted: c.failures_omitted,
            unsuccessful: again.unsuccessful,
        });
    }
    for (f, &(k, o)) in c.failures.iter().zip(&again.lowest) {
        if f.trial != Some(k) {
            return Err(Untrusted::FailureTrial {
                cell,
                listed: f.trial,
                want: k,
            });
        }
        let outcome = if o == FAILURE {
            Outcome::Failure
        } else {
            Outcome::Timeout
        };
        let (values, seed) =
            trial_values(&c.bounds, trial_seed(r.seed, index, (k - first) as usize));
        let field = |field, listed: String, want: String| Untrusted::FailureField {
            trial: k,
            field,
            listed,
            want,
        };
        if f.outcome != outcome {
            return Err(field(
                "outcome",
                f.outcome.name().into(),
                outcome.name().into(),
            ));
        }
        if f.seed != seed {
            return Err(field("seed", f.seed.to_string(), seed.to_string()));
        }
        if f.values != values {
            return Err(field(
                "values",
                format!("{:?}", f.values),
                format!("{values:?}"),
            ));
        }
    }
    Ok(())
}

/// Refuses `done` ranges other than the trials the record has: a range widened by
/// hand claims trials that never ran.
pub(crate) fn check_done(r: &SweepResult, v: &Verified) -> Result<(), Untrusted> {
    let claimed = r.shard.as_ref().map(|s| s.done.clone()).unwrap_or_default();
    let claimed = Done::from_ranges(claimed).ok_or(Untrusted::DoneRanges)?;
    let recorded = v.record.done();
    if claimed != recorded {
        return Err(Untrusted::DoneClaim {
            claimed: claimed.len(),
            recorded: recorded.len(),
        });
    }
    Ok(())
}

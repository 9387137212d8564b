//! Shards put back together: each part verified against its own record, all of
//! them of one sweep, each once and complete, summed into exactly the whole's result.

use std::collections::BTreeMap;
use std::fmt;

use crate::identity::{Difference, difference, identified};
use crate::sweep_result::{CellResult, SweepResult};
use crate::tally::cap_final;
use crate::untrusted::Untrusted;
use crate::verify::{check_done, verify};

/// Missing shards listed by number; the rest are counted.
const MISSING_LISTED: usize = 10;

/// Why partial results do not merge into one sweep.
#[derive(Debug, Clone, PartialEq)]
pub enum MergeError {
    /// No part was given.
    NoParts,
    /// A part is a whole sweep, not a shard.
    NotAShard {
        /// The part, as named by the caller.
        part: String,
    },
    /// A part lacks what verifies it (an older ebt wrote it).
    Unverifiable {
        /// The part.
        part: String,
    },
    /// A part belongs to another sweep.
    Foreign {
        /// The part.
        part: String,
        /// The first part, which it is compared with.
        first: String,
        /// The field that differs, with the part's value and the first part's.
        difference: Difference,
    },
    /// A part's counts, failures or `done` ranges are not what its trials gave.
    Untrusted {
        /// The part.
        part: String,
        /// What is wrong.
        why: Untrusted,
    },
    /// Two parts are the same shard.
    Repeated {
        /// The shard's index.
        index: u64,
        /// The first part holding it.
        first: String,
        /// The second.
        again: String,
    },
    /// A shard was interrupted: its checkpoint lacks trials.
    Incomplete {
        /// The part.
        part: String,
        /// Trials it has.
        done: u64,
        /// Trials it should have.
        of: u64,
    },
    /// A part records other contact monitors than the first part with a trial.
    Monitors {
        /// The part.
        part: String,
        /// Its monitors.
        these: Vec<String>,
        /// The part it is compared with.
        first: String,
        /// That part's monitors.
        those: Vec<String>,
    },
    /// Shards are missing.
    Missing {
        /// The first of their indices.
        indices: Vec<u64>,
        /// How many more are missing.
        more: u64,
        /// Of how many.
        count: u64,
    },
}

/// Monitors as a message names them: `` `a` and `b` ``, or `(none)`.
fn monitors(names: &[String]) -> String {
    if names.is_empty() {
        return "(none)".into();
    }
    listed(&names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>())
}

/// `a`, `a and b`, `a, b and c`.
fn listed(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [one] => one.clone(),
        [init @ .., last] => format!("{} and {last}", init.join(", ")),
    }
}

impl fmt::Display for MergeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MergeError::NoParts => f.write_str("no shard to merge"),
            MergeError::NotAShard { part } => write!(
                f,
                "`{part}` is not a shard's result (write it with `ebt sweep --shard I/N`)"
            ),
            MergeError::Unverifiable { part } => write!(
                f,
                "`{part}` cannot be verified: it lacks the sweep's identity or its trials' outcomes (an older ebt wrote it); run the shard again"
            ),
            MergeError::Foreign {
                part,
                first,
                difference: d,
            } => write!(
                f,
                "`{part}` is a shard of another sweep: shard `{part}` was run with {} {}, shard `{first}` with {}",
                d.field, d.this, d.that
            ),
            MergeError::Untrusted { part, why } => write!(f, "`{part}`: {why}"),
            MergeError::Repeated {
                index,
                first,
                again,
            } => write!(f, "shard {index} is given twice: `{first}` and `{again}`"),
            MergeError::Incomplete { part, done, of } => write!(
                f,
                "`{part}` is an interrupted shard ({done} of {of} trials): finish it with `ebt sweep ... --resume {part}`"
            ),
            MergeError::Monitors {
                part,
                these,
                first,
                those,
            } => write!(
                f,
                "`{part}` records the contact monitors {}, but `{first}` records {}",
                monitors(these),
                monitors(those)
            ),
            MergeError::Missing {
                indices,
                more,
                count,
            } => {
                let mut items: Vec<String> = indices.iter().map(u64::to_string).collect();
                if *more > 0 {
                    items.push(format!("{more} more"));
                }
                let several = items.len() > 1 || *more > 0;
                let (s, verb) = if several { ("s", "are") } else { ("", "is") };
                write!(f, "shard{s} {} of {count} {verb} missing", listed(&items))
            }
        }
    }
}

impl std::error::Error for MergeError {}

/// The whole sweep from its shards' partial results, named for messages.
pub fn merge(parts: &[(String, SweepResult)]) -> Result<SweepResult, MergeError> {
    let Some((first_name, first)) = parts.first() else {
        return Err(MergeError::NoParts);
    };
    let mut seen: BTreeMap<u64, &String> = BTreeMap::new();
    let mut bins: Vec<CellResult> = (first.cells.iter())
        .map(|c| CellResult::empty(c.bounds.clone()))
        .collect();
    let mut count = 0;
    let mut with_trials: Option<(&String, Vec<String>)> = None;
    for (name, r) in parts {
        let shard = checked(name, r, (first_name, first))?;
        same_monitors(name, r, &mut with_trials)?;
        count = shard.count;
        if let Some(prev) = seen.insert(shard.index, name) {
            return Err(MergeError::Repeated {
                index: shard.index,
                first: prev.clone(),
                again: name.clone(),
            });
        }
        for (a, b) in bins.iter_mut().zip(&r.cells) {
            add_counts(a, b);
        }
    }
    missing(&seen, count)?;
    cap_final(&mut bins);
    for b in &mut bins {
        b.failures.iter_mut().for_each(|f| f.trial = None);
    }
    Ok(SweepResult {
        keys: first.keys.clone(),
        file: first.file.clone(),
        world: first.world.clone(),
        seed: first.seed,
        trials: first.trials,
        cells: bins,
        shard: None,
    })
}

/// One part checked: a shard, verifiable, of the first part's sweep, its counts
/// and `done` ranges proven by its record, complete.
fn checked(
    name: &str,
    r: &SweepResult,
    (first_name, first): (&str, &SweepResult),
) -> Result<crate::shard::Shard, MergeError> {
    let part = || name.to_owned();
    if r.shard.is_none() {
        return Err(MergeError::NotAShard { part: part() });
    }
    let has_record = r.shard.as_ref().is_some_and(|s| s.record.is_some());
    if !identified(r) || !has_record {
        return Err(MergeError::Unverifiable { part: part() });
    }
    if let Some(difference) = difference(r, first) {
        return Err(MergeError::Foreign {
            part: part(),
            first: first_name.to_owned(),
            difference,
        });
    }
    let untrusted = |why| MergeError::Untrusted { part: part(), why };
    let v = verify(r).map_err(untrusted)?;
    check_done(r, &v).map_err(untrusted)?;
    let done = v.record.done().len();
    if done != v.record.len() {
        return Err(MergeError::Incomplete {
            part: part(),
            done,
            of: v.record.len(),
        });
    }
    Ok(v.shard)
}

/// Refuses a part whose contact monitors are not those of the first part with
/// a trial (a shard without trials records none): a monitor dropped from one
/// part would silently lose its touches, a made-up one would be counted.
fn same_monitors<'a>(
    name: &'a String,
    r: &SweepResult,
    first: &mut Option<(&'a String, Vec<String>)>,
) -> Result<(), MergeError> {
    let Some(record) = r.shard.as_ref().and_then(|s| s.record.as_ref()) else {
        return Ok(());
    };
    if record.len() == 0 {
        return Ok(());
    }
    let these: Vec<String> = record.touched.keys().cloned().collect();
    match first {
        None => *first = Some((name, these)),
        Some((first, those)) if *those != these => {
            return Err(MergeError::Monitors {
                part: name.clone(),
                these,
                first: (*first).clone(),
                those: those.clone(),
            });
        }
        Some(_) => {}
    }
    Ok(())
}

/// Refuses a merge that lacks shards, naming the first few.
fn missing(seen: &BTreeMap<u64, &String>, count: u64) -> Result<(), MergeError> {
    let absent = count - seen.len() as u64;
    if absent == 0 {
        return Ok(());
    }
    // Every index seen is below the count: the first absent ones are among the
    // first `seen + MISSING_LISTED` indices.
    let indices: Vec<u64> = (0..count)
        .filter(|i| !seen.contains_key(i))
        .take(MISSING_LISTED)
        .collect();
    Err(MergeError::Missing {
        more: absent - indices.len() as u64,
        indices,
        count,
    })
}

/// Adds one shard's counts of a cell to the whole sweep's.
fn add_counts(a: &mut CellResult, b: &CellResult) {
    a.trials += b.trials;
    a.successes += b.successes;
    a.timeouts += b.timeouts;
    a.at_rest += b.at_rest;
    for (n, c) in &b.contacts {
        let e = a.contacts.entry(n.clone()).or_default();
        e.trials += c.trials;
        e.successes += c.successes;
    }
    a.failures.extend(b.failures.iter().cloned());
    a.failures_omitted += b.failures_omitted;
}

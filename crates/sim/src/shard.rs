//! Splitting a sweep over processes and putting it back together: shard I of N
//! runs the trials whose global index k has k mod N = I, each with the seed it has
//! in the whole sweep, and `merge` sums the parts into exactly the whole's result.

use std::fmt;

use crate::done::Done;
use crate::sweep_result::{CellResult, ShardInfo, SweepResult};
use crate::tally::cap_final;

/// One shard of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, from 0.
    pub index: u64,
    /// Of how many.
    pub count: u64,
}

impl Shard {
    /// The whole sweep.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// How many of the global indices `0..total` are this shard's.
    pub fn len(self, total: u64) -> u64 {
        total.saturating_sub(self.index).div_ceil(self.count)
    }

    /// Whether the shard has no trial of `0..total`.
    pub fn is_empty(self, total: u64) -> bool {
        self.len(total) == 0
    }

    /// The `j`-th global index of this shard.
    pub fn nth(self, j: u64) -> u64 {
        self.index + j * self.count
    }
}

/// A stable 64-bit FNV-1a hash of some texts, in hex: the same contents, the same hash.
pub fn content_hash<'a>(texts: impl IntoIterator<Item = &'a str>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for t in texts {
        for b in t.bytes().chain([0xff]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}

/// Why partial results do not merge into one sweep.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MergeError {
    /// A part is a whole sweep, not a shard.
    NotAShard {
        /// The part, as named by the caller.
        part: String,
    },
    /// A part belongs to another sweep: the field that differs.
    Foreign {
        /// The part.
        part: String,
        /// What differs from the first part.
        field: &'static str,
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
    /// Shards are missing.
    Missing {
        /// Their indices.
        indices: Vec<u64>,
        /// Of how many.
        count: u64,
    },
}

impl fmt::Display for MergeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MergeError::NotAShard { part } => {
                write!(
                    f,
                    "`{part}` is not a shard's result (write it with `ebt sweep --shard I/N`)"
                )
            }
            MergeError::Foreign { part, field } => write!(
                f,
                "`{part}` is a shard of another sweep: its {field} differs from the first part's"
            ),
            MergeError::Repeated {
                index,
                first,
                again,
            } => {
                write!(f, "shard {index} is given twice: `{first}` and `{again}`")
            }
            MergeError::Incomplete { part, done, of } => write!(
                f,
                "`{part}` is an interrupted shard ({done} of {of} trials): finish it with `ebt sweep ... --resume {part}`"
            ),
            MergeError::Missing { indices, count } => {
                let list: Vec<String> = indices.iter().map(u64::to_string).collect();
                write!(
                    f,
                    "shard{} {} of {count} missing",
                    if indices.len() == 1 { " is" } else { "s are" },
                    list.join(", ")
                )
            }
        }
    }
}

impl std::error::Error for MergeError {}

/// The whole sweep from its shards' partial results, named for messages.
pub fn merge(parts: &[(String, SweepResult)]) -> Result<SweepResult, MergeError> {
    let Some((first_name, first)) = parts.first() else {
        return Err(MergeError::Missing {
            indices: Vec::new(),
            count: 0,
        });
    };
    let lead = info(first_name, first)?;
    let mut seen: Vec<Option<&String>> = vec![None; lead.count as usize];
    let mut bins: Vec<CellResult> = first
        .cells
        .iter()
        .map(|c| CellResult::empty(c.bounds.clone()))
        .collect();
    for (name, r) in parts {
        let s = info(name, r)?;
        let foreign = |field| MergeError::Foreign {
            part: name.clone(),
            field,
        };
        if s.index >= s.count {
            return Err(foreign("shard index"));
        }
        if let Some(field) = differing_field((&lead, first), (&s, r)) {
            return Err(foreign(field));
        }
        check_complete(name, &s, r)?;
        match &mut seen[s.index as usize] {
            Some(prev) => {
                return Err(MergeError::Repeated {
                    index: s.index,
                    first: (*prev).clone(),
                    again: name.clone(),
                });
            }
            slot => *slot = Some(name),
        }
        for (a, b) in bins.iter_mut().zip(&r.cells) {
            add_counts(a, b);
        }
    }
    let missing: Vec<u64> = (0..lead.count)
        .filter(|&i| seen[i as usize].is_none())
        .collect();
    if !missing.is_empty() {
        return Err(MergeError::Missing {
            indices: missing,
            count: lead.count,
        });
    }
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

/// The shard a partial result says it is, or why it is not one.
fn info(name: &str, r: &SweepResult) -> Result<ShardInfo, MergeError> {
    r.shard.clone().ok_or_else(|| MergeError::NotAShard {
        part: name.to_owned(),
    })
}

/// The first field in which a part's sweep differs from the first part's, if any.
fn differing_field(
    (lead, first): (&ShardInfo, &SweepResult),
    (s, r): (&ShardInfo, &SweepResult),
) -> Option<&'static str> {
    let differs = [
        ("shard count", s.count != lead.count),
        (
            "skill files",
            s.file_hash != lead.file_hash || r.file != first.file,
        ),
        (
            "world",
            s.world_hash != lead.world_hash || r.world != first.world,
        ),
        ("varied keys", r.keys != first.keys),
        ("seed", r.seed != first.seed),
        ("trials per cell", r.trials != first.trials),
        (
            "bins",
            r.cells.len() != first.cells.len()
                || r.cells
                    .iter()
                    .zip(&first.cells)
                    .any(|(a, b)| a.bounds != b.bounds),
        ),
    ];
    differs
        .into_iter()
        .find(|(_, d)| *d)
        .map(|(field, _)| field)
}

/// Refuses a shard that did not finish every trial it owns.
fn check_complete(name: &str, s: &ShardInfo, r: &SweepResult) -> Result<(), MergeError> {
    let of = Shard {
        index: s.index,
        count: s.count,
    }
    .len((r.cells.len() as u64).saturating_mul(r.trials as u64));
    let done = Done::from_ranges(s.done.clone()).map_or(0, |d| d.len());
    if done != of || (of > 0 && s.done != [[0, of]]) {
        return Err(MergeError::Incomplete {
            part: name.to_owned(),
            done,
            of,
        });
    }
    Ok(())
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

/// The `ShardInfo` a shard's partial result carries.
pub fn shard_info(shard: Shard, file_hash: String, world_hash: String, done: &Done) -> ShardInfo {
    ShardInfo {
        index: shard.index,
        count: shard.count,
        file_hash,
        world_hash,
        done: done.ranges().to_vec(),
    }
}

//! Why a shard's partial result (or checkpoint) cannot be trusted: what it says
//! against what its trials' outcomes give.

use std::fmt;

use crate::shard::Shard;

/// A cell, named as its result names it: a bin of one key, a cell of a grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CellName {
    /// Its index, from 0.
    pub index: usize,
    /// Whether the sweep is a grid over several keys.
    pub grid: bool,
}

impl fmt::Display for CellName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = if self.grid { "cell" } else { "bin" };
        write!(f, "{what} {}", self.index)
    }
}

/// A count a cell keeps.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Count {
    /// Trials.
    Trials,
    /// Trials that did not succeed.
    Unsuccessful,
    /// Successes.
    Successes,
    /// Time-outs.
    Timeouts,
    /// Time-outs that ended early at rest.
    AtRest,
    /// Trials in which a contact monitor's pair touched.
    Touched(String),
    /// Successes among those.
    TouchedSuccesses(String),
}

impl Count {
    /// `n` of this, in words: `1 success`, `3 trials at rest`.
    fn of(&self, n: usize) -> String {
        let (one, many) = match self {
            Count::Trials => ("trial", "trials"),
            Count::Unsuccessful => ("trial that did not succeed", "trials that did not succeed"),
            Count::Successes => ("success", "successes"),
            Count::Timeouts => ("time-out", "time-outs"),
            Count::AtRest => ("time-out at rest", "time-outs at rest"),
            Count::Touched(m) => return format!("{n} {} in which `{m}` touched", trials(n)),
            Count::TouchedSuccesses(m) => {
                let s = if n == 1 { "success" } else { "successes" };
                return format!("{n} {s} in which `{m}` touched");
            }
        };
        format!("{n} {}", if n == 1 { one } else { many })
    }
}

fn trials(n: usize) -> &'static str {
    if n == 1 { "trial" } else { "trials" }
}

/// Why a shard's file cannot be trusted.
#[derive(Clone, Debug, PartialEq)]
pub enum Untrusted {
    /// It lacks the sweep's identity or its trials' outcomes (an older ebt wrote it).
    Unverifiable,
    /// Its shard index is not below its count.
    ShardIndex(Shard),
    /// It has no trials per bin.
    NoTrials,
    /// Its cells are not the grid of its keys and bins.
    Cells,
    /// Its cells times its trials overflow.
    Overflow,
    /// Its record covers another number of trials than its shard has.
    RecordLength {
        /// Trials the record covers.
        has: u64,
        /// The shard.
        shard: Shard,
        /// Trials the shard has.
        len: u64,
    },
    /// A trial's outcome is not one of the record's letters.
    BadOutcome {
        /// The trial (global index).
        trial: u64,
        /// What the record holds.
        byte: u8,
    },
    /// A contact monitor's column disagrees with the outcomes.
    BadContact {
        /// The monitor.
        name: String,
        /// The first trial at which it does, if within the record.
        trial: Option<u64>,
    },
    /// A cell counts more trials than the sweep runs in it.
    TooManyTrials {
        /// The cell.
        cell: CellName,
        /// Its count.
        trials: usize,
        /// The sweep's trials per cell.
        per_cell: usize,
    },
    /// A count is more than the count it is part of.
    Impossible {
        /// The cell.
        cell: CellName,
        /// The count.
        count: Count,
        /// Its value.
        n: usize,
        /// The count it is part of.
        among: Count,
        /// Its value.
        of: usize,
    },
    /// The contact monitors a cell counts are not those its trials' outcomes record.
    Monitor {
        /// The cell.
        cell: CellName,
        /// The first monitor on one side only.
        name: String,
    },
    /// A count differs from the one the trials' outcomes give.
    Recount {
        /// The cell.
        cell: CellName,
        /// The count.
        count: Count,
        /// What the file says.
        stored: usize,
        /// What the outcomes give.
        recounted: usize,
    },
    /// A cell's failures are not its unsuccessful trials.
    FailureCount {
        /// The cell.
        cell: CellName,
        /// Failures listed.
        listed: usize,
        /// Failures counted as omitted.
        omitted: usize,
        /// Trials that did not succeed, by the outcomes.
        unsuccessful: usize,
    },
    /// A listed failure is not the trial its place in the list calls for.
    FailureTrial {
        /// The cell.
        cell: CellName,
        /// The trial listed, if it has an index.
        listed: Option<u64>,
        /// The trial the outcomes call for.
        want: u64,
    },
    /// A listed failure's outcome, seed or values are not its trial's.
    FailureField {
        /// The trial.
        trial: u64,
        /// `outcome`, `seed` or `values`.
        field: &'static str,
        /// What the file says.
        listed: String,
        /// What the trial gives.
        want: String,
    },
    /// Its `done` ranges overlap or are out of order.
    DoneRanges,
    /// Its `done` ranges are not the trials its outcomes record.
    DoneClaim {
        /// Trials the ranges claim.
        claimed: u64,
        /// Trials the outcomes record.
        recorded: u64,
    },
}

impl fmt::Display for Untrusted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Untrusted::TooManyTrials { .. }
            | Untrusted::Impossible { .. }
            | Untrusted::Monitor { .. }
            | Untrusted::Recount { .. } => self.counts(f),
            Untrusted::FailureCount { .. }
            | Untrusted::FailureTrial { .. }
            | Untrusted::FailureField { .. }
            | Untrusted::DoneRanges
            | Untrusted::DoneClaim { .. } => self.trials(f),
            _ => self.shape(f),
        }
    }
}

impl Untrusted {
    /// What is wrong with the file's shard, cells or record.
    fn shape(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Untrusted::ShardIndex(s) => write!(
                f,
                "its shard index {} is not below its shard count {}",
                s.index, s.count
            ),
            Untrusted::Unverifiable => f.write_str(
                "it cannot be verified: it lacks the sweep's identity or its trials' outcomes (an older ebt wrote it); run the shard again",
            ),
            Untrusted::NoTrials => f.write_str("it has no trials per bin"),
            Untrusted::Cells => f.write_str("its bins are not those of its keys' `--bins`"),
            Untrusted::Overflow => f.write_str("its bins times its trials are too many to count"),
            Untrusted::RecordLength { has, shard, len } => write!(
                f,
                "its trials' outcomes cover {has} trials, but shard {}/{} of the sweep has {len}",
                shard.index, shard.count
            ),
            Untrusted::BadOutcome { trial, byte } => write!(
                f,
                "its trials' outcomes hold `{}` for trial {trial} (outcomes are S, F, T, R, or . for a trial not run)",
                char::from(*byte).escape_default()
            ),
            Untrusted::BadContact { name, trial } => match trial {
                Some(k) => write!(
                    f,
                    "its record of the contact `{name}` disagrees with its trials' outcomes at trial {k}"
                ),
                None => write!(
                    f,
                    "its record of the contact `{name}` covers another number of trials than its outcomes"
                ),
            },
            _ => Ok(()),
        }
    }

    /// Which of a cell's counts the outcomes refute.
    fn counts(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Untrusted::Monitor { cell, name } => write!(
                f,
                "the contact monitors {cell} counts are not those its trials' outcomes record (`{name}`)"
            ),
            Untrusted::TooManyTrials {
                cell,
                trials,
                per_cell,
            } => write!(
                f,
                "{cell} counts {trials} trials, more than the sweep's {per_cell} per {}",
                if cell.grid { "cell" } else { "bin" }
            ),
            Untrusted::Impossible {
                cell,
                count,
                n,
                among,
                of,
            } => write!(f, "{cell} counts {} of {}", count.of(*n), among.of(*of)),
            Untrusted::Recount {
                cell,
                count,
                stored,
                recounted,
            } => write!(
                f,
                "{cell} counts {}, but its trials' outcomes give {recounted}",
                count.of(*stored)
            ),
            _ => Ok(()),
        }
    }

    /// Which failures or `done` trials the outcomes refute.
    fn trials(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Untrusted::FailureCount {
                cell,
                listed,
                omitted,
                unsuccessful,
            } => write!(
                f,
                "{cell} lists {listed} failures and omits {omitted}, but {unsuccessful} of its trials did not succeed"
            ),
            Untrusted::FailureTrial { cell, listed, want } => match listed {
                Some(k) => write!(
                    f,
                    "{cell} lists a failure of trial {k} where its trials' outcomes call for trial {want}"
                ),
                None => write!(
                    f,
                    "{cell} lists a failure without its trial index where its trials' outcomes call for trial {want}"
                ),
            },
            Untrusted::FailureField {
                trial,
                field,
                listed,
                want,
            } => write!(
                f,
                "the failure of trial {trial} has {field} {listed}, but the sweep gives trial {trial} {field} {want}"
            ),
            Untrusted::DoneRanges => f.write_str("its `done` ranges overlap or are out of order"),
            Untrusted::DoneClaim { claimed, recorded } if claimed == recorded => write!(
                f,
                "its `done` ranges claim {claimed} trials done, but not the {recorded} its trials' outcomes record"
            ),
            Untrusted::DoneClaim { claimed, recorded } => write!(
                f,
                "its `done` ranges claim {claimed} trials done, but its trials' outcomes record {recorded}"
            ),
            _ => Ok(()),
        }
    }
}

impl std::error::Error for Untrusted {}

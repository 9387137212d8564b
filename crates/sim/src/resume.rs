//! A shard's checkpoint taken back (`ebt sweep --resume`): it must be this very
//! shard of this very sweep, its counts proven by its record; the trials it cannot
//! prove done run again, whatever its `done` ranges claim.

use std::fmt;

use crate::identity::{Difference, difference, identified};
use crate::shard::Shard;
use crate::sweep::Progress;
use crate::sweep_result::SweepResult;
use crate::untrusted::Untrusted;
use crate::verify::verify;

/// Why a checkpoint does not resume this shard.
#[derive(Debug, Clone, PartialEq)]
pub enum ResumeError {
    /// It is a whole sweep's result.
    NotAShard,
    /// It is another shard of the sweep.
    OtherShard {
        /// Its shard.
        theirs: Shard,
        /// This one.
        mine: Shard,
    },
    /// It belongs to another sweep: the field, its value and this sweep's.
    Foreign(Difference),
    /// Its counts or failures are not what its trials gave (or it cannot be verified).
    Untrusted(Untrusted),
}

impl fmt::Display for ResumeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ResumeError::NotAShard => f.write_str("it is not a shard's result"),
            ResumeError::OtherShard { theirs, mine } => write!(
                f,
                "it is a checkpoint of shard {}/{}, not of shard {}/{}",
                theirs.index, theirs.count, mine.index, mine.count
            ),
            ResumeError::Foreign(d) => write!(
                f,
                "it was run with {} {}, this sweep with {}",
                d.field, d.this, d.that
            ),
            ResumeError::Untrusted(why) => why.fmt(f),
        }
    }
}

impl std::error::Error for ResumeError {}

/// The progress a checkpoint proves, to resume the shard whose (empty) result is
/// `this`: its counts, and as done only the trials its record has.
pub fn resume(part: SweepResult, this: &SweepResult) -> Result<Progress, ResumeError> {
    let info = part.shard.as_ref().ok_or(ResumeError::NotAShard)?;
    if !identified(&part) || info.record.is_none() {
        return Err(ResumeError::Untrusted(Untrusted::Unverifiable));
    }
    if let Some(mine) = &this.shard
        && mine.index != info.index
    {
        let shard = |index, count| Shard { index, count };
        return Err(ResumeError::OtherShard {
            theirs: shard(info.index, info.count),
            mine: shard(mine.index, mine.count),
        });
    }
    if let Some(d) = difference(&part, this) {
        return Err(ResumeError::Foreign(d));
    }
    let v = verify(&part).map_err(ResumeError::Untrusted)?;
    let done = v.record.done();
    let record = v.record.clone();
    Ok(Progress {
        cells: part.cells,
        done,
        record: Some(record),
    })
}

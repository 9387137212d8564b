//! A shard's checkpoint (`ebt sweep --resume`): read back and matched against the
//! shard about to run.

use std::path::Path;

use ebt_sim::{Progress, SweepResult};

use crate::error::Error;

/// A shard's checkpoint to resume: it must be this very shard of this very sweep,
/// its counts proven by its trials' outcomes. `this` is the result the shard would
/// write before running any trial.
pub(crate) fn checkpoint(path: &Path, limit: u64, this: &SweepResult) -> Result<Progress, Error> {
    let name = path.display();
    let bad = |why: String| Error::refused(format!("cannot resume from `{name}`: {why}"));
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let part: SweepResult = serde_json::from_slice(&bytes).map_err(|e| bad(e.to_string()))?;
    ebt_sim::resume(part, this).map_err(|e| bad(e.to_string()))
}

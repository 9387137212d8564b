//! A shard's checkpoint (`ebt sweep --resume`): read back and matched against the
//! shard about to run.

use std::path::Path;

use ebt_sim::{Axis, Progress, ShardInfo, SweepResult};

use crate::error::Error;

/// A shard's checkpoint to resume: it must be this very shard of this very sweep.
/// `this` is the result the shard would write, `mine` its shard information.
pub(crate) fn checkpoint(
    path: &Path,
    limit: u64,
    this: &SweepResult,
    mine: &ShardInfo,
    axes: &[Axis],
) -> Result<Progress, Error> {
    let name = path.display();
    let bad = |why: String| Error::refused(format!("cannot resume from `{name}`: {why}"));
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let part: SweepResult = serde_json::from_slice(&bytes).map_err(|e| bad(e.to_string()))?;
    let Some(info) = &part.shard else {
        return Err(bad("it is not a shard's result".into()));
    };
    if !same_sweep(&part, info, this, mine, axes) {
        return Err(bad(format!(
            "it is a checkpoint of another sweep or shard (shard {}/{}, seed {}, keys `{}`)",
            info.index,
            info.count,
            part.seed,
            part.keys.join("`, `")
        )));
    }
    let done = ebt_sim::Done::from_ranges(info.done.clone())
        .ok_or_else(|| bad("its `done` ranges overlap".into()))?;
    Ok(Progress {
        cells: part.cells,
        done,
    })
}

/// The checkpoint `part` (its shard `info`) is of the same shard of the same sweep
/// as `this` (its shard `mine`): files, world, keys, bins, seed and trials alike.
fn same_sweep(
    part: &SweepResult,
    info: &ShardInfo,
    this: &SweepResult,
    mine: &ShardInfo,
    axes: &[Axis],
) -> bool {
    info.index == mine.index
        && info.count == mine.count
        && info.file_hash == mine.file_hash
        && info.world_hash == mine.world_hash
        && part.keys == this.keys
        && part.seed == this.seed
        && part.trials == this.trials
        && part
            .cells
            .iter()
            .map(|c| &c.bounds)
            .eq(ebt_sim::cell_bounds(axes).iter())
        && part.file == this.file
        && part.world == this.world
}

//! A sweep result on disk: read back with the types `ebt sweep` wrote it with,
//! and written as `ebt sweep --format json` prints it.

use std::path::Path;

use ebt_sim::SweepResult;

use crate::error::Error;

/// Reads a sweep result back: at least one cell, every bin's edges finite.
pub(crate) fn read_sweep(path: &Path, limit: u64) -> Result<SweepResult, Error> {
    let bad =
        |why: String| Error::refused(format!("`{}` is not a sweep result: {why}", path.display()));
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let sweep: SweepResult = serde_json::from_slice(&bytes)
        .map_err(|e| bad(format!("{e} (write it with `ebt sweep --format json`)")))?;
    if sweep.cells.is_empty() {
        return Err(bad("it has no bins".into()));
    }
    if let Some(c) = sweep
        .cells
        .iter()
        .find(|c| c.successes + c.timeouts > c.trials)
    {
        return Err(bad(format!(
            "a bin counts {} successes and {} time-outs of {} trials",
            c.successes, c.timeouts, c.trials
        )));
    }
    if let Some([from, to]) = sweep
        .cells
        .iter()
        .flat_map(|c| c.bounds.iter())
        .find(|[from, to]| !(from.is_finite() && to.is_finite()))
    {
        return Err(bad(format!("a bin's edges are not finite: {from} .. {to}")));
    }
    Ok(sweep)
}

/// The one line `ebt sweep --format json` prints for `result`.
pub(crate) fn json_line(result: &SweepResult) -> std::io::Result<String> {
    // Through a `Value`, whose maps are sorted: the output does not depend on field order.
    let value = serde_json::to_value(result).map_err(std::io::Error::other)?;
    Ok(format!("{value}\n"))
}

/// Writes a sweep result as `ebt sweep --format json` prints it, atomically: a
/// reader (or a resumed shard) never sees half a file.
pub(crate) fn write_atomically(path: &Path, result: &SweepResult) -> std::io::Result<()> {
    let tmp = path.with_extension("json.part");
    std::fs::write(&tmp, json_line(result)?)?;
    std::fs::rename(&tmp, path)
}

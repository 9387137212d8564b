//! `ebt merge`: the shards of a sweep put back together.

use std::path::PathBuf;

use ebt_sim::SweepResult;

use crate::error::Error;
use crate::sweep_file::json_line;

/// What to merge.
#[derive(Debug, Clone, Default)]
pub struct MergeRequest {
    /// The shards' partial results, in any order.
    pub parts: Vec<PathBuf>,
    /// Write the merged result here (as `ebt sweep --format json` prints it).
    pub out: Option<PathBuf>,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// Reads the partial results and merges them into the whole sweep's result,
/// written to `out` if the request names it.
pub fn merge(request: &MergeRequest) -> Result<SweepResult, Error> {
    let mut parts = Vec::with_capacity(request.parts.len());
    for path in &request.parts {
        let name = path.display().to_string();
        let bad = |why: String| Error::refused(format!("`{name}` is not a sweep result: {why}"));
        let bytes =
            ebt_lang::read_file(path, request.max_file_bytes).map_err(|e| bad(e.to_string()))?;
        let part: SweepResult = serde_json::from_slice(&bytes).map_err(|e| bad(e.to_string()))?;
        parts.push((name, part));
    }
    let merged = ebt_sim::merge(&parts).map_err(|e| Error::refused(e.to_string()))?;
    if let Some(out) = &request.out {
        // The same bytes `ebt sweep --format json` prints.
        json_line(&merged)
            .and_then(|line| std::fs::write(out, line))
            .map_err(|e| Error::refused(format!("cannot write `{}`: {e}", out.display())))?;
    }
    Ok(merged)
}

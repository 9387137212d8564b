//! `ebt merge PARTIAL.json... [-o OUT.json]`: the shards of a sweep, put back together.

use std::path::PathBuf;

use ebt_sim::SweepResult;

use super::error::{Error, Exit, Outcome};
use super::output::print_json;

#[derive(clap::Args, Debug)]
pub(crate) struct MergeArgs {
    /// The shards' partial results (`ebt sweep --shard I/N --format json`), in any order.
    #[arg(required = true)]
    parts: Vec<PathBuf>,
    /// Write the merged result here instead of stdout.
    #[arg(long, short, value_name = "OUT.json")]
    out: Option<PathBuf>,
}

pub(crate) fn run(a: &MergeArgs, limit: u64) -> Outcome {
    let mut parts = Vec::with_capacity(a.parts.len());
    for path in &a.parts {
        let name = path.display().to_string();
        let bad = |why: String| Error::invalid(format!("`{name}` is not a sweep result: {why}"));
        let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
        let part: SweepResult = serde_json::from_slice(&bytes).map_err(|e| bad(e.to_string()))?;
        parts.push((name, part));
    }
    let merged = ebt_sim::merge(&parts).map_err(|e| Error::invalid(e.to_string()))?;
    match &a.out {
        None => print_json(&merged, false),
        Some(out) => {
            // The same bytes `ebt sweep --format json` prints.
            let value = serde_json::to_value(&merged).expect("typed reports always serialise");
            std::fs::write(out, format!("{value}\n"))
                .map_err(|e| Error::invalid(format!("cannot write `{}`: {e}", out.display())))?;
        }
    }
    Ok(Exit::Success)
}

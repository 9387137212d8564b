//! `ebt merge PARTIAL.json... [-o OUT.json]`: the shards of a sweep, put back together.

use std::path::PathBuf;

use super::error::{Exit, Outcome};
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
    let merged = ebt_api::merge(&ebt_api::MergeRequest {
        parts: a.parts.clone(),
        out: a.out.clone(),
        max_file_bytes: limit,
    })?;
    if a.out.is_none() {
        print_json(&merged, false);
    }
    Ok(Exit::Success)
}

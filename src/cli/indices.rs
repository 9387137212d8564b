//! `ebt indices STUDY.json... -o OUT.svg`: robustness studies' Sobol indices side by side.

use std::path::PathBuf;

use super::error::{Exit, Outcome};

#[derive(clap::Args, Debug)]
pub(crate) struct IndicesArgs {
    /// Robustness studies (`ebt robustness --format json`) over the same keys, one bar colour each.
    #[arg(required = true)]
    studies: Vec<PathBuf>,
    /// The SVG to write.
    #[arg(long, short, value_name = "OUT.svg")]
    out: PathBuf,
    /// The figure's title.
    #[arg(long, default_value = "what explains the outcome")]
    title: String,
}

pub(crate) fn run(a: &IndicesArgs, limit: u64) -> Outcome {
    ebt_api::indices(&ebt_api::IndicesRequest {
        studies: a.studies.clone(),
        out: a.out.clone(),
        title: a.title.clone(),
        max_file_bytes: limit,
    })?;
    Ok(Exit::Success)
}

//! `ebt map SWEEP.json -o OUT.svg`: a grid sweep over two keys as a heat map of
//! its success rate.

use std::path::PathBuf;

use super::error::{Exit, Outcome};

#[derive(clap::Args, Debug)]
pub(crate) struct MapArgs {
    /// A sweep result over two keys (`ebt sweep --vary A=.. --vary B=.. --format json`):
    /// the first key on the x axis, the second on the y axis.
    sweep: PathBuf,
    /// The SVG to write.
    #[arg(long, short, value_name = "OUT.svg")]
    out: PathBuf,
    /// The figure's title (default: the skill file and the keys).
    #[arg(long)]
    title: Option<String>,
}

pub(crate) fn run(a: &MapArgs, limit: u64) -> Outcome {
    ebt_api::map(&ebt_api::MapRequest {
        sweep: a.sweep.clone(),
        out: a.out.clone(),
        title: a.title.clone(),
        max_file_bytes: limit,
    })?;
    Ok(Exit::Success)
}

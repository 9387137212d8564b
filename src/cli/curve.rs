//! `ebt curve SWEEP.json... -o OUT.svg`: sweep success rates as curves.

use std::path::PathBuf;

use super::error::{Exit, Outcome};

#[derive(clap::Args, Debug)]
pub(crate) struct CurveArgs {
    /// Sweep results over one key, one curve each; every one must vary the same key.
    #[arg(required = true)]
    sweeps: Vec<PathBuf>,
    /// The SVG to write.
    #[arg(long, short, value_name = "OUT.svg")]
    out: PathBuf,
    /// The figure's title.
    #[arg(long, default_value = "success rate")]
    title: String,
}

pub(crate) fn run(a: &CurveArgs, limit: u64) -> Outcome {
    ebt_api::curve(&ebt_api::CurveRequest {
        sweeps: a.sweeps.clone(),
        out: a.out.clone(),
        title: a.title.clone(),
        max_file_bytes: limit,
    })?;
    Ok(Exit::Success)
}

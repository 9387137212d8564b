//! `ebt curve SWEEP.json... -o OUT.svg`: sweep success rates as curves.

use std::path::{Path, PathBuf};

use ebt_sim::SweepResult;

use super::error::{Error, Exit, Outcome};

#[derive(clap::Args, Debug)]
pub(crate) struct CurveArgs {
    /// Sweep results, one curve each.
    #[arg(required = true)]
    sweeps: Vec<PathBuf>,
    /// The SVG to write.
    #[arg(long, short, value_name = "OUT.svg")]
    out: PathBuf,
    /// The figure's title.
    #[arg(long, default_value = "success rate")]
    title: String,
}

/// Reads a sweep result back with the types `ebt sweep` wrote it with.
fn read(path: &Path, limit: u64) -> Result<SweepResult, Error> {
    let bad =
        |why: String| Error::invalid(format!("`{}` is not a sweep result: {why}", path.display()));
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let sweep: SweepResult = serde_json::from_slice(&bytes)
        .map_err(|e| bad(format!("{e} (write it with `ebt sweep --format json`)")))?;
    if sweep.bins.is_empty() {
        return Err(bad("it has no bins".into()));
    }
    if let Some(b) = sweep
        .bins
        .iter()
        .find(|b| !(b.from.is_finite() && b.to.is_finite()))
    {
        return Err(bad(format!(
            "a bin's edges are not finite: {} .. {}",
            b.from, b.to
        )));
    }
    Ok(sweep)
}

pub(crate) fn run(a: &CurveArgs, limit: u64) -> Outcome {
    let mut curves = Vec::new();
    for path in &a.sweeps {
        let sweep = read(path, limit)?;
        let bins = sweep
            .bins
            .iter()
            .map(|b| {
                let trials = b.trials.max(1) as f64;
                ebt_report::CurveBin {
                    from: b.from,
                    to: b.to,
                    rate: b.successes as f64 / trials,
                    interval: ebt_report::wilson(b.successes, b.trials),
                    contacts: b
                        .contacts
                        .iter()
                        .map(|(k, c)| (k.clone(), c.trials as f64 / trials))
                        .collect(),
                }
            })
            .collect();
        let label = match Path::new(&sweep.file).file_stem() {
            Some(stem) => stem.to_string_lossy().into_owned(),
            None => path.display().to_string(),
        };
        let key = if sweep.key.is_empty() {
            "value".to_string()
        } else {
            sweep.key
        };
        curves.push(ebt_report::Curve { label, key, bins });
    }
    ebt_report::curves(&a.out, &a.title, &curves)
        .map_err(|e| Error::invalid(format!("cannot write `{}`: {e}", a.out.display())))?;
    Ok(Exit::Success)
}

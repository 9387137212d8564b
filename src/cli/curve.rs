//! `ebt curve SWEEP.json... -o OUT.svg`: sweep success rates as curves.

use std::path::{Path, PathBuf};

use super::error::{Error, Exit, Outcome};
use super::load::read_sweep;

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
    let mut curves: Vec<ebt_report::Curve> = Vec::new();
    for path in &a.sweeps {
        let sweep = read_sweep(path, limit)?;
        if sweep.keys.len() != 1 {
            return Err(Error::invalid(format!(
                "`{}` is a grid over {} keys ({}): draw it with `ebt map`",
                path.display(),
                sweep.keys.len(),
                sweep.keys.join(", ")
            )));
        }
        let bins = sweep
            .cells
            .iter()
            .map(|b| {
                let trials = b.trials.max(1) as f64;
                let [from, to] = b.bounds[0];
                ebt_report::CurveBin {
                    from,
                    to,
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
        let key = match sweep.keys[0].as_str() {
            "" => "value".to_string(),
            k => k.to_string(),
        };
        if let Some(first) = curves.first()
            && first.key != key
        {
            return Err(Error::invalid(format!(
                "`{}` varies `{key}`, but `{}` varies `{}`: one axis draws one key",
                path.display(),
                a.sweeps[0].display(),
                first.key
            )));
        }
        let unit = ebt_report::Unit::person(super::load::key_dimension(
            Path::new(&sweep.world),
            &key,
            limit,
        ));
        curves.push(ebt_report::Curve {
            label,
            key,
            unit,
            bins,
        });
    }
    ebt_report::curves(&a.out, &a.title, &curves)
        .map_err(|e| Error::invalid(format!("cannot write `{}`: {e}", a.out.display())))?;
    Ok(Exit::Success)
}

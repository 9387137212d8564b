//! `ebt curve`: the success rates of sweeps over one key, drawn as curves.

use std::path::{Path, PathBuf};

use ebt_sim::SweepResult;

use crate::error::Error;
use crate::sweep_file::read_sweep;
use crate::unit::key_unit;

/// What to draw.
#[derive(Debug, Clone, Default)]
pub struct CurveRequest {
    /// Sweep results over one key, one curve each; every one must vary the same key.
    pub sweeps: Vec<PathBuf>,
    /// The SVG to write.
    pub out: PathBuf,
    /// The figure's title.
    pub title: String,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// Reads the sweeps and draws their curves into the SVG `out`.
pub fn curve(request: &CurveRequest) -> Result<(), Error> {
    let mut curves: Vec<ebt_report::Curve> = Vec::new();
    for path in &request.sweeps {
        let sweep = read_sweep(path, request.max_file_bytes)?;
        if sweep.keys.len() != 1 {
            return Err(Error::refused(format!(
                "`{}` is a grid over {} keys ({}): draw it with `ebt map`",
                path.display(),
                sweep.keys.len(),
                sweep.keys.join(", ")
            )));
        }
        let key = match sweep.keys[0].as_str() {
            "" => "value".to_string(),
            k => k.to_string(),
        };
        if let Some(first) = curves.first()
            && first.key != key
        {
            return Err(Error::refused(format!(
                "`{}` varies `{key}`, but `{}` varies `{}`: one axis draws one key",
                path.display(),
                request.sweeps[0].display(),
                first.key
            )));
        }
        curves.push(one_curve(path, &sweep, key, request.max_file_bytes));
    }
    ebt_report::curves(&request.out, &request.title, &curves)
        .map_err(|e| Error::refused(format!("cannot write `{}`: {e}", request.out.display())))
}

/// The curve of the sweep read from `path`, over its one `key`: each bin's
/// success rate with its interval, and its contact rates.
fn one_curve(path: &Path, sweep: &SweepResult, key: String, limit: u64) -> ebt_report::Curve {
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
    let unit = key_unit(Path::new(&sweep.world), &key, limit);
    ebt_report::Curve {
        label,
        key,
        unit,
        bins,
    }
}

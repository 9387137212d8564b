//! `ebt indices`: robustness studies (`ebt robustness --format json`) over the
//! same parameters drawn side by side, each parameter's first-order index per study.

use std::path::{Path, PathBuf};

use crate::error::Error;
use crate::robustness::Robustness;
use crate::unit::key_unit;

/// What to draw.
#[derive(Debug, Clone, Default)]
pub struct IndicesRequest {
    /// The studies, one bar colour each; every one must draw the same keys.
    pub studies: Vec<PathBuf>,
    /// The SVG to write.
    pub out: PathBuf,
    /// The figure's title.
    pub title: String,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// Reads the studies and draws their indices into the SVG `out`.
pub fn indices(request: &IndicesRequest) -> Result<(), Error> {
    let limit = request.max_file_bytes;
    let mut studies = Vec::new();
    for path in &request.studies {
        studies.push((path, read_study(path, limit)?));
    }
    let Some((first_path, first)) = studies.first() else {
        return Err(Error::refused("give at least one study"));
    };
    let keys = |s: &Robustness| s.draws.iter().map(|d| d.key.clone()).collect::<Vec<_>>();
    if let Some((path, _)) = studies.iter().find(|(_, s)| s.draws != first.draws) {
        return Err(Error::refused(format!(
            "`{}` draws other keys or ranges than `{}` ({}): one chart compares the same draws",
            path.display(),
            first_path.display(),
            keys(first).join(", ")
        )));
    }
    let world = Path::new(&first.world);
    let rows = (first.draws.iter())
        .map(|d| {
            let unit = key_unit(world, &d.key, limit);
            let range = format!("{}-{}", unit.number(d.from), unit.number(d.to));
            match unit.name {
                "" => format!("{} {range}", d.key),
                name => format!("{} {range} {name}", d.key),
            }
        })
        .collect();
    let bars = ebt_report::Indices {
        rows,
        studies: studies.iter().map(|(_, s)| study(s)).collect(),
    };
    ebt_report::index_bars(&request.out, &request.title, &bars)
        .map_err(|e| Error::refused(format!("cannot write `{}`: {e}", request.out.display())))
}

/// A study read back: its counts consistent, one index per drawn key.
fn read_study(path: &Path, limit: u64) -> Result<Robustness, Error> {
    let bad = |why: String| {
        Error::refused(format!(
            "`{}` is not a robustness study: {why} (write it with `ebt robustness --format json`)",
            path.display()
        ))
    };
    let bytes = ebt_lang::read_file(path, limit).map_err(|e| bad(e.to_string()))?;
    let study: Robustness = serde_json::from_slice(&bytes).map_err(|e| bad(e.to_string()))?;
    if study.successes > study.trials || study.trials == 0 {
        return Err(bad(format!(
            "it counts {} successes of {} trials",
            study.successes, study.trials
        )));
    }
    if let Some(ix) = &study.indices
        && ix.len() != study.draws.len()
    {
        return Err(bad(format!(
            "{} indices for {} drawn keys",
            ix.len(),
            study.draws.len()
        )));
    }
    Ok(study)
}

/// One study's bars and legend line: its skill file's name, its success rate and interval.
fn study(s: &Robustness) -> ebt_report::Study {
    let name = Path::new(&s.file)
        .file_stem()
        .map_or_else(|| s.file.clone(), |x| x.to_string_lossy().into_owned());
    let pct = |x: f64| format!("{:.0}", 100.0 * x);
    let label = format!(
        "{name}: {}/{} succeeded ({} %, 95 % CI {}-{} %)",
        s.successes,
        s.trials,
        pct(s.successes as f64 / s.trials as f64),
        pct(s.interval[0]),
        pct(s.interval[1])
    );
    let indices = (s.indices.as_ref()).map(|ix| {
        (ix.iter()
            .map(|k| (k.first_order, (k.interval[0], k.interval[1]))))
        .collect()
    });
    ebt_report::Study { label, indices }
}

//! `ebt map SWEEP.json -o OUT.svg`: a grid sweep over two keys as a heat map of
//! its success rate.

use std::path::PathBuf;

use super::error::{Error, Exit, Outcome};
use super::load::read_sweep;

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
    let sweep = read_sweep(&a.sweep, limit)?;
    let [x, y] = &sweep.keys[..] else {
        return Err(Error::invalid(format!(
            "`{}` varies {} key{}: a map draws a grid over two (`ebt sweep --vary A=... --vary B=...`){}",
            a.sweep.display(),
            sweep.keys.len(),
            if sweep.keys.len() == 1 { "" } else { "s" },
            if sweep.keys.len() == 1 {
                "; draw one key with `ebt curve`"
            } else {
                ""
            }
        )));
    };
    // The edges of each axis, from the cells' bounds (the grid's first key varies slowest).
    let edges = |i: usize| {
        let mut e: Vec<f64> = Vec::new();
        for c in &sweep.cells {
            let [from, to] = c.bounds[i];
            for v in [from, to] {
                if !e.contains(&v) {
                    e.push(v);
                }
            }
        }
        e.sort_by(f64::total_cmp);
        e
    };
    let (xs, ys) = (edges(0), edges(1));
    let index = |edges: &[f64], from: f64| edges.iter().position(|&e| e == from);
    let mut cells = Vec::with_capacity(sweep.cells.len());
    for c in &sweep.cells {
        let (i, j) = (index(&xs, c.bounds[0][0]), index(&ys, c.bounds[1][0]));
        let spans = |edges: &[f64], i: Option<usize>, to: f64| {
            i.is_some_and(|i| edges.get(i + 1) == Some(&to))
        };
        let (Some(i), Some(j)) = (i, j) else {
            continue; // every bound is among the edges collected from the cells
        };
        if !spans(&xs, Some(i), c.bounds[0][1]) || !spans(&ys, Some(j), c.bounds[1][1]) {
            return Err(Error::invalid(format!(
                "`{}` is not a grid: a cell spans more than one bin of the others' edges",
                a.sweep.display()
            )));
        }
        cells.push(ebt_report::MapCell {
            x: i,
            y: j,
            successes: c.successes,
            trials: c.trials,
        });
    }
    let title = a.title.clone().unwrap_or_else(|| {
        let stem = std::path::Path::new(&sweep.file).file_stem().map_or_else(
            || a.sweep.display().to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
        format!(
            "{stem}: success rate over {x} and {y} ({} trials per cell)",
            sweep.trials
        )
    });
    let unit = |key: &str| {
        ebt_report::Unit::person(super::load::key_dimension(
            std::path::Path::new(&sweep.world),
            key,
            limit,
        ))
    };
    let map = ebt_report::Map {
        units: [unit(x), unit(y)],
        x: (x.clone(), xs),
        y: (y.clone(), ys),
        cells,
    };
    ebt_report::heat_map(&a.out, &title, &map)
        .map_err(|e| Error::invalid(format!("cannot write `{}`: {e}", a.out.display())))?;
    Ok(Exit::Success)
}

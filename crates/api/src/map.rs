//! `ebt map`: a grid sweep over two keys drawn as a heat map of its success rate.

use std::path::{Path, PathBuf};

use ebt_sim::SweepResult;

use crate::error::Error;
use crate::sweep_file::read_sweep;
use crate::unit::key_unit;

/// What to draw.
#[derive(Debug, Clone, Default)]
pub struct MapRequest {
    /// A sweep result over two keys: the first on the x axis, the second on the y axis.
    pub sweep: PathBuf,
    /// The SVG to write.
    pub out: PathBuf,
    /// The figure's title (default: the skill file and the keys).
    pub title: Option<String>,
    /// The largest input file read, in bytes.
    pub max_file_bytes: u64,
}

/// Reads the sweep and draws its heat map into the SVG `out`.
pub fn map(request: &MapRequest) -> Result<(), Error> {
    let path = &request.sweep;
    let sweep = read_sweep(path, request.max_file_bytes)?;
    let [x, y] = &sweep.keys[..] else {
        let n = sweep.keys.len();
        return Err(Error::refused(format!(
            "`{}` varies {n} key{}: a map draws a grid over two (`ebt sweep --vary A=... --vary B=...`){}",
            path.display(),
            if n == 1 { "" } else { "s" },
            if n == 1 {
                "; draw one key with `ebt curve`"
            } else {
                ""
            }
        )));
    };
    let (xs, ys) = (edges(&sweep, 0), edges(&sweep, 1));
    let cells = grid_cells(path, &sweep, &xs, &ys)?;
    let title = request.title.clone().unwrap_or_else(|| {
        let stem = Path::new(&sweep.file).file_stem().map_or_else(
            || path.display().to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
        format!(
            "{stem}: success rate over {x} and {y} ({} trials per cell)",
            sweep.trials
        )
    });
    let unit = |key: &str| key_unit(Path::new(&sweep.world), key, request.max_file_bytes);
    let map = ebt_report::Map {
        units: [unit(x), unit(y)],
        x: (x.clone(), xs),
        y: (y.clone(), ys),
        cells,
    };
    ebt_report::heat_map(&request.out, &title, &map)
        .map_err(|e| Error::refused(format!("cannot write `{}`: {e}", request.out.display())))
}

/// The edges of axis `i`, from the cells' bounds (the grid's first key varies slowest).
fn edges(sweep: &SweepResult, i: usize) -> Vec<f64> {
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
}

/// Each cell at its place among the edges `xs` and `ys`; refused when a cell
/// spans more than one bin of them (the sweep read from `path` is not a grid).
fn grid_cells(
    path: &Path,
    sweep: &SweepResult,
    xs: &[f64],
    ys: &[f64],
) -> Result<Vec<ebt_report::MapCell>, Error> {
    let index = |edges: &[f64], from: f64| edges.iter().position(|&e| e == from);
    let spans = |edges: &[f64], i: usize, to: f64| edges.get(i + 1) == Some(&to);
    let mut cells = Vec::with_capacity(sweep.cells.len());
    for c in &sweep.cells {
        let (Some(i), Some(j)) = (index(xs, c.bounds[0][0]), index(ys, c.bounds[1][0])) else {
            continue; // every bound is among the edges collected from the cells
        };
        if !spans(xs, i, c.bounds[0][1]) || !spans(ys, j, c.bounds[1][1]) {
            return Err(Error::refused(format!(
                "`{}` is not a grid: a cell spans more than one bin of the others' edges",
                path.display()
            )));
        }
        cells.push(ebt_report::MapCell {
            x: i,
            y: j,
            successes: c.successes,
            trials: c.trials,
        });
    }
    Ok(cells)
}

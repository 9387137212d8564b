//! The plot of a run in the manner of the paper's Fig. 8: the x, y, z error to
//! the target and the sensed force norm over time, with one lane per motion
//! primitive showing when it contributed.

use plotters::prelude::*;

use ebt_sim::Row;

/// What a run recorded for its plot, one sample per tick.
#[derive(Default)]
pub struct Recording {
    t: Vec<f64>,
    /// End-effector position minus the reference (the believed target), m.
    error: Vec<[f64; 3]>,
    force: Vec<f64>,
    /// Each primitive's path, and the ticks at which it was active.
    lanes: Vec<(String, Vec<usize>)>,
}

impl Recording {
    /// Records a tick; `reference` is where the error is measured from.
    pub fn push(&mut self, row: &Row, reference: &nalgebra::Vector3<f64>) {
        let k = self.t.len();
        self.t.push(row.t);
        let e = row.ee.x - reference;
        self.error.push([e.x, e.y, e.z]);
        self.force.push(row.force.norm());
        for path in row.active.split(';').filter(|p| !p.is_empty()) {
            match self.lanes.iter_mut().find(|(p, _)| p == path) {
                Some((_, ticks)) => ticks.push(k),
                None => self.lanes.push((path.to_string(), vec![k])),
            }
        }
    }

    /// Draws the panels into an SVG file; `of` names what the error is measured
    /// from ("target", or "origin" when there is no reference).
    pub fn svg(&self, path: &std::path::Path, title: &str, of: &str) -> Result<(), PlotError> {
        let Some(&last) = self.t.last() else {
            return Err(PlotError::NoTicks);
        };
        let lanes = self.lanes.len().max(1);
        let height = 760 + 24 * lanes as u32;
        let root = SVGBackend::new(path, (960, height)).into_drawing_area();
        let err = |e: DrawingAreaErrorKind<std::io::Error>| PlotError::Draw(e.to_string());
        root.fill(&WHITE).map_err(err)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(err)?;
        let (z_area, rest) = root.split_vertically(220);
        let (xy_area, rest) = rest.split_vertically(200);
        let (middle, bottom) = rest.split_vertically(200);
        let t_end = last + 1e-9;
        let mm: Vec<[f64; 3]> = self
            .error
            .iter()
            .map(|e| [e[0] * 1e3, e[1] * 1e3, e[2] * 1e3])
            .collect();
        // z spans the approach (centimetres), x and y the fit (millimetres): two panels.
        for (area, axes, what) in [
            (
                &z_area,
                &[(2usize, "z", BLUE)][..],
                format!("z error to {of} (mm)"),
            ),
            (
                &xy_area,
                &[(0usize, "x", RED), (1, "y", GREEN)][..],
                format!("x, y error to {of} (mm)"),
            ),
        ] {
            let (lo, hi) = mm
                .iter()
                .flat_map(|e| axes.iter().map(move |(k, ..)| e[*k]))
                .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
            let pad = ((hi - lo) * 0.05).max(0.5);
            let mut c = ChartBuilder::on(area)
                .margin(8)
                .x_label_area_size(28)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))
                .map_err(err)?;
            c.configure_mesh()
                .y_desc(what.as_str())
                .label_style(("sans-serif", 12))
                .x_desc("time (s)")
                .draw()
                .map_err(err)?;
            for &(axis, name, colour) in axes {
                c.draw_series(LineSeries::new(
                    self.t.iter().zip(&mm).map(|(t, e)| (*t, e[axis])),
                    colour.stroke_width(2),
                ))
                .map_err(err)?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2))
                });
            }
            c.configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(err)?;
        }

        let f_max = self.force.iter().fold(1.0f64, |a, f| a.max(*f)) * 1.05;
        let mut c = ChartBuilder::on(&middle)
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, 0.0..f_max)
            .map_err(err)?;
        c.configure_mesh()
            .y_desc("force norm (N)")
            .label_style(("sans-serif", 12))
            .x_desc("time (s)")
            .draw()
            .map_err(err)?;
        c.draw_series(LineSeries::new(
            self.t.iter().zip(&self.force).map(|(t, f)| (*t, *f)),
            BLACK.stroke_width(2),
        ))
        .map_err(err)?;

        // One lane per primitive: a bar over each tick period it contributed in.
        let mut c = ChartBuilder::on(&bottom)
            .margin(8)
            .x_label_area_size(28)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_end, 0.0..lanes as f64)
            .map_err(err)?;
        c.configure_mesh()
            .disable_y_mesh()
            .disable_y_axis()
            .x_label_style(("sans-serif", 12))
            .x_desc("time (s); bars: active motion primitives")
            .draw()
            .map_err(err)?;
        let period = if self.t.len() > 1 {
            self.t[1] - self.t[0]
        } else {
            0.05
        };
        for (lane, (name, ticks)) in self.lanes.iter().enumerate() {
            let colour = Palette99::pick(lane).to_rgba();
            let y = (lanes - 1 - lane) as f64;
            c.draw_series(ticks.iter().map(|&k| {
                Rectangle::new(
                    [(self.t[k], y + 0.15), (self.t[k] + period, y + 0.85)],
                    colour.filled(),
                )
            }))
            .map_err(err)?;
            // The lane's name: the primitive's skill, the path's second-to-last element.
            let short = name.rsplit('/').nth(1).unwrap_or(name);
            c.draw_series(std::iter::once(Text::new(
                short.to_string(),
                (t_end * 0.005, y + 0.5),
                ("sans-serif", 13).into_font().color(&BLACK),
            )))
            .map_err(err)?;
        }
        root.present().map_err(err)
    }
}

/// Why a plot could not be drawn.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlotError {
    /// A run with no tick has nothing to draw.
    NoTicks,
    /// Sweeps with no bin have nothing to draw.
    NoBins,
    /// The SVG backend failed (usually: the file cannot be written).
    Draw(String),
}

impl std::fmt::Display for PlotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            PlotError::NoTicks => f.write_str("the run recorded no ticks"),
            PlotError::NoBins => f.write_str("the sweeps have no bins"),
            PlotError::Draw(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for PlotError {}

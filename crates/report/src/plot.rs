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

/// One sweep to draw: its label, the varied key, and its bins.
pub struct Curve {
    /// The legend's label.
    pub label: String,
    /// The varied key, for the x axis.
    pub key: String,
    /// The bins.
    pub bins: Vec<CurveBin>,
}

/// A bin of a sweep: its range, its success rate, each contact monitor's rate.
pub struct CurveBin {
    /// Lower edge.
    pub from: f64,
    /// Upper edge.
    pub to: f64,
    /// Success rate, 0 to 1.
    pub rate: f64,
    /// The success rate's 95 % Wilson score interval, 0 to 1.
    pub interval: (f64, f64),
    /// Each contact monitor's rate, 0 to 1.
    pub contacts: Vec<(String, f64)>,
}

/// The 95 % Wilson score interval of `successes` in `trials`, as rates from 0 to 1
/// (0 to 1 when there is no trial): unlike the normal approximation, it stays in
/// [0, 1] and does not shrink to a point at 0 % or 100 %.
pub fn wilson(successes: usize, trials: usize) -> (f64, f64) {
    if trials == 0 {
        return (0.0, 1.0);
    }
    let (k, n, z) = (successes as f64, trials as f64, 1.959_964);
    let p = k / n;
    let centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
    let half = z / (1.0 + z * z / n) * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

/// Success rate over the varied value, one step curve per sweep with its 95 % Wilson
/// band; contact rates dashed.
pub fn curves(path: &std::path::Path, title: &str, curves: &[Curve]) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<std::io::Error>| PlotError::Draw(e.to_string());
    let (lo, hi) = curves
        .iter()
        .flat_map(|c| c.bins.iter())
        .fold((f64::MAX, f64::MIN), |(a, b), bin| {
            (a.min(bin.from), b.max(bin.to))
        });
    if lo >= hi {
        return Err(PlotError::NoBins);
    }
    let root = SVGBackend::new(path, (960, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 18)).map_err(err)?;
    let mut c = ChartBuilder::on(&root)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..hi, 0.0..105.0)
        .map_err(err)?;
    let key = curves.first().map_or("", |c| c.key.as_str());
    c.configure_mesh()
        .x_desc(format!("{key} (SI units)"))
        .y_desc("rate (%)")
        .label_style(("sans-serif", 12))
        .draw()
        .map_err(err)?;
    let mut n = 0;
    for curve in curves {
        let steps = |rate: &dyn Fn(&CurveBin) -> f64| {
            curve
                .bins
                .iter()
                .flat_map(|b| [(b.from, 100.0 * rate(b)), (b.to, 100.0 * rate(b))])
                .collect::<Vec<_>>()
        };
        let colour = Palette99::pick(n).to_rgba();
        n += 1;
        c.draw_series(curve.bins.iter().map(|b| {
            Rectangle::new(
                [(b.from, 100.0 * b.interval.0), (b.to, 100.0 * b.interval.1)],
                colour.mix(0.12).filled(),
            )
        }))
        .map_err(err)?;
        c.draw_series(LineSeries::new(steps(&|b| b.rate), colour.stroke_width(3)))
            .map_err(err)?
            .label(format!("{}: success (band: 95 % Wilson)", curve.label))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(3)));
        let monitors: Vec<String> = curve
            .bins
            .first()
            .map(|b| b.contacts.iter().map(|m| m.0.clone()).collect())
            .unwrap_or_default();
        for (k, name) in monitors.iter().enumerate() {
            let colour = Palette99::pick(n).to_rgba();
            n += 1;
            let pts = steps(&|b| b.contacts.get(k).map_or(0.0, |m| m.1));
            c.draw_series(DashedLineSeries::new(pts, 8, 5, colour.stroke_width(2)))
                .map_err(err)?
                .label(format!("{}: {name}", curve.label))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 16, y)], colour.stroke_width(2))
                });
        }
    }
    c.configure_series_labels()
        .position(SeriesLabelPosition::MiddleRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(err)?;
    root.present().map_err(err)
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

//! The plot of a run in the manner of the paper's Fig. 8: the x, y, z error to
//! the target, the sensed force and torque over time, one lane per motion
//! primitive showing when it contributed, and the path seen from above.
//! Millimetres, newtons and seconds; legends above the panels, never on the data.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use ebt_sim::Row;

/// Added to the last time on the time axes, so that a run that ends at its first
/// tick still has a range to draw (a nanosecond: invisible at any scale drawn).
const TIME_PAD: f64 = 1e-9;

/// What a run recorded for its plot, one sample per tick.
#[derive(Default)]
pub struct Recording {
    t: Vec<f64>,
    /// End-effector position minus the reference (the believed target), mm.
    error: Vec<[f64; 3]>,
    force: Vec<f64>,
    torque: Vec<f64>,
    /// Each primitive's path, and the ticks at which it was active.
    lanes: Vec<(String, Vec<usize>)>,
}

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type DrawResult<T> = Result<T, PlotError>;
/// A line of a time panel: its name, its colour, its value at each tick.
type Series<'f> = (&'f str, RGBColor, &'f dyn Fn(usize) -> f64);

fn err(e: DrawingAreaErrorKind<std::io::Error>) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Width of the label area left of every time panel: the lanes' names fit in it,
/// and every panel's time axis starts at the same pixel.
const LEFT: u32 = 150;

impl Recording {
    /// Records a tick; `reference` is where the error is measured from.
    pub fn push(&mut self, row: &Row, reference: &nalgebra::Vector3<f64>) {
        let k = self.t.len();
        self.t.push(row.t);
        let e = (row.ee.x - reference) * 1e3;
        self.error.push([e.x, e.y, e.z]);
        self.force.push(row.force.norm());
        self.torque.push(row.torque.norm());
        for path in row.active.split(';').filter(|p| !p.is_empty()) {
            match self.lanes.iter_mut().find(|(p, _)| p == path) {
                Some((_, ticks)) => ticks.push(k),
                None => self.lanes.push((path.to_string(), vec![k])),
            }
        }
    }

    /// Draws the panels into an SVG file; `of` names what the error is measured
    /// from ("target", or "origin" when there is no reference).
    pub fn svg(&self, path: &std::path::Path, title: &str, of: &str) -> DrawResult<()> {
        let Some(&last) = self.t.last() else {
            return Err(PlotError::NoTicks);
        };
        let lanes = self.lanes.len().max(1);
        let lanes_h = 60 + 26 * lanes as u32;
        let height = 40 + 210 + 190 + 170 + 150 + lanes_h + 420;
        let canvas = SVGBackend::new(path, (1000, height)).into_drawing_area();
        canvas.fill(&WHITE).map_err(err)?;
        let root = canvas.titled(title, ("sans-serif", 18)).map_err(err)?;
        let (z_area, rest) = root.split_vertically(210);
        let (xy_area, rest) = rest.split_vertically(190);
        let (f_area, rest) = rest.split_vertically(170);
        let (t_area, rest) = rest.split_vertically(150);
        let (lane_area, path_area) = rest.split_vertically(lanes_h);
        let t_end = last + TIME_PAD;
        // z spans the approach (centimetres), x and y the fit (millimetres): two panels.
        self.panel(
            &z_area,
            t_end,
            &format!("z error to {of} (mm)"),
            &[("z", BLUE, &|k| self.error[k][2])],
            0.5,
        )?;
        self.panel(
            &xy_area,
            t_end,
            &format!("x, y error to {of} (mm)"),
            &[
                ("x", RED, &|k| self.error[k][0]),
                ("y", RGBColor(0, 160, 60), &|k| self.error[k][1]),
            ],
            0.5,
        )?;
        self.panel(
            &f_area,
            t_end,
            "sensed force norm (N)",
            &[("|F|", BLACK, &|k| self.force[k])],
            1.0,
        )?;
        self.panel(
            &t_area,
            t_end,
            "sensed torque norm (N m)",
            &[("|T|", MAGENTA, &|k| self.torque[k])],
            0.1,
        )?;
        self.lanes(&canvas, &lane_area, t_end)?;
        self.path(&path_area, of)?;
        canvas.present().map_err(err)
    }

    /// One time panel: its series, their names in a legend above the plot.
    fn panel(
        &self,
        area: &Area,
        t_end: f64,
        what: &str,
        series: &[Series],
        min_span: f64,
    ) -> DrawResult<()> {
        let n = self.t.len();
        let (lo, hi) = series
            .iter()
            .flat_map(|(_, _, f)| (0..n).map(f))
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(v), b.max(v)));
        let pad = ((hi - lo) * 0.08).max(min_span);
        let (legend, area) = area.split_vertically(18);
        legend_strip(&legend, series.iter().map(|(name, c, _)| (*name, *c)))?;
        let mut c = ChartBuilder::on(&area)
            .margin_right(16)
            .margin_top(4)
            .x_label_area_size(30)
            .y_label_area_size(LEFT)
            .build_cartesian_2d(0.0..t_end, (lo - pad)..(hi + pad))
            .map_err(err)?;
        c.configure_mesh()
            .y_desc(what)
            .x_desc("time (s)")
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        for (_, colour, f) in series {
            c.draw_series(LineSeries::new(
                (0..n).map(|k| (self.t[k], f(k))),
                colour.stroke_width(2),
            ))
            .map_err(err)?;
        }
        Ok(())
    }

    /// One lane per primitive, its name left of it: a bar over each stretch of ticks
    /// it contributed in (a stretch is one bar, not one per tick).
    fn lanes(&self, canvas: &Area, area: &Area, t_end: f64) -> DrawResult<()> {
        let lanes = self.lanes.len().max(1);
        let (legend, area) = area.split_vertically(18);
        legend
            .draw(&Text::new(
                "active motion primitives (ConfigMotion contributions in force)",
                (LEFT as i32, 2),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(err)?;
        let mut c = ChartBuilder::on(&area)
            .margin_right(16)
            .x_label_area_size(30)
            .y_label_area_size(LEFT)
            .build_cartesian_2d(0.0..t_end, 0.0..lanes as f64)
            .map_err(err)?;
        c.configure_mesh()
            .disable_y_mesh()
            .y_labels(0)
            .x_desc("time (s)")
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        let period = if self.t.len() > 1 {
            self.t[1] - self.t[0]
        } else {
            0.05
        };
        let name_style = TextStyle::from(("sans-serif", 13).into_font())
            .pos(Pos::new(HPos::Right, VPos::Center));
        for (lane, (name, ticks)) in self.lanes.iter().enumerate() {
            let colour = Palette99::pick(lane).to_rgba();
            let y = (lanes - 1 - lane) as f64;
            c.draw_series(stretches(ticks).map(|(a, b)| {
                Rectangle::new(
                    [(self.t[a], y + 0.18), (self.t[b] + period, y + 0.82)],
                    colour.filled(),
                )
            }))
            .map_err(err)?;
            // The lane's name: the primitive's skill, the path's second-to-last element,
            // on the canvas left of the plot (the chart clips outside its area).
            let short = name.rsplit('/').nth(1).unwrap_or(name);
            let (px, py) = c.backend_coord(&(0.0, y + 0.5));
            canvas
                .draw(&Text::new(
                    short.to_string(),
                    (px - 8, py),
                    name_style.clone(),
                ))
                .map_err(err)?;
        }
        Ok(())
    }

    /// The path seen from above, y error over x error at equal scales: the whole path,
    /// and beside it the last 6 mm around where it ended (the fit, Shake's circle).
    fn path(&self, area: &Area, of: &str) -> DrawResult<()> {
        let (legend, area) = area.split_vertically(18);
        let (whole, near) = area.split_horizontally(LEFT + 400);
        legend_strip(
            &legend,
            [
                ("path", RGBColor(40, 40, 40)),
                ("start", BLUE),
                ("end", RED),
            ]
            .into_iter(),
        )?;
        let (mut lo, mut hi) = (f64::MAX, f64::MIN);
        for e in &self.error {
            lo = lo.min(e[0]).min(e[1]);
            hi = hi.max(e[0]).max(e[1]);
        }
        let pad = ((hi - lo) * 0.08).max(0.5);
        self.path_chart(&whole, (lo - pad, hi + pad), (lo - pad, hi + pad), of, LEFT)?;
        let end = self.error[self.error.len() - 1];
        let span = |c: f64| (c - 6.0, c + 6.0);
        self.path_chart(&near, span(end[0]), span(end[1]), of, 60)
    }

    fn path_chart(
        &self,
        area: &Area,
        x: (f64, f64),
        y: (f64, f64),
        of: &str,
        left: u32,
    ) -> DrawResult<()> {
        let mut c = ChartBuilder::on(area)
            .margin_top(4)
            .margin_right(16)
            .x_label_area_size(34)
            .y_label_area_size(left)
            .build_cartesian_2d(x.0..x.1, y.0..y.1)
            .map_err(err)?;
        let (x_desc, y_desc) = if left == LEFT {
            (
                format!("x error to {of} (mm)"),
                format!("y error to {of} (mm), seen from above"),
            )
        } else {
            (
                "x (mm), the last 6 mm around the end".to_string(),
                String::new(),
            )
        };
        c.configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(err)?;
        c.draw_series(LineSeries::new(
            self.error.iter().map(|e| (e[0], e[1])),
            RGBColor(40, 40, 40).stroke_width(2),
        ))
        .map_err(err)?;
        // Markers are not clipped: only those inside the window are drawn.
        let inside = |e: &[f64; 3]| x.0 <= e[0] && e[0] <= x.1 && y.0 <= e[1] && e[1] <= y.1;
        let (first, last) = (self.error[0], self.error[self.error.len() - 1]);
        let marks = [(first, BLUE), (last, RED)];
        c.draw_series(
            marks
                .iter()
                .filter(|(e, _)| inside(e))
                .map(|(e, colour)| Circle::new((e[0], e[1]), 6, colour.filled())),
        )
        .map_err(err)?;
        Ok(())
    }
}

/// The runs of consecutive ticks in `ticks` (sorted), as (first, last).
fn stretches(ticks: &[usize]) -> impl Iterator<Item = (usize, usize)> + '_ {
    let mut i = 0;
    std::iter::from_fn(move || {
        let a = *ticks.get(i)?;
        let mut b = a;
        i += 1;
        while ticks.get(i) == Some(&(b + 1)) {
            b += 1;
            i += 1;
        }
        Some((a, b))
    })
}

/// A legend in a strip above a panel: a coloured line and a name per series.
fn legend_strip<'n>(
    strip: &Area,
    entries: impl Iterator<Item = (&'n str, RGBColor)>,
) -> DrawResult<()> {
    let mut x = LEFT as i32;
    for (name, colour) in entries {
        strip
            .draw(&PathElement::new(
                [(x, 10), (x + 22, 10)],
                colour.stroke_width(3),
            ))
            .map_err(err)?;
        strip
            .draw(&Text::new(
                name.to_string(),
                (x + 28, 3),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(err)?;
        x += 40 + 8 * name.len() as i32;
    }
    Ok(())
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

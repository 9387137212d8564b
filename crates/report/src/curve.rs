//! Sweep success rates as step curves over the varied value, each with its 95 %
//! Wilson band, and contact rates dashed.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::plot::PlotError;

/// One sweep to draw: its label, the varied key, and its bins.
pub struct Curve {
    /// The legend's label.
    pub label: String,
    /// The varied key, for the x axis.
    pub key: String,
    /// The unit the x axis shows the key in.
    pub unit: crate::Unit,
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

/// The chart the curves are drawn on: the varied value (in its unit) against the rate (%).
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

fn err(e: DrawingAreaErrorKind<std::io::Error>) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Success rate over the varied value, one step curve per sweep with its 95 % Wilson
/// band and a marker at each bin's centre (each sweep its own shape, shifted a little
/// so that curves on top of each other stay apart); contact rates dashed. The
/// legend is under the chart, off the data.
pub fn curves(path: &std::path::Path, title: &str, curves: &[Curve]) -> Result<(), PlotError> {
    let unit = curves.first().map_or(crate::Unit::PLAIN, |c| c.unit);
    let (lo, hi) = x_range(curves, unit)?;
    let legend_h = 16 + 20 * legend_entries(curves).div_ceil(2) as u32;
    let root = SVGBackend::new(path, (960, 480 + legend_h)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 18)).map_err(err)?;
    let (chart, legend) = root.split_vertically(480 - 30);
    let mut c = ChartBuilder::on(&chart)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..hi, 0.0..105.0)
        .map_err(err)?;
    let key = curves.first().map_or("", |c| c.key.as_str());
    c.configure_mesh()
        .x_desc(unit.label(key))
        .y_desc("rate (%)")
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 13))
        .draw()
        .map_err(err)?;
    let mut drawn = Drawn {
        unit,
        // Each sweep's markers sit this much apart, so equal rates do not hide each other.
        nudge: (hi - lo) * 0.012,
        sweeps: curves.len(),
        colours: 0,
        dashes: 0,
        keys: Vec::new(),
    };
    for (i, curve) in curves.iter().enumerate() {
        drawn.sweep(&mut c, i, curve)?;
    }
    for (k, key) in drawn.keys.iter().enumerate() {
        draw_key(&legend, k, key)?;
    }
    root.present().map_err(err)
}

/// The varied value's range over every bin of every sweep, in the unit shown.
fn x_range(curves: &[Curve], unit: crate::Unit) -> Result<(f64, f64), PlotError> {
    let (lo, hi) = curves
        .iter()
        .flat_map(|c| c.bins.iter())
        .fold((f64::MAX, f64::MIN), |(a, b), bin| {
            (a.min(bin.from), b.max(bin.to))
        });
    if lo >= hi {
        return Err(PlotError::NoBins);
    }
    Ok((lo * unit.scale, hi * unit.scale))
}

/// The legend's lines: one per sweep and one per contact monitor of each.
fn legend_entries(curves: &[Curve]) -> usize {
    curves
        .iter()
        .map(|c| 1 + c.bins.first().map_or(0, |b| b.contacts.len()))
        .sum()
}

/// A line of the legend: its text, its colour, and whether its line is dashed.
struct LegendKey {
    text: String,
    colour: RGBAColor,
    dashed: bool,
}

/// The curves drawn so far and what the next one depends on: the palette's next
/// colour, how many contact lines are drawn (each later one thinner), the legend.
struct Drawn {
    unit: crate::Unit,
    /// How far apart neighbouring sweeps' markers are shifted.
    nudge: f64,
    /// How many sweeps the chart has.
    sweeps: usize,
    colours: usize,
    /// Contact rates drawn so far: as with the success lines, each later one is
    /// thinner, so equal rates of two sweeps (a strike count both share) both show.
    dashes: u32,
    keys: Vec<LegendKey>,
}

impl Drawn {
    /// The palette's next colour.
    fn colour(&mut self) -> RGBAColor {
        let colour = Palette99::pick(self.colours).to_rgba();
        self.colours += 1;
        colour
    }

    /// The `i`-th sweep: its band, its success line, its markers, then its contact rates.
    fn sweep(&mut self, c: &mut Chart, i: usize, curve: &Curve) -> Result<(), PlotError> {
        let colour = self.colour();
        let x = |v: f64| v * self.unit.scale;
        c.draw_series(curve.bins.iter().map(|b| {
            Rectangle::new(
                [
                    (x(b.from), 100.0 * b.interval.0),
                    (x(b.to), 100.0 * b.interval.1),
                ],
                colour.mix(0.12).filled(),
            )
        }))
        .map_err(err)?;
        // Each later curve is drawn thinner, over the earlier: where two coincide, both
        // show (a narrow line inside a wide one).
        let width = 7u32.saturating_sub(2 * i as u32).max(2);
        c.draw_series(LineSeries::new(
            self.steps(curve, &|b| b.rate),
            colour.stroke_width(width),
        ))
        .map_err(err)?;
        self.markers(c, i, curve, colour)?;
        self.keys.push(LegendKey {
            text: format!("{}: success, 95 % Wilson band", curve.label),
            colour,
            dashed: false,
        });
        self.contacts(c, curve)
    }

    /// A rate of each bin as a step curve over the bins' ranges, in %.
    fn steps(&self, curve: &Curve, rate: &dyn Fn(&CurveBin) -> f64) -> Vec<(f64, f64)> {
        let x = |v: f64| v * self.unit.scale;
        curve
            .bins
            .iter()
            .flat_map(|b| [(x(b.from), 100.0 * rate(b)), (x(b.to), 100.0 * rate(b))])
            .collect::<Vec<_>>()
    }

    /// A marker at each bin's centre, the `i`-th sweep's shape, shifted off its neighbours'.
    fn markers(
        &self,
        c: &mut Chart,
        i: usize,
        curve: &Curve,
        colour: RGBAColor,
    ) -> Result<(), PlotError> {
        let x = |v: f64| v * self.unit.scale;
        let offset = (i as f64 - (self.sweeps as f64 - 1.0) / 2.0) * self.nudge;
        let centres = curve
            .bins
            .iter()
            .map(move |b| ((x(b.from) + x(b.to)) / 2.0 + offset, 100.0 * b.rate));
        match i % 3 {
            0 => c
                .draw_series(centres.map(|p| Circle::new(p, 5, colour.filled())))
                .map(|_| ()),
            1 => c
                .draw_series(centres.map(|p| TriangleMarker::new(p, 7, colour.filled())))
                .map(|_| ()),
            _ => c
                .draw_series(centres.map(|p| Cross::new(p, 6, colour.stroke_width(3))))
                .map(|_| ()),
        }
        .map_err(err)
    }

    /// Each contact monitor's rate of the sweep, dashed, each in a colour of its own.
    fn contacts(&mut self, c: &mut Chart, curve: &Curve) -> Result<(), PlotError> {
        let monitors: Vec<String> = curve
            .bins
            .first()
            .map(|b| b.contacts.iter().map(|m| m.0.clone()).collect())
            .unwrap_or_default();
        for (k, name) in monitors.iter().enumerate() {
            let colour = self.colour();
            let pts = self.steps(curve, &|b| b.contacts.get(k).map_or(0.0, |m| m.1));
            let width = 6u32.saturating_sub(2 * self.dashes).max(2);
            self.dashes += 1;
            c.draw_series(DashedLineSeries::new(pts, 8, 5, colour.stroke_width(width)))
                .map_err(err)?;
            self.keys.push(LegendKey {
                text: format!("{}: {name} (dashed)", curve.label),
                colour,
                dashed: true,
            });
        }
        Ok(())
    }
}

/// The `k`-th line of the legend, two to a row: a short line (broken for a dashed
/// one) and its text.
fn draw_key(
    legend: &DrawingArea<SVGBackend, Shift>,
    k: usize,
    key: &LegendKey,
) -> Result<(), PlotError> {
    let (col, row) = ((k % 2) as i32, (k / 2) as i32);
    let (x0, y0) = (72 + 440 * col, 8 + 20 * row);
    let line = [(x0, y0 + 7), (x0 + 24, y0 + 7)];
    if key.dashed {
        legend
            .draw(&PathElement::new(
                [line[0], (x0 + 9, y0 + 7)],
                key.colour.stroke_width(2),
            ))
            .map_err(err)?;
        legend
            .draw(&PathElement::new(
                [(x0 + 15, y0 + 7), line[1]],
                key.colour.stroke_width(2),
            ))
            .map_err(err)?;
    } else {
        legend
            .draw(&PathElement::new(line, key.colour.stroke_width(3)))
            .map_err(err)?;
    }
    legend
        .draw(&Text::new(
            key.text.clone(),
            (x0 + 32, y0),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(err)?;
    Ok(())
}

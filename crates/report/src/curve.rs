//! Sweep success rates as step curves over the varied value, each with its 95 %
//! Wilson band, and contact rates dashed.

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
/// band and a marker at each bin's centre (each sweep its own shape, shifted a little
/// so that curves on top of each other stay apart); contact rates dashed. The
/// legend is under the chart, off the data.
pub fn curves(path: &std::path::Path, title: &str, curves: &[Curve]) -> Result<(), PlotError> {
    let err = |e: DrawingAreaErrorKind<std::io::Error>| PlotError::Draw(e.to_string());
    let unit = curves.first().map_or(crate::Unit::PLAIN, |c| c.unit);
    let (lo, hi) = curves
        .iter()
        .flat_map(|c| c.bins.iter())
        .fold((f64::MAX, f64::MIN), |(a, b), bin| {
            (a.min(bin.from), b.max(bin.to))
        });
    if lo >= hi {
        return Err(PlotError::NoBins);
    }
    let (lo, hi) = (lo * unit.scale, hi * unit.scale);
    let entries: usize = curves
        .iter()
        .map(|c| 1 + c.bins.first().map_or(0, |b| b.contacts.len()))
        .sum();
    let legend_h = 16 + 20 * entries.div_ceil(2) as u32;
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
    let mut n = 0;
    // Contact rates drawn so far: as with the success lines, each later one is
    // thinner, so equal rates of two sweeps (a strike count both share) both show.
    let mut dashes = 0u32;
    let mut keys: Vec<(String, RGBAColor, bool)> = Vec::new();
    // Each sweep's markers sit this much apart, so equal rates do not hide each other.
    let nudge = (hi - lo) * 0.012;
    for (i, curve) in curves.iter().enumerate() {
        let x = |v: f64| v * unit.scale;
        let steps = |rate: &dyn Fn(&CurveBin) -> f64| {
            curve
                .bins
                .iter()
                .flat_map(|b| [(x(b.from), 100.0 * rate(b)), (x(b.to), 100.0 * rate(b))])
                .collect::<Vec<_>>()
        };
        let colour = Palette99::pick(n).to_rgba();
        n += 1;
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
            steps(&|b| b.rate),
            colour.stroke_width(width),
        ))
        .map_err(err)?;
        let offset = (i as f64 - (curves.len() as f64 - 1.0) / 2.0) * nudge;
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
        .map_err(err)?;
        keys.push((
            format!("{}: success, 95 % Wilson band", curve.label),
            colour,
            false,
        ));
        let monitors: Vec<String> = curve
            .bins
            .first()
            .map(|b| b.contacts.iter().map(|m| m.0.clone()).collect())
            .unwrap_or_default();
        for (k, name) in monitors.iter().enumerate() {
            let colour = Palette99::pick(n).to_rgba();
            n += 1;
            let pts = steps(&|b| b.contacts.get(k).map_or(0.0, |m| m.1));
            let width = 6u32.saturating_sub(2 * dashes).max(2);
            dashes += 1;
            c.draw_series(DashedLineSeries::new(pts, 8, 5, colour.stroke_width(width)))
                .map_err(err)?;
            keys.push((format!("{}: {name} (dashed)", curve.label), colour, true));
        }
    }
    for (k, (text, colour, dashed)) in keys.iter().enumerate() {
        let (col, row) = ((k % 2) as i32, (k / 2) as i32);
        let (x0, y0) = (72 + 440 * col, 8 + 20 * row);
        let line = [(x0, y0 + 7), (x0 + 24, y0 + 7)];
        if *dashed {
            legend
                .draw(&PathElement::new(
                    [line[0], (x0 + 9, y0 + 7)],
                    colour.stroke_width(2),
                ))
                .map_err(err)?;
            legend
                .draw(&PathElement::new(
                    [(x0 + 15, y0 + 7), line[1]],
                    colour.stroke_width(2),
                ))
                .map_err(err)?;
        } else {
            legend
                .draw(&PathElement::new(line, colour.stroke_width(3)))
                .map_err(err)?;
        }
        legend
            .draw(&Text::new(
                text.clone(),
                (x0 + 32, y0),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(err)?;
    }
    root.present().map_err(err)
}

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

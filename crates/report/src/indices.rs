//! Robustness studies side by side: for each drawn parameter (a row), each
//! study's first-order Sobol index as a bar with its 95 % interval as a
//! whisker; the legend gives each study's success rate with its interval.

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::plot::PlotError;

/// The studies to draw over the same parameters.
pub struct Indices {
    /// Each row's label: the parameter and its range, for people.
    pub rows: Vec<String>,
    /// The studies, one bar colour each.
    pub studies: Vec<Study>,
}

/// One study: its legend line and its indices (none: the outcome never varied).
pub struct Study {
    /// The legend's text: the experiment and its success rate.
    pub label: String,
    /// Each row's index and its interval, in the order of the rows.
    pub indices: Option<Vec<(f64, (f64, f64))>>,
}

fn err(e: DrawingAreaErrorKind<std::io::Error>) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Each row this tall per study, in pixels.
const BAR_PX: u32 = 14;
/// The row labels' column.
const LABEL_PX: u32 = 300;

/// Writes the chart of `indices` to `path` (SVG).
pub fn index_bars(path: &std::path::Path, title: &str, indices: &Indices) -> Result<(), PlotError> {
    let (rows, n) = (indices.rows.len(), indices.studies.len());
    if rows == 0 || n == 0 {
        return Err(PlotError::NoBins);
    }
    let chart_h = 90 + rows as u32 * (BAR_PX * n as u32 + 14);
    let legend_h = 20 + 20 * n as u32;
    let width = 1000;
    let canvas = SVGBackend::new(path, (width, chart_h + legend_h)).into_drawing_area();
    canvas.fill(&WHITE).map_err(err)?;
    let root = canvas.titled(title, ("sans-serif", 18)).map_err(err)?;
    let (chart, legend) = root.split_vertically(chart_h - 30);
    let (_, plot) = chart.split_horizontally(LABEL_PX);
    let mut c = ChartBuilder::on(&plot)
        .margin(12)
        .x_label_area_size(44)
        .build_cartesian_2d(-0.05..1.0, 0.0..rows as f64)
        .map_err(err)?;
    c.configure_mesh()
        .y_labels(0)
        .disable_y_mesh()
        .x_desc("first-order Sobol index: the share of the outcome's variance this parameter explains alone")
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 13))
        .draw()
        .map_err(err)?;
    let label_style = TextStyle::from(("sans-serif", 13)).pos(Pos::new(HPos::Right, VPos::Center));
    for (i, row) in indices.rows.iter().enumerate() {
        // Row 0 at the top.
        let centre = rows as f64 - i as f64 - 0.5;
        let (_, py) = c.backend_coord(&(0.0, centre));
        let at = (LABEL_PX as i32 - 8, py);
        canvas
            .draw(&Text::new(row.clone(), at, label_style.clone()))
            .map_err(err)?;
        for (s, study) in indices.studies.iter().enumerate() {
            let Some(values) = &study.indices else {
                continue;
            };
            let (index, (low, high)) = values[i];
            let colour = Palette99::pick(s).to_rgba();
            // The study's slot in the row, top to bottom in legend order.
            let slot = 0.8 / n as f64;
            let top = centre + 0.4 - slot * s as f64;
            let (y0, y1) = (top - slot * 0.85, top);
            let bar = Rectangle::new([(0.0, y0), (index.max(0.0), y1)], colour.filled());
            c.draw_series([bar]).map_err(err)?;
            let mid = (y0 + y1) / 2.0;
            let whisker = [(low.max(-0.05), mid), (high.min(1.0), mid)];
            c.draw_series([PathElement::new(whisker, BLACK.stroke_width(1))])
                .map_err(err)?;
        }
    }
    draw_legend(&legend, indices)?;
    canvas.present().map_err(err)
}

/// One legend line per study: its colour, and its label.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    indices: &Indices,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let draw = |e: DrawingAreaErrorKind<DB::ErrorType>| PlotError::Draw(e.to_string());
    for (s, study) in indices.studies.iter().enumerate() {
        let y = 8 + 20 * s as i32;
        let colour = Palette99::pick(s).to_rgba();
        area.draw(&Rectangle::new(
            [(LABEL_PX as i32, y), (LABEL_PX as i32 + 24, y + 12)],
            colour.filled(),
        ))
        .map_err(draw)?;
        let text = match study.indices {
            Some(_) => study.label.clone(),
            None => format!(
                "{} (every trial ended alike: nothing to explain)",
                study.label
            ),
        };
        area.draw(&Text::new(
            text,
            (LABEL_PX as i32 + 32, y),
            ("sans-serif", 13),
        ))
        .map_err(draw)?;
    }
    Ok(())
}

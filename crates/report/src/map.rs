//! A grid sweep over two keys as a heat map: one rectangle per cell coloured by
//! its success rate, with the count, the rate and its 95 % Wilson interval
//! written in it, and a colour bar. Cells are drawn the same size whatever their
//! bins' widths: the axes name each bin's range.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::plot::PlotError;
use crate::stats::wilson;

/// A grid to draw: the keys on x and y, each one's bin edges, and the cells.
pub struct Map {
    /// The key on the x axis and its bin edges.
    pub x: (String, Vec<f64>),
    /// The key on the y axis and its bin edges.
    pub y: (String, Vec<f64>),
    /// The units the x and y axes show their keys in.
    pub units: [crate::Unit; 2],
    /// The cells.
    pub cells: Vec<MapCell>,
}

/// One cell: its bin on each axis (indices into the edges) and its counts.
pub struct MapCell {
    /// The x bin.
    pub x: usize,
    /// The y bin.
    pub y: usize,
    /// Trials that succeeded.
    pub successes: usize,
    /// Trials run.
    pub trials: usize,
}

/// The chart the cells are drawn on: one unit square per cell.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;

fn err(e: DrawingAreaErrorKind<std::io::Error>) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Writes the heat map of `map` to `path` (SVG).
pub fn heat_map(path: &std::path::Path, title: &str, map: &Map) -> Result<(), PlotError> {
    let (nx, ny) = (
        map.x.1.len().saturating_sub(1),
        map.y.1.len().saturating_sub(1),
    );
    if nx == 0 || ny == 0 || map.cells.is_empty() {
        return Err(PlotError::NoBins);
    }
    // Wide enough for the cells and for the title (about 9 px a character at 18 px).
    let width = (180 + 110 * nx as u32)
        .max(40 + 9 * title.chars().count() as u32)
        .clamp(640, 1600);
    let height = (150 + 60 * ny as u32).clamp(420, 1200);
    let canvas = SVGBackend::new(path, (width, height)).into_drawing_area();
    canvas.fill(&WHITE).map_err(err)?;
    let root = canvas.titled(title, ("sans-serif", 18)).map_err(err)?;
    let (plot, bar) = root.split_horizontally(width - 110);
    let [ux, uy] = map.units;
    let y_label_width = (0..ny)
        .map(|j| bin_label(&map.y.1, j, uy).len())
        .max()
        .unwrap_or(0) as u32;
    let mut c = ChartBuilder::on(&plot)
        .margin(12)
        .x_label_area_size(48)
        .y_label_area_size(30 + 7 * y_label_width)
        .build_cartesian_2d(0.0..nx as f64, 0.0..ny as f64)
        .map_err(err)?;
    c.configure_mesh()
        .disable_mesh()
        .x_labels(0)
        .y_labels(0)
        .x_desc(ux.label(&map.x.0))
        .y_desc(uy.label(&map.y.0))
        .axis_desc_style(("sans-serif", 13))
        .draw()
        .map_err(err)?;
    bin_ranges(&canvas, &c, map)?;
    for cell in &map.cells {
        draw_cell(&mut c, cell)?;
    }
    colour_bar(&bar).map_err(err)?;
    canvas.present().map_err(err)
}

/// The range of bin `i` of `edges`, in unit `u`.
fn bin_label(edges: &[f64], i: usize, u: crate::Unit) -> String {
    format!("{}..{}", u.number(edges[i]), u.number(edges[i + 1]))
}

/// Each bin's range under its column and left of its row, on the whole canvas
/// (the chart would clip text outside its plotting area).
fn bin_ranges(canvas: &Area, c: &Chart, map: &Map) -> Result<(), PlotError> {
    let [ux, uy] = map.units;
    let (nx, ny) = (
        map.x.1.len().saturating_sub(1),
        map.y.1.len().saturating_sub(1),
    );
    let tick = TextStyle::from(("sans-serif", 12).into_font());
    for i in 0..nx {
        let (px, py) = c.backend_coord(&(i as f64 + 0.5, 0.0));
        let style = tick.clone().pos(Pos::new(HPos::Center, VPos::Top));
        canvas
            .draw(&Text::new(bin_label(&map.x.1, i, ux), (px, py + 8), style))
            .map_err(err)?;
    }
    for j in 0..ny {
        let (px, py) = c.backend_coord(&(0.0, j as f64 + 0.5));
        let style = tick.clone().pos(Pos::new(HPos::Right, VPos::Center));
        canvas
            .draw(&Text::new(bin_label(&map.y.1, j, uy), (px - 8, py), style))
            .map_err(err)?;
    }
    Ok(())
}

/// A cell's colour and the lines written in it: its count, its rate and its
/// interval, or that it had no trials.
fn cell_look(cell: &MapCell) -> (RGBColor, Vec<String>) {
    if cell.trials == 0 {
        return (RGBColor(220, 220, 220), vec!["no trials".to_string()]);
    }
    let rate = cell.successes as f64 / cell.trials as f64;
    let (lo, hi) = wilson(cell.successes, cell.trials);
    (
        ViridisRGB::get_color(rate),
        vec![
            format!("{}/{} = {:.0}%", cell.successes, cell.trials, 100.0 * rate),
            format!("95%: {:.0}-{:.0}%", 100.0 * lo, 100.0 * hi),
        ],
    )
}

/// One cell: its square, a white border, and its lines centred in it.
fn draw_cell(c: &mut Chart, cell: &MapCell) -> Result<(), PlotError> {
    let (x, y) = (cell.x as f64, cell.y as f64);
    let corners = [(x, y), (x + 1.0, y + 1.0)];
    let (fill, lines) = cell_look(cell);
    c.draw_series([Rectangle::new(corners, fill.filled())])
        .map_err(err)?;
    c.draw_series([Rectangle::new(corners, WHITE.stroke_width(2))])
        .map_err(err)?;
    // Dark text on the light end of the scale, light text on the dark end.
    let ink = if luminance(fill) > 0.5 { BLACK } else { WHITE };
    let style = TextStyle::from(("sans-serif", 13).into_font())
        .color(&ink)
        .pos(Pos::new(HPos::Center, VPos::Center));
    let n = lines.len() as i32;
    let centre = (x + 0.5, y + 0.5);
    for (k, line) in lines.into_iter().enumerate() {
        let dy = (2 * k as i32 - (n - 1)) * 9;
        c.plotting_area()
            .draw(&(EmptyElement::at(centre) + Text::new(line, (0, dy), style.clone())))
            .map_err(err)?;
    }
    Ok(())
}

/// The scale from 0 % to 100 %, right of the map.
fn colour_bar(
    area: &DrawingArea<SVGBackend, Shift>,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let (_, h) = area.dim_in_pixel();
    let (top, bottom) = (40_i32, h as i32 - 60);
    let steps = 100;
    for s in 0..steps {
        let rate = 1.0 - f64::from(s) / f64::from(steps);
        let y0 = top + (bottom - top) * s / steps;
        let y1 = top + (bottom - top) * (s + 1) / steps;
        area.draw(&Rectangle::new(
            [(20, y0), (44, y1 + 1)],
            ViridisRGB::get_color(rate).filled(),
        ))?;
    }
    area.draw(&Rectangle::new(
        [(20, top), (44, bottom)],
        BLACK.stroke_width(1),
    ))?;
    let style =
        TextStyle::from(("sans-serif", 12).into_font()).pos(Pos::new(HPos::Left, VPos::Center));
    for pct in [0, 25, 50, 75, 100] {
        let y = bottom - (bottom - top) * pct / 100;
        area.draw(&PathElement::new([(44, y), (50, y)], BLACK))?;
        area.draw(&Text::new(format!("{pct}%"), (54, y), style.clone()))?;
    }
    area.draw(&Text::new(
        "success",
        (14, top - 18),
        TextStyle::from(("sans-serif", 12).into_font()),
    ))?;
    Ok(())
}

/// Relative luminance of an sRGB colour, 0 (black) to 1 (white), near enough to
/// choose the text's ink.
fn luminance(c: RGBColor) -> f64 {
    (0.2126 * f64::from(c.0) + 0.7152 * f64::from(c.1) + 0.0722 * f64::from(c.2)) / 255.0
}

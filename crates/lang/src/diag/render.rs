//! Diagnostics drawn for people: through miette, in the manner of rustc, or as
//! a short excerpt where miette should not draw the source.

use std::fmt;

use super::diagnostic::Diagnostic;
use super::miette_diag::MietteDiag;
use super::source::{SourceMap, Span};

/// How to draw diagnostics for people.
#[derive(Clone, Copy, Debug)]
pub struct Style {
    /// Colours (only on a terminal, never with NO_COLOR).
    pub color: bool,
    /// Wrap width of the text; the default is wide enough that snapshots stay stable.
    pub width: usize,
}

impl Default for Style {
    fn default() -> Style {
        Style {
            color: false,
            width: 100,
        }
    }
}

/// Lines longer than this, or holding control characters, are shown as an excerpt
/// around the label instead of whole (miette draws whole lines, and fails on huge ones).
const MAX_DRAWN_LINE: usize = 240;

/// Renders one diagnostic in the manner of rustc, through miette's graphical handler.
pub fn render_human(sources: &SourceMap, diag: &Diagnostic, style: Style) -> String {
    // Spans from other parsers (YAML) may fall inside a character: widen them to whole ones.
    let mut diag = diag.clone();
    for l in &mut diag.labels {
        let text = &sources.get(l.span.file()).text;
        let (mut a, mut b) = (
            (l.span.start as usize).min(text.len()),
            (l.span.end as usize).min(text.len()),
        );
        while !text.is_char_boundary(a) {
            a -= 1;
        }
        while !text.is_char_boundary(b) {
            b += 1;
        }
        l.span = Span::new(l.span.file(), a, b.max(a));
    }
    if !drawable(sources, &diag) {
        return render_excerpt(sources, &diag);
    }
    render_miette(sources, &diag, style)
}

/// Whether every line miette would draw (the labelled lines and one either side) is short, plain text.
fn drawable(sources: &SourceMap, diag: &Diagnostic) -> bool {
    diag.labels.iter().all(|l| {
        let file = sources.get(l.span.file());
        let (first, _) = file.line_col(l.span.start as usize);
        let (last, _) = file.line_col(l.span.end as usize);
        (first.saturating_sub(1).max(1)..=last + 1).all(|n| {
            file.line(n).is_none_or(|t| {
                t.len() <= MAX_DRAWN_LINE && !t.chars().any(|c| c.is_control() && c != '\t')
            })
        })
    })
}

/// A compact rendering for sources miette should not draw: position, and a short
/// escaped excerpt of the labelled text.
fn render_excerpt(sources: &SourceMap, diag: &Diagnostic) -> String {
    let mut out = format!("{}[ebt::{}]: {}\n", diag.severity, diag.code, diag.message);
    for label in &diag.labels {
        let file = sources.get(label.span.file());
        let (line, col) = file.line_col(label.span.start as usize);
        let start = label.span.start as usize;
        let mut from = start.saturating_sub(30);
        while !file.text.is_char_boundary(from) {
            from -= 1;
        }
        let end_want = (start + label.span.len().clamp(1, 40)).min(file.text.len());
        let mut to = end_want;
        while !file.text.is_char_boundary(to) {
            to += 1;
        }
        let before: String = file.text[from..start].escape_debug().collect();
        let marked: String = file.text[start..to].escape_debug().collect();
        let _ = fmt::Write::write_fmt(
            &mut out,
            format_args!(
                "  --> {}:{line}:{col}\n   | …{before}{marked}…\n   |  {}{} {}\n",
                file.name,
                " ".repeat(before.chars().count()),
                "^".repeat(marked.chars().count().max(1)),
                label.message
            ),
        );
    }
    if let Some(help) = &diag.help {
        out.push_str(&format!("  help: {help}\n"));
    }
    out
}

fn render_miette(sources: &SourceMap, diag: &Diagnostic, style: Style) -> String {
    use miette::{GraphicalReportHandler, GraphicalTheme};
    let theme = if style.color {
        GraphicalTheme::unicode()
    } else {
        GraphicalTheme::unicode_nocolor()
    };
    let handler = GraphicalReportHandler::new_themed(theme)
        .with_width(style.width)
        .with_links(false);
    let report = MietteDiag::new(sources, diag);
    let mut out = String::new();
    if handler.render_report(&mut out, &report).is_err() {
        out = format!("{}: {}\n", diag.severity, diag.message);
    }
    out
}

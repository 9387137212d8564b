//! Diagnostics: source files, spans, and the errors and warnings that point into them.
//!
//! The library only builds [`Diagnostic`]s; the CLI renders them, through miette
//! for people ([`render_human`]) or as one JSON document for tools ([`DiagnosticReport`]).

use std::fmt;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

pub use crate::code::Code;

/// Which loaded file a span points into.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct FileId(pub u32);

/// A byte range in one loaded file.
///
/// Spans compare equal whatever their position, so that AST equality in tests
/// is about structure only (the kdl-rs habit).
#[derive(Clone, Copy, Debug, Default)]
pub struct Span {
    pub(crate) file: u32,
    pub(crate) start: u32,
    pub(crate) end: u32,
}

impl PartialEq for Span {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
impl Eq for Span {}

impl Span {
    /// The bytes `start..end` of `file`.
    pub fn new(file: FileId, start: usize, end: usize) -> Span {
        Span {
            file: file.0,
            start: start as u32,
            end: end as u32,
        }
    }
    /// The file it lies in.
    pub fn file(&self) -> FileId {
        FileId(self.file)
    }
    /// Its byte range.
    pub fn range(&self) -> std::ops::Range<usize> {
        self.start as usize..self.end as usize
    }
    /// Its length in bytes.
    pub fn len(&self) -> usize {
        (self.end - self.start) as usize
    }
    /// Whether it covers no byte.
    pub fn is_empty(&self) -> bool {
        self.end == self.start
    }
}

/// One loaded file: its name as the user gave it, its text and where its lines start.
#[derive(Debug)]
pub struct SourceFile {
    pub(crate) name: String,
    /// The whole text.
    pub text: Arc<str>,
    line_starts: Vec<u32>,
}

impl SourceFile {
    /// A file of this name and text; its line starts are indexed once.
    pub fn new(name: String, text: Arc<str>) -> SourceFile {
        let mut line_starts = vec![0];
        line_starts.extend(memchr_newlines(&text));
        SourceFile {
            name,
            text,
            line_starts,
        }
    }

    /// The name it was loaded under (its path as given).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: usize) -> (usize, usize) {
        let offset = offset.min(self.text.len());
        let line = self.line_starts.partition_point(|&s| s as usize <= offset) - 1;
        let start = self.line_starts[line] as usize;
        let mut end = offset;
        while !self.text.is_char_boundary(end) {
            end -= 1;
        }
        (line + 1, self.text[start..end].chars().count() + 1)
    }

    /// The text a span covers.
    pub fn slice(&self, span: Span) -> &str {
        let r = span.range();
        self.text.get(r).unwrap_or("")
    }

    /// The text of 1-based line `n`, without its newline.
    pub fn line(&self, n: usize) -> Option<&str> {
        let start = *self.line_starts.get(n.checked_sub(1)?)? as usize;
        let end = self
            .line_starts
            .get(n)
            .map_or(self.text.len(), |&e| e as usize - 1);
        self.text.get(start..end)
    }
}

fn memchr_newlines(text: &str) -> impl Iterator<Item = u32> + '_ {
    text.bytes()
        .enumerate()
        .filter(|&(_, b)| b == b'\n')
        .map(|(i, _)| i as u32 + 1)
}

/// Every file loaded for one command, indexed by [`FileId`].
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    /// Registers a file and gives its id.
    pub fn add(&mut self, name: String, text: Arc<str>) -> FileId {
        self.files.push(SourceFile::new(name, text));
        FileId(self.files.len() as u32 - 1)
    }
    /// The file with this id.
    pub fn get(&self, id: FileId) -> &SourceFile {
        &self.files[id.0 as usize]
    }
    /// The text a span covers, in whichever file it lies.
    pub fn slice(&self, span: Span) -> &str {
        self.get(span.file()).slice(span)
    }
    /// How many files are registered.
    pub fn len(&self) -> usize {
        self.files.len()
    }
    /// Whether no file is registered.
    pub fn is_empty(&self) -> bool {
        self.files.is_empty()
    }
}

/// How bad a diagnostic is: an error makes the input invalid, a warning does not.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Severity {
    /// The input is refused.
    Error,
    /// The input is accepted, but likely not what was meant.
    Warning,
}

impl fmt::Display for Severity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Severity::Error => "error",
            Severity::Warning => "warning",
        })
    }
}

/// A text pointed at by a diagnostic.
#[derive(Clone, Debug)]
pub struct Label {
    pub(crate) span: Span,
    pub(crate) message: String,
}

/// An error or warning about the user's input.
#[derive(Clone, Debug)]
pub struct Diagnostic {
    pub(crate) severity: Severity,
    /// A stable, kebab-case name of the problem (`unknown-child`), shown as `ebt::unknown-child`.
    pub code: Code,
    /// The one-line message.
    pub message: String,
    /// The first label is the primary one; it decides the reported line and column.
    pub(crate) labels: Vec<Label>,
    pub(crate) help: Option<String>,
}

impl Diagnostic {
    /// An error: the input is refused.
    pub fn error(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Error,
            code,
            message: message.into(),
            labels: Vec::new(),
            help: None,
        }
    }
    /// A warning: the input is accepted.
    pub fn warning(code: Code, message: impl Into<String>) -> Diagnostic {
        Diagnostic {
            severity: Severity::Warning,
            ..Diagnostic::error(code, message)
        }
    }
    /// Adds a label at `span`; the first is the primary one.
    pub fn label(mut self, span: Span, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label {
            span,
            message: message.into(),
        });
        self
    }
    /// Sets the help line: the suggested fix.
    pub fn help(mut self, help: impl Into<String>) -> Diagnostic {
        self.help = Some(help.into());
        self
    }
    /// Sets the help line, if there is one.
    pub fn help_opt(mut self, help: Option<String>) -> Diagnostic {
        self.help = help;
        self
    }
    /// Whether it is an error.
    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
    /// The primary label: where the diagnostic points.
    pub fn primary(&self) -> Option<&Label> {
        self.labels.first()
    }
}

/// Orders diagnostics by file and position (errors before warnings at one place),
/// and shortens names quoted in their texts, so that a 200,000-character
/// identifier does not make a 200,000-character message.
pub(crate) fn finish(diags: &mut [Diagnostic]) {
    diags.sort_by_key(|d| {
        let at = d.primary().map(|l| (l.span.file, l.span.start));
        (at, d.severity)
    });
    for d in diags.iter_mut() {
        clip_quoted(&mut d.message);
        if let Some(h) = &mut d.help {
            clip_quoted(h);
        }
        for l in &mut d.labels {
            clip_quoted(&mut l.message);
        }
    }
}

/// Longer `quoted` names than this are shown by their start and end.
const MAX_QUOTED: usize = 100;

fn clip_quoted(text: &mut String) {
    if text.len() <= MAX_QUOTED {
        return;
    }
    let mut out = String::with_capacity(text.len().min(4 * MAX_QUOTED));
    for (i, part) in text.split('`').enumerate() {
        if i > 0 {
            out.push('`');
        }
        // Odd parts are inside backticks.
        if i % 2 == 1 && part.chars().count() > MAX_QUOTED {
            let head: String = part.chars().take(MAX_QUOTED / 2).collect();
            let tail: String = part.chars().skip(part.chars().count() - 10).collect();
            out.push_str(&format!("{head}…{tail}"));
        } else {
            out.push_str(part);
        }
    }
    *text = out;
}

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

/// The adapter from our diagnostic to miette's: labels in the primary file are drawn
/// in place, labels in other files become related diagnostics with their own source.
struct MietteDiag {
    severity: Severity,
    code: &'static str,
    message: String,
    help: Option<String>,
    source: Option<miette::NamedSource<Arc<str>>>,
    labels: Vec<miette::LabeledSpan>,
    related: Vec<MietteDiag>,
}

impl MietteDiag {
    fn new(sources: &SourceMap, diag: &Diagnostic) -> MietteDiag {
        let mut here = MietteDiag {
            severity: diag.severity,
            code: diag.code.as_str(),
            message: diag.message.clone(),
            help: diag.help.clone(),
            source: None,
            labels: Vec::new(),
            related: Vec::new(),
        };
        let Some(primary) = diag.primary() else {
            return here;
        };
        let file = sources.get(primary.span.file());
        here.source = Some(miette::NamedSource::new(&file.name, file.text.clone()));
        for (i, label) in diag.labels.iter().enumerate() {
            let span = miette::SourceSpan::from(label.span.range());
            let text = (!label.message.is_empty()).then(|| label.message.clone());
            if label.span.file == primary.span.file {
                here.labels.push(if i == 0 {
                    miette::LabeledSpan::new_primary_with_span(text, span)
                } else {
                    miette::LabeledSpan::new_with_span(text, span)
                });
            } else {
                let other = sources.get(label.span.file());
                here.related.push(MietteDiag {
                    severity: Severity::Warning,
                    code: "",
                    message: label.message.clone(),
                    help: None,
                    source: Some(miette::NamedSource::new(&other.name, other.text.clone())),
                    labels: vec![miette::LabeledSpan::new_primary_with_span(None, span)],
                    related: Vec::new(),
                });
            }
        }
        here
    }
}

impl fmt::Debug for MietteDiag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}
impl fmt::Display for MietteDiag {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}
impl std::error::Error for MietteDiag {}

impl miette::Diagnostic for MietteDiag {
    fn code<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        (!self.code.is_empty())
            .then(|| Box::new(format!("ebt::{}", self.code)) as Box<dyn fmt::Display>)
    }
    fn severity(&self) -> Option<miette::Severity> {
        Some(match self.severity {
            Severity::Error => miette::Severity::Error,
            Severity::Warning if self.code.is_empty() => miette::Severity::Advice,
            Severity::Warning => miette::Severity::Warning,
        })
    }
    fn help<'a>(&'a self) -> Option<Box<dyn fmt::Display + 'a>> {
        self.help
            .as_ref()
            .map(|h| Box::new(h) as Box<dyn fmt::Display>)
    }
    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.source.as_ref().map(|s| s as &dyn miette::SourceCode)
    }
    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        (!self.labels.is_empty()).then(|| Box::new(self.labels.iter().cloned()) as Box<_>)
    }
    fn related<'a>(&'a self) -> Option<Box<dyn Iterator<Item = &'a dyn miette::Diagnostic> + 'a>> {
        (!self.related.is_empty())
            .then(|| Box::new(self.related.iter().map(|r| r as &dyn miette::Diagnostic)) as Box<_>)
    }
}

/// Where a span lies, for tools: file, 1-based line and column of both ends, byte offset and length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Place {
    /// The file's name as given.
    pub file: String,
    /// 1-based line of the start.
    pub line: usize,
    /// 1-based column (in characters) of the start.
    pub column: usize,
    /// 1-based line of the end.
    pub end_line: usize,
    /// 1-based column of the end.
    pub end_column: usize,
    /// Byte offset of the start.
    pub offset: u32,
    /// Length in bytes.
    pub length: usize,
}

impl Place {
    fn of(sources: &SourceMap, span: Span) -> Place {
        let file = sources.get(span.file());
        let (line, column) = file.line_col(span.start as usize);
        let (end_line, end_column) = file.line_col(span.end as usize);
        Place {
            file: file.name.clone(),
            line,
            column,
            end_line,
            end_column,
            offset: span.start,
            length: span.len(),
        }
    }
}

/// One label of a [`DiagnosticReport`], with its own position.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LabelReport {
    /// Where the label points.
    #[serde(flatten)]
    pub place: Place,
    /// What it says there.
    pub message: String,
}

/// One diagnostic as tools read it (`--format json`): severity, code, message,
/// the primary label's position, every label with its own, and the help line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DiagnosticReport {
    /// `error` or `warning`.
    pub severity: Severity,
    /// The code, `ebt::` and the diagnostic's own.
    pub code: String,
    /// The one-line message.
    pub message: String,
    /// The suggested fix, if any.
    pub help: Option<String>,
    /// Every label, the primary first.
    pub labels: Vec<LabelReport>,
    /// The primary label's position (absent for a diagnostic with no label).
    #[serde(flatten)]
    pub place: Option<Place>,
}

impl DiagnosticReport {
    /// Describes `diag`, resolving its spans in `sources`.
    pub fn new(sources: &SourceMap, diag: &Diagnostic) -> DiagnosticReport {
        DiagnosticReport {
            severity: diag.severity,
            code: format!("ebt::{}", diag.code),
            message: diag.message.clone(),
            help: diag.help.clone(),
            labels: diag
                .labels
                .iter()
                .map(|l| LabelReport {
                    place: Place::of(sources, l.span),
                    message: l.message.clone(),
                })
                .collect(),
            place: diag.primary().map(|p| Place::of(sources, p.span)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_col_counts_characters_from_one() {
        let f = SourceFile::new("f".into(), "ab\nµc\n".into());
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(3), (2, 1));
        // `c` follows the two-byte `µ`: byte 5, column 2.
        assert_eq!(f.line_col(5), (2, 2));
        assert_eq!(f.line_col(100), (3, 1));
    }
}

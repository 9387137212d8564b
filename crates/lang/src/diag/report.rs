//! Diagnostics as tools read them (`--format json`): every position resolved
//! to file, line and column.

use serde::{Deserialize, Serialize};

use super::diagnostic::{Diagnostic, Severity};
use super::source::{SourceMap, Span};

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

//! A diagnostic as Python sees it: where (file, line, column), what, and the fix.

use pyo3::prelude::*;

use ebt_lang::DiagnosticReport;

/// One diagnostic of the checker or the world: `ebt check --format json`'s fields.
#[pyclass(frozen, get_all, module = "ebt")]
#[derive(Clone)]
pub(crate) struct Diagnostic {
    /// `"error"` or `"warning"`.
    severity: String,
    /// The stable code, `ebt::unknown-child`.
    code: String,
    /// The one-line message.
    message: String,
    /// The suggested fix, if any.
    help: Option<String>,
    /// The file of the primary label (None for a diagnostic with no place).
    file: Option<String>,
    /// Its 1-based line.
    line: Option<usize>,
    /// Its 1-based column, in characters.
    column: Option<usize>,
    /// The 1-based line of its end.
    end_line: Option<usize>,
    /// The 1-based column of its end.
    end_column: Option<usize>,
    /// Every label, the primary first: (file, line, column, message).
    labels: Vec<(String, usize, usize, String)>,
    /// The diagnostic rendered as `ebt check` prints it (rustc-style, no colour).
    rendered: String,
}

impl Diagnostic {
    /// The diagnostic `d`, resolved and rendered against `sources`.
    pub(crate) fn new(sources: &ebt_lang::SourceMap, d: &ebt_lang::Diagnostic) -> Diagnostic {
        let r = DiagnosticReport::new(sources, d);
        let place = r.place.as_ref();
        Diagnostic {
            severity: r.severity.to_string(),
            code: r.code,
            message: r.message,
            help: r.help,
            file: place.map(|p| p.file.clone()),
            line: place.map(|p| p.line),
            column: place.map(|p| p.column),
            end_line: place.map(|p| p.end_line),
            end_column: place.map(|p| p.end_column),
            labels: r
                .labels
                .into_iter()
                .map(|l| (l.place.file, l.place.line, l.place.column, l.message))
                .collect(),
            rendered: ebt_lang::render_human(sources, d, ebt_lang::Style::default()),
        }
    }

    /// The rendered text.
    pub(crate) fn rendered_text(&self) -> &str {
        &self.rendered
    }

    /// Every diagnostic of `d`.
    pub(crate) fn all(d: &ebt_api::Diagnostics) -> Vec<Diagnostic> {
        d.diags
            .iter()
            .map(|x| Diagnostic::new(&d.sources, x))
            .collect()
    }
}

#[pymethods]
impl Diagnostic {
    fn __repr__(&self) -> String {
        match (&self.file, self.line, self.column) {
            (Some(f), Some(l), Some(c)) => format!(
                "<Diagnostic {} {} at {f}:{l}:{c}: {}>",
                self.severity, self.code, self.message
            ),
            _ => format!(
                "<Diagnostic {} {}: {}>",
                self.severity, self.code, self.message
            ),
        }
    }

    fn __str__(&self) -> String {
        self.rendered.clone()
    }
}

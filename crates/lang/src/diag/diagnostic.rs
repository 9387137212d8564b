//! The diagnostic itself: severity, code, message, labels and help, and the
//! last pass over a command's diagnostics before they are shown.

use std::fmt;

use serde::{Deserialize, Serialize};

use super::source::Span;
use crate::code::Code;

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
    /// The same without its labels: for a fault of the command line, not of the file it points into.
    pub fn without_labels(mut self) -> Diagnostic {
        self.labels.clear();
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

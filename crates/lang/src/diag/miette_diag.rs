//! The adapter from our diagnostic to miette's, which draws it.

use std::fmt;
use std::sync::Arc;

use super::diagnostic::{Diagnostic, Severity};
use super::source::SourceMap;

/// The adapter from our diagnostic to miette's: labels in the primary file are drawn
/// in place, labels in other files become related diagnostics with their own source.
pub(super) struct MietteDiag {
    severity: Severity,
    code: &'static str,
    message: String,
    help: Option<String>,
    source: Option<miette::NamedSource<Arc<str>>>,
    labels: Vec<miette::LabeledSpan>,
    related: Vec<MietteDiag>,
}

impl MietteDiag {
    pub(super) fn new(sources: &SourceMap, diag: &Diagnostic) -> MietteDiag {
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

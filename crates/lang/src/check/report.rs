//! What `ebt check --format json` prints: per file, and every diagnostic.

use serde::Serialize;

use super::Checked;
use crate::diag::{DiagnosticReport, Severity};

/// The check of one or more files.
#[derive(Clone, Debug, Default, Serialize)]
pub struct CheckReport {
    /// Every file is valid.
    pub valid: bool,
    /// Errors over all files.
    pub errors: usize,
    /// Warnings over all files.
    pub warnings: usize,
    /// Each file's verdict.
    pub files: Vec<FileReport>,
    /// Every diagnostic, in file order.
    pub diagnostics: Vec<DiagnosticReport>,
}

/// One checked file.
#[derive(Clone, Debug, Serialize)]
pub struct FileReport {
    /// The file, as given.
    pub file: String,
    /// No error.
    pub valid: bool,
    /// Skills declared (in the file and those it uses).
    pub skills: usize,
    /// The root skill, if there is one.
    pub root: Option<String>,
    /// The file is a library: no root by design.
    pub library: bool,
    /// Its errors.
    pub errors: usize,
    /// Its warnings.
    pub warnings: usize,
}

impl CheckReport {
    /// Adds the file `name` as checked; `valid` is the file's verdict after any world check.
    pub fn add(&mut self, name: String, checked: &Checked) {
        let valid = checked.is_valid();
        self.files.push(FileReport {
            file: name,
            valid,
            skills: checked.program.skills.len(),
            root: checked
                .program
                .root
                .map(|r| checked.program.skill(r).name.clone()),
            library: checked.program.library,
            errors: checked.errors(),
            warnings: checked.warnings(),
        });
        self.diagnostics.extend(
            checked
                .diags
                .iter()
                .map(|d| DiagnosticReport::new(&checked.sources, d)),
        );
        self.errors = self
            .diagnostics
            .iter()
            .filter(|d| d.severity == Severity::Error)
            .count();
        self.warnings = self.diagnostics.len() - self.errors;
        self.valid = self.files.iter().all(|f| f.valid);
    }
}

/// What `--format json` prints when a command refuses its input (exit 2): why,
/// and the diagnostics behind it.
#[derive(Clone, Debug, Serialize)]
pub struct RefusalReport {
    /// Always false: the input was refused.
    pub valid: bool,
    /// The closing message, `error: ...` in human output.
    pub error: Option<String>,
    /// The diagnostics behind it, if any.
    pub diagnostics: Vec<DiagnosticReport>,
}

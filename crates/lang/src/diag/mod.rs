//! Diagnostics: source files, spans, and the errors and warnings that point into them.
//!
//! The library only builds [`Diagnostic`]s; the CLI renders them, through miette
//! for people ([`render_human`]) or as one JSON document for tools ([`DiagnosticReport`]).

mod diagnostic;
mod miette_diag;
mod render;
mod report;
mod source;

pub use crate::code::Code;
pub(crate) use diagnostic::finish;
pub use diagnostic::{Diagnostic, Label, Severity};
pub use render::{Style, render_human};
pub use report::{DiagnosticReport, LabelReport, Place};
pub use source::{FileId, SourceFile, SourceMap, Span};

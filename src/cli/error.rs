//! How a command ends, and the exit code each ending maps to (`docs/cli.md`).

use std::fmt;

use ebt_lang::{DiagnosticReport, RefusalReport};

use super::output::{print_json, render_diagnostics};

/// A command that ran to its end: it did what was asked, or the task did not succeed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Exit {
    /// Exit 0.
    Success,
    /// Exit 1: the task ran and did not succeed (a failed run, `--deny` found something).
    Failed,
}

/// A command refused its input or usage: exit 2, with the diagnostics that say why.
#[derive(Debug)]
pub(crate) struct Error {
    /// The closing line, `error: MESSAGE`.
    message: Option<String>,
    /// The diagnostics, rendered for people.
    human: String,
    /// The same diagnostics, for `--format json`.
    reports: Vec<DiagnosticReport>,
    /// The command printed its own account already (`check --format json`).
    printed: bool,
}

impl Error {
    pub(crate) fn invalid(message: impl Into<String>) -> Error {
        Error {
            message: Some(message.into()),
            human: String::new(),
            reports: Vec::new(),
            printed: false,
        }
    }

    /// The command has said everything already.
    pub(crate) fn reported() -> Error {
        Error {
            message: None,
            human: String::new(),
            reports: Vec::new(),
            printed: true,
        }
    }
}

/// A library refusal: its diagnostics, then its summary (if any); or the reason.
impl From<ebt_api::Error> for Error {
    fn from(e: ebt_api::Error) -> Error {
        match e {
            ebt_api::Error::Diagnosed {
                diagnostics,
                summary,
            } => Error {
                message: summary,
                human: render_diagnostics(&diagnostics),
                reports: diagnostics
                    .diags
                    .iter()
                    .map(|d| DiagnosticReport::new(&diagnostics.sources, d))
                    .collect(),
                printed: false,
            },
            e @ ebt_api::Error::Stopped => Error::invalid(e.to_string()),
            ebt_api::Error::Refused { reason } => Error::invalid(reason),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message.as_deref().unwrap_or("invalid input"))
    }
}

/// What every command returns.
pub(crate) type Outcome = Result<Exit, Error>;

/// Exit codes: 0 success, 1 the task ran and did not succeed, 2 invalid input or
/// usage. With `json`, a refusal is one JSON document on stdout too.
pub(crate) fn exit_code(outcome: Outcome, json: bool) -> i32 {
    match outcome {
        Ok(Exit::Success) => 0,
        Ok(Exit::Failed) => 1,
        Err(e) if e.printed => 2,
        Err(e) if json => {
            print_json(
                &RefusalReport {
                    valid: false,
                    error: e.message,
                    diagnostics: e.reports,
                },
                false,
            );
            2
        }
        Err(e) => {
            eprint!("{}", e.human);
            if let Some(m) = e.message {
                eprintln!("error: {m}");
            }
            2
        }
    }
}

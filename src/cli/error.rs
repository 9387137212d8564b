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
    /// The exit code: 2, or the robot bridge's (3, or 128 + the signal).
    code: i32,
}

impl Error {
    pub(crate) fn invalid(message: impl Into<String>) -> Error {
        Error {
            message: Some(message.into()),
            human: String::new(),
            reports: Vec::new(),
            printed: false,
            code: 2,
        }
    }

    /// The robot could not be driven to the end (`docs/cli.md`): exit `code`.
    pub(crate) fn robot(message: impl Into<String>, code: i32) -> Error {
        Error {
            code,
            ..Error::invalid(message)
        }
    }

    /// The command has said everything already.
    pub(crate) fn reported() -> Error {
        Error {
            message: None,
            human: String::new(),
            reports: Vec::new(),
            printed: true,
            code: 2,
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
                code: 2,
            },
            e @ ebt_api::Error::Stopped => Error::invalid(e.to_string()),
            e @ ebt_api::Error::Robot(_) => Error::robot(e.to_string(), 3),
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
/// usage, 3 the robot could not be reached or went silent, 128 + n a signal stopped a robot. With `json`, a refusal is one JSON document on stdout too.
pub(crate) fn exit_code(outcome: Outcome, json: bool) -> i32 {
    match outcome {
        Ok(Exit::Success) => 0,
        Ok(Exit::Failed) => 1,
        Err(e) if e.printed => e.code,
        Err(e) if json => {
            let code = e.code;
            print_json(
                &RefusalReport {
                    valid: false,
                    error: e.message,
                    diagnostics: e.reports,
                },
                false,
            );
            code
        }
        Err(e) => {
            eprint!("{}", e.human);
            if let Some(m) = e.message {
                eprintln!("error: {m}");
            }
            e.code
        }
    }
}

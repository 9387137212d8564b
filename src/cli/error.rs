//! How a command ends, and the exit code each ending maps to (`docs/cli.md`).

use std::fmt;

/// A command that ran to its end: it did what was asked, or the task did not succeed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Exit {
    /// Exit 0.
    Success,
    /// Exit 1: the task ran and did not succeed (a failed run, `--deny` found something).
    Failed,
}

/// A command refused: invalid input or usage, exit 2.
#[derive(Debug)]
pub(crate) enum Error {
    /// Printed as `error: MESSAGE`, after any diagnostics.
    Invalid(String),
    /// The diagnostics already printed say everything.
    Reported,
}

impl Error {
    pub(crate) fn invalid(message: impl Into<String>) -> Error {
        Error::Invalid(message.into())
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Invalid(m) => f.write_str(m),
            Error::Reported => f.write_str("invalid input"),
        }
    }
}

/// What every command returns.
pub(crate) type Outcome = Result<Exit, Error>;

/// Exit codes: 0 success, 1 the task ran and did not succeed, 2 invalid input or usage.
pub(crate) fn exit_code(outcome: Outcome) -> i32 {
    match outcome {
        Ok(Exit::Success) => 0,
        Ok(Exit::Failed) => 1,
        Err(Error::Invalid(m)) => {
            eprintln!("error: {m}");
            2
        }
        Err(Error::Reported) => 2,
    }
}

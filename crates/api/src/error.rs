//! Why a command refused its request, with what it takes to render the reasons.

use std::fmt;

use ebt_lang::{Checked, Diagnostic, SourceMap};

/// Diagnostics and the files they point into: enough to render them.
#[derive(Debug, Default)]
pub struct Diagnostics {
    /// The files read, for rendering.
    pub sources: SourceMap,
    /// The diagnostics, in the order they are shown.
    pub diags: Vec<Diagnostic>,
}

impl Diagnostics {
    /// Takes the diagnostics of `checked`, and its sources with them.
    pub(crate) fn take(checked: &mut Checked) -> Diagnostics {
        Diagnostics {
            sources: std::mem::take(&mut checked.sources),
            diags: std::mem::take(&mut checked.diags),
        }
    }
}

/// Why a command refused its request: invalid input or usage.
#[derive(Debug)]
pub enum Error {
    /// The input has errors.
    Diagnosed {
        /// The errors, with the files they point into.
        diagnostics: Diagnostics,
        /// The line that sums them up, if the command has one.
        summary: Option<String>,
    },
    /// The caller stopped the run or the sweep ([`crate::RunObserver::stop`],
    /// [`crate::SweepProgress::stop`]) before it ended.
    Stopped,
    /// The robot could not be reached, or stopped answering (a hold was commanded).
    Robot(ebt_ros2::Ros2Error),
    /// The request, or a file it names, is refused.
    Refused {
        /// Why, in one sentence.
        reason: String,
    },
}

impl Error {
    /// A refusal.
    pub(crate) fn refused(reason: impl Into<String>) -> Error {
        Error::Refused {
            reason: reason.into(),
        }
    }

    /// The diagnostics of `checked` (its sources taken with them), then `summary`.
    pub(crate) fn diagnosed(checked: &mut Checked, summary: Option<String>) -> Error {
        Error::Diagnosed {
            diagnostics: Diagnostics::take(checked),
            summary,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Diagnosed {
                summary: Some(s), ..
            } => f.write_str(s),
            Error::Diagnosed { summary: None, .. } => f.write_str("invalid input"),
            Error::Stopped => f.write_str("stopped by the caller"),
            Error::Robot(e) => write!(f, "{e}"),
            Error::Refused { reason, .. } => f.write_str(reason),
        }
    }
}

impl std::error::Error for Error {}

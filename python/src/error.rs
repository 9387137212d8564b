//! The exceptions: a library refusal becomes `ebt.InputError`, whose message is
//! the rustc-style text `ebt` prints and which carries the diagnostics.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

use crate::diagnostic::Diagnostic;

create_exception!(
    ebt,
    EbtError,
    PyException,
    "Every error ebt raises: the input, the usage, or the run."
);
create_exception!(
    ebt,
    InputError,
    EbtError,
    "The input is refused: `diagnostics` says where and why (as `ebt check` does)."
);

/// An `InputError` with `message` and its `diagnostics`.
pub(crate) fn input_error(py: Python<'_>, message: String, diagnostics: Vec<Diagnostic>) -> PyErr {
    let err = InputError::new_err(message);
    if let Err(e) = err.value(py).setattr("diagnostics", diagnostics) {
        return e;
    }
    err
}

/// The exception for a library error: the diagnostics rendered, then the
/// summary line, as the binary prints them on stderr.
pub(crate) fn from_api(py: Python<'_>, e: ebt_api::Error) -> PyErr {
    match e {
        ebt_api::Error::Diagnosed {
            diagnostics,
            summary,
        } => {
            let all = Diagnostic::all(&diagnostics);
            let mut text: String = all.iter().map(Diagnostic::rendered_text).collect();
            text.push_str(&format!(
                "error: {}",
                summary.as_deref().unwrap_or("invalid input")
            ));
            input_error(py, text, all)
        }
        ebt_api::Error::Refused { reason } => input_error(py, reason, Vec::new()),
        // Python runs only simulate; a robot's error cannot arise here, and would read as any other.
        e @ (ebt_api::Error::Stopped | ebt_api::Error::Robot(_)) => {
            EbtError::new_err(e.to_string())
        }
    }
}

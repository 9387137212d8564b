//! `ebt.check`: a skill file, or skill text, parsed and validated.

use std::path::PathBuf;

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;

use crate::diagnostic::Diagnostic;
use crate::error::input_error;
use crate::worker::on_worker;

/// Checks the file at `path`, or `source` as if it were the file `name`, and
/// grounds it in `world` if given. Returns the warnings; raises `InputError`
/// (rustc-style text, `.diagnostics`) if there is an error.
#[pyfunction]
#[pyo3(signature = (path=None, source=None, *, name=None, world=None, skill=None, runtime="rapier", max_file_bytes=ebt_lang::MAX_FILE_BYTES))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of `ebt check`'s flags
pub(crate) fn check(
    py: Python<'_>,
    path: Option<PathBuf>,
    source: Option<String>,
    name: Option<PathBuf>,
    world: Option<PathBuf>,
    skill: Option<String>,
    runtime: &str,
    max_file_bytes: u64,
) -> PyResult<Vec<Diagnostic>> {
    let request = ebt_api::CheckRequest {
        files: path.clone().into_iter().collect(),
        skill,
        world,
        runtime: crate::run::runtime(runtime)?,
        max_file_bytes,
    };
    let file = match (path, source) {
        (Some(_), None) => on_worker(py, move |_| ebt_api::check(&request).pop())?,
        (None, Some(text)) => {
            let name = name.unwrap_or_else(|| PathBuf::from("<source>"));
            on_worker(py, move |_| {
                Some(ebt_api::check_text(&name, text.as_bytes(), &request))
            })?
        }
        _ => None,
    };
    let Some(file) = file else {
        return Err(PyTypeError::new_err(
            "check() takes a path or source=, not both",
        ));
    };
    let diags: Vec<Diagnostic> = file
        .checked
        .diags
        .iter()
        .map(|d| Diagnostic::new(&file.checked.sources, d))
        .collect();
    let Some(why) = file.refusal() else {
        return Ok(diags);
    };
    let mut text: String = diags.iter().map(Diagnostic::rendered_text).collect();
    text.push_str(&format!("error: {why}"));
    Err(input_error(py, text, diags))
}

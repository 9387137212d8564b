//! `ebt.enumerate` and `ebt.tree`: what a skill can do, without running it.

use std::path::PathBuf;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::diagnostic::Diagnostic;
use crate::error::from_api;
use crate::worker::on_worker;

/// Every motion combination the root skill of `skill` can produce, with safety
/// verdicts: `ebt enumerate --format json`'s document as a dict, with the
/// input's `warnings` (Diagnostic objects).
#[pyfunction]
#[pyo3(signature = (skill, *, world=None, root=None, count=false, limit=None, explain=false, judge_all=false, max_file_bytes=ebt_lang::MAX_FILE_BYTES))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of `ebt enumerate`'s flags
pub(crate) fn enumerate<'py>(
    py: Python<'py>,
    skill: PathBuf,
    world: Option<PathBuf>,
    root: Option<String>,
    count: bool,
    limit: Option<u64>,
    explain: bool,
    judge_all: bool,
    max_file_bytes: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let request = ebt_api::EnumerateRequest {
        file: skill,
        skill: root,
        world,
        count,
        limit,
        deny_unsafe: judge_all,
        max_file_bytes,
    };
    let e = on_worker(py, move |_| {
        ebt_api::enumerate(&request).map(|e| (e.report(explain), Diagnostic::all(&e.warnings)))
    })?;
    let (report, warnings) = e.map_err(|e| from_api(py, e))?;
    let out = pythonize::pythonize(py, &report)?.cast_into::<PyDict>()?;
    out.set_item("warnings", warnings)?;
    Ok(out)
}

/// The tree of the root skill of `skill`, drawn as `ebt tree --format FORMAT`
/// draws it: `"ascii"`, `"dot"` (Graphviz) or `"btcpp"` (BehaviorTree.CPP v4 XML).
#[pyfunction]
#[pyo3(signature = (skill, *, format="ascii", root=None, max_depth=64, max_file_bytes=ebt_lang::MAX_FILE_BYTES))]
pub(crate) fn tree(
    py: Python<'_>,
    skill: PathBuf,
    format: &str,
    root: Option<String>,
    max_depth: usize,
    max_file_bytes: u64,
) -> PyResult<String> {
    let format = match format {
        "ascii" => ebt_api::TreeFormat::Ascii,
        "dot" => ebt_api::TreeFormat::Dot,
        "btcpp" => ebt_api::TreeFormat::Btcpp,
        other => {
            return Err(PyValueError::new_err(format!(
                "format={other:?} is not a drawing: \"ascii\", \"dot\" or \"btcpp\""
            )));
        }
    };
    let request = ebt_api::TreeRequest {
        file: skill,
        skill: root,
        format,
        max_depth,
        max_file_bytes,
    };
    on_worker(py, move |_| ebt_api::tree(&request))?.map_err(|e| from_api(py, e))
}

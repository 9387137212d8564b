//! `ebt.run`: one run of a skill in a world, with its trace as columns.

use std::path::PathBuf;

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use ebt_sim::RuntimeKind;

use crate::diagnostic::Diagnostic;
use crate::error::from_api;
use crate::samples::{STATUS_NAMES, Samples, f64_bytes, u32_bytes};
use crate::worker::on_worker;

/// The runtime called `name`, or a ValueError that lists them.
pub(crate) fn runtime(name: &str) -> PyResult<RuntimeKind> {
    RuntimeKind::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = RuntimeKind::ALL.iter().map(|k| k.name()).collect();
        PyValueError::new_err(format!(
            "runtime={name:?} is not a runtime: one of {}",
            names.join(", ")
        ))
    })
}

/// Runs the root skill of `skill` in `world` as `ebt run` does (`set` is the
/// list of `KEY=VALUE` overrides). Returns a dict: `summary` (`ebt run
/// --format json`'s document), `explanation`, `warnings` (Diagnostic objects)
/// and the trace's columns as little-endian bytes with their names.
#[pyfunction]
#[pyo3(signature = (skill, world, *, set=Vec::new(), seed=0, runtime="rapier", max_time=None, root=None, trace=None, precision=None, plot=None, max_file_bytes=ebt_lang::MAX_FILE_BYTES))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of `ebt run`'s flags
pub(crate) fn run<'py>(
    py: Python<'py>,
    skill: PathBuf,
    world: PathBuf,
    set: Vec<String>,
    seed: u64,
    runtime: &str,
    max_time: Option<f64>,
    root: Option<String>,
    trace: Option<PathBuf>,
    precision: Option<u32>,
    plot: Option<PathBuf>,
    max_file_bytes: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let kind = self::runtime(runtime)?;
    if let Some(p) = precision
        && p > 17
    {
        return Err(PyValueError::new_err(format!(
            "precision={p}: a trace keeps 0 to 17 decimals (None: every bit)"
        )));
    }
    if let Some(t) = max_time
        && !(t.is_finite() && t >= 0.0)
    {
        return Err(PyValueError::new_err(format!(
            "max_time={t} is not a non-negative number of seconds"
        )));
    }
    let request = ebt_api::RunRequest {
        file: skill,
        world,
        skill: root,
        sets: set,
        warn_bare_numbers: false,
        seed,
        runtime: kind,
        robot: None,
        max_time,
        trace,
        // At most 17: checked above.
        precision: precision.and_then(|p| u8::try_from(p).ok()),
        plot,
        max_file_bytes,
    };
    let (ran, samples) = on_worker(py, move |stop| {
        let mut samples = Samples::new(stop);
        let ran = ebt_api::run_observed(&request, &mut samples);
        (ran, samples)
    })?;
    let ran = ran.map_err(|e| from_api(py, e))?;
    let summary = ebt_sim::RunSummary::new(&ran.report, kind, seed);
    let out = PyDict::new(py);
    out.set_item("summary", pythonize::pythonize(py, &summary)?)?;
    out.set_item("explanation", ran.report.explanation())?;
    out.set_item("warnings", Diagnostic::all(&ran.warnings))?;
    out.set_item("trace", columns(py, &samples)?)?;
    Ok(out)
}

/// The trace's columns: each numeric one as bytes, with the names its codes index.
fn columns<'py>(py: Python<'py>, s: &Samples) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("ticks", s.len())?;
    for (name, values) in [
        ("t", &s.t),
        ("position", &s.position),
        ("orientation", &s.orientation),
        ("velocity", &s.velocity),
        ("force", &s.force),
        ("torque", &s.torque),
        ("force_norm", &s.force_norm),
    ] {
        d.set_item(name, PyBytes::new(py, &f64_bytes(values)))?;
    }
    d.set_item("active", PyBytes::new(py, &u32_bytes(&s.active)))?;
    d.set_item("active_names", &s.active_names)?;
    d.set_item("nodes", &s.nodes)?;
    d.set_item("statuses", PyBytes::new(py, &s.statuses))?;
    d.set_item("status_names", STATUS_NAMES.to_vec())?;
    Ok(d)
}

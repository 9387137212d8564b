//! `ebt.sweep`: Monte-Carlo success rates per bin, with every trial's record,
//! the GIL released, a progress callback, and Ctrl-C heard.

use std::num::NonZeroUsize;
use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, PoisonError};

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};

use ebt_sim::{CellResult, Outcome, Trial};

use crate::diagnostic::Diagnostic;
use crate::error::from_api;
use crate::run::runtime;
use crate::samples::{f64_bytes, u32_bytes};
use crate::worker::{StopFlag, on_worker};

/// The outcomes, in the codes of the trial record.
const OUTCOME_NAMES: [&str; 3] = ["success", "failure", "timeout"];

/// A trial's outcome as a code into [`OUTCOME_NAMES`].
fn outcome_code(o: Outcome) -> u8 {
    match o {
        Outcome::Success => 0,
        Outcome::Failure => 1,
        Outcome::Timeout => 2,
    }
}

/// One finished trial, as the record keeps it.
struct TrialRow {
    index: u64,
    cell: u32,
    values: Vec<f64>,
    seed: u64,
    outcome: u8,
    sim_time: f64,
}

/// What the sweep tells Python: each trial into the record, the count to the
/// progress callback; and the stop flag it is asked about.
struct Listener {
    stop: StopFlag,
    rows: Mutex<Vec<TrialRow>>,
    progress: Option<Py<PyAny>>,
    total: AtomicU64,
    /// Trials done: the callback is told under this lock, so that it hears the
    /// counts in order though trials finish on several threads.
    done: Mutex<u64>,
    /// The callback's exception, if it raised: the sweep stops and raises it.
    failed: Mutex<Option<PyErr>>,
}

impl Listener {
    /// Calls the progress callback with (done, total); an exception stops the sweep.
    fn tell(&self, done: u64) {
        let Some(callback) = &self.progress else {
            return;
        };
        let total = self.total.load(Ordering::Relaxed);
        let raised = Python::attach(|py| callback.call1(py, (done, total)).err());
        if let Some(e) = raised {
            let mut failed = self.failed.lock().unwrap_or_else(PoisonError::into_inner);
            failed.get_or_insert(e);
        }
    }
}

impl ebt_api::SweepProgress for Listener {
    fn start(&self, total: u64) {
        self.total.store(total, Ordering::Relaxed);
        let done = self.done.lock().unwrap_or_else(PoisonError::into_inner);
        self.tell(*done);
    }

    fn advance(&self, trials: u64) {
        // Held while the callback runs (it takes the GIL, never this lock's holder's).
        let mut done = self.done.lock().unwrap_or_else(PoisonError::into_inner);
        *done += trials;
        self.tell(*done);
    }

    fn trial(&self, trial: &Trial<'_>) {
        let row = TrialRow {
            index: trial.index,
            cell: trial.cell as u32,
            values: trial.values.clone(),
            seed: trial.seed,
            outcome: outcome_code(trial.report.outcome),
            sim_time: trial.report.sim_time,
        };
        self.rows
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push(row);
    }

    fn stop(&self) -> bool {
        self.stop.is_set()
            || self
                .failed
                .lock()
                .unwrap_or_else(PoisonError::into_inner)
                .is_some()
    }
}

/// Sweeps as `ebt sweep` does (`vary` the `--vary` list, `bins` the `--bins`
/// list, `set` the `--set` list). Returns a dict: `document` (`ebt sweep
/// --format json`'s), `cells` with Wilson intervals, `trials` (the record as
/// little-endian columns), `keys`, `units`, `jobs`, `wall_seconds`, `warnings`.
#[pyfunction]
#[pyo3(signature = (skill, world, *, vary, bins=Vec::new(), trials=20, seed=0, jobs=None, set=Vec::new(), runtime="rapier", max_time=None, root=None, early_end=true, progress=None, max_file_bytes=ebt_lang::MAX_FILE_BYTES))]
#[allow(clippy::too_many_arguments)] // the keyword arguments of `ebt sweep`'s flags
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    skill: PathBuf,
    world: PathBuf,
    vary: Vec<String>,
    bins: Vec<String>,
    trials: usize,
    seed: u64,
    jobs: Option<usize>,
    set: Vec<String>,
    runtime: &str,
    max_time: Option<f64>,
    root: Option<String>,
    early_end: bool,
    progress: Option<Py<PyAny>>,
    max_file_bytes: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let kind = self::runtime(runtime)?;
    let jobs = match jobs {
        None => None,
        Some(n) => Some(
            NonZeroUsize::new(n)
                .ok_or_else(|| PyValueError::new_err("jobs= is a number of threads, at least 1"))?,
        ),
    };
    let (axes, warnings) = ebt_api::axes(&vary, &bins, &world, &set, max_file_bytes, false)
        .map_err(|e| from_api(py, e))?;
    let request = ebt_api::SweepRequest {
        file: skill,
        world,
        axes,
        trials,
        seed,
        jobs,
        skill: root,
        sets: set,
        runtime: kind,
        shard: None,
        out: None,
        resume: None,
        max_time,
        early_end,
        only_cell: None,
        max_file_bytes,
    };
    let (swept, listener) = on_worker(py, move |stop| {
        let listener = Listener {
            stop,
            rows: Mutex::new(Vec::new()),
            progress,
            total: AtomicU64::new(0),
            done: Mutex::new(0),
            failed: Mutex::new(None),
        };
        (ebt_api::sweep(&request, &listener), listener)
    })?;
    if let Some(e) = listener
        .failed
        .into_inner()
        .unwrap_or_else(PoisonError::into_inner)
    {
        return Err(e);
    }
    let report = swept.map_err(|e| from_api(py, e))?;
    let rows = listener
        .rows
        .into_inner()
        .unwrap_or_else(PoisonError::into_inner);
    let out = PyDict::new(py);
    out.set_item("document", pythonize::pythonize(py, &report.result)?)?;
    out.set_item("keys", &report.result.keys)?;
    let units: Vec<&str> = report.units.iter().map(|u| u.name).collect();
    out.set_item("units", units)?;
    out.set_item("jobs", report.jobs)?;
    out.set_item("wall_seconds", report.wall_seconds)?;
    out.set_item("warnings", Diagnostic::all(&warnings))?;
    let cells: PyResult<Vec<_>> = report.result.cells.iter().map(|c| cell(py, c)).collect();
    out.set_item("cells", cells?)?;
    out.set_item("trials", record(py, rows)?)?;
    Ok(out)
}

/// One cell's counts, with the 95 % Wilson interval `ebt sweep` prints.
fn cell<'py>(py: Python<'py>, c: &CellResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let (low, high) = ebt_report::wilson(c.successes, c.trials);
    d.set_item(
        "bounds",
        c.bounds.iter().map(|b| (b[0], b[1])).collect::<Vec<_>>(),
    )?;
    d.set_item("trials", c.trials)?;
    d.set_item("successes", c.successes)?;
    d.set_item("timeouts", c.timeouts)?;
    d.set_item("at_rest", c.at_rest)?;
    d.set_item("low", low)?;
    d.set_item("high", high)?;
    let contacts = PyDict::new(py);
    for (name, n) in &c.contacts {
        contacts.set_item(name, (n.trials, n.successes))?;
    }
    d.set_item("contacts", contacts)?;
    Ok(d)
}

/// The trial record, in trial order, as columns.
fn record(py: Python<'_>, mut rows: Vec<TrialRow>) -> PyResult<Bound<'_, PyDict>> {
    rows.sort_unstable_by_key(|r| r.index);
    let d = PyDict::new(py);
    d.set_item("count", rows.len())?;
    let index: Vec<u8> = rows.iter().flat_map(|r| r.index.to_le_bytes()).collect();
    let seed: Vec<u8> = rows.iter().flat_map(|r| r.seed.to_le_bytes()).collect();
    let cell: Vec<u32> = rows.iter().map(|r| r.cell).collect();
    let values: Vec<f64> = rows.iter().flat_map(|r| r.values.iter().copied()).collect();
    let sim_time: Vec<f64> = rows.iter().map(|r| r.sim_time).collect();
    let outcome: Vec<u8> = rows.iter().map(|r| r.outcome).collect();
    d.set_item("index", PyBytes::new(py, &index))?;
    d.set_item("seed", PyBytes::new(py, &seed))?;
    d.set_item("cell", PyBytes::new(py, &u32_bytes(&cell)))?;
    d.set_item("values", PyBytes::new(py, &f64_bytes(&values)))?;
    d.set_item("sim_time", PyBytes::new(py, &f64_bytes(&sim_time)))?;
    d.set_item("outcome", PyBytes::new(py, &outcome))?;
    d.set_item("outcome_names", OUTCOME_NAMES.to_vec())?;
    Ok(d)
}

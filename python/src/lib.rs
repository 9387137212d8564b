//! `ebt._native`, the extension module under the `ebt` Python package: one
//! function per command over `ebt-api`, the same library the `ebt` binary calls,
//! so the two cannot drift. The package's Python layer (`ebt/`) turns what these
//! return into arrays and data frames; docs/python.md shows the API by example.

use pyo3::prelude::*;

mod check;
mod diagnostic;
mod error;
mod run;
mod samples;
mod static_views;
mod sweep;
mod worker;

/// The module: the functions, the diagnostic class and the exceptions.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<diagnostic::Diagnostic>()?;
    m.add("EbtError", py.get_type::<error::EbtError>())?;
    m.add("InputError", py.get_type::<error::InputError>())?;
    m.add_function(wrap_pyfunction!(check::check, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(static_views::enumerate, m)?)?;
    m.add_function(wrap_pyfunction!(static_views::tree, m)?)?;
    Ok(())
}

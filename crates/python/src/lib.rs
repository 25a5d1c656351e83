//! Python bindings of afala: the extension module `afala._afala`, re-exported
//! as `afala` by `python/afala/__init__.py`.
//!
//! Every function converts its numpy/Python arguments, calls the Rust
//! library with the GIL released, and converts the result back; nothing of
//! the method is re-implemented here. The JSON a result's `to_dict()`
//! returns is the library's report type, the same one the `afala` command
//! writes ([`afala_core::report`], [`afala_sim::simulate`]).
//!
//! Errors: invalid input raises `ValueError` with the library's message
//! (which names the offending edge, node, key or parameter).
// pyo3's macros keep their FFI glue's unsafe code out of this crate's
// own lint scope, so the crate itself can forbid it.
#![forbid(unsafe_code)]

use pyo3::prelude::*;

mod arrays;
mod check;
mod errors;
mod localize;
mod options;
mod simulate;
mod sweep;
mod tracker;

/// The extension module.
#[pymodule]
fn _afala(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(localize::localize, m)?)?;
    m.add_class::<localize::Localization>()?;
    m.add_function(wrap_pyfunction!(check::check, m)?)?;
    m.add_function(wrap_pyfunction!(check::check_many, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_class::<simulate::Simulation>()?;
    m.add_function(wrap_pyfunction!(sweep::sweep_shard, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_merge, m)?)?;
    m.add_class::<tracker::Tracker>()?;
    Ok(())
}

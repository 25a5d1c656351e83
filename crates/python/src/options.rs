//! Options shared by several functions, parsed as the CLI parses them.

use pyo3::prelude::*;
use pyo3::types::PyBool;

use afala_core::localizer::Refinement;

use crate::errors::value_error;

/// The refine argument, as the CLI's `--refine`: "global" (the default, also
/// True), "local", or "none" (also False); `None` is the default.
pub fn refine_mode(refine: Option<&Bound<'_, PyAny>>) -> PyResult<Refinement> {
    let Some(refine) = refine.filter(|r| !r.is_none()) else {
        return Ok(Refinement::default());
    };
    if let Ok(b) = refine.cast::<PyBool>() {
        return Ok(if b.is_true() {
            Refinement::Global
        } else {
            Refinement::None
        });
    }
    match refine.extract::<String>().ok().as_deref() {
        Some("global") => Ok(Refinement::Global),
        Some("local") => Ok(Refinement::Local),
        Some("none") => Ok(Refinement::None),
        _ => Err(value_error(format!(
            "refine {}: expected \"global\", \"local\", \"none\", True or False",
            refine.repr()?
        ))),
    }
}

//! Options shared by several functions, parsed as the CLI parses them.

use pyo3::prelude::*;
use pyo3::types::PyBool;

use afala_core::localizer::{JointMode, JointOptions, LocalizerOptions, Refinement};

use crate::errors::value_error;

/// The initial_triangles argument, as the CLI's `--initial-triangles`: at
/// least 1; `None` is the default
/// ([`LocalizerOptions::initial_triangles`]).
pub fn initial_triangles(value: Option<usize>) -> PyResult<usize> {
    match value {
        None => Ok(LocalizerOptions::default().initial_triangles),
        Some(0) => Err(value_error(
            "initial_triangles 0: must be at least 1 (1 is the paper's single triangle)",
        )),
        Some(k) => Ok(k),
    }
}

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

/// The joint argument, as the CLI's `--joint`: "kept" (the default),
/// "every" (also True) or "off" (also False); `None` is the default.
pub fn joint_mode(joint: Option<&Bound<'_, PyAny>>) -> PyResult<JointMode> {
    let Some(joint) = joint.filter(|j| !j.is_none()) else {
        return Ok(JointOptions::default().mode);
    };
    if let Ok(b) = joint.cast::<PyBool>() {
        return Ok(if b.is_true() {
            JointMode::Every
        } else {
            JointMode::Off
        });
    }
    joint
        .extract::<String>()
        .ok()
        .and_then(|s| s.parse().ok())
        .ok_or_else(|| {
            value_error(format!(
                "joint {}: expected \"kept\", \"every\", \"off\", True or False",
                joint
                    .repr()
                    .map_or_else(|_| "?".to_string(), |r| r.to_string())
            ))
        })
}

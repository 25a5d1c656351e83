//! The `afala` method's settings from keyword arguments, parsed as the
//! CLI parses its flags: the one parser of `afala.localize`,
//! `afala.simulate` and `afala.sweep_shard`.

use pyo3::prelude::*;
use pyo3::types::PyBool;

use afala_core::localizer::{JointMode, JointOptions, LocalizerOptions, Refinement};
use afala_core::settings::AfalaSettings;

use crate::errors::value_error;

/// The keyword arguments of [`AfalaSettings`], as a function received them
/// (`None`: not given, or given as Python's `None`). A new setting is one
/// field here, one line in [`SettingsKwargs::parse`], and the keyword in
/// each function's signature.
pub struct SettingsKwargs<'a, 'py> {
    /// `refine`: "global", "local", "none", True or False.
    pub refine: Option<&'a Bound<'py, PyAny>>,
    /// `joint`: "kept", "every", "off", True or False.
    pub joint: Option<&'a Bound<'py, PyAny>>,
    /// `patch`: whether the patch decides stalled nodes.
    pub patch: bool,
    /// `initial_triangles`: at least 1.
    pub initial_triangles: Option<usize>,
    /// `faults`: the fault budget K, at least 0.
    pub faults: Option<i64>,
}

impl SettingsKwargs<'_, '_> {
    /// The settings, or a ValueError naming the keyword.
    pub fn parse(self) -> PyResult<AfalaSettings> {
        Ok(AfalaSettings {
            refine: refine_mode(self.refine)?,
            initial_triangles: initial_triangles(self.initial_triangles)?,
            joint: joint_mode(self.joint)?,
            patch: self.patch,
            faults: fault_budget(self.faults)?,
        })
    }
}

/// The faults argument, as the CLI's `--faults`: a budget of at least 0
/// readings beyond their bound; `None` is 0.
fn fault_budget(value: Option<i64>) -> PyResult<u32> {
    match value {
        None => Ok(0),
        Some(k) => u32::try_from(k).map_err(|_| {
            value_error(format!(
                "faults {k}: must be a number of readings, at least 0 (0: every reading within its bound)"
            ))
        }),
    }
}

/// The initial_triangles argument, as the CLI's `--initial-triangles`: at
/// least 1; `None` is the default
/// ([`LocalizerOptions::initial_triangles`]).
fn initial_triangles(value: Option<usize>) -> PyResult<usize> {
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
fn refine_mode(refine: Option<&Bound<'_, PyAny>>) -> PyResult<Refinement> {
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
fn joint_mode(joint: Option<&Bound<'_, PyAny>>) -> PyResult<JointMode> {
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

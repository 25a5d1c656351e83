//! [`GeomError`]: invalid geometric input.

use thiserror::Error;

/// Why a geometric object could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeomError {
    /// A parameter is NaN or infinite.
    #[error("{what} must be a finite number, got {value}")]
    NotFinite {
        /// Which parameter.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A parameter that must be ≥ 0 (or > 0) is not.
    #[error("{what} must be {requirement}, got {}", crate::ShortFloat(*.value))]
    OutOfRange {
        /// Which parameter.
        what: &'static str,
        /// What it must satisfy.
        requirement: &'static str,
        /// Its value.
        value: f64,
    },
    /// [`Region::new`](crate::Region::new) works in the local frame: the
    /// ring must be centred at the origin.
    #[error("the ring must be centred at the origin of the local frame, got ({x}, {y})")]
    NotInFrame {
        /// Centre x.
        x: f64,
        /// Centre y.
        y: f64,
    },
}

/// Largest accepted magnitude of a coordinate, distance or ε: the geometry
/// squares distances and adds a few of them, so 10¹⁵⁰ keeps every
/// intermediate far from f64 overflow.
pub const MAX_VALUE: f64 = 1e150;

pub(crate) fn finite(what: &'static str, value: f64) -> Result<f64, GeomError> {
    if !value.is_finite() {
        return Err(GeomError::NotFinite { what, value });
    }
    if value.abs() > MAX_VALUE {
        return Err(GeomError::OutOfRange {
            what,
            requirement: "at most 1e150 in magnitude",
            value,
        });
    }
    Ok(value)
}

pub(crate) fn non_negative(what: &'static str, value: f64) -> Result<f64, GeomError> {
    finite(what, value)?;
    if value < 0.0 {
        return Err(GeomError::OutOfRange {
            what,
            requirement: "≥ 0",
            value,
        });
    }
    Ok(value)
}

//! Library errors as Python exceptions.

use std::fmt::Display;

use pyo3::PyErr;
use pyo3::exceptions::PyValueError;

/// `ValueError` carrying the library's message (which names the item).
pub fn value_error(e: impl Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

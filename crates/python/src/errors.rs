//! Library errors as Python exceptions.

use std::fmt::Display;

use pyo3::PyErr;
use pyo3::exceptions::{PyNotImplementedError, PyValueError};

/// `ValueError` carrying the library's message (which names the item).
pub fn value_error(e: impl Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// `NotImplementedError` for an option the library does not have yet.
pub fn not_yet(what: &str, issue: &str) -> PyErr {
    PyNotImplementedError::new_err(format!(
        "{what} is not supported by the afala library yet ({issue}); \
         the parameter is accepted so that code written for it keeps working once it lands"
    ))
}

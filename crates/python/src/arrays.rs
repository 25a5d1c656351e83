//! numpy conversions: any array-like in (coerced by numpy itself, with the
//! dtype checked), owned numpy arrays out. JSON-shaped values (reports,
//! provenance, stats) go through Python's `json` so that a dict equals the
//! parsed JSON of the CLI exactly.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

use afala_core::methods::Point;

use crate::errors::value_error;

fn asarray<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    obj.py().import("numpy")?.call_method1("asarray", (obj,))
}

/// An m × 2 array of node ids (any integer dtype; an empty sequence is
/// zero edges).
pub fn id_pairs(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[usize; 2]>> {
    let arr = asarray(obj)?;
    let size: usize = arr.getattr("size")?.extract()?;
    if size == 0 {
        return Ok(Vec::new());
    }
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    if kind != "i" && kind != "u" {
        return Err(value_error(format!(
            "{name} must hold integer node ids, got dtype {}",
            arr.getattr("dtype")?.str()?
        )));
    }
    let arr = arr.call_method1("astype", ("int64",))?;
    let a: PyReadonlyArray2<i64> = arr.extract().map_err(|_| {
        value_error(format!(
            "{name} must be an m × 2 array of node ids, got shape {}",
            arr.getattr("shape").map_or("?".into(), |s| s.to_string())
        ))
    })?;
    let a = a.as_array();
    if a.ncols() != 2 {
        return Err(value_error(format!(
            "{name} must be an m × 2 array of node ids, got {} columns",
            a.ncols()
        )));
    }
    a.rows()
        .into_iter()
        .enumerate()
        .map(|(k, r)| {
            let id = |v: i64| {
                usize::try_from(v)
                    .map_err(|_| value_error(format!("{name}[{k}]: node id {v} is negative")))
            };
            Ok([id(r[0])?, id(r[1])?])
        })
        .collect()
}

/// A 1-D float array (any real dtype).
pub fn floats(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let arr = obj
        .py()
        .import("numpy")?
        .call_method1("asarray", (obj, "float64"))
        .map_err(|e| value_error(format!("{name} must be an array of numbers: {e}")))?;
    let a: PyReadonlyArray1<f64> = arr
        .call_method1("reshape", (-1,))?
        .extract()
        .map_err(|_| value_error(format!("{name} must be a 1-D array of numbers")))?;
    Ok(a.as_array().to_vec())
}

/// An m × 2 float array (any real dtype), as rows.
pub fn float_pairs(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<[f64; 2]>> {
    let arr = obj
        .py()
        .import("numpy")?
        .call_method1("asarray", (obj, "float64"))
        .map_err(|e| value_error(format!("{name} must be an array of numbers: {e}")))?;
    if arr.getattr("size")?.extract::<usize>()? == 0 {
        return Ok(Vec::new());
    }
    let a: PyReadonlyArray2<f64> = arr.extract().map_err(|_| {
        value_error(format!(
            "{name} must be an m × 2 array of numbers, got shape {}",
            arr.getattr("shape").map_or("?".into(), |s| s.to_string())
        ))
    })?;
    let a = a.as_array();
    if a.ncols() != 2 {
        return Err(value_error(format!(
            "{name} must be an m × 2 array of numbers, got {} columns",
            a.ncols()
        )));
    }
    Ok(a.rows().into_iter().map(|r| [r[0], r[1]]).collect())
}

/// n × 2 positions, NaN where a node has none.
pub fn points<'py>(py: Python<'py>, pts: &[Option<Point>]) -> Bound<'py, PyArray2<f64>> {
    let mut a = Array2::from_elem((pts.len(), 2), f64::NAN);
    for (i, p) in pts.iter().enumerate() {
        if let Some([x, y]) = p {
            a[[i, 0]] = *x;
            a[[i, 1]] = *y;
        }
    }
    a.into_pyarray(py)
}

/// m × 2 node ids.
pub fn pairs<'py>(py: Python<'py>, pairs: &[[usize; 2]]) -> Bound<'py, PyArray2<i64>> {
    let mut a = Array2::zeros((pairs.len(), 2));
    for (k, [x, y]) in pairs.iter().enumerate() {
        a[[k, 0]] = *x as i64;
        a[[k, 1]] = *y as i64;
    }
    a.into_pyarray(py)
}

/// A float vector.
pub fn vector<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    v.into_pyarray(py)
}

/// A serializable value as the Python object `json.loads` makes of its
/// JSON (dicts, lists, floats, ints, str, None).
pub fn json_value<'py>(py: Python<'py>, v: &impl serde::Serialize) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(v).map_err(value_error)?;
    py.import("json")?.call_method1("loads", (text,))
}

/// A value of a library wire type from its JSON form: a JSON string, or
/// the Python object `json.loads` would make of it (turned to text by
/// Python's `json.dumps`, so a dict reads exactly as the CLI reads a file).
pub fn from_json<T: serde::de::DeserializeOwned>(
    obj: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<T> {
    let text: String = if obj.is_instance_of::<pyo3::types::PyString>() {
        obj.extract()?
    } else {
        obj.py()
            .import("json")?
            .call_method1("dumps", (obj,))
            .map_err(|e| value_error(format!("{what}: not JSON-serializable: {e}")))?
            .extract()?
    };
    serde_json::from_str(&text).map_err(|e| value_error(format!("not a {what} JSON: {e}")))
}

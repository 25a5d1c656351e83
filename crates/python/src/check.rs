//! `afala.check` and `afala.check_many`: side decisions of single local
//! configurations, with the library's criteria and the `afala check`
//! request/response types.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::{ConfigLine, Decision, LocalConfig};
use afala_geom::{DistanceBounds, Tolerance};

use crate::arrays::{floats, json_value};
use crate::errors::value_error;

/// Configurations decided in order by one thread, sharing a region cache
/// (as `afala check` does).
const CHUNK: usize = 64;

/// The criterion named by `method`.
enum Choice {
    Exact(Exact),
    Grid,
}

fn criterion(method: &str, tolerance: f64) -> PyResult<Choice> {
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(value_error(format!(
            "tolerance must be a positive number, got {tolerance}"
        )));
    }
    match method {
        "exact" => Ok(Choice::Exact(Exact::with_tolerance(
            Tolerance::RelativeToEps(tolerance),
        ))),
        "grid" => Ok(Choice::Grid),
        other => Err(value_error(format!(
            "method {other:?}: expected \"exact\" or \"grid\""
        ))),
    }
}

impl Choice {
    /// Decides every line, in parallel chunks (as `afala check` does).
    fn decide_all(&self, lines: &[ConfigLine]) -> Vec<Result<Decision, String>> {
        match self {
            Choice::Exact(c) => decide_all(c, lines),
            Choice::Grid => decide_all(&Grid, lines),
        }
    }
}

/// Validates and decides each line; consecutive lines of one chunk share
/// the criterion's cache (generic, not `dyn`, so the cache type is known).
fn decide_all<C: Criterion + Sync>(
    criterion: &C,
    lines: &[ConfigLine],
) -> Vec<Result<Decision, String>> {
    lines
        .par_chunks(CHUNK)
        .flat_map_iter(|chunk| {
            let mut cache = C::Cache::default();
            chunk
                .iter()
                .map(|line| {
                    let cfg = LocalConfig::try_from(*line).map_err(|e| e.to_string())?;
                    criterion
                        .decide_cached(&cfg, &mut cache)
                        .map_err(|e| e.to_string())
                })
                .collect::<Vec<_>>()
        })
        .collect()
}

/// Decides one configuration: where node i lies relative to q across line
/// o–p. Give exactly one of `qi` (q and i are neighbours: Theorem 2) and
/// `range_lower` (D_qi, they are not: Theorem 1). Returns the dict
/// `afala check` prints: verdict ("same", "opposite", "ambiguous",
/// "inconsistent") and the certified bounds "same"/"opposite"
/// ({"min", "max"} or None). A provenance's "config" is a valid input:
/// `afala.check(**prov["config"])`.
///
/// `method="grid"` is the paper's sampled test (not certified);
/// `tolerance` the polygonization tolerance as a fraction of eps.
///
/// >>> import afala
/// >>> afala.check(eps=0.2, op=20.1, oq=18.0, pq=15.2, oi=17.3, pi=12.0, range_lower=19.5)["verdict"]
/// 'opposite'
#[pyfunction]
#[pyo3(signature = (eps, op, oq, pq, oi, pi, qi=None, range_lower=None, *, method="exact", tolerance=1.0/400.0))]
#[allow(clippy::too_many_arguments)] // mirrors the check protocol's fields
pub fn check<'py>(
    py: Python<'py>,
    eps: f64,
    op: f64,
    oq: f64,
    pq: f64,
    oi: f64,
    pi: f64,
    qi: Option<f64>,
    range_lower: Option<f64>,
    method: &str,
    tolerance: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let c = criterion(method, tolerance)?;
    // Python passes readings (± eps); intervals come through check lines.
    let req = ConfigLine {
        eps: Some(eps),
        op: op.into(),
        oq: oq.into(),
        pq: pq.into(),
        oi: oi.into(),
        pi: pi.into(),
        qi: qi.map(Into::into),
        range_lower,
    };
    let response = py
        .detach(|| c.decide_all(std::slice::from_ref(&req)).remove(0))
        .map_err(value_error)?;
    json_value(py, &response)
}

fn bounds_row(a: &mut Array2<f64>, k: usize, b: Option<DistanceBounds>) {
    if let Some(b) = b {
        a[[k, 0]] = b.min;
        a[[k, 1]] = b.max;
    }
}

/// Decides many configurations at once (in parallel, GIL released).
///
/// Every argument is an array (or a scalar), broadcast together by numpy.
/// Per row give exactly one of `qi` and `range_lower`: NaN (or None for a
/// whole argument) marks "not given". Returns a dict with "verdict" (array
/// of str), "same" and "opposite" (k × 2 arrays of [min, max], NaN where
/// that region is empty). Raises ValueError naming the first invalid row.
///
/// >>> import afala, numpy as np
/// >>> r = afala.check_many(0.2, 20.1, 18.0, 15.2, 17.3, 12.0,
/// ...                      range_lower=np.array([19.5, np.nan]), qi=np.array([np.nan, 3.2]))
/// >>> r["verdict"].tolist()
/// ['opposite', 'same']
#[pyfunction]
#[pyo3(signature = (eps, op, oq, pq, oi, pi, qi=None, range_lower=None, *, method="exact", tolerance=1.0/400.0))]
#[allow(clippy::too_many_arguments)] // mirrors the check protocol's fields
pub fn check_many<'py>(
    py: Python<'py>,
    eps: &Bound<'py, PyAny>,
    op: &Bound<'py, PyAny>,
    oq: &Bound<'py, PyAny>,
    pq: &Bound<'py, PyAny>,
    oi: &Bound<'py, PyAny>,
    pi: &Bound<'py, PyAny>,
    qi: Option<&Bound<'py, PyAny>>,
    range_lower: Option<&Bound<'py, PyAny>>,
    method: &str,
    tolerance: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let c = criterion(method, tolerance)?;
    let nan = f64::NAN.into_pyobject(py)?.into_any();
    let qi = qi.cloned().unwrap_or_else(|| nan.clone());
    let range_lower = range_lower.cloned().unwrap_or(nan);
    // numpy broadcasts; the values are then plain columns.
    let np = py.import("numpy")?;
    let args = (eps, op, oq, pq, oi, pi, &qi, &range_lower);
    let cols = np
        .call_method1("broadcast_arrays", args)
        .map_err(|e| value_error(format!("the arguments do not broadcast together: {e}")))?;
    let names = ["eps", "op", "oq", "pq", "oi", "pi", "qi", "range_lower"];
    let cols: Vec<Vec<f64>> = names
        .iter()
        .enumerate()
        .map(|(k, name)| floats(&cols.get_item(k)?, name))
        .collect::<PyResult<_>>()?;
    let given = |v: f64| (!v.is_nan()).then_some(v);
    let requests: Vec<ConfigLine> = (0..cols[0].len())
        .map(|k| ConfigLine {
            eps: Some(cols[0][k]),
            op: cols[1][k].into(),
            oq: cols[2][k].into(),
            pq: cols[3][k].into(),
            oi: cols[4][k].into(),
            pi: cols[5][k].into(),
            qi: given(cols[6][k]).map(Into::into),
            range_lower: given(cols[7][k]),
        })
        .collect();
    let answers = py.detach(|| c.decide_all(&requests));
    let k = answers.len();
    let (mut same, mut opposite) = (
        Array2::from_elem((k, 2), f64::NAN),
        Array2::from_elem((k, 2), f64::NAN),
    );
    let mut verdicts = Vec::with_capacity(k);
    for (row, a) in answers.into_iter().enumerate() {
        let r = a.map_err(|e| value_error(format!("configuration {row}: {e}")))?;
        verdicts.push(r.verdict.as_str());
        bounds_row(&mut same, row, r.same);
        bounds_row(&mut opposite, row, r.opposite);
    }
    let out = PyDict::new(py);
    out.set_item("verdict", np.call_method1("array", (verdicts, "U12"))?)?;
    let same: Bound<'py, PyArray2<f64>> = same.into_pyarray(py);
    out.set_item("same", same)?;
    out.set_item("opposite", opposite.into_pyarray(py))?;
    Ok(out)
}

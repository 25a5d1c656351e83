//! `afala.simulate`: one random network of the paper's §V, through the
//! library's [`SimulateParams`], the same code `afala simulate` runs.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use afala_core::methods::TriangleChoice;
use afala_sim::methods::MethodKind;
use afala_sim::scenario::DEFAULT_SIDE;
use afala_sim::simulate::{SimulateParams, SimulateReport};

use crate::arrays::{json_value, pairs, points, vector};
use crate::errors::value_error;

/// A simulated network (truth and measurements) and one method's result.
#[pyclass(frozen, module = "afala")]
pub struct Simulation {
    report: SimulateReport,
    edges: Vec<[usize; 2]>,
    distances: Vec<f64>,
    eps: f64,
    summary: String,
}

#[pymethods]
impl Simulation {
    /// Number of nodes.
    #[getter]
    fn nodes(&self) -> usize {
        self.report.params.nodes
    }

    /// n × 2 true positions.
    #[getter]
    fn truth<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let t: Vec<_> = self.report.nodes.iter().map(|n| Some(n.truth)).collect();
        points(py, &t)
    }

    /// m × 2 node ids of the measured links (a < b).
    #[getter]
    fn edges<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<i64>> {
        pairs(py, &self.edges)
    }

    /// The m measured distances (within ±eps of the truth).
    #[getter]
    fn distances<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.distances.clone())
    }

    /// The error bound told to the methods (e_max + d_max).
    #[getter]
    fn eps(&self) -> f64 {
        self.eps
    }

    /// n × 2 estimates mapped into the truth frame (NaN where unlocalized).
    #[getter]
    fn estimates<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let e: Vec<_> = self.report.nodes.iter().map(|n| n.estimate).collect();
        points(py, &e)
    }

    /// Per node, the reference (o, p, q) that decided its side, or None.
    #[getter]
    fn references(&self) -> Vec<Option<(usize, usize, usize)>> {
        self.report
            .nodes
            .iter()
            .map(|n| n.reference.map(|[o, p, q]| (o, p, q)))
            .collect()
    }

    /// The initial triangle (o, p, q).
    #[getter]
    fn initial(&self) -> (usize, usize, usize) {
        let [o, p, q] = self.report.params.initial;
        (o, p, q)
    }

    /// Metrics (localized, fraction, mean_error, flips, gross).
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.report.metrics)
    }

    /// The one-line summary `afala simulate` prints on stderr.
    #[getter]
    fn summary(&self) -> &str {
        &self.summary
    }

    /// The report as a dict: equal to the parsed JSON of `afala simulate`
    /// with the same parameters.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.report)
    }

    /// The report as JSON text, as `afala simulate` writes it (without the
    /// trailing newline).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(value_error)
    }

    fn __repr__(&self) -> String {
        format!("<afala.Simulation: {}>", self.summary)
    }
}

/// Simulates one network as `afala simulate` does, with its parameters
/// and defaults: `nodes` uniform in a side × side square, linked iff
/// within `radius`; distances |d + m + e| with e ~ N(0, delta²) clipped to
/// ±epsilon (default delta) and m ~ U[−dmax, dmax]; localized by `method`
/// ("afala", "afala-grid", "tla", "sela", "robust-quad") from the
/// `triangle` rule ("special" or "random"). The same seed gives the same
/// network, triangle and result as `afala simulate --seed`.
///
/// >>> import afala
/// >>> sim = afala.simulate(nodes=60, radius=30, delta=0.2, seed=3)
/// >>> sim.metrics["flips"]
/// 0
#[pyfunction]
#[pyo3(signature = (nodes, radius, delta, *, epsilon=None, dmax=0.0, triangle="special",
                    method="afala", seed=0, side=DEFAULT_SIDE))]
#[allow(clippy::too_many_arguments)] // mirrors `afala simulate`'s options
pub fn simulate(
    py: Python<'_>,
    nodes: usize,
    radius: f64,
    delta: f64,
    epsilon: Option<f64>,
    dmax: f64,
    triangle: &str,
    method: &str,
    seed: u64,
    side: f64,
) -> PyResult<Simulation> {
    let triangle = match triangle {
        "special" => TriangleChoice::Special,
        "random" => TriangleChoice::Random,
        other => {
            return Err(value_error(format!(
                "triangle {other:?}: expected \"special\" or \"random\""
            )));
        }
    };
    let method: MethodKind = method.parse().map_err(value_error)?;
    let params = SimulateParams {
        nodes,
        radius,
        delta,
        epsilon,
        dmax,
        triangle,
        method,
        seed,
        side,
        ..SimulateParams::new(nodes, radius, delta)
    };
    let sim = py.detach(|| params.run()).map_err(value_error)?;
    let net = &sim.instance.network;
    let (edges, distances) = net.edges().map(|e| ([e.a, e.b], e.distance)).unzip();
    Ok(Simulation {
        report: sim.report(),
        edges,
        distances,
        eps: net.eps(),
        summary: sim.summary(),
    })
}

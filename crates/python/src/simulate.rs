//! `afala.simulate`: one random network of the paper's §V, through the
//! library's [`SimulateParams`], the same code `afala simulate` runs.

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use afala_core::methods::TriangleChoice;
use afala_core::network::NetworkSpec;
use afala_sim::instance::DEFAULT_CRLB_MAX_NODES;
use afala_sim::methods::MethodKind;
use afala_sim::ranging::{AltitudeSpread, LosLaw, Ranging};
use afala_sim::scenario::DEFAULT_SIDE;
use afala_sim::simulate::{SimulateParams, SimulateReport};

use crate::arrays::{json_value, pairs, points, vector};
use crate::errors::value_error;
use crate::options::SettingsKwargs;

/// A simulated network (truth and measurements) and one method's result.
#[pyclass(frozen, module = "afala")]
pub struct Simulation {
    report: SimulateReport,
    edges: Vec<[usize; 2]>,
    distances: Vec<f64>,
    eps: f64,
    summary: String,
    /// What the method was told, in the `afala localize` input form.
    spec: NetworkSpec,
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

    /// The m measured distances (within ±eps of the truth under the
    /// paper's model; with an error model, NLOS links or altitudes each
    /// has its own interval, in `network`). With altitudes, the horizontal
    /// network the method localizes: its links' horizontal estimates.
    #[getter]
    fn distances<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector(py, self.distances.clone())
    }

    /// The network-wide error bound told to the methods (e_max + d_max).
    #[getter]
    fn eps(&self) -> f64 {
        self.eps
    }

    /// The measured network as the method was told it, as a dict in the
    /// input form of `afala localize` (`"edges"` with each edge's own
    /// `"interval"` under an error model, `"ranges"`, `"altitudes"` with
    /// the 3-D readings): `afala.localize(sim.network)` localizes it.
    #[getter]
    fn network<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.spec)
    }

    /// The n per-node communication ranges, drawn in [radius_min, radius]
    /// and told to the method; None without `radius_min`.
    #[getter]
    fn ranges<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.spec.ranges.clone().map(|r| vector(py, r))
    }

    /// The n true heights (each node's `"height"` in `to_dict()`); None
    /// without `altitude_spread`.
    #[getter]
    fn heights<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        let h: Option<Vec<f64>> = self.report.nodes.iter().map(|n| n.height).collect();
        h.map(|h| vector(py, h))
    }

    /// The altitudes told to the method, one `{"h", "eps"}` per node (the
    /// barometer reading and its bound, as `network["altitudes"]`); None
    /// without `altitude_spread`.
    #[getter]
    fn altitudes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.spec.altitudes)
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

    /// Metrics, as `to_dict()["metrics"]`: localized, fraction,
    /// mean_error, flips, gross, the fit after aligning all localized
    /// nodes, crlb and, when it is None, crlb_absent (e.g.
    /// "biased_errors" with NLOS links, "altitudes" at different heights),
    /// and self_check (the links outside their intervals, whether the
    /// layout is bent and where, without the truth).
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
/// `triangle` rule ("special" or "random"), `refine` as the CLI's
/// `--refine` ("global", "local", "none"), `initial_triangles` as its
/// `--initial-triangles`. The same seed gives the same
/// network, triangle and result as `afala simulate --seed`.
///
/// Realistic ranging, as the CLI's options of the same names (the
/// simulator draws from the model it tells the method):
/// `error_model` "constant" (|e| ≤ epsilon) or "affine:A,B"
/// (|e| ≤ A + B·d); `nlos_fraction` of the links read long by up to
/// `nlos_bias`; `radius_min` draws per-node ranges in [radius_min,
/// radius]; `altitude_spread` H puts the nodes at heights in [0, H]
/// (3-D readings, horizontal localization) with barometer bound
/// `altitude_eps`. `joint`, `patch` and `faults` as in `localize` (the
/// CLI's `--joint`, `--no-patch` and `--faults`). Out-of-range values raise ValueError
/// naming the parameter.
///
/// Faults, as the CLI's options of the same names (docs/faults.md):
/// `link_loss` (fraction of in-range links never measured), `outliers`
/// (fraction of readings replaced by outliers), `outlier_sign` ("long",
/// "short", "both"), `outlier_magnitude` (lo, hi) of their deviation from
/// the truth, and `absent` ("out_of_range" or "unknown"), how the method
/// reads pairs not measured. With a fault model `metrics["faults"]` counts
/// what was injected and the nodes certified on the wrong side.
///
/// >>> import afala
/// >>> lossy = afala.simulate(nodes=100, radius=30, delta=1, seed=2,
/// ...     link_loss=0.05, absent="unknown")
/// >>> lossy.metrics["flips"], lossy.metrics["faults"]["dropped"] > 0
/// (0, True)
///
/// >>> sim = afala.simulate(nodes=60, radius=30, delta=0.2, seed=3)
/// >>> sim.metrics["flips"]
/// 0
/// >>> uwb = afala.simulate(nodes=80, radius=30, delta=0.1, seed=1,
/// ...     error_model="affine:0.1,0.01", nlos_fraction=0.1, nlos_bias=1.0)
/// >>> uwb.metrics["flips"], uwb.metrics["crlb_absent"]
/// (0, 'biased_errors')
#[pyfunction]
#[pyo3(signature = (nodes, radius, delta, *, epsilon=None, dmax=0.0, triangle="special",
                    method="afala", seed=0, side=DEFAULT_SIDE, refine=None, initial_triangles=None,
                    crlb_max_nodes=DEFAULT_CRLB_MAX_NODES, radius_min=None,
                    error_model="constant", nlos_fraction=0.0, nlos_bias=0.0,
                    altitude_spread=None, altitude_eps=None, joint=None, patch=true,
                    faults=None, link_loss=0.0, outliers=0.0, outlier_sign="long",
                    outlier_magnitude=(3.0, 10.0), absent="out_of_range"))]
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
    refine: Option<&Bound<'_, PyAny>>,
    initial_triangles: Option<usize>,
    crlb_max_nodes: usize,
    radius_min: Option<f64>,
    error_model: &str,
    nlos_fraction: f64,
    nlos_bias: f64,
    altitude_spread: Option<f64>,
    altitude_eps: Option<f64>,
    joint: Option<&Bound<'_, PyAny>>,
    patch: bool,
    faults: Option<i64>,
    link_loss: f64,
    outliers: f64,
    outlier_sign: &str,
    outlier_magnitude: (f64, f64),
    absent: &str,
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
    let law: LosLaw = error_model.parse().map_err(value_error)?;
    let fault_model = afala_sim::faults::FaultModel {
        link_loss,
        outliers,
        outlier_sign: outlier_sign.parse().map_err(value_error)?,
        outlier_magnitude: [outlier_magnitude.0, outlier_magnitude.1],
    };
    let absent: afala_core::network::AbsentReading = absent.parse().map_err(value_error)?;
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
        afala: SettingsKwargs {
            refine,
            joint,
            patch,
            initial_triangles,
            faults,
        }
        .parse()?,
        crlb_max_nodes,
        radius_min,
        ranging: Ranging {
            law,
            nlos_fraction,
            nlos_bias,
            altitude: AltitudeSpread::from_options(altitude_spread, altitude_eps)
                .map_err(value_error)?,
        },
        faults: fault_model,
        absent,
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
        spec: net.to_spec(),
    })
}

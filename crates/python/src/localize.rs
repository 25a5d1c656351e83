//! `afala.localize`: a measured network from numpy arrays, localized by the
//! library's [`afala_estimate::Localizer`]; the result carries the library's report, the
//! same value `afala localize` writes as JSON.

use numpy::PyArray2;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use afala_core::localizer::NodeStatus;
use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::{Edge, EdgeBound, EdgeSpec, ErrorBound, Network, NetworkSpec};
use afala_core::report::{LocalizeReport, ReportSettings, TriangleRule};

use crate::arrays::{float_pairs, floats, from_json, id_pairs, json_value, points};
use crate::errors::value_error;
use crate::options::SettingsKwargs;

/// The result of [`localize`]: estimates, per-node status, provenance and
/// the full report.
#[pyclass(frozen, module = "afala")]
pub struct Localization {
    report: LocalizeReport,
    status: Vec<&'static str>,
}

impl Localization {
    /// The report of `result` on `net`, with each node's status named.
    pub(crate) fn new(
        settings: &ReportSettings,
        net: &Network,
        result: &afala_core::localizer::Localization,
    ) -> Self {
        let status = result
            .status
            .iter()
            .map(|s| match s {
                NodeStatus::Initial => "initial",
                NodeStatus::Localized(_) => "localized",
                NodeStatus::Unlocalized(_) => "unlocalized",
            })
            .collect();
        Self {
            report: LocalizeReport::new(settings, net, result),
            status,
        }
    }
}

#[pymethods]
impl Localization {
    /// n × 2 float array of estimates in the network frame (o of the
    /// initial triangle at the origin, p on +x, q above); NaN rows for
    /// unlocalized nodes.
    #[getter]
    fn estimates<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let e: Vec<_> = self.report.nodes.iter().map(|n| n.estimate).collect();
        points(py, &e)
    }

    /// Per node: "initial", "localized" or "unlocalized".
    #[getter]
    fn status(&self) -> Vec<&'static str> {
        self.status.clone()
    }

    /// Per node: why it is unlocalized ("too_few_localized_neighbors",
    /// "always_ambiguous", "inconsistent"), None otherwise.
    #[getter]
    fn reason(&self) -> Vec<Option<&'static str>> {
        self.report
            .nodes
            .iter()
            .map(|n| n.unlocalized_reason.map(|r| r.as_str()))
            .collect()
    }

    /// Per node: the decision that placed it (dict with reference, theorem,
    /// verdict, same, opposite, config, step), None for the initial
    /// triangle and unlocalized nodes. `afala.check(**p["config"])`
    /// re-decides it.
    #[getter]
    fn provenance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let p: Vec<_> = self.report.nodes.iter().map(|n| &n.provenance).collect();
        json_value(py, &p)
    }

    /// The initial triangle (o, p, q).
    #[getter]
    fn initial(&self) -> (usize, usize, usize) {
        let [o, p, q] = self.report.params.initial;
        (o, p, q)
    }

    /// Work counters of the localizer (dict).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.report.metrics.stats)
    }

    /// Number of localized nodes (initial triangle included).
    #[getter]
    fn localized(&self) -> usize {
        self.report.metrics.localized
    }

    /// Localized fraction.
    #[getter]
    fn fraction(&self) -> f64 {
        self.report.metrics.fraction
    }

    /// The report as a dict: equal to the parsed JSON of `afala localize`
    /// for the same network and options.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_value(py, &self.report)
    }

    /// The report as JSON text, byte for byte what `afala localize` writes
    /// (without the trailing newline).
    fn to_json(&self) -> PyResult<String> {
        serde_json::to_string(&self.report).map_err(value_error)
    }

    fn __repr__(&self) -> String {
        format!(
            "<afala.Localization: {} of {} nodes localized, initial {:?}>",
            self.report.metrics.localized, self.report.params.nodes, self.report.params.initial
        )
    }
}

/// The initial triangle argument: "special", "random" or (o, p, q).
pub(crate) fn initial_triangle(
    triangle: &Bound<'_, PyAny>,
    seed: u64,
    range: Option<f64>,
) -> PyResult<(InitialTriangle, TriangleRule)> {
    if triangle.is_instance_of::<PyString>() {
        let name: String = triangle.extract()?;
        let (choice, rule) = match name.as_str() {
            "special" => (TriangleChoice::Special, TriangleRule::Special),
            "random" => (TriangleChoice::Random, TriangleRule::Random),
            other => {
                return Err(value_error(format!(
                    "triangle {other:?}: expected \"special\", \"random\" or three node ids (o, p, q)"
                )));
            }
        };
        return Ok((
            InitialTriangle::Choose {
                choice,
                seed,
                range,
            },
            rule,
        ));
    }
    let (o, p, q): (usize, usize, usize) = triangle.extract().map_err(|_| {
        PyTypeError::new_err("triangle must be \"special\", \"random\" or three node ids (o, p, q)")
    })?;
    Ok((InitialTriangle::Given([o, p, q]), TriangleRule::Given))
}

/// Localizes a measured network.
///
/// The network is given either as arrays, `localize(n, edges, distances,
/// eps)`, or as one dict (or JSON string) in the input form of `afala
/// localize`, `localize(network)`: `{"nodes", "eps" (or "e_max" and
/// "d_max"), "edges": [{"a", "b", "distance"}, …]}`, each edge optionally
/// with its own bound (`"eps"`, `"below"` with `"above"`, or
/// `"interval": [lo, hi]`), and optionally `"ranges"`, `"error_model"`
/// and `"altitudes"` (`[{"h", "eps"}, …]`: the distances are then 3-D
/// readings and the nodes are localized in the horizontal plane).
/// `Simulation.network` is such a dict. Unknown keys are refused.
///
/// Arrays: `edges` is an m × 2 integer array of node ids (0..n),
/// `distances` the m measured distances, each within ±eps of the truth.
/// By default every pair within range must be measured: Theorem 1 reads a
/// missing edge as "out of range". `absent="unknown"` says a pair not
/// measured may be within range (lost links), and then only the pairs of
/// `out_of_range` (a k × 2 array of node ids, known to be out of range)
/// are read so; `absent` also overrides a network dict's `"absent"`
/// (docs/faults.md). Give `eps`, or `e_max` and `d_max` (eps =
/// e_max + d_max). `bounds`: an m × 2 array of each edge's own interval
/// [lo, hi] of true distances (its `"interval"`), instead of ±eps.
/// `ranges`: the communication range of each node, when known (n values;
/// neighbours iff d ≤ min(r_i, r_j), and Theorem 1 then uses
/// min(r_q, r_i)), as the `"ranges"` field of the CLI's input.
///
/// `triangle` is "special" (acute, edges > 4/5 of `range`, by default the
/// largest distance), "random" (drawn with `seed`) or (o, p, q).
/// `refine`: "global" (default; also True), "local" or "none" (also False),
/// as the CLI's `--refine`. `joint`: where the joint criterion runs after the
/// single checks leave a node ambiguous, as the CLI's `--joint`: "kept"
/// (default: the run kept among the initial triangles, once more),
/// "every" (also True) or "off" (also False). `patch`: whether nodes still
/// waiting when the search runs dry are decided through the patch around
/// them (theorem 4; default True), as the CLI's `--no-patch` when False.
/// `faults`: the fault budget K, as the CLI's `--faults` (default 0; a
/// negative budget raises ValueError).
/// `initial_triangles`: at most this many initial triangles of the rule
/// when nodes are left unlocalized, as the CLI's `--initial-triangles`.
///
/// `input` is recorded as `params.input` (the CLI records its `--input`
/// path there; default "<numpy>", or "<network>" for a dict). Raises
/// ValueError naming the offending edge, node or key.
///
/// >>> import afala
/// >>> sim = afala.simulate(nodes=60, radius=30, delta=0.2, seed=3)
/// >>> res = afala.localize(sim.nodes, sim.edges, sim.distances, eps=sim.eps)
/// >>> res.estimates.shape
/// (60, 2)
/// >>> afala.localize(sim.network).localized == res.localized
/// True
#[pyfunction]
#[pyo3(signature = (n, edges=None, distances=None, eps=None, *, e_max=None, d_max=None,
                    bounds=None, ranges=None, triangle=None, seed=0, range=None, refine=None,
                    joint=None, patch=true, initial_triangles=None, input=None, absent=None,
                    out_of_range=None, faults=None))]
#[allow(clippy::too_many_arguments)] // mirrors the Python keyword arguments
pub fn localize(
    py: Python<'_>,
    n: &Bound<'_, PyAny>,
    edges: Option<&Bound<'_, PyAny>>,
    distances: Option<&Bound<'_, PyAny>>,
    eps: Option<f64>,
    e_max: Option<f64>,
    d_max: Option<f64>,
    bounds: Option<&Bound<'_, PyAny>>,
    ranges: Option<&Bound<'_, PyAny>>,
    triangle: Option<&Bound<'_, PyAny>>,
    seed: u64,
    range: Option<f64>,
    refine: Option<&Bound<'_, PyAny>>,
    joint: Option<&Bound<'_, PyAny>>,
    patch: bool,
    initial_triangles: Option<usize>,
    input: Option<String>,
    absent: Option<&str>,
    out_of_range: Option<&Bound<'_, PyAny>>,
    faults: Option<i64>,
) -> PyResult<Localization> {
    let given = |o: Option<&Bound<'_, PyAny>>| o.is_some_and(|o| !o.is_none());
    let network = n.is_instance_of::<PyDict>() || n.is_instance_of::<PyString>();
    let (spec, default_input) = if !network {
        let (Some(edges), Some(distances)) = (edges, distances) else {
            return Err(value_error(
                "give the network as n, edges, distances (and eps), or as one network dict",
            ));
        };
        let arrays = Arrays {
            n: n.extract()?,
            edges,
            distances,
            eps,
            e_max,
            d_max,
            bounds: bounds.filter(|b| !b.is_none()),
            ranges: ranges.filter(|r| !r.is_none()),
        };
        (arrays.spec()?, "<numpy>")
    } else {
        let extra = given(edges)
            || given(distances)
            || eps.is_some()
            || e_max.is_some()
            || d_max.is_some()
            || given(bounds)
            || given(ranges)
            || given(out_of_range);
        if extra {
            return Err(value_error(
                "a network dict carries its edges, bounds, ranges and out_of_range pairs: give it alone",
            ));
        }
        (from_json::<NetworkSpec>(n, "network")?, "<network>")
    };
    let mut spec = spec;
    if let Some(reading) = absent {
        spec.absent = reading.parse().map_err(value_error)?;
    }
    if let Some(pairs) = out_of_range.filter(|p| !p.is_none()) {
        spec.out_of_range = id_pairs(pairs, "out_of_range")?;
    }
    let afala = SettingsKwargs {
        refine,
        joint,
        patch,
        initial_triangles,
        faults,
    }
    .parse()?;
    let (initial, rule) = match triangle {
        Some(t) => initial_triangle(t, seed, range)?,
        None => (
            InitialTriangle::Choose {
                choice: TriangleChoice::Special,
                seed,
                range,
            },
            TriangleRule::Special,
        ),
    };
    let settings = ReportSettings {
        input: input.unwrap_or_else(|| default_input.to_string()),
        triangle: rule,
        range,
        seed,
        refine: afala.refine,
    };
    let report = py.detach(|| {
        let net = Network::from_spec(&spec).map_err(|e| e.to_string())?;
        let result = afala_estimate::localizer(afala.into())
            .localize_from(&net, initial)
            .map_err(|e| e.to_string())?;
        Ok::<_, String>(Localization::new(&settings, &net, &result))
    });
    report.map_err(value_error)
}

/// The bound from the `eps`, `e_max` and `d_max` keywords: eps, or e_max
/// (and d_max, default 0), never both.
pub(crate) fn error_bound(
    eps: Option<f64>,
    e_max: Option<f64>,
    d_max: Option<f64>,
) -> PyResult<ErrorBound> {
    match (eps, e_max, d_max) {
        (Some(eps), None, None) => Ok(ErrorBound::Eps { eps }),
        (None, Some(e_max), d_max) => Ok(ErrorBound::Motion {
            e_max,
            d_max: d_max.unwrap_or(0.0),
        }),
        (None, None, _) => Err(value_error("give eps, or e_max (and d_max)")),
        _ => Err(value_error("give eps or e_max/d_max, not both")),
    }
}

/// The array form of a network, before it becomes the library's
/// [`NetworkSpec`] (which checks everything else, by item).
pub(crate) struct Arrays<'a, 'py> {
    pub n: usize,
    pub edges: &'a Bound<'py, PyAny>,
    pub distances: &'a Bound<'py, PyAny>,
    pub eps: Option<f64>,
    pub e_max: Option<f64>,
    pub d_max: Option<f64>,
    pub bounds: Option<&'a Bound<'py, PyAny>>,
    pub ranges: Option<&'a Bound<'py, PyAny>>,
}

impl Arrays<'_, '_> {
    /// The network these arrays give, checked by the library.
    pub fn spec(&self) -> PyResult<NetworkSpec> {
        let bound = error_bound(self.eps, self.e_max, self.d_max)?;
        let pairs = id_pairs(self.edges, "edges")?;
        let dist = floats(self.distances, "distances")?;
        if pairs.len() != dist.len() {
            return Err(value_error(format!(
                "edges has {} rows but distances has {} values",
                pairs.len(),
                dist.len()
            )));
        }
        let bounds = match self.bounds {
            Some(b) => {
                let b = float_pairs(b, "bounds")?;
                if b.len() != pairs.len() {
                    return Err(value_error(format!(
                        "edges has {} rows but bounds has {}",
                        pairs.len(),
                        b.len()
                    )));
                }
                Some(b)
            }
            None => None,
        };
        let ranges = self.ranges.map(|r| floats(r, "ranges")).transpose()?;
        let edges = pairs
            .iter()
            .zip(&dist)
            .enumerate()
            .map(|(k, (&[a, b], &distance))| {
                let edge = Edge { a, b, distance };
                match &bounds {
                    Some(iv) => EdgeSpec::with_bound(edge, EdgeBound::Interval(iv[k])),
                    None => edge.into(),
                }
            })
            .collect();
        Ok(NetworkSpec {
            nodes: self.n,
            bound,
            ranges,
            error_model: None,
            altitudes: None,
            edges,
            absent: Default::default(),
            out_of_range: Vec::new(),
        })
    }
}

//! The wire shapes of a network: [`Edge`], [`ErrorBound`] and
//! [`NetworkSpec`] (the input of `afala localize`).

use serde::{Deserialize, Serialize};

use crate::measurement::{Measurement, MeasurementError, check_value};

/// Index of a node: `0..network.len()`.
pub type NodeId = usize;

/// One measured edge, as given by the caller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Edge {
    /// One end.
    pub a: NodeId,
    /// The other end.
    pub b: NodeId,
    /// Measured distance d̂_ab (within ±ε of the truth).
    pub distance: f64,
}

/// How the error bound is given: directly, or as measurement error plus
/// motion (Lemmas 1–2: ε = e_max + d_max).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ErrorBound {
    /// ε itself.
    Eps {
        /// Bound on |d − d̂|.
        eps: f64,
    },
    /// Measurement error plus motion per time unit.
    Motion {
        /// Largest measurement error.
        e_max: f64,
        /// Largest distance moved in one time unit.
        d_max: f64,
    },
}

impl ErrorBound {
    /// The combined bound ε.
    pub fn eps(&self) -> f64 {
        match *self {
            ErrorBound::Eps { eps } => eps,
            ErrorBound::Motion { e_max, d_max } => e_max + d_max,
        }
    }
}

/// An edge's own error bound, overriding the network's ε for that edge.
///
/// Every form is a measurement error bound; with a motion bound
/// (`ErrorBound::Motion`) the network's `d_max` is added on both sides, as
/// for every other edge (ε = e_max + d_max, per edge).
///
/// ```
/// use afala_core::network::EdgeBound;
/// use afala_core::Measurement;
/// assert_eq!(EdgeBound::Eps(0.5).measurement(10.0, 0.0), Ok(Measurement::Interval([9.5, 10.5])));
/// // Non-line-of-sight: may read long by up to 2, never short.
/// let nlos = EdgeBound::Skewed { below: 2.1, above: 0.1 };
/// assert_eq!(nlos.measurement(10.0, 0.0), Ok(Measurement::Interval([7.9, 10.1])));
/// assert!(EdgeBound::Interval([11.0, 10.0]).measurement(10.0, 0.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EdgeBound {
    /// `[d̂ − e, d̂ + e]` (JSON: `"eps": e`).
    Eps(f64),
    /// `[d̂ − below, d̂ + above]` (JSON: `"below": b, "above": a`).
    Skewed {
        /// How far the truth may lie below the reading.
        below: f64,
        /// How far the truth may lie above the reading.
        above: f64,
    },
    /// `[lo, hi]` directly (JSON: `"interval": [lo, hi]`).
    Interval([f64; 2]),
}

impl EdgeBound {
    /// The interval this bound gives a reading `distance`, widened by the
    /// motion allowance `d_max` on both sides (lower end clamped at 0).
    ///
    /// # Errors
    /// [`MeasurementError`] for a negative or non-finite value or lo > hi.
    pub fn measurement(self, distance: f64, d_max: f64) -> Result<Measurement, MeasurementError> {
        let (below, above) = match self {
            EdgeBound::Eps(e) => (check_value(e)?, e),
            EdgeBound::Skewed { below, above } => (check_value(below)?, check_value(above)?),
            EdgeBound::Interval(iv) => {
                Measurement::Interval(iv).validate()?;
                let [lo, hi] = iv;
                let m = Measurement::Interval([(lo - d_max).max(0.0), hi + d_max]);
                m.validate()?;
                return Ok(m);
            }
        };
        let m = Measurement::Interval([
            (distance - below - d_max).max(0.0),
            distance + above + d_max,
        ]);
        m.validate()?;
        Ok(m)
    }
}

/// One edge as the network JSON gives it: an [`Edge`] and, optionally, its
/// own bound (`"eps"`, or `"below"` and `"above"`, or `"interval"`; at most
/// one form). Unknown fields are rejected, so a misspelt bound is an error.
///
/// ```
/// use afala_core::network::{EdgeBound, EdgeSpec};
/// let e: EdgeSpec = serde_json::from_str(r#"{"a":0,"b":1,"distance":7.0,"below":1.5,"above":0.1}"#)?;
/// assert_eq!(e.bound(), Ok(Some(EdgeBound::Skewed { below: 1.5, above: 0.1 })));
/// let plain: EdgeSpec = serde_json::from_str(r#"{"a":0,"b":1,"distance":7.0}"#)?;
/// assert_eq!(serde_json::to_string(&plain)?, r#"{"a":0,"b":1,"distance":7.0}"#);
/// let both: EdgeSpec = serde_json::from_str(r#"{"a":0,"b":1,"distance":7.0,"eps":0.1,"interval":[6,8]}"#)?;
/// assert!(both.bound().is_err());
/// # Ok::<(), serde_json::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EdgeSpec {
    /// One end.
    pub a: NodeId,
    /// The other end.
    pub b: NodeId,
    /// Measured distance d̂_ab (the reading; estimates use it).
    pub distance: f64,
    /// Own symmetric bound.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub eps: Option<f64>,
    /// Own bound below the reading (with `above`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub below: Option<f64>,
    /// Own bound above the reading (with `below`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub above: Option<f64>,
    /// Own interval.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interval: Option<[f64; 2]>,
    /// The estimation's weight of the reading (default 1; 0: the interval
    /// serves the decisions only, the reading is no target of the
    /// estimation). Decisions never read it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weight: Option<f64>,
}

/// The forms of an edge bound given together, or half of one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("give at most one bound per edge: \"eps\", or \"below\" with \"above\", or \"interval\"")]
pub struct BoundFormError;

impl EdgeSpec {
    /// The edge's own bound, if it has one.
    ///
    /// # Errors
    /// [`BoundFormError`] when forms are mixed or `below`/`above` comes
    /// alone.
    pub fn bound(&self) -> Result<Option<EdgeBound>, BoundFormError> {
        match (self.eps, self.below, self.above, self.interval) {
            (None, None, None, None) => Ok(None),
            (Some(e), None, None, None) => Ok(Some(EdgeBound::Eps(e))),
            (None, Some(below), Some(above), None) => Ok(Some(EdgeBound::Skewed { below, above })),
            (None, None, None, Some(iv)) => Ok(Some(EdgeBound::Interval(iv))),
            _ => Err(BoundFormError),
        }
    }

    /// The edge without its bound.
    pub fn edge(&self) -> Edge {
        Edge {
            a: self.a,
            b: self.b,
            distance: self.distance,
        }
    }

    /// This edge with its own bound `bound`.
    pub fn with_bound(edge: Edge, bound: EdgeBound) -> Self {
        let mut e = Self::from(edge);
        match bound {
            EdgeBound::Eps(v) => e.eps = Some(v),
            EdgeBound::Skewed { below, above } => (e.below, e.above) = (Some(below), Some(above)),
            EdgeBound::Interval(iv) => e.interval = Some(iv),
        }
        e
    }
}

impl From<Edge> for EdgeSpec {
    fn from(e: Edge) -> Self {
        Self {
            a: e.a,
            b: e.b,
            distance: e.distance,
            eps: None,
            below: None,
            above: None,
            interval: None,
            weight: None,
        }
    }
}

/// The serialized form of a network (see README: input format).
///
/// Unknown fields are rejected, and so is an error bound given twice or
/// half-given, so a misspelt key (`"altitude"`, `"range"`) is an error
/// rather than silently ignored. An `"error_model"` replaces the bound: ε
/// is then the largest deviation the model allows from a reading.
///
/// ```
/// use afala_core::network::{ErrorBound, NetworkSpec};
/// let ok = r#"{"nodes":2,"eps":0.1,"edges":[{"a":0,"b":1,"distance":5.0}]}"#;
/// let spec: NetworkSpec = serde_json::from_str(ok)?;
/// assert_eq!(spec.bound, ErrorBound::Eps { eps: 0.1 });
/// assert_eq!(serde_json::to_string(&spec)?, ok);
/// let motion: NetworkSpec = serde_json::from_str(&ok.replace(r#""eps":0.1"#, r#""e_max":0.1,"d_max":0.2"#))?;
/// assert_eq!(motion.bound, ErrorBound::Motion { e_max: 0.1, d_max: 0.2 });
/// assert!(serde_json::from_str::<NetworkSpec>(&ok.replace("edges", "egdes")).is_err());
/// assert!(serde_json::from_str::<NetworkSpec>(&ok.replace(r#""eps":0.1"#, r#""eps":0.1,"altitude":[]"#)).is_err());
/// assert!(serde_json::from_str::<NetworkSpec>(&ok.replace(r#""eps":0.1"#, r#""eps":0.1,"d_max":0.2"#)).is_err());
/// # Ok::<(), serde_json::Error>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SpecWire")]
pub struct NetworkSpec {
    /// Number of nodes; ids are `0..nodes`.
    pub nodes: usize,
    /// The error bound.
    #[serde(flatten)]
    pub bound: ErrorBound,
    /// Measured edges, each with its own bound or the network's.
    pub edges: Vec<EdgeSpec>,
    /// Communication range of each node, when known (`"ranges": [r_0, …]`,
    /// one per node). Neighbours iff d ≤ min(r_i, r_j); Theorem 1 then uses
    /// min(r_q, r_i) instead of the bi-boundary estimate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ranges: Option<Vec<f64>>,
    /// A network-wide error model (`"error_model"`): every edge without its
    /// own bound gets the interval the model derives from its reading
    /// ([`ErrorModel::interval`](crate::error_model::ErrorModel::interval)),
    /// instead of ± eps.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error_model: Option<crate::error_model::ErrorModel>,
    /// Each node's altitude with its bound (`"altitudes": [{"h": 12.0,
    /// "eps": 0.5}, …]`, one per node): the distances are then 3-D readings
    /// and the network localizes in the horizontal plane
    /// ([`crate::altitude`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub altitudes: Option<Vec<crate::altitude::Altitude>>,
    /// How pairs not measured are read (`"absent": "out_of_range"`, the
    /// default and the paper's link model, or `"unknown"`: see
    /// [`AbsentReading`](super::AbsentReading)); left out at the default.
    #[serde(default, skip_serializing_if = "super::AbsentReading::is_default")]
    pub absent: super::AbsentReading,
    /// Pairs known to be out of range (`"out_of_range": [[a, b], …]`, for
    /// example from repeated failed ranging), valid under both readings;
    /// left out when empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub out_of_range: Vec<[NodeId; 2]>,
}

/// What [`NetworkSpec`] reads: the same fields with the bound's spelt out,
/// so that unknown fields can be refused (serde cannot refuse them next to
/// a flattened field).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpecWire {
    nodes: usize,
    eps: Option<f64>,
    e_max: Option<f64>,
    d_max: Option<f64>,
    edges: Vec<EdgeSpec>,
    #[serde(default)]
    ranges: Option<Vec<f64>>,
    #[serde(default)]
    error_model: Option<crate::error_model::ErrorModel>,
    #[serde(default)]
    altitudes: Option<Vec<crate::altitude::Altitude>>,
    #[serde(default)]
    absent: super::AbsentReading,
    #[serde(default)]
    out_of_range: Vec<[NodeId; 2]>,
}

/// The ε of a network whose error model replaces it: the largest
/// deviation the model allows from any plain reading (the edges with their
/// own bound keep it), so every use of ε outside the edges' intervals (the
/// frame's d̂_op > ε, the screen's spread) stays on the safe side. 0 when
/// no reading is usable: the network then names the bad edge or model.
fn model_eps(model: &crate::error_model::ErrorModel, edges: &[EdgeSpec]) -> f64 {
    edges
        .iter()
        .filter(|e| matches!(e.bound(), Ok(None)))
        .filter_map(|e| match model.interval(e.distance) {
            Ok(crate::Measurement::Interval([lo, hi])) => {
                Some((e.distance - lo).max(hi - e.distance))
            }
            _ => None,
        })
        .fold(0.0, f64::max)
}

/// The network's error bound given twice, or half of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("give the error bound as \"eps\", or as \"e_max\" with \"d_max\" (not both)")]
pub struct SpecBoundError;

impl TryFrom<SpecWire> for NetworkSpec {
    type Error = SpecBoundError;

    fn try_from(w: SpecWire) -> Result<Self, SpecBoundError> {
        let bound = match (w.eps, w.e_max, w.d_max, &w.error_model) {
            (Some(eps), None, None, _) => ErrorBound::Eps { eps },
            (None, Some(e_max), Some(d_max), _) => ErrorBound::Motion { e_max, d_max },
            (None, None, None, Some(model)) => ErrorBound::Eps {
                eps: model_eps(model, &w.edges),
            },
            _ => return Err(SpecBoundError),
        };
        Ok(Self {
            nodes: w.nodes,
            bound,
            edges: w.edges,
            ranges: w.ranges,
            error_model: w.error_model,
            altitudes: w.altitudes,
            absent: w.absent,
            out_of_range: w.out_of_range,
        })
    }
}

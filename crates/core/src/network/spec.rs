//! The wire shapes of a network: [`Edge`], [`ErrorBound`] and
//! [`NetworkSpec`] (the input of `afala localize`).

use serde::{Deserialize, Serialize};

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

/// The serialized form of a network (see README: input format).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NetworkSpec {
    /// Number of nodes; ids are `0..nodes`.
    pub nodes: usize,
    /// The error bound.
    #[serde(flatten)]
    pub bound: ErrorBound,
    /// Measured edges.
    pub edges: Vec<Edge>,
    /// Communication range of each node, when known (`"ranges": [r_0, …]`,
    /// one per node). Neighbours iff d ≤ min(r_i, r_j); Theorem 1 then uses
    /// min(r_q, r_i) instead of the bi-boundary estimate.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ranges: Option<Vec<f64>>,
}

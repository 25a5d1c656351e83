//! [`Network`]: nodes, measured distances on edges, and the error bound ε.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::point::{Point, dist};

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
}

/// Why a network was rejected. Every variant names the offending item.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NetworkError {
    /// ε (or e_max, d_max) is negative, NaN or infinite.
    #[error("error bound {name} = {value} must be a finite number >= 0")]
    BadBound {
        /// Which bound.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A network needs at least one node.
    #[error("the network has no nodes")]
    Empty,
    /// More nodes than [`Network::MAX_NODES`].
    #[error("the network has {nodes} nodes, more than the supported {max}")]
    TooManyNodes {
        /// The number given.
        nodes: usize,
        /// The limit.
        max: usize,
    },
    /// An edge refers to a node id outside `0..nodes`.
    #[error("edge {index} ({a}, {b}) refers to node {unknown}, but ids run 0..{nodes}")]
    UnknownNode {
        /// Position of the edge in the input.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The id out of range.
        unknown: NodeId,
        /// Number of nodes.
        nodes: usize,
    },
    /// An edge joins a node to itself.
    #[error("edge {index} joins node {node} to itself")]
    SelfEdge {
        /// Position of the edge in the input.
        index: usize,
        /// The node.
        node: NodeId,
    },
    /// A distance is NaN, infinite or negative.
    #[error("edge {index} ({a}, {b}) has distance {distance}: it must be a finite number >= 0")]
    BadDistance {
        /// Position of the edge in the input.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The value given.
        distance: f64,
    },
    /// The same pair was given twice with different distances.
    #[error(
        "edge {index} ({a}, {b}) repeats edge {first} with a different distance ({distance} vs {previous})"
    )]
    ConflictingEdge {
        /// Position of the repeated edge.
        index: usize,
        /// Position of the first occurrence.
        first: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The repeated value.
        distance: f64,
        /// The first value.
        previous: f64,
    },
}

/// A validated network of nodes and measured distances.
///
/// Adjacency is stored in compressed rows (one flat array, one offset per
/// node), each row sorted by neighbour id, so lookups are binary searches,
/// iteration order is deterministic and memory is two words per node plus
/// two entries per edge.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// let net = Network::new(3, 0.1, &[
///     Edge { a: 0, b: 1, distance: 10.0 },
///     Edge { a: 1, b: 2, distance: 10.0 },
///     Edge { a: 0, b: 2, distance: 10.0 },
/// ])?;
/// assert_eq!(net.distance(0, 2), Some(10.0));
/// assert_eq!(net.degree(1), 2);
/// # Ok::<(), afala_core::network::NetworkError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Network {
    eps: f64,
    bound: ErrorBound,
    /// `offsets[v]..offsets[v + 1]` is the row of node `v` in `flat`.
    offsets: Vec<usize>,
    flat: Vec<(NodeId, f64)>,
}

impl Network {
    /// The largest number of nodes accepted (2²⁴), so that a hostile node
    /// count cannot make the constructor allocate without bound.
    pub const MAX_NODES: usize = 1 << 24;

    /// Builds a network with error bound `eps`.
    ///
    /// An exact duplicate of an edge (same pair, same distance, either
    /// orientation) is accepted once; a duplicate with another distance is an
    /// error.
    ///
    /// # Errors
    /// [`NetworkError`] naming the first offending item: the bound, then the
    /// node count, then per edge in input order unknown ids, self edges and
    /// bad distances, then the first repeated edge whose distance conflicts
    /// with an earlier one.
    pub fn new(nodes: usize, eps: f64, edges: &[Edge]) -> Result<Self, NetworkError> {
        Self::with_bound(nodes, ErrorBound::Eps { eps }, edges)
    }

    /// The network of a known layout: exact distances between every pair
    /// within `range`, told the bound `eps`. For examples, tests and quick
    /// trials; measured data goes through [`Network::new`].
    ///
    /// ```
    /// use afala_core::network::Network;
    /// let net = Network::from_positions(&[[0.0, 0.0], [3.0, 4.0], [30.0, 0.0]], 10.0, 0.1)?;
    /// assert_eq!(net.distance(0, 1), Some(5.0));
    /// assert_eq!(net.distance(0, 2), None); // out of range
    /// # Ok::<(), afala_core::network::NetworkError>(())
    /// ```
    ///
    /// # Errors
    /// See [`Network::new`] (a NaN position gives a bad distance).
    pub fn from_positions(points: &[Point], range: f64, eps: f64) -> Result<Self, NetworkError> {
        let mut edges = Vec::new();
        for a in 0..points.len() {
            for b in a + 1..points.len() {
                let d = dist(points[a], points[b]);
                // A NaN distance is kept, to be rejected by name.
                if d <= range || d.is_nan() {
                    edges.push(Edge { a, b, distance: d });
                }
            }
        }
        Self::new(points.len(), eps, &edges)
    }

    /// Builds a network with an [`ErrorBound`] (ε directly or e_max + d_max).
    ///
    /// ```
    /// use afala_core::network::{Edge, ErrorBound, Network};
    /// let bound = ErrorBound::Motion { e_max: 0.2, d_max: 0.5 };
    /// let net = Network::with_bound(2, bound, &[Edge { a: 0, b: 1, distance: 7.0 }])?;
    /// assert!((net.eps() - 0.7).abs() < 1e-12);
    /// # Ok::<(), afala_core::network::NetworkError>(())
    /// ```
    ///
    /// # Errors
    /// See [`Network::new`].
    pub fn with_bound(
        nodes: usize,
        bound: ErrorBound,
        edges: &[Edge],
    ) -> Result<Self, NetworkError> {
        let parts: &[(&'static str, f64)] = match bound {
            ErrorBound::Eps { eps } => &[("eps", eps)],
            ErrorBound::Motion { e_max, d_max } => &[("e_max", e_max), ("d_max", d_max)],
        };
        for &(name, value) in parts {
            if !value.is_finite() || value < 0.0 {
                return Err(NetworkError::BadBound { name, value });
            }
        }
        let eps = bound.eps();
        if !eps.is_finite() {
            // e_max + d_max can overflow to infinity.
            return Err(NetworkError::BadBound {
                name: "eps",
                value: eps,
            });
        }
        if nodes == 0 {
            return Err(NetworkError::Empty);
        }
        if nodes > Self::MAX_NODES {
            return Err(NetworkError::TooManyNodes {
                nodes,
                max: Self::MAX_NODES,
            });
        }
        let mut degree = vec![0usize; nodes + 1];
        for (index, e) in edges.iter().enumerate() {
            let (a, b) = (e.a, e.b);
            for id in [a, b] {
                if id >= nodes {
                    return Err(NetworkError::UnknownNode {
                        index,
                        a,
                        b,
                        unknown: id,
                        nodes,
                    });
                }
            }
            if a == b {
                return Err(NetworkError::SelfEdge { index, node: a });
            }
            if !e.distance.is_finite() || e.distance < 0.0 {
                return Err(NetworkError::BadDistance {
                    index,
                    a,
                    b,
                    distance: e.distance,
                });
            }
            degree[a] += 1;
            degree[b] += 1;
        }
        // Fill rows with (neighbour, distance, input index), both directions.
        let mut offsets = Vec::with_capacity(nodes + 1);
        let mut acc = 0usize;
        for d in &degree[..nodes] {
            offsets.push(acc);
            acc += d;
        }
        offsets.push(acc);
        let mut cursor = offsets.clone();
        let mut rows: Vec<(NodeId, f64, usize)> = vec![(0, 0.0, 0); acc];
        for (index, e) in edges.iter().enumerate() {
            rows[cursor[e.a]] = (e.b, e.distance, index);
            cursor[e.a] += 1;
            rows[cursor[e.b]] = (e.a, e.distance, index);
            cursor[e.b] += 1;
        }
        // Sort each row by (neighbour, input index); repeats become adjacent
        // and the first occurrence comes first.
        let mut conflict: Option<NetworkError> = None;
        let mut flat: Vec<(NodeId, f64)> = Vec::with_capacity(acc);
        let mut new_offsets = Vec::with_capacity(nodes + 1);
        for v in 0..nodes {
            new_offsets.push(flat.len());
            let row = &mut rows[offsets[v]..offsets[v + 1]];
            row.sort_unstable_by_key(|&(n, _, index)| (n, index));
            let mut k = 0;
            while k < row.len() {
                let (n, first_distance, first) = row[k];
                flat.push((n, first_distance));
                let mut m = k + 1;
                while m < row.len() && row[m].0 == n {
                    let (_, distance, index) = row[m];
                    // Same bits or both zero: an exact duplicate (distances
                    // are finite, so `!=` is a faithful comparison).
                    if distance != first_distance {
                        let better = match &conflict {
                            Some(NetworkError::ConflictingEdge { index: old, .. }) => index < *old,
                            _ => true,
                        };
                        if better {
                            let e = edges[index];
                            conflict = Some(NetworkError::ConflictingEdge {
                                index,
                                first,
                                a: e.a,
                                b: e.b,
                                distance,
                                previous: first_distance,
                            });
                        }
                    }
                    m += 1;
                }
                k = m;
            }
        }
        new_offsets.push(flat.len());
        if let Some(err) = conflict {
            return Err(err);
        }
        flat.shrink_to_fit();
        Ok(Self {
            eps,
            bound,
            offsets: new_offsets,
            flat,
        })
    }

    /// Builds from the serialized form.
    ///
    /// # Errors
    /// See [`Network::new`].
    pub fn from_spec(spec: &NetworkSpec) -> Result<Self, NetworkError> {
        Self::with_bound(spec.nodes, spec.bound, &spec.edges)
    }

    /// The serialized form (edges with a < b, sorted).
    pub fn to_spec(&self) -> NetworkSpec {
        NetworkSpec {
            nodes: self.len(),
            bound: self.bound,
            edges: self.edges().collect(),
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// Always false: a network has at least one node.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of distinct edges.
    pub fn edge_count(&self) -> usize {
        self.flat.len() / 2
    }

    /// The error bound ε.
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The error bound as given.
    pub fn bound(&self) -> ErrorBound {
        self.bound
    }

    /// Neighbours of `node` with measured distances, sorted by id.
    ///
    /// # Panics
    /// If `node >= self.len()`.
    pub fn neighbors(&self, node: NodeId) -> &[(NodeId, f64)] {
        &self.flat[self.offsets[node]..self.offsets[node + 1]]
    }

    /// Common neighbours q of `a` and `b` with d̂_aq and d̂_bq, by id.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let net = Network::new(4, 0.1, &[e(0, 1, 5.0), e(0, 2, 3.0), e(1, 2, 4.0), e(1, 3, 2.0)])?;
    /// assert_eq!(net.common_neighbors(0, 1).collect::<Vec<_>>(), vec![(2, 3.0, 4.0)]);
    /// # Ok::<(), afala_core::network::NetworkError>(())
    /// ```
    ///
    /// # Panics
    /// If `a` or `b` is `>= self.len()`.
    pub fn common_neighbors(
        &self,
        a: NodeId,
        b: NodeId,
    ) -> impl Iterator<Item = (NodeId, f64, f64)> + '_ {
        common(self.neighbors(a), self.neighbors(b))
    }

    /// Neighbours of `node`, or `None` when the id is out of range.
    pub fn try_neighbors(&self, node: NodeId) -> Option<&[(NodeId, f64)]> {
        (node < self.len()).then(|| self.neighbors(node))
    }

    /// Number of neighbours of `node` (0 for an id out of range).
    pub fn degree(&self, node: NodeId) -> usize {
        self.try_neighbors(node).map_or(0, <[_]>::len)
    }

    /// The largest measured distance of `node` to a neighbour: max D¹ of the
    /// bi-boundary model (`None` for an isolated node or an id out of range).
    pub fn max_neighbor_distance(&self, node: NodeId) -> Option<f64> {
        self.try_neighbors(node)?
            .iter()
            .map(|&(_, d)| d)
            .fold(None, |m, d| Some(m.map_or(d, |m: f64| m.max(d))))
    }

    /// The largest measured distance in the network (`None` without edges).
    pub fn max_distance(&self) -> Option<f64> {
        self.flat
            .iter()
            .map(|&(_, d)| d)
            .fold(None, |m, d| Some(m.map_or(d, |m: f64| m.max(d))))
    }

    /// Measured distance between `a` and `b`, `None` when they are not
    /// neighbours (or an id is out of range).
    pub fn distance(&self, a: NodeId, b: NodeId) -> Option<f64> {
        let list = self.try_neighbors(a)?;
        list.binary_search_by_key(&b, |&(n, _)| n)
            .ok()
            .map(|k| list[k].1)
    }

    /// True when `a` and `b` are neighbours.
    pub fn adjacent(&self, a: NodeId, b: NodeId) -> bool {
        self.distance(a, b).is_some()
    }

    /// All edges once, with `a < b`, in order.
    pub fn edges(&self) -> impl Iterator<Item = Edge> + '_ {
        (0..self.len()).flat_map(move |a| {
            self.neighbors(a)
                .iter()
                .filter(move |&&(b, _)| a < b)
                .map(move |&(b, distance)| Edge { a, b, distance })
        })
    }
}

/// The ids present in both sorted neighbour lists, with both distances:
/// a linear merge.
pub(crate) fn common<'a>(
    x: &'a [(NodeId, f64)],
    y: &'a [(NodeId, f64)],
) -> impl Iterator<Item = (NodeId, f64, f64)> + 'a {
    let (mut i, mut j) = (0, 0);
    std::iter::from_fn(move || {
        while i < x.len() && j < y.len() {
            let ((a, da), (b, db)) = (x[i], y[j]);
            if a < b {
                i += 1;
            } else if b < a {
                j += 1;
            } else {
                i += 1;
                j += 1;
                return Some((a, da, db));
            }
        }
        None
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(a: NodeId, b: NodeId, distance: f64) -> Edge {
        Edge { a, b, distance }
    }

    fn triangle() -> Vec<Edge> {
        vec![e(0, 1, 10.0), e(1, 2, 11.0), e(2, 0, 12.0)]
    }

    #[test]
    fn builds_sorted_symmetric_rows() {
        let net = Network::new(4, 0.1, &[e(3, 0, 5.0), e(0, 2, 4.0), e(1, 0, 3.0)]).unwrap();
        assert_eq!(net.len(), 4);
        assert_eq!(net.edge_count(), 3);
        assert_eq!(net.neighbors(0), &[(1, 3.0), (2, 4.0), (3, 5.0)]);
        assert_eq!(net.neighbors(3), &[(0, 5.0)]);
        assert_eq!(net.distance(3, 0), Some(5.0));
        assert_eq!(net.distance(1, 2), None);
        assert_eq!(net.distance(9, 0), None);
        assert!(net.try_neighbors(4).is_none());
        assert_eq!(net.degree(17), 0);
        assert_eq!(net.max_neighbor_distance(0), Some(5.0));
        assert_eq!(net.max_distance(), Some(5.0));
        let edges: Vec<Edge> = net.edges().collect();
        assert_eq!(edges, vec![e(0, 1, 3.0), e(0, 2, 4.0), e(0, 3, 5.0)]);
    }

    #[test]
    fn isolated_nodes_and_no_edges_are_fine() {
        let net = Network::new(3, 0.0, &[]).unwrap();
        assert_eq!(net.edge_count(), 0);
        assert!(net.neighbors(2).is_empty());
        assert_eq!(net.max_neighbor_distance(1), None);
        assert_eq!(net.max_distance(), None);
        assert!(!net.is_empty());
    }

    #[test]
    fn exact_duplicates_are_merged_in_either_orientation() {
        let mut edges = triangle();
        edges.push(e(1, 0, 10.0));
        edges.push(e(0, 1, 10.0));
        let net = Network::new(3, 0.1, &edges).unwrap();
        assert_eq!(net.edge_count(), 3);
        assert_eq!(net.neighbors(0), &[(1, 10.0), (2, 12.0)]);
    }

    #[test]
    fn rejects_each_bad_bound() {
        for (eps, ok) in [
            (-0.1, false),
            (f64::NAN, false),
            (f64::INFINITY, false),
            (0.0, true),
        ] {
            let r = Network::new(3, eps, &triangle());
            assert_eq!(r.is_ok(), ok, "eps = {eps}");
            if !ok {
                assert!(matches!(r, Err(NetworkError::BadBound { name: "eps", .. })));
            }
        }
        let r = Network::with_bound(
            3,
            ErrorBound::Motion {
                e_max: 0.1,
                d_max: -1.0,
            },
            &triangle(),
        );
        assert!(matches!(r, Err(NetworkError::BadBound { name: "d_max", value }) if value == -1.0));
        let r = Network::with_bound(
            3,
            ErrorBound::Motion {
                e_max: f64::NAN,
                d_max: 0.0,
            },
            &triangle(),
        );
        assert!(matches!(
            r,
            Err(NetworkError::BadBound { name: "e_max", .. })
        ));
        let r = Network::with_bound(
            3,
            ErrorBound::Motion {
                e_max: f64::MAX,
                d_max: f64::MAX,
            },
            &triangle(),
        );
        assert!(matches!(r, Err(NetworkError::BadBound { name: "eps", .. })));
    }

    #[test]
    fn rejects_node_counts() {
        assert_eq!(Network::new(0, 0.1, &[]), Err(NetworkError::Empty));
        assert!(matches!(
            Network::new(usize::MAX, 0.1, &[]),
            Err(NetworkError::TooManyNodes {
                nodes: usize::MAX,
                ..
            })
        ));
    }

    #[test]
    fn rejects_unknown_ids_naming_the_edge() {
        let mut edges = triangle();
        edges.push(e(1, 7, 3.0));
        assert_eq!(
            Network::new(3, 0.1, &edges),
            Err(NetworkError::UnknownNode {
                index: 3,
                a: 1,
                b: 7,
                unknown: 7,
                nodes: 3
            })
        );
        let edges = vec![e(usize::MAX, 0, 1.0)];
        assert!(matches!(
            Network::new(3, 0.1, &edges),
            Err(NetworkError::UnknownNode {
                index: 0,
                unknown: usize::MAX,
                ..
            })
        ));
    }

    #[test]
    fn rejects_self_edges() {
        let mut edges = triangle();
        edges.insert(1, e(2, 2, 0.0));
        assert_eq!(
            Network::new(3, 0.1, &edges),
            Err(NetworkError::SelfEdge { index: 1, node: 2 })
        );
    }

    #[test]
    fn rejects_bad_distances() {
        for d in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -1e-9] {
            let mut edges = triangle();
            edges.push(e(0, 1, d));
            match Network::new(3, 0.1, &edges) {
                Err(NetworkError::BadDistance {
                    index: 3,
                    a: 0,
                    b: 1,
                    distance,
                }) => {
                    assert!(distance.is_nan() == d.is_nan());
                }
                other => panic!("distance {d}: {other:?}"),
            }
        }
        // Zero is a valid (if useless) measurement.
        assert!(Network::new(2, 0.1, &[e(0, 1, 0.0)]).is_ok());
    }

    #[test]
    fn rejects_conflicting_duplicates_naming_both() {
        let mut edges = triangle();
        edges.push(e(2, 1, 11.5));
        edges.push(e(0, 1, 9.0));
        // The first repeat in input order is reported.
        assert_eq!(
            Network::new(3, 0.1, &edges),
            Err(NetworkError::ConflictingEdge {
                index: 3,
                first: 1,
                a: 2,
                b: 1,
                distance: 11.5,
                previous: 11.0
            })
        );
        let msg = Network::new(3, 0.1, &edges).unwrap_err().to_string();
        assert!(
            msg.contains("edge 3 (2, 1)") && msg.contains("edge 1"),
            "{msg}"
        );
    }

    #[test]
    fn per_edge_errors_come_in_input_order() {
        // The self edge at 0 is reported before the unknown id at 1.
        let edges = vec![e(1, 1, 1.0), e(0, 9, 1.0)];
        assert!(matches!(
            Network::new(3, 0.1, &edges),
            Err(NetworkError::SelfEdge { index: 0, .. })
        ));
    }

    #[test]
    fn serde_round_trip() {
        let net = Network::new(4, 0.25, &[e(3, 0, 5.5), e(0, 2, 4.0), e(1, 0, 3.0)]).unwrap();
        let json = serde_json::to_string(&net.to_spec()).unwrap();
        assert!(json.contains("\"eps\":0.25"), "{json}");
        let spec: NetworkSpec = serde_json::from_str(&json).unwrap();
        assert_eq!(spec, net.to_spec());
        assert_eq!(Network::from_spec(&spec).unwrap(), net);

        let motion = Network::with_bound(
            2,
            ErrorBound::Motion {
                e_max: 0.1,
                d_max: 0.4,
            },
            &[e(0, 1, 7.0)],
        )
        .unwrap();
        let json = serde_json::to_string(&motion.to_spec()).unwrap();
        let back = Network::from_spec(&serde_json::from_str(&json).unwrap()).unwrap();
        assert_eq!(back, motion);
        assert_eq!(
            back.bound(),
            ErrorBound::Motion {
                e_max: 0.1,
                d_max: 0.4
            }
        );
    }

    #[test]
    fn json_input_errors_are_errors() {
        let bad = [
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":-1,"distance":1.0}]}"#,
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":NaN}]}"#,
            r#"{"nodes":3,"edges":[]}"#,
            r#"{"nodes":3,"eps":"x","edges":[]}"#,
            r#"[1,2,3]"#,
        ];
        for text in bad {
            assert!(serde_json::from_str::<NetworkSpec>(text).is_err(), "{text}");
        }
        let spec: NetworkSpec =
            serde_json::from_str(r#"{"nodes":2,"eps":-1,"edges":[{"a":0,"b":1,"distance":1.0}]}"#)
                .unwrap();
        assert!(matches!(
            Network::from_spec(&spec),
            Err(NetworkError::BadBound { .. })
        ));
    }
}

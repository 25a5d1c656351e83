//! [`Network`]: nodes, measured distances on edges, and the error bound ε.

mod absent;
mod error;
mod link;
mod plain;
mod ranges;
mod spec;
#[cfg(test)]
mod tests;
mod weight;

pub use absent::AbsentReading;
pub use error::NetworkError;
pub use link::link_band;
pub use spec::{
    BoundFormError, Edge, EdgeBound, EdgeSpec, ErrorBound, NetworkSpec, NodeId, SpecBoundError,
};

use crate::Measurement;
use crate::altitude::{NodeAltitude, horizontal_estimate, horizontal_floor, horizontal_interval};

/// An edge's own bound and the interval it gives.
type OwnBound = (EdgeBound, [f64; 2]);

/// What a network built from 3-D readings and altitudes keeps beyond its
/// horizontal edges: Theorem 1's horizontal allowances and the input.
#[derive(Debug, Clone, PartialEq)]
struct Altitudes {
    /// `M_q` per node.
    nodes: NodeAltitude,
    /// Per node, `L_q` of the 3-D intervals made horizontal with `M_q`.
    floor_lower: Vec<Option<f64>>,
    /// The input, returned by [`Network::to_spec`].
    source: Box<NetworkSpec>,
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
    /// Known communication ranges, one per node.
    ranges: Option<Vec<f64>>,
    /// Per entry of `flat`, the edge's own bound as given and its interval
    /// (motion included); `None` when no edge has its own bound (then
    /// nothing is stored).
    bands: Option<Vec<Option<OwnBound>>>,
    /// Set when the distances were 3-D readings made horizontal.
    altitudes: Option<Altitudes>,
    /// How absent pairs are read.
    absent: AbsentReading,
    /// The pairs known to be out of range, `a < b`, sorted.
    out_of_range: Vec<[NodeId; 2]>,
    /// Per entry of `flat`, the estimation's weight of the edge; `None`
    /// when every edge has weight 1 (`weight.rs`).
    weights: Option<Vec<f64>>,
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
    /// bad distances (NaN, infinite, negative, or beyond
    /// [`afala_geom::MAX_VALUE`]), then the first repeated edge whose
    /// distance conflicts with an earlier one.
    pub fn new(nodes: usize, eps: f64, edges: &[Edge]) -> Result<Self, NetworkError> {
        Self::with_bound(nodes, ErrorBound::Eps { eps }, edges)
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
        Self::build(nodes, bound, edges, &[])
    }

    /// Builds a network whose edges may carry their own bounds
    /// ([`EdgeSpec`]); the others use `bound`.
    ///
    /// ```
    /// use afala_core::network::{Edge, EdgeBound, EdgeSpec, ErrorBound, Network, NetworkError};
    /// use afala_core::Measurement;
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let edges = [
    ///     EdgeSpec::from(e(0, 1, 10.0)),
    ///     EdgeSpec::with_bound(e(1, 2, 8.0), EdgeBound::Skewed { below: 1.0, above: 0.1 }),
    /// ];
    /// let net = Network::from_edges(3, ErrorBound::Eps { eps: 0.1 }, &edges)?;
    /// assert_eq!(net.measurement(0, 1), Some(Measurement::Reading(10.0)));
    /// assert_eq!(net.measurement(2, 1), Some(Measurement::Interval([7.0, 8.1])));
    /// let bad = [EdgeSpec::with_bound(e(0, 1, 10.0), EdgeBound::Interval([11.0, 9.0]))];
    /// assert!(matches!(Network::from_edges(2, ErrorBound::Eps { eps: 0.1 }, &bad),
    ///     Err(NetworkError::BadEdgeBound { index: 0, .. })));
    /// # Ok::<(), NetworkError>(())
    /// ```
    ///
    /// # Errors
    /// As [`Network::new`], and [`NetworkError::BadEdgeBound`] naming the
    /// edge (forms mixed, a negative or non-finite value, lo > hi), and
    /// [`NetworkError::ConflictingBound`] for a repeated edge with another
    /// bound.
    pub fn from_edges(
        nodes: usize,
        bound: ErrorBound,
        edges: &[EdgeSpec],
    ) -> Result<Self, NetworkError> {
        let d_max = match bound {
            ErrorBound::Eps { .. } => 0.0,
            ErrorBound::Motion { d_max, .. } => d_max,
        };
        Self::from_edges_widened(nodes, bound, edges, d_max)
    }

    /// [`Network::from_edges`], each own bound widened by `d_max` (the
    /// altitude path passes 0: its intervals hold the motion already).
    fn from_edges_widened(
        nodes: usize,
        bound: ErrorBound,
        edges: &[EdgeSpec],
        d_max: f64,
    ) -> Result<Self, NetworkError> {
        let plain: Vec<Edge> = edges.iter().map(EdgeSpec::edge).collect();
        let mut own = Vec::with_capacity(edges.len());
        for (index, e) in edges.iter().enumerate() {
            let reason = |reason: String| NetworkError::BadEdgeBound {
                index,
                a: e.a,
                b: e.b,
                reason,
            };
            let b = e.bound().map_err(|err| reason(err.to_string()))?;
            own.push(match b {
                None => None,
                Some(b) => match b.measurement(e.distance, d_max) {
                    Ok(Measurement::Interval(iv)) => Some((b, iv)),
                    Ok(Measurement::Reading(_)) => None,
                    Err(err) => return Err(reason(format!("its bound {err}"))),
                },
            });
        }
        if own.iter().all(Option::is_none) {
            own.clear();
        }
        Self::build(nodes, bound, &plain, &own)?.with_edge_weights(edges)
    }

    /// The shared constructor: `own` is empty or holds one entry per edge.
    fn build(
        nodes: usize,
        bound: ErrorBound,
        edges: &[Edge],
        own: &[Option<OwnBound>],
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
            if e.distance > afala_geom::MAX_VALUE {
                return Err(NetworkError::DistanceTooLarge {
                    index,
                    a,
                    b,
                    distance: e.distance,
                    max: afala_geom::MAX_VALUE,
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
        let mut bands: Vec<Option<OwnBound>> =
            Vec::with_capacity(if own.is_empty() { 0 } else { acc });
        let mut new_offsets = Vec::with_capacity(nodes + 1);
        for v in 0..nodes {
            new_offsets.push(flat.len());
            let row = &mut rows[offsets[v]..offsets[v + 1]];
            row.sort_unstable_by_key(|&(n, _, index)| (n, index));
            let mut k = 0;
            while k < row.len() {
                let (n, first_distance, first) = row[k];
                flat.push((n, first_distance));
                if !own.is_empty() {
                    bands.push(own[first]);
                }
                let mut m = k + 1;
                while m < row.len() && row[m].0 == n {
                    let (_, distance, index) = row[m];
                    // Bounds were validated (finite), so `!=` is faithful.
                    if !own.is_empty() && own[index] != own[first] && conflict.is_none() {
                        conflict = Some(NetworkError::ConflictingBound { index, first });
                    }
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
            ranges: None,
            bands: (!own.is_empty()).then_some(bands),
            altitudes: None,
            absent: AbsentReading::OutOfRange,
            out_of_range: Vec::new(),
            weights: None,
        })
    }

    /// Builds from the serialized form.
    ///
    /// # Errors
    /// See [`Network::new`].
    ///
    /// With an `error_model`, every edge without its own bound is given the
    /// model's interval of its reading (stored as that edge's own
    /// `"interval"`, so [`Network::to_spec`] writes the intervals).
    ///
    /// ```
    /// use afala_core::network::{Network, NetworkSpec};
    /// use afala_core::Measurement;
    /// let spec: NetworkSpec = serde_json::from_str(r#"{"nodes":2,"eps":0.1,
    ///     "error_model":{"law":{"affine":{"a":0.1,"b":0.01}},"nlos":1.0},
    ///     "edges":[{"a":0,"b":1,"distance":20.0}]}"#).unwrap();
    /// let net = Network::from_spec(&spec)?;
    /// let Some(Measurement::Interval([lo, hi])) = net.measurement(0, 1) else { unreachable!() };
    /// assert!(lo < (20.0 - 0.1 - 1.0) / 1.01 && hi > 20.1 / 0.99);
    /// # Ok::<(), afala_core::network::NetworkError>(())
    /// ```
    pub fn from_spec(spec: &NetworkSpec) -> Result<Self, NetworkError> {
        let modelled: Vec<EdgeSpec>;
        let edges = match &spec.error_model {
            None => &spec.edges,
            Some(model) => {
                model
                    .validate()
                    .map_err(|e| NetworkError::BadErrorModel(e.to_string()))?;
                let mut out = Vec::with_capacity(spec.edges.len());
                for (index, e) in spec.edges.iter().enumerate() {
                    let own = e.bound().map_err(|err| NetworkError::BadEdgeBound {
                        index,
                        a: e.a,
                        b: e.b,
                        reason: err.to_string(),
                    })?;
                    out.push(match (own, model.interval(e.distance)) {
                        (Some(_), _) => *e,
                        (None, Ok(Measurement::Interval(iv))) => {
                            EdgeSpec::with_bound(e.edge(), EdgeBound::Interval(iv))
                        }
                        (None, Ok(Measurement::Reading(_))) => *e,
                        (None, Err(err)) => {
                            return Err(NetworkError::BadEdgeBound {
                                index,
                                a: e.a,
                                b: e.b,
                                reason: format!("its reading {err}"),
                            });
                        }
                    });
                }
                modelled = out;
                &modelled
            }
        };
        let net = Self::from_edges(spec.nodes, spec.bound, edges)?;
        let net = match &spec.ranges {
            Some(r) => net.with_ranges(r.clone())?,
            None => net,
        };
        let net = match &spec.altitudes {
            Some(alt) => net.horizontal(alt, spec)?,
            None => net,
        };
        net.with_absent(spec.absent, &spec.out_of_range)
    }

    /// The horizontal network of this 3-D one (every distance a 3-D
    /// reading, its interval made horizontal with the altitudes; docs in
    /// [`crate::altitude`]). `spec` is kept for [`Network::to_spec`].
    fn horizontal(
        &self,
        altitudes: &[crate::altitude::Altitude],
        spec: &NetworkSpec,
    ) -> Result<Self, NetworkError> {
        if altitudes.len() != self.len() {
            return Err(NetworkError::AltitudeCount {
                given: altitudes.len(),
                nodes: self.len(),
            });
        }
        for (node, a) in altitudes.iter().enumerate() {
            a.validate()
                .map_err(|reason| NetworkError::BadAltitude { node, reason })?;
        }
        let mut edges = Vec::with_capacity(self.edge_count());
        for e in self.edges() {
            let iv = match self.measurement(e.a, e.b) {
                Some(Measurement::Interval(iv)) => iv,
                _ => [(e.distance - self.eps).max(0.0), e.distance + self.eps],
            };
            let (aa, ab) = (altitudes[e.a], altitudes[e.b]);
            let reason = |reason| NetworkError::InconsistentEdge {
                a: e.a,
                b: e.b,
                reason,
            };
            let h = horizontal_interval(iv, aa, ab).map_err(reason)?;
            let edge = Edge {
                distance: horizontal_estimate(e.distance, aa, ab, h),
                ..e
            };
            edges.push(EdgeSpec::with_bound(edge, EdgeBound::Interval(h)));
        }
        let mut net = Self::from_edges_widened(self.len(), self.bound, &edges, 0.0)?;
        net.ranges = self.ranges.clone();
        let nodes = NodeAltitude::new(altitudes);
        let floor_lower = (0..self.len())
            .map(|q| {
                self.max_neighbor_lower(q)
                    .map(|l| horizontal_floor(l, nodes.max_difference(q)))
            })
            .collect();
        net.altitudes = Some(Altitudes {
            nodes,
            floor_lower,
            source: Box::new(spec.clone()),
        });
        Ok(net)
    }

    /// The serialized form (edges with a < b, sorted, each with its own
    /// bound as given). A network built from altitudes returns its input
    /// (3-D readings and altitudes), so it is rebuilt the same.
    pub fn to_spec(&self) -> NetworkSpec {
        if let Some(alt) = &self.altitudes {
            return (*alt.source).clone();
        }
        NetworkSpec {
            nodes: self.len(),
            bound: self.bound,
            edges: self
                .edges()
                .map(|e| {
                    let mut spec = match self.own_bound(e.a, e.b) {
                        Some((b, _)) => EdgeSpec::with_bound(e, b),
                        None => EdgeSpec::from(e),
                    };
                    spec.weight = self.has_weights().then(|| self.weight(e.a, e.b));
                    spec
                })
                .collect(),
            ranges: self.ranges.clone(),
            error_model: None,
            altitudes: None,
            absent: self.absent,
            out_of_range: self.out_of_range.clone(),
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

    /// What is known of d_ab: the reading (± [`Network::eps`]) for an edge
    /// without its own bound, its interval (motion included) otherwise;
    /// `None` when `a` and `b` are not neighbours.
    pub fn measurement(&self, a: NodeId, b: NodeId) -> Option<Measurement> {
        let d = self.distance(a, b)?;
        Some(match self.own_bound(a, b) {
            Some((_, iv)) => Measurement::Interval(iv),
            None => Measurement::Reading(d),
        })
    }

    /// The own bound of edge a–b, if it has one.
    fn own_bound(&self, a: NodeId, b: NodeId) -> Option<OwnBound> {
        let bands = self.bands.as_ref()?;
        let list = self.try_neighbors(a)?;
        let k = list.binary_search_by_key(&b, |&(n, _)| n).ok()?;
        bands[self.offsets[a] + k]
    }

    /// True when some edge carries its own bound.
    pub fn has_edge_bounds(&self) -> bool {
        self.bands.is_some()
    }

    /// The least distance `node`'s farthest neighbour may truly be at:
    /// max over neighbours of the lower end of each edge's interval
    /// (`d̂ − ε` for an edge without its own bound, not clamped). Range
    /// lower bound of the bi-boundary model (eq. 2, per edge); `None` for an
    /// isolated node. With altitudes, the 3-D value made horizontal with
    /// `M_node` ([`crate::altitude::horizontal_floor`]): a bound on the
    /// horizontal distance of non-neighbours (docs/geometry.md §8).
    pub fn max_neighbor_lower(&self, node: NodeId) -> Option<f64> {
        if let Some(alt) = &self.altitudes {
            return *alt.floor_lower.get(node)?;
        }
        let row = self.try_neighbors(node)?;
        let start = self.offsets[node];
        row.iter()
            .enumerate()
            .map(
                |(k, &(_, d))| match self.bands.as_ref().and_then(|bands| bands[start + k]) {
                    Some((_, [lo, _])) => lo,
                    None => d - self.eps,
                },
            )
            .fold(None, |m, d| Some(m.map_or(d, |m: f64| m.max(d))))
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

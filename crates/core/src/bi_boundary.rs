//! The bi-boundary model of communication ranges (Guo et al., eqs. 2–4 and
//! 19–21).
//!
//! # Link assumption
//!
//! Every node `i` has its own (unknown) communication range `r_i`, and two
//! nodes are neighbours — their distance was measured and is an edge of the
//! [`Network`] — **if and only if** `d_ij ≤ min(r_i, r_j)`. Both directions
//! matter: every measured pair is within range, and every pair within range
//! was measured. A network with missing measurements (a dropped link) breaks
//! the second direction, and with it the soundness of Theorem 1, which
//! infers "far apart" from "not measured".
//!
//! # The bounds
//!
//! With every measurement within ±ε of the truth:
//!
//! * **Lower bound** (eq. 2): each neighbour `j` of `i` satisfies
//!   `r_i ≥ d_ij ≥ d̂_ij − ε`, so `r_i ≥ max D_i¹ − ε`, where D_i¹ is the set
//!   of measured distances from `i` to its neighbours.
//! * **Upper bound** (eq. 3): for a non-neighbour `j` reached through a
//!   common neighbour `l`, `d_ij ≤ d_il + d_lj ≤ d̂_il + d̂_lj + 2ε`, and not
//!   being neighbours means `min(r_i, r_j) < d_ij`. With a common range
//!   (`r_i = r_j`, the paper's setting) this is `r_i < min D_i² + 2ε`. With
//!   per-node ranges it only bounds `min(r_i, r_j)` for that pair, so
//!   [`RangeBounds::upper`] is reported for information and **never** used
//!   in a decision.
//! * **D_qi** (eq. 21 with its −ε): for non-neighbours `q` and `i`,
//!   `d_qi > min(r_q, r_i) ≥ min(max D_q¹ − ε, max D_i¹ − ε)
//!   = min(max D_q¹, max D_i¹) − ε = D_qi`.
//!
//! # Per-edge bounds
//!
//! When edges carry their own intervals `[lo_ij, hi_ij]` (a network with
//! [`EdgeSpec`](crate::network::EdgeSpec) bounds; a reading ± ε is
//! `[d̂ − ε, d̂ + ε]`), the same argument reads, per edge:
//! `r_i ≥ d_ij ≥ lo_ij` for every neighbour, so `r_i ≥ L_i = max_j lo_ij`
//! ([`Network::max_neighbor_lower`]), and
//! `D_qi = min(L_q, L_i) < d_qi` for non-neighbours; the upper bound is
//! `min_{l, j} (hi_il + hi_lj)`. With every edge at the network's ε,
//! `L_i = max_j (d̂_ij − ε) = max D_i¹ − ε` exactly (rounding is monotone),
//! so D_qi is bit-for-bit the formula above. Motion (ε = e_max + d_max) is
//! already inside each interval. So `D_qi` is a valid strict lower
//!   bound on the true distance of every non-neighbour pair, whatever the
//!   individual ranges are; it is the only quantity of this model the
//!   localizer relies on. (The paper's code omits the −ε; that bound can
//!   exceed the truth by up to ε and is unsound.)
//!
//! # Cost
//!
//! D¹ is one pass over the edges. D² is computed per node over the
//! neighbours of its neighbours, marking the node's own neighbours in a
//! reused stamp array: `O(Σ_l deg(l)²)` time, `O(n)` extra memory, and no
//! pass over all pairs of nodes.
//!
//! ```
//! use afala_core::{bi_boundary::BiBoundary, network::{Edge, Network}};
//! // A path 0 - 1 - 2: nodes 0 and 2 are not neighbours.
//! let net = Network::new(3, 0.1, &[
//!     Edge { a: 0, b: 1, distance: 6.0 },
//!     Edge { a: 1, b: 2, distance: 8.0 },
//! ])?;
//! let bb = BiBoundary::new(&net);
//! let r0 = bb.range(0);
//! assert!((r0.lower - 5.9).abs() < 1e-12);          // max D¹ − ε
//! assert!((r0.upper - 14.2).abs() < 1e-12);         // min D² + 2ε
//! assert!((bb.d_qi(0, 2).unwrap() - 5.9).abs() < 1e-12); // min(6, 8) − ε
//! # Ok::<(), afala_core::network::NetworkError>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::network::{Network, NodeId};

/// Bounds on one node's communication range (eq. 4):
/// `lower ≤ r_i < upper` (the upper bound only under a common range).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RangeBounds {
    /// `max D_i¹ − ε`; `-ε` for an isolated node (no information).
    pub lower: f64,
    /// `min D_i² + 2ε`; `+∞` when the node has no 2-hop non-neighbour.
    /// Serialized as `null` when infinite.
    #[serde(with = "infinite_as_null")]
    pub upper: f64,
}

/// Per-node bi-boundary quantities of a network.
#[derive(Debug, Clone, PartialEq)]
pub struct BiBoundary {
    eps: f64,
    /// `max D_i¹` per node (`None`: isolated).
    max_d1: Vec<Option<f64>>,
    /// `L_i`, the largest lower end of i's edges (`None`: isolated).
    max_lower: Vec<Option<f64>>,
    /// `min D_i²` per node (`None`: no 2-hop non-neighbour).
    min_d2: Vec<Option<f64>>,
    /// With per-edge bounds, `min (hi_il + hi_lj)` per node.
    upper_2hop: Option<Vec<Option<f64>>>,
}

impl BiBoundary {
    /// Computes D¹ and D² for every node of `net`.
    pub fn new(net: &Network) -> Self {
        let n = net.len();
        let max_d1: Vec<Option<f64>> = (0..n).map(|i| net.max_neighbor_distance(i)).collect();
        let max_lower: Vec<Option<f64>> = (0..n).map(|i| net.max_neighbor_lower(i)).collect();
        let mut min_d2: Vec<Option<f64>> = vec![None; n];
        let mut upper_2hop: Option<Vec<Option<f64>>> = net.has_edge_bounds().then(|| vec![None; n]);
        let hi = |a: NodeId, b: NodeId| match net.measurement(a, b) {
            Some(crate::Measurement::Interval([_, hi])) => hi,
            Some(crate::Measurement::Reading(d)) => d + net.eps(),
            None => f64::INFINITY,
        };
        // stamp[j] == i + 1 marks j as i itself or a neighbour of i.
        let mut stamp: Vec<usize> = vec![0; n];
        for (i, slot) in min_d2.iter_mut().enumerate() {
            let mark = i + 1;
            stamp[i] = mark;
            for &(l, _) in net.neighbors(i) {
                stamp[l] = mark;
            }
            let mut best: Option<f64> = None;
            let mut best_hi: Option<f64> = None;
            for &(l, d_il) in net.neighbors(i) {
                for &(j, d_lj) in net.neighbors(l) {
                    if stamp[j] != mark {
                        let two_hop = d_il + d_lj;
                        best = Some(best.map_or(two_hop, |b| b.min(two_hop)));
                        if upper_2hop.is_some() {
                            let h = hi(i, l) + hi(l, j);
                            best_hi = Some(best_hi.map_or(h, |b| b.min(h)));
                        }
                    }
                }
            }
            *slot = best;
            if let Some(u) = upper_2hop.as_mut() {
                u[i] = best_hi;
            }
        }
        Self {
            eps: net.eps(),
            max_d1,
            max_lower,
            min_d2,
            upper_2hop,
        }
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.max_d1.len()
    }

    /// Always false: a network has at least one node.
    pub fn is_empty(&self) -> bool {
        self.max_d1.is_empty()
    }

    /// The error bound ε the model was built with.
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// `max D_i¹`, `None` for an isolated node.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn max_d1(&self, i: NodeId) -> Option<f64> {
        self.max_d1[i]
    }

    /// `min D_i²`, `None` when `i` has no 2-hop non-neighbour.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn min_d2(&self, i: NodeId) -> Option<f64> {
        self.min_d2[i]
    }

    /// Range bounds of node `i` (eq. 20).
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn range(&self, i: NodeId) -> RangeBounds {
        let upper = match &self.upper_2hop {
            Some(u) => u[i].unwrap_or(f64::INFINITY),
            None => self.min_d2[i].map_or(f64::INFINITY, |d| d + 2.0 * self.eps),
        };
        RangeBounds {
            lower: self.max_lower[i].unwrap_or(-self.eps),
            upper,
        }
    }

    /// `L_i = max_j lo_ij` (`max D_i¹ − ε` with the network's ε on every
    /// edge), `None` for an isolated node.
    ///
    /// # Panics
    /// If `i` is out of range.
    pub fn max_lower(&self, i: NodeId) -> Option<f64> {
        self.max_lower[i]
    }

    /// `D_qi = min(L_q, L_i)` (eq. 21 with the −ε, per edge: see the module
    /// documentation), a strict lower bound on the true distance between
    /// `q` and `i` **when they are not neighbours**. `None` when either
    /// node is isolated or an id is out of range. The value can be ≤ 0,
    /// which excludes nothing.
    pub fn d_qi(&self, q: NodeId, i: NodeId) -> Option<f64> {
        let a = (*self.max_lower.get(q)?)?;
        let b = (*self.max_lower.get(i)?)?;
        Some(a.min(b))
    }
}

/// Theorem 1's lower bound on the true distance of the non-neighbours q and
/// i: `min(r_q, r_i)` when both ranges are known (the link model itself),
/// else the bi-boundary `D_qi = min(L_q, L_i)` from the nodes' largest
/// edge lower ends ([`Network::max_neighbor_lower`]: `max D¹ − ε` with a
/// uniform ε). `None` when neither is available. The one home of this
/// choice, used by the localizer and by
/// [`Provenance::config_from_network`](crate::provenance::Provenance::config_from_network).
///
/// ```
/// use afala_core::bi_boundary::range_lower;
/// assert_eq!(range_lower((Some(30.0), Some(25.0)), (Some(27.5), Some(19.5))), Some(25.0));
/// assert_eq!(range_lower((None, Some(25.0)), (Some(27.5), Some(19.5))), Some(19.5));
/// assert_eq!(range_lower((None, None), (None, Some(19.5))), None);
/// ```
pub fn range_lower(
    (range_q, range_i): (Option<f64>, Option<f64>),
    (lower_q, lower_i): (Option<f64>, Option<f64>),
) -> Option<f64> {
    match (range_q, range_i) {
        (Some(a), Some(b)) => Some(a.min(b)),
        _ => Some(lower_q?.min(lower_i?)),
    }
}

/// Theorem 1's bound for the pair a–b of `net` as a decision may use it:
/// [`range_lower`] of the pair's ranges and of L from `max_lower`, when
/// the network grants that the pair is farther than min(r_a, r_b)
/// ([`Network::grants_far`]: the pair is not measured, and absent pairs
/// are out of range or this one is listed as such). `None` otherwise: under
/// [`AbsentReading::Unknown`](crate::network::AbsentReading::Unknown) an
/// unlisted absent pair may be within range, and no bound is known. The
/// one gate through which every decision reads an absent pair (the
/// localizer's third constraints, the joint criterion's and the patch's
/// absent links, the implied intervals, and their re-checks).
///
/// ```
/// use afala_core::bi_boundary::absent_lower;
/// use afala_core::network::{AbsentReading, Edge, Network};
/// let e = |a, b, distance| Edge { a, b, distance };
/// let net = Network::new(3, 0.1, &[e(0, 1, 6.0), e(1, 2, 8.0)])?;
/// assert_eq!(absent_lower(&net, |_| Some(5.9), 0, 2), Some(5.9));
/// assert_eq!(absent_lower(&net, |_| Some(5.9), 0, 1), None); // measured
/// let unknown = net.with_absent(AbsentReading::Unknown, &[])?;
/// assert_eq!(absent_lower(&unknown, |_| Some(5.9), 0, 2), None);
/// # Ok::<(), afala_core::network::NetworkError>(())
/// ```
pub fn absent_lower(
    net: &Network,
    max_lower: impl Fn(NodeId) -> Option<f64>,
    a: NodeId,
    b: NodeId,
) -> Option<f64> {
    if !net.grants_far(a, b) {
        return None;
    }
    range_lower((net.range(a), net.range(b)), (max_lower(a), max_lower(b)))
}

mod infinite_as_null {
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        if v.is_finite() {
            s.serialize_f64(*v)
        } else {
            s.serialize_none()
        }
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::INFINITY))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::Edge;

    fn e(a: NodeId, b: NodeId, distance: f64) -> Edge {
        Edge { a, b, distance }
    }

    /// Reference implementation: all pairs, O(n³).
    fn brute_min_d2(net: &Network, i: NodeId) -> Option<f64> {
        let mut best: Option<f64> = None;
        for j in 0..net.len() {
            if j == i || net.adjacent(i, j) {
                continue;
            }
            for l in 0..net.len() {
                if let (Some(a), Some(b)) = (net.distance(i, l), net.distance(l, j)) {
                    best = Some(best.map_or(a + b, |x: f64| x.min(a + b)));
                }
            }
        }
        best
    }

    #[test]
    fn matches_brute_force_on_a_random_graph() {
        // Deterministic pseudo-random geometric graph.
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<[f64; 2]> = (0..60).map(|_| [100.0 * next(), 100.0 * next()]).collect();
        let mut edges = Vec::new();
        for a in 0..pts.len() {
            for b in a + 1..pts.len() {
                let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
                if d <= 25.0 {
                    edges.push(e(a, b, d));
                }
            }
        }
        let net = Network::new(pts.len(), 0.3, &edges).unwrap();
        let bb = BiBoundary::new(&net);
        for i in 0..net.len() {
            assert_eq!(bb.min_d2(i), brute_min_d2(&net, i), "node {i}");
            let r = bb.range(i);
            assert!(
                r.lower <= 25.0,
                "lower bound {r:?} must not exceed the true range"
            );
            assert!(
                r.upper > 25.0,
                "upper bound {r:?} must exceed the true range"
            );
        }
        // D_qi never exceeds the true distance of a non-neighbour pair.
        for q in 0..net.len() {
            for i in 0..net.len() {
                if q != i
                    && !net.adjacent(q, i)
                    && let Some(d) = bb.d_qi(q, i)
                {
                    let truth = (pts[q][0] - pts[i][0]).hypot(pts[q][1] - pts[i][1]);
                    assert!(d < truth, "D_qi {d} vs true {truth}");
                }
            }
        }
    }

    #[test]
    fn isolated_and_complete_cases() {
        let net = Network::new(4, 0.5, &[e(0, 1, 3.0), e(1, 2, 4.0), e(0, 2, 5.0)]).unwrap();
        let bb = BiBoundary::new(&net);
        assert_eq!(bb.len(), 4);
        assert_eq!(bb.max_d1(3), None);
        assert_eq!(bb.d_qi(3, 0), None);
        assert_eq!(bb.d_qi(0, 99), None);
        assert_eq!(
            bb.min_d2(0),
            None,
            "complete triangle: no 2-hop non-neighbour"
        );
        assert_eq!(
            bb.range(0),
            RangeBounds {
                lower: 4.5,
                upper: f64::INFINITY
            }
        );
        let json = serde_json::to_string(&bb.range(0)).unwrap();
        assert_eq!(json, r#"{"lower":4.5,"upper":null}"#);
        let back: RangeBounds = serde_json::from_str(&json).unwrap();
        assert_eq!(back, bb.range(0));
    }
}

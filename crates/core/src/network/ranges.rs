//! Known communication ranges: [`Network::with_ranges`] and
//! [`Network::range`], what Theorem 1 reads instead of the bi-boundary
//! estimate when the ranges are known.

use super::{Network, NetworkError, NodeId};
use crate::Measurement;
use crate::altitude::horizontal_floor;

impl Network {
    /// The same network with known communication ranges, one per node
    /// (neighbours iff d ≤ min(r_i, r_j)). Theorem 1 then bounds the
    /// distance of two non-neighbours by min(r_q, r_i), which is at least
    /// the bi-boundary estimate.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network, NetworkError};
    /// let net = Network::new(3, 0.1, &[Edge { a: 0, b: 1, distance: 6.0 }])?;
    /// let net = net.with_ranges(vec![10.0, 7.0, 9.0])?;
    /// assert_eq!(net.range(1), Some(7.0));
    /// // A 6.0 link cannot exist if node 1 only reaches 5.
    /// let short = Network::new(3, 0.1, &[Edge { a: 0, b: 1, distance: 6.0 }])?;
    /// assert!(matches!(short.with_ranges(vec![10.0, 5.0, 9.0]), Err(NetworkError::EdgeBeyondRange { .. })));
    /// # Ok::<(), NetworkError>(())
    /// ```
    ///
    /// # Errors
    /// [`NetworkError::RangeCount`], [`NetworkError::BadRange`] (not a
    /// positive finite number), or [`NetworkError::EdgeBeyondRange`] (an
    /// edge with d̂ − ε > min(r_a, r_b)), naming the first offender.
    pub fn with_ranges(mut self, ranges: Vec<f64>) -> Result<Self, NetworkError> {
        if ranges.len() != self.len() {
            return Err(NetworkError::RangeCount {
                given: ranges.len(),
                nodes: self.len(),
            });
        }
        for (node, &value) in ranges.iter().enumerate() {
            if !(value.is_finite() && value > 0.0) {
                return Err(NetworkError::BadRange { node, value });
            }
        }
        for e in self.edges() {
            let range = ranges[e.a].min(ranges[e.b]);
            let lower = match self.measurement(e.a, e.b) {
                Some(Measurement::Interval([lo, _])) => lo,
                _ => e.distance - self.eps,
            };
            if lower > range {
                return Err(NetworkError::EdgeBeyondRange {
                    a: e.a,
                    b: e.b,
                    distance: e.distance,
                    range,
                    eps: self.eps,
                });
            }
        }
        self.ranges = Some(ranges);
        Ok(self)
    }

    /// The communication range of `node`, when the network knows it, as
    /// Theorem 1 may use it: with altitudes, the horizontal allowance
    /// `√(r² − M_q²)` rounded down ([`crate::altitude`]; links are made by
    /// 3-D distance).
    pub fn range(&self, node: NodeId) -> Option<f64> {
        let r = self.ranges.as_ref()?.get(node).copied()?;
        Some(match &self.altitudes {
            Some(alt) => horizontal_floor(r, alt.nodes.max_difference(node)),
            None => r,
        })
    }
}

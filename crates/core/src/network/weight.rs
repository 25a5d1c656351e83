//! The estimation's weight of an edge: how much its reading counts as a
//! target of the least-squares estimation (`"weight"` in the edge JSON,
//! default 1). The decisions never read it: an edge of weight 0 is still an
//! interval every certified decision uses, and the bounded solve still
//! holds its length within that interval; only its reading is no target.
//! The tracker gives its carried, unmeasured pairs weight 0
//! (docs/tracking.md): their intervals are facts, their midpoints are not
//! readings.

use super::{EdgeSpec, Network, NetworkError, NodeId};

impl Network {
    /// The estimation's weight of each of `node`'s edges, in the order of
    /// [`Network::neighbors`], or `None` when every edge has weight 1 (then
    /// nothing is stored).
    ///
    /// ```
    /// use afala_core::network::{Edge, EdgeSpec, ErrorBound, Network};
    /// let mut carried = EdgeSpec::from(Edge { a: 0, b: 2, distance: 9.0 });
    /// carried.weight = Some(0.0);
    /// let edges = [EdgeSpec::from(Edge { a: 0, b: 1, distance: 10.0 }), carried];
    /// let net = Network::from_edges(3, ErrorBound::Eps { eps: 0.1 }, &edges)?;
    /// assert_eq!(net.neighbor_weights(0), Some(&[1.0, 0.0][..]));
    /// assert_eq!(net.weight(2, 0), 0.0);
    /// assert_eq!(net.to_spec().edges[1].weight, Some(0.0));
    /// let plain = Network::from_edges(3, ErrorBound::Eps { eps: 0.1 }, &edges[..1])?;
    /// assert_eq!(plain.neighbor_weights(0), None);
    /// # Ok::<(), afala_core::network::NetworkError>(())
    /// ```
    pub fn neighbor_weights(&self, node: NodeId) -> Option<&[f64]> {
        let weights = self.weights.as_ref()?;
        let (start, end) = (*self.offsets.get(node)?, *self.offsets.get(node + 1)?);
        Some(&weights[start..end])
    }

    /// The estimation's weight of the edge a–b (1 for an edge without one,
    /// 0 for a pair that is no edge).
    pub fn weight(&self, a: NodeId, b: NodeId) -> f64 {
        let Some(row) = self.try_neighbors(a) else {
            return 0.0;
        };
        let Ok(k) = row.binary_search_by_key(&b, |&(n, _)| n) else {
            return 0.0;
        };
        self.neighbor_weights(a).map_or(1.0, |w| w[k])
    }

    /// True when some edge has a weight other than 1.
    pub fn has_weights(&self) -> bool {
        self.weights.is_some()
    }

    /// This network with the weights `edges` give (the edges it was built
    /// from, in the same order; a repeated edge keeps its first weight).
    ///
    /// # Errors
    /// [`NetworkError::BadEdgeBound`] naming an edge whose weight is
    /// negative or not finite.
    pub(super) fn with_edge_weights(mut self, edges: &[EdgeSpec]) -> Result<Self, NetworkError> {
        for (index, e) in edges.iter().enumerate() {
            if let Some(w) = e.weight
                && !(w.is_finite() && w >= 0.0)
            {
                return Err(NetworkError::BadEdgeBound {
                    index,
                    a: e.a,
                    b: e.b,
                    reason: format!("its weight {w} is not a finite value ≥ 0"),
                });
            }
        }
        if edges.iter().all(|e| e.weight.is_none_or(|w| w == 1.0)) {
            return Ok(self);
        }
        let mut weights = vec![1.0; self.flat.len()];
        // In reverse, so that the first of repeated edges is written last.
        for e in edges.iter().rev() {
            let w = e.weight.unwrap_or(1.0);
            for (from, to) in [(e.a, e.b), (e.b, e.a)] {
                let row = self.neighbors(from);
                if let Ok(k) = row.binary_search_by_key(&to, |&(n, _)| n) {
                    weights[self.offsets[from] + k] = w;
                }
            }
        }
        self.weights = Some(weights);
        Ok(self)
    }
}

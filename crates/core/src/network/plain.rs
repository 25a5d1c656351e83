//! Networks from plain data: [`Network::from_distances`] (`(a, b,
//! distance)` triples, the shape measured data usually comes in) and
//! [`Network::from_positions`] (a known layout, for examples and tests).

use super::{Edge, Network, NetworkError, NodeId};
use crate::point::{Point, dist};

impl Network {
    /// Builds a network of `nodes` nodes with error bound `eps` from
    /// `(a, b, distance)` triples: [`Network::new`] without the [`Edge`]
    /// literals.
    ///
    /// ```
    /// use afala_core::network::{Network, NetworkError};
    /// let net = Network::from_distances(3, 0.1, [(0, 1, 10.0), (1, 2, 9.0), (0, 2, 9.5)])?;
    /// assert_eq!(net.distance(2, 1), Some(9.0));
    /// // Bad input is named, never localized.
    /// assert!(matches!(Network::from_distances(3, 0.1, [(0, 1, f64::NAN)]),
    ///     Err(NetworkError::BadDistance { index: 0, .. })));
    /// assert!(matches!(Network::from_distances(3, 0.1, [(0, 1, 1e300)]),
    ///     Err(NetworkError::DistanceTooLarge { a: 0, b: 1, .. })));
    /// # Ok::<(), NetworkError>(())
    /// ```
    ///
    /// # Errors
    /// As [`Network::new`].
    pub fn from_distances(
        nodes: usize,
        eps: f64,
        distances: impl IntoIterator<Item = (NodeId, NodeId, f64)>,
    ) -> Result<Self, NetworkError> {
        let edges: Vec<Edge> = distances
            .into_iter()
            .map(|(a, b, distance)| Edge { a, b, distance })
            .collect();
        Self::new(nodes, eps, &edges)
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
}

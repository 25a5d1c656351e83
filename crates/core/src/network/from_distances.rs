//! [`Network::from_distances`]: a network from plain `(a, b, distance)`
//! triples, the shape measured data usually comes in.

use super::{Edge, Network, NetworkError, NodeId};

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
}

//! [`link_band`]: the interval of true lengths a link's measurement allows,
//! the one home of reading a link as an interval (the implied bands of the
//! joint criterion, the layout checks and the estimation all use it).

use afala_geom::Band;

use super::{Network, NodeId};

/// The interval of true lengths the measurement of link a–b allows (its
/// reading ± the network's ε, or the edge's own bounds); `None` without a
/// link or when the measurement cannot be read as an interval. What the
/// layout checks, the bounded solve and the implied intervals of
/// [`JointUse::implied_band`](crate::provenance::JointUse::implied_band)
/// hold lengths to.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// use afala_core::network::link_band;
/// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
/// let band = link_band(&net, 0, 1).unwrap();
/// assert!((band.inner() - 2.9).abs() < 1e-12 && (band.outer() - 3.1).abs() < 1e-12);
/// assert!(link_band(&net, 0, 0).is_none());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn link_band(net: &Network, a: NodeId, b: NodeId) -> Option<Band> {
    net.measurement(a, b)?.band(Some(net.eps())).ok()
}

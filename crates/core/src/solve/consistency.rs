//! Whether a layout is one the measurements allow: the links whose
//! estimated length lies outside the measured interval (a reading ± ε, or
//! the link's own bound), widened by a slack. A layout no bounded-error
//! truth could have is the mark of a fold or a wrong basin; the localizer
//! runs its costlier starts and hops only on such layouts
//! ([`GlobalOptions::escalation`](crate::solve::options::GlobalOptions::escalation),
//! docs/accuracy.md).
//!
//! ```
//! use afala_core::network::{Edge, Network};
//! use afala_core::solve::consistency::{Beyond, links_beyond};
//! // Three links of a right triangle, read within ±0.1.
//! let edges = [
//!     Edge { a: 0, b: 1, distance: 3.0 },
//!     Edge { a: 1, b: 2, distance: 4.05 },
//!     Edge { a: 0, b: 2, distance: 5.0 },
//! ];
//! let net = Network::new(3, 0.1, &edges)?;
//! let truth = [Some([0.0, 0.0]), Some([3.0, 0.0]), Some([3.0, 4.0])];
//! assert_eq!(links_beyond(&net, &truth, 0.0), Beyond { links: 3, beyond: 0 });
//! // Node 2 folded onto the other side of 0–1 keeps every length: no link shows it.
//! let folded = [Some([0.0, 0.0]), Some([3.0, 0.0]), Some([3.0, -4.0])];
//! assert_eq!(links_beyond(&net, &folded, 0.0).beyond, 0);
//! // Node 2 pulled 1 unit off: two links beyond ±0.1, still within ±(1 + 10)·0.1.
//! let off = [Some([0.0, 0.0]), Some([3.0, 0.0]), Some([3.0, 3.0])];
//! assert_eq!(links_beyond(&net, &off, 0.0).beyond, 2);
//! assert_eq!(links_beyond(&net, &off, 10.0).beyond, 0);
//! // Slack −1: the readings themselves; the truth misses 1–2 by 0.05.
//! assert_eq!(links_beyond(&net, &truth, -1.0).beyond, 1);
//! // Only links between placed nodes count.
//! let two = [Some([0.0, 0.0]), Some([3.0, 0.0]), None];
//! assert_eq!(links_beyond(&net, &two, 0.0), Beyond { links: 1, beyond: 0 });
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::network::{Network, link_band};
use crate::point::{Point, dist};

/// How many links between placed nodes there are, and how many of them
/// are beyond their interval ([`links_beyond`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Beyond {
    /// Links whose both ends are placed.
    pub links: usize,
    /// … of which this many are longer or shorter than their interval
    /// allows.
    pub beyond: usize,
}

impl Beyond {
    /// The share of the links that are beyond (0 without links).
    ///
    /// ```
    /// use afala_core::solve::consistency::Beyond;
    /// assert_eq!(Beyond { links: 4, beyond: 1 }.share(), 0.25);
    /// assert_eq!(Beyond::default().share(), 0.0);
    /// ```
    pub fn share(self) -> f64 {
        if self.links == 0 {
            0.0
        } else {
            self.beyond as f64 / self.links as f64
        }
    }
}

/// The links between placed nodes of `est`, and those whose length is
/// outside their measured interval widened by `slack` half-widths on each
/// side (and by 10⁻⁹ of the link's length, so that an exact network
/// solved to rounding shows none; a slack of −1 shrinks the interval to
/// its midpoint, the estimate the solve fits). A link whose measurement
/// cannot be read as an interval counts as beyond; a non-finite estimate
/// does too.
pub fn links_beyond(net: &Network, est: &[Option<Point>], slack: f64) -> Beyond {
    links_beyond_each(net, est, [slack])[0]
}

/// [`links_beyond`] at several slacks in one pass over the links.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// use afala_core::solve::consistency::{links_beyond, links_beyond_each};
/// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
/// let est = [Some([0.0, 0.0]), Some([3.15, 0.0])];
/// let [bare, wide] = links_beyond_each(&net, &est, [0.0, 1.0]);
/// assert_eq!((bare.beyond, wide.beyond), (1, 0));
/// assert_eq!(bare, links_beyond(&net, &est, 0.0));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn links_beyond_each<const K: usize>(
    net: &Network,
    est: &[Option<Point>],
    slacks: [f64; K],
) -> [Beyond; K] {
    let mut out = [Beyond::default(); K];
    for e in net.edges() {
        let (Some(Some(a)), Some(Some(b))) = (est.get(e.a), est.get(e.b)) else {
            continue;
        };
        let band = link_band(net, e.a, e.b);
        let length = dist(*a, *b);
        for (count, &slack) in out.iter_mut().zip(&slacks) {
            count.links += 1;
            let Some(band) = band else {
                count.beyond += 1;
                continue;
            };
            // An infinite slack admits every length, even of a reading
            // with ε = 0.
            let widen = if slack == f64::INFINITY {
                slack
            } else {
                slack * band.half_width() + 1e-9 * band.outer().max(1.0)
            };
            if !(length >= band.inner() - widen && length <= band.outer() + widen) {
                count.beyond += 1;
            }
        }
    }
    out
}

/// The least-squares cost of `est` over the links between placed nodes,
/// Σ (|ẑ_a − ẑ_b| − d̂_ab)²: what the global solve minimizes
/// ([`crate::solve::options::GlobalStats::final_cost`] over its rigid
/// nodes), for any layout.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// use afala_core::solve::consistency::link_cost;
/// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
/// assert_eq!(link_cost(&net, &[Some([0.0, 0.0]), Some([3.5, 0.0])]), 0.25);
/// assert_eq!(link_cost(&net, &[Some([0.0, 0.0]), None]), 0.0);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn link_cost(net: &Network, est: &[Option<Point>]) -> f64 {
    net.edges()
        .filter_map(|e| match (est.get(e.a), est.get(e.b)) {
            (Some(Some(a)), Some(Some(b))) => Some((dist(*a, *b) - e.distance).powi(2)),
            _ => None,
        })
        .sum()
}

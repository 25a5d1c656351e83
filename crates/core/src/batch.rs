//! Localizing many networks at once, in parallel (rayon), for sweeps and
//! batch jobs. Results come back in input order and do not depend on the
//! number of threads: each network is localized independently and every
//! method is deterministic given its inputs.
//!
//! ```
//! use afala_core::batch::localize_all;
//! use afala_core::methods::{afala::Afala, InitialTriangle};
//! use afala_core::network::{Edge, Network};
//!
//! let square = |d: f64| Network::new(4, 0.01, &[
//!     Edge { a: 0, b: 1, distance: d }, Edge { a: 1, b: 2, distance: d },
//!     Edge { a: 2, b: 3, distance: d }, Edge { a: 0, b: 3, distance: d },
//!     Edge { a: 0, b: 2, distance: d * 2f64.sqrt() }, Edge { a: 1, b: 3, distance: d * 2f64.sqrt() },
//! ]);
//! let jobs = vec![
//!     (square(10.0)?, InitialTriangle::Given([0, 1, 2])),
//!     (square(20.0)?, InitialTriangle::Given([0, 1, 2])),
//! ];
//! let results = localize_all(&Afala::default(), &jobs);
//! assert_eq!(results.len(), 2);
//! assert_eq!(results[1].as_ref().unwrap().localized(), 4);
//! # Ok::<(), afala_core::network::NetworkError>(())
//! ```

use rayon::prelude::*;

use crate::methods::Method;
use crate::network::Network;
use crate::{InitialTriangle, MethodError, Outcome};

/// Localizes every `(network, initial triangle)` job with `method`, in
/// parallel on rayon's global pool; one result per job, in order.
pub fn localize_all<M: Method + ?Sized>(
    method: &M,
    jobs: &[(Network, InitialTriangle)],
) -> Vec<Result<Outcome, MethodError>> {
    // One job per split: networks differ widely in cost, and a run of
    // costly ones left in one worker's unsplit range is not stolen.
    jobs.par_iter()
        .with_max_len(1)
        .map(|(network, initial)| method.localize(network, *initial))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::methods::TriangleChoice;
    use crate::methods::afala::Afala;
    use crate::network::Edge;

    /// A jittered lattice with exact distances: deterministic, well connected.
    fn lattice(k: usize, jitter: f64) -> Network {
        let pts: Vec<[f64; 2]> = (0..k * k)
            .map(|i| {
                let (x, y) = ((i % k) as f64, (i / k) as f64);
                let w = (i as f64 * 1.618 + jitter).sin() * 0.3;
                [10.0 * x + w, 10.0 * y - w]
            })
            .collect();
        let mut edges = Vec::new();
        for a in 0..pts.len() {
            for b in a + 1..pts.len() {
                let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
                if d <= 25.0 {
                    edges.push(Edge { a, b, distance: d });
                }
            }
        }
        Network::new(pts.len(), 0.05, &edges).unwrap()
    }

    #[test]
    fn parallel_equals_sequential_in_order() {
        let jobs: Vec<_> = (0..8)
            .map(|s| {
                (
                    lattice(6, s as f64),
                    InitialTriangle::Choose {
                        choice: TriangleChoice::Random,
                        seed: s,
                        range: None,
                    },
                )
            })
            .collect();
        let method = Afala::default();
        let parallel = localize_all(&method, &jobs);
        let sequential: Vec<_> = jobs.iter().map(|(n, t)| method.localize(n, *t)).collect();
        assert_eq!(parallel, sequential);
        assert!(
            parallel
                .iter()
                .all(|r| r.as_ref().is_ok_and(|o| o.localized() > 3))
        );
    }
}

//! Random scenarios: `n` nodes uniform in a `side × side` square, with a
//! common communication range or per-node ranges; nodes i, j are linked iff
//! their true distance is at most min(r_i, r_j) (docs/design.md §2).

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use crate::{SimError, bad};
use afala_core::methods::Point;
use afala_core::network::NodeId;

/// Communication ranges.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Ranges {
    /// Every node has range r.
    Common(f64),
    /// Node i has range `ranges[i]`.
    PerNode(Vec<f64>),
    /// Each node's range drawn uniformly from [min, max].
    Uniform {
        /// Smallest range.
        min: f64,
        /// Largest range.
        max: f64,
    },
}

impl Ranges {
    /// The range assumed by methods that know one (SELA) and used for the
    /// gross-error threshold: r itself, or the mean range.
    pub fn nominal(&self) -> f64 {
        match self {
            Ranges::Common(r) => *r,
            Ranges::PerNode(v) => v.iter().sum::<f64>() / v.len().max(1) as f64,
            Ranges::Uniform { min, max } => 0.5 * (min + max),
        }
    }
}

/// Positions and ranges of one scenario (the ground truth).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scenario {
    /// Side of the square.
    pub side: f64,
    /// True positions.
    pub positions: Vec<Point>,
    /// Communication range of each node.
    pub ranges: Vec<f64>,
}

/// The default side of the square (the paper's 100 × 100 area).
pub const DEFAULT_SIDE: f64 = 100.0;

impl Scenario {
    /// Draws `nodes` positions uniformly in [0, side]² (then the ranges, for
    /// [`Ranges::Uniform`]) from `rng`.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for no nodes, a non-positive side or range,
    /// or a per-node list of the wrong length.
    pub fn generate(
        nodes: usize,
        side: f64,
        ranges: &Ranges,
        rng: &mut impl Rng,
    ) -> Result<Self, SimError> {
        if nodes == 0 {
            return Err(bad("nodes", nodes, "need at least one node"));
        }
        if !(side.is_finite() && side > 0.0) {
            return Err(bad("side", side, "must be a finite number > 0"));
        }
        let positions: Vec<Point> = (0..nodes)
            .map(|_| [rng.random_range(0.0..side), rng.random_range(0.0..side)])
            .collect();
        let ranges = match ranges {
            Ranges::Common(r) => vec![*r; nodes],
            Ranges::PerNode(v) => {
                if v.len() != nodes {
                    return Err(bad("ranges", v.len(), "need one range per node"));
                }
                v.clone()
            }
            Ranges::Uniform { min, max } => {
                let ordered = min.is_finite() && max.is_finite() && min <= max;
                if !ordered {
                    return Err(bad("ranges", format!("[{min}, {max}]"), "need min <= max"));
                }
                (0..nodes)
                    .map(|_| {
                        if min == max {
                            *min
                        } else {
                            rng.random_range(*min..=*max)
                        }
                    })
                    .collect()
            }
        };
        Self::from_parts(side, positions, ranges)
    }

    /// A scenario from given positions and ranges.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for lengths that differ, or a range or
    /// coordinate that is not finite (ranges must be > 0).
    pub fn from_parts(
        side: f64,
        positions: Vec<Point>,
        ranges: Vec<f64>,
    ) -> Result<Self, SimError> {
        if positions.len() != ranges.len() {
            return Err(bad("ranges", ranges.len(), "need one range per node"));
        }
        if let Some(r) = ranges.iter().find(|r| !(r.is_finite() && **r > 0.0)) {
            return Err(bad("radius", r, "must be a finite number > 0"));
        }
        if positions.iter().flatten().any(|c| !c.is_finite()) {
            return Err(bad("positions", "non-finite", "coordinates must be finite"));
        }
        Ok(Self {
            side,
            positions,
            ranges,
        })
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.positions.len()
    }

    /// True when there are no nodes.
    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// True distance between two nodes.
    pub fn distance(&self, a: NodeId, b: NodeId) -> f64 {
        dist(self.positions[a], self.positions[b])
    }

    /// All links (a < b, in order) with their true distances:
    /// d_ab ≤ min(r_a, r_b).
    ///
    /// Nodes are bucketed in square cells as wide as the largest range, so
    /// only pairs in neighbouring cells are measured: O(n · density) rather
    /// than O(n²), which matters for swarms of 10⁵ nodes.
    pub fn links(&self) -> Vec<(NodeId, NodeId, f64)> {
        let n = self.len();
        let cell = self.ranges.iter().copied().fold(0.0f64, f64::max);
        let mut out = Vec::new();
        let push = |a: NodeId, b: NodeId, out: &mut Vec<(NodeId, NodeId, f64)>| {
            let d = self.distance(a, b);
            if d <= self.ranges[a].min(self.ranges[b]) {
                out.push((a.min(b), a.max(b), d));
            }
        };
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in &self.positions {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let cols = |k: usize| ((hi[k] - lo[k]) / cell).floor() as usize + 1;
        let grid_ok = cell.is_finite() && cell > 0.0 && n > 1 && {
            let cells = cols(0).saturating_mul(cols(1));
            cells <= 4 * n + 16
        };
        if !grid_ok {
            for a in 0..n {
                for b in a + 1..n {
                    push(a, b, &mut out);
                }
            }
            return out;
        }
        let (nx, ny) = (cols(0), cols(1));
        let cell_of = |p: Point| {
            let cx = (((p[0] - lo[0]) / cell).floor() as usize).min(nx - 1);
            let cy = (((p[1] - lo[1]) / cell).floor() as usize).min(ny - 1);
            (cx, cy)
        };
        // Counting sort of the nodes by cell.
        let mut start = vec![0usize; nx * ny + 1];
        for &p in &self.positions {
            let (cx, cy) = cell_of(p);
            start[cy * nx + cx + 1] += 1;
        }
        for k in 1..start.len() {
            start[k] += start[k - 1];
        }
        let mut fill = start.clone();
        let mut members = vec![0 as NodeId; n];
        for (i, &p) in self.positions.iter().enumerate() {
            let (cx, cy) = cell_of(p);
            members[fill[cy * nx + cx]] = i;
            fill[cy * nx + cx] += 1;
        }
        for (a, &p) in self.positions.iter().enumerate() {
            let (cx, cy) = cell_of(p);
            for y in cy.saturating_sub(1)..=(cy + 1).min(ny - 1) {
                for x in cx.saturating_sub(1)..=(cx + 1).min(nx - 1) {
                    let c = y * nx + x;
                    for &b in &members[start[c]..start[c + 1]] {
                        if b > a {
                            push(a, b, &mut out);
                        }
                    }
                }
            }
        }
        out.sort_unstable_by_key(|&(a, b, _)| (a, b));
        out
    }
}

/// Euclidean distance (its home is `afala_core::point`).
pub use afala_core::point::dist;

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn generate_is_seeded_and_in_the_square() {
        let mk = |s| {
            Scenario::generate(
                80,
                50.0,
                &Ranges::Common(10.0),
                &mut ChaCha8Rng::seed_from_u64(s),
            )
            .unwrap()
        };
        let a = mk(3);
        assert_eq!(a, mk(3));
        assert_ne!(a, mk(4));
        assert!(
            a.positions
                .iter()
                .flatten()
                .all(|&c| (0.0..50.0).contains(&c))
        );
    }

    #[test]
    fn cell_grid_links_equal_all_pairs() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for (n, side, r) in [(300usize, 100.0, 30.0), (500, 300.0, 7.5), (50, 10.0, 40.0)] {
            let s = Scenario::generate(
                n,
                side,
                &Ranges::Uniform {
                    min: 0.5 * r,
                    max: r,
                },
                &mut rng,
            )
            .unwrap();
            let mut brute = Vec::new();
            for a in 0..n {
                for b in a + 1..n {
                    let d = s.distance(a, b);
                    if d <= s.ranges[a].min(s.ranges[b]) {
                        brute.push((a, b, d));
                    }
                }
            }
            assert_eq!(s.links(), brute);
        }
    }

    #[test]
    fn links_use_the_smaller_range() {
        let s = Scenario::from_parts(
            100.0,
            vec![[0.0, 0.0], [10.0, 0.0], [25.0, 0.0]],
            vec![30.0, 12.0, 30.0],
        )
        .unwrap();
        let l: Vec<_> = s.links().iter().map(|&(a, b, _)| (a, b)).collect();
        assert_eq!(l, vec![(0, 1), (0, 2)]);
    }

    #[test]
    fn bad_parameters_are_errors() {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        assert!(Scenario::generate(0, 100.0, &Ranges::Common(1.0), &mut rng).is_err());
        assert!(Scenario::generate(5, -1.0, &Ranges::Common(1.0), &mut rng).is_err());
        assert!(Scenario::generate(5, 100.0, &Ranges::Common(0.0), &mut rng).is_err());
        assert!(Scenario::generate(5, 100.0, &Ranges::PerNode(vec![1.0]), &mut rng).is_err());
    }
}

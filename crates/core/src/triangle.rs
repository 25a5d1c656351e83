//! Choosing the initial triangle (o, p, q) that fixes the frame: o at the
//! origin, p on the positive x-axis, q above.
//!
//! Shared by every [`Method`](crate::methods::Method), so all methods start
//! from the same triangle for the same [`InitialTriangle`].
//!
//! * [`TriangleChoice::Special`]: mutually adjacent, acute, every edge longer
//!   than 4/5 of the range (the paper's "special triangle"), judged on the
//!   measured distances. One is drawn uniformly with the seed among all that
//!   qualify.
//! * [`TriangleChoice::Random`]: any mutually adjacent triple that can fix a
//!   frame, drawn uniformly with the seed.
//! * [`InitialTriangle::Given`]: checked and used in the caller's order.
//!
//! A chosen triangle is returned with its longest edge as o–p (the best
//! conditioned base), ordered so the result does not depend on the order in
//! which edges were given. Every triangle returned can fix a frame: `d̂_op > ε`
//! and q strictly off line o–p (see [`frame`]).
//!
//! Enumerating the triangles costs `O(Σ_v deg(v)²)` (sorted-list merges), with
//! no allocation beyond the result.
//!
//! ```
//! use afala_core::network::{Edge, Network};
//! use afala_core::triangle::{choose_triangle, InitialTriangle};
//! let net = Network::new(3, 0.1, &[
//!     Edge { a: 0, b: 1, distance: 10.0 },
//!     Edge { a: 1, b: 2, distance: 9.0 },
//!     Edge { a: 0, b: 2, distance: 9.5 },
//! ])?;
//! let rule = InitialTriangle::special(Some(10.0)).with_seed(7);
//! assert_eq!(choose_triangle(&net, rule)?, [0, 1, 2]); // longest edge 0–1 is the base
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::network::{Network, NodeId};
use crate::point::Point;

/// How the initial triangle is chosen. Spelled `special` / `random` in JSON,
/// on the command line and in CSV files ([`TriangleChoice::as_str`]).
///
/// ```
/// use afala_core::TriangleChoice;
/// assert_eq!("random".parse::<TriangleChoice>(), Ok(TriangleChoice::Random));
/// assert_eq!(TriangleChoice::Special.to_string(), "special");
/// assert!("acute".parse::<TriangleChoice>().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "lowercase")]
pub enum TriangleChoice {
    /// Acute, mutually connected, every edge longer than 4/5 of the range
    /// (the given range, or else the largest measured distance).
    Special,
    /// Any mutually connected triple, drawn with the seed.
    Random,
}

crate::names::by_name!(TriangleChoice, "triangle rule", {
    Special => "special",
    Random => "random",
});

/// Why a method could not run at all.
///
/// ```
/// use afala_core::{MethodError, TriangleChoice};
/// let e = MethodError::NoTriangle(TriangleChoice::Special);
/// assert_eq!(e.to_string(), "no initial triangle satisfies the special rule in this network");
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MethodError {
    /// No triangle satisfies the requested rule.
    #[error("no initial triangle satisfies the {0} rule in this network")]
    NoTriangle(TriangleChoice),
    /// The given initial triangle is not mutually connected or repeats a node.
    #[error("nodes {0:?} do not form a mutually connected triangle of distinct nodes")]
    BadTriangle([NodeId; 3]),
    /// The given triangle names a node that does not exist.
    #[error("initial triangle names node {node}, but ids run 0..{nodes}")]
    UnknownNode {
        /// The id.
        node: NodeId,
        /// Number of nodes.
        nodes: usize,
    },
    /// The given triangle cannot fix a frame (d̂_op ≤ ε, or collinear).
    #[error("initial triangle {0:?} is degenerate: it cannot fix a frame")]
    DegenerateTriangle([NodeId; 3]),
}

/// The initial triangle: chosen by rule, or given by the caller.
///
/// ```
/// use afala_core::{InitialTriangle, TriangleChoice};
/// let rule = InitialTriangle::random(42);
/// assert_eq!(rule, InitialTriangle::Choose { choice: TriangleChoice::Random, seed: 42, range: None });
/// let special = InitialTriangle::special(Some(30.0)).with_seed(5);
/// assert!(matches!(special, InitialTriangle::Choose { seed: 5, .. }));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum InitialTriangle {
    /// Chosen by rule; `seed` drives any random choice.
    Choose {
        /// The rule.
        choice: TriangleChoice,
        /// Seed for random choices.
        seed: u64,
        /// Communication range for the `special` rule; `None` uses the
        /// largest measured distance.
        range: Option<f64>,
    },
    /// Given: o, p, q, mutually adjacent.
    Given([NodeId; 3]),
}

impl InitialTriangle {
    /// The rules [`Localizer::localize`](crate::localizer::Localizer::localize)
    /// tries in turn, the next only when the previous one finds no
    /// triangle: the paper's special triangle (range: the largest measured
    /// distance), then any triangle that can fix a frame, both with seed 0.
    /// A small real network often has no acute triangle with every edge
    /// beyond 4/5 of its longest link.
    ///
    /// ```
    /// use afala_core::InitialTriangle;
    /// let [first, then] = InitialTriangle::DEFAULT_RULES;
    /// assert_eq!(first, InitialTriangle::special(None));
    /// assert_eq!(then, InitialTriangle::random(0));
    /// ```
    pub const DEFAULT_RULES: [InitialTriangle; 2] =
        [InitialTriangle::special(None), InitialTriangle::random(0)];

    /// The paper's special triangle for communication range `range` (`None`:
    /// the largest measured distance), seed 0.
    pub const fn special(range: Option<f64>) -> Self {
        InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed: 0,
            range,
        }
    }

    /// Any mutually connected triple, drawn with `seed`.
    pub const fn random(seed: u64) -> Self {
        InitialTriangle::Choose {
            choice: TriangleChoice::Random,
            seed,
            range: None,
        }
    }

    /// The triangle (o, p, q), checked and used in this order.
    pub fn given(o: NodeId, p: NodeId, q: NodeId) -> Self {
        InitialTriangle::Given([o, p, q])
    }

    /// The same rule with another seed (no effect on a given triangle).
    pub fn with_seed(self, seed: u64) -> Self {
        match self {
            InitialTriangle::Choose { choice, range, .. } => InitialTriangle::Choose {
                choice,
                seed,
                range,
            },
            given => given,
        }
    }
}

/// Chooses (or checks) the initial triangle, returned as `[o, p, q]`.
///
/// # Errors
/// * [`MethodError::NoTriangle`] when no triangle satisfies the rule;
/// * for a given triangle: [`MethodError::UnknownNode`],
///   [`MethodError::BadTriangle`] (repeated node or missing edge) or
///   [`MethodError::DegenerateTriangle`] (cannot fix a frame).
pub fn choose_triangle(
    net: &Network,
    initial: InitialTriangle,
) -> Result<[NodeId; 3], MethodError> {
    match initial {
        InitialTriangle::Given(t) => {
            check_given(net, t)?;
            Ok(t)
        }
        InitialTriangle::Choose { .. } => choose_among(net, initial, None),
    }
}

/// The rule's choice among the triangles all of whose nodes are `allowed`
/// (every triangle when `None`); a given triangle is returned checked, as
/// by [`choose_triangle`]. What the localizer's further initial triangles
/// are drawn by ([`LocalizerOptions::initial_triangles`](crate::localizer::LocalizerOptions::initial_triangles)).
pub(crate) fn choose_among(
    net: &Network,
    initial: InitialTriangle,
    allowed: Option<&[bool]>,
) -> Result<[NodeId; 3], MethodError> {
    let InitialTriangle::Choose {
        choice,
        seed,
        range,
    } = initial
    else {
        return choose_triangle(net, initial);
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let special_min = match choice {
        TriangleChoice::Special => {
            let r = match range {
                Some(r) if r.is_finite() && r > 0.0 => r,
                Some(_) => return Err(MethodError::NoTriangle(choice)),
                None => net.max_distance().unwrap_or(0.0),
            };
            Some(0.8 * r)
        }
        TriangleChoice::Random => None,
    };
    let mut chosen: Option<[NodeId; 3]> = None;
    let mut count: u64 = 0;
    for_each_triangle(net, allowed, |a, b, c, ab, ac, bc| {
        if let Some(min) = special_min
            && !(ab > min && ac > min && bc > min && acute(ab, ac, bc))
        {
            return;
        }
        let t = oriented(a, b, c, ab, ac, bc);
        if frame(net, t).is_none() {
            return;
        }
        // Reservoir sampling: the k-th qualifying triangle replaces the
        // current choice with probability 1/k.
        count += 1;
        if count == 1 || rng.random_range(0..count) == 0 {
            chosen = Some(t);
        }
    });
    chosen.ok_or(MethodError::NoTriangle(choice))
}

/// Estimates of the initial triangle in its own frame: `o = (0, 0)`,
/// `p = (d̂_op, 0)`, `q` by bilateration with `y > 0`. `None` when the
/// triangle cannot fix a frame: a missing edge, `d̂_op ≤ ε`, q on (or
/// numerically indistinguishable from) line o–p, or coordinates that
/// overflow f64.
pub fn frame(net: &Network, [o, p, q]: [NodeId; 3]) -> Option<[Point; 3]> {
    let op = net.distance(o, p)?;
    let oq = net.distance(o, q)?;
    let pq = net.distance(p, q)?;
    if !(op > net.eps()) || op <= 0.0 {
        return None;
    }
    let (x, y) = crate::bilateration::local_coordinates(op, oq, pq);
    let scale = op.max(oq).max(pq);
    // q must be clearly off the axis so that its side is well defined.
    if !(y > 1e-9 * scale) {
        return None;
    }
    let q = [x, y];
    if !(op.is_finite() && q[0].is_finite() && q[1].is_finite()) {
        return None;
    }
    Some([[0.0, 0.0], [op, 0.0], q])
}

fn check_given(net: &Network, t: [NodeId; 3]) -> Result<(), MethodError> {
    for &v in &t {
        if v >= net.len() {
            return Err(MethodError::UnknownNode {
                node: v,
                nodes: net.len(),
            });
        }
    }
    let [o, p, q] = t;
    if o == p
        || o == q
        || p == q
        || !net.adjacent(o, p)
        || !net.adjacent(o, q)
        || !net.adjacent(p, q)
    {
        return Err(MethodError::BadTriangle(t));
    }
    if frame(net, t).is_none() {
        return Err(MethodError::DegenerateTriangle(t));
    }
    Ok(())
}

/// Acute by the law of cosines on measured lengths.
fn acute(ab: f64, ac: f64, bc: f64) -> bool {
    let (a2, b2, c2) = (ab * ab, ac * ac, bc * bc);
    a2 + b2 > c2 && a2 + c2 > b2 && b2 + c2 > a2
}

/// `[o, p, q]` with o–p the longest edge (ties broken by the lower id
/// pair), and o < p.
fn oriented(a: NodeId, b: NodeId, c: NodeId, ab: f64, ac: f64, bc: f64) -> [NodeId; 3] {
    // a < b < c, so edges in lexicographic order are ab, ac, bc.
    if ab >= ac && ab >= bc {
        [a, b, c]
    } else if ac >= bc {
        [a, c, b]
    } else {
        [b, c, a]
    }
}

/// Calls `f(a, b, c, d_ab, d_ac, d_bc)` for every triangle `a < b < c` of
/// mutually adjacent nodes that are all `allowed` (all nodes when `None`),
/// in lexicographic order; rows of nodes not allowed are skipped.
fn for_each_triangle(
    net: &Network,
    allowed: Option<&[bool]>,
    mut f: impl FnMut(NodeId, NodeId, NodeId, f64, f64, f64),
) {
    let ok = |v: NodeId| allowed.is_none_or(|a| a.get(v).copied().unwrap_or(false));
    for a in (0..net.len()).filter(|&a| ok(a)) {
        let na = net.neighbors(a);
        let start = na.partition_point(|&(v, _)| v <= a);
        for (k, &(b, ab)) in na[start..].iter().enumerate() {
            if !ok(b) {
                continue;
            }
            // Common neighbours c > b of a and b: merge the tails.
            let ta = &na[start + k + 1..];
            let nb = net.neighbors(b);
            let tb = &nb[nb.partition_point(|&(v, _)| v <= b)..];
            for (c, ac, bc) in crate::network::common(ta, tb) {
                if ok(c) {
                    f(a, b, c, ab, ac, bc);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::Edge;

    fn e(a: NodeId, b: NodeId, distance: f64) -> Edge {
        Edge { a, b, distance }
    }

    #[test]
    fn names_agree_with_serde() {
        for c in TriangleChoice::ALL {
            assert_eq!(c.as_str().parse::<TriangleChoice>(), Ok(c));
            let json = serde_json::to_string(&c).unwrap();
            assert_eq!(json, format!("{:?}", c.as_str()));
        }
    }

    fn choose(choice: TriangleChoice, seed: u64, range: Option<f64>) -> InitialTriangle {
        InitialTriangle::Choose {
            choice,
            seed,
            range,
        }
    }

    /// Square 0-1-2-3 with both diagonals, side 10, plus a far node 4.
    fn square() -> Network {
        let d = 200f64.sqrt();
        Network::new(
            5,
            0.1,
            &[
                e(0, 1, 10.0),
                e(1, 2, 10.0),
                e(2, 3, 10.0),
                e(3, 0, 10.0),
                e(0, 2, d),
                e(1, 3, d),
                e(3, 4, 3.0),
            ],
        )
        .unwrap()
    }

    #[test]
    fn enumerates_each_triangle_once() {
        let mut seen = Vec::new();
        for_each_triangle(&square(), None, |a, b, c, _, _, _| seen.push([a, b, c]));
        assert_eq!(seen, vec![[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]);
        // Only the triangles of allowed nodes, and a drawn one among them.
        let allowed = [false, true, true, true];
        seen.clear();
        for_each_triangle(&square(), Some(&allowed), |a, b, c, _, _, _| {
            seen.push([a, b, c])
        });
        assert_eq!(seen, vec![[1, 2, 3]]);
        for s in 0..8 {
            let t = choose_among(
                &square(),
                choose(TriangleChoice::Random, s, None),
                Some(&allowed),
            );
            assert!(t.unwrap().iter().all(|&v| v != 0));
        }
        let none = [true, true, false, false];
        assert_eq!(
            choose_among(
                &square(),
                choose(TriangleChoice::Random, 0, None),
                Some(&none)
            ),
            Err(MethodError::NoTriangle(TriangleChoice::Random))
        );
    }

    #[test]
    fn random_is_seeded_and_uses_longest_base() {
        let net = square();
        let a = choose_triangle(&net, choose(TriangleChoice::Random, 1, None)).unwrap();
        let b = choose_triangle(&net, choose(TriangleChoice::Random, 1, None)).unwrap();
        assert_eq!(a, b);
        // Every triangle of the square is right-angled: its base is a diagonal.
        let d = net.distance(a[0], a[1]).unwrap();
        assert!((d - 200f64.sqrt()).abs() < 1e-12, "{a:?}");
        let mut all: Vec<_> = (0..64)
            .map(|s| choose_triangle(&net, choose(TriangleChoice::Random, s, None)).unwrap())
            .collect();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), 4, "all four triangles are drawn for some seed");
    }

    #[test]
    fn special_needs_acute_long_edges() {
        // Right triangles are not acute.
        assert_eq!(
            choose_triangle(&square(), choose(TriangleChoice::Special, 0, None)),
            Err(MethodError::NoTriangle(TriangleChoice::Special))
        );
        let net = Network::new(
            4,
            0.1,
            &[
                e(0, 1, 10.0),
                e(1, 2, 9.0),
                e(0, 2, 9.5),
                e(2, 3, 2.0),
                e(1, 3, 8.0),
            ],
        )
        .unwrap();
        let t = choose_triangle(&net, choose(TriangleChoice::Special, 3, Some(11.0))).unwrap();
        assert_eq!(t, [0, 1, 2]);
        // 4/5 of 12 = 9.6 > 9.5: nothing qualifies.
        assert!(choose_triangle(&net, choose(TriangleChoice::Special, 3, Some(12.0))).is_err());
        assert!(choose_triangle(&net, choose(TriangleChoice::Special, 3, Some(f64::NAN))).is_err());
        assert!(choose_triangle(&net, choose(TriangleChoice::Special, 3, Some(-1.0))).is_err());
    }

    #[test]
    fn given_triangles_are_checked() {
        let net = square();
        assert_eq!(
            choose_triangle(&net, InitialTriangle::Given([2, 0, 1])),
            Ok([2, 0, 1])
        );
        assert_eq!(
            choose_triangle(&net, InitialTriangle::Given([0, 1, 9])),
            Err(MethodError::UnknownNode { node: 9, nodes: 5 })
        );
        assert_eq!(
            choose_triangle(&net, InitialTriangle::Given([0, 1, 1])),
            Err(MethodError::BadTriangle([0, 1, 1]))
        );
        assert_eq!(
            choose_triangle(&net, InitialTriangle::Given([0, 1, 4])),
            Err(MethodError::BadTriangle([0, 1, 4]))
        );
        // Collinear: 0-1 = 5, 1-2 = 5, 0-2 = 10.
        let flat = Network::new(3, 0.1, &[e(0, 1, 5.0), e(1, 2, 5.0), e(0, 2, 10.0)]).unwrap();
        assert_eq!(
            choose_triangle(&flat, InitialTriangle::Given([0, 2, 1])),
            Err(MethodError::DegenerateTriangle([0, 2, 1]))
        );
        assert!(choose_triangle(&flat, choose(TriangleChoice::Random, 0, None)).is_err());
        // d̂_op ≤ ε cannot fix a frame.
        let tiny = Network::new(3, 1.0, &[e(0, 1, 0.5), e(1, 2, 5.0), e(0, 2, 5.0)]).unwrap();
        assert_eq!(
            choose_triangle(&tiny, InitialTriangle::Given([0, 1, 2])),
            Err(MethodError::DegenerateTriangle([0, 1, 2]))
        );
    }

    #[test]
    fn frame_places_q_above() {
        let net = square();
        let [o, p, q] = frame(&net, [0, 1, 2]).unwrap();
        assert_eq!(o, [0.0, 0.0]);
        assert_eq!(p, [10.0, 0.0]);
        assert!((q[0] - 10.0).abs() < 1e-9 && (q[1] - 10.0).abs() < 1e-9);
        assert!(frame(&net, [0, 1, 4]).is_none());
    }
}

//! Where a decided node is put: the refinement of its bilateration on the
//! certified base, and of further starts from better-conditioned pairs of
//! its placed neighbours, keeping the least-squares best.
//!
//! The certified base (o, p) of a reference is chosen for what it decides,
//! not for how well it places: a short base seen from far away amplifies
//! the distance errors into the along-base coordinate, and a local
//! refinement from there can stop in a wrong minimum that later nodes are
//! placed from (docs/accuracy.md). Any pair (a, b) of placed neighbours
//! gives two more starts (the mirror points of bilateration on â–b̂); the
//! best-conditioned pairs are tried. **Sides.** The side is certified for
//! the recorded reference only: a start is used only if it lies on the
//! certified side of line ô–p̂, the refinement keeps it there
//! ([`refine`]), and a result is kept only if it holds the side by the
//! margin of [`side_holds`](crate::estimate::side_holds); so every result
//! has the orientation product the verdict certifies. Starts on the other
//! side are dropped, never reflected.

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::run::Run;
use crate::bilateration::{local_coordinates, on_side, place, side_margin};
use crate::criterion::Criterion;
use crate::estimate::refine;
use crate::network::{Network, NodeId};
use crate::point::{Point, dist, orient};

/// Σ (|z − c| − d)² over `anchors`.
///
/// ```
/// use afala_core::localizer::place::local_cost;
/// let anchors = [([0.0, 0.0], 5.0), ([6.0, 0.0], 5.0)];
/// assert_eq!(local_cost([3.0, 4.0], &anchors), 0.0);
/// assert_eq!(local_cost([3.0, 0.0], &anchors), 8.0);
/// ```
pub fn local_cost(z: Point, anchors: &[(Point, f64)]) -> f64 {
    anchors
        .iter()
        .map(|&(c, d)| {
            let r = dist(z, c) - d;
            r * r
        })
        .sum()
}

/// Where a node may be put: on side `side` of line `o`–`p`, the side its
/// verdict certifies relative to `q`.
#[derive(Debug, Clone, Copy)]
pub struct Side {
    /// ô, p̂, q̂ of the certified reference.
    pub reference: [Point; 3],
    /// +1: left of ô → p̂; −1: right.
    pub side: f64,
}

impl Side {
    /// Whether `z` is on the side by the margin of
    /// [`side_holds`](crate::estimate::side_holds).
    fn holds(&self, z: Point) -> bool {
        on_side(self.reference, self.side, z)
    }
}

/// The placed neighbours of `i` (positions by `get`) with their measured
/// distances: the anchors of its refinement.
pub fn anchors_of(
    net: &Network,
    get: impl Fn(NodeId) -> Option<Point>,
    i: NodeId,
    out: &mut Vec<(Point, f64)>,
) {
    out.clear();
    out.extend(
        net.neighbors(i)
            .iter()
            .filter_map(|&(j, d)| get(j).map(|c| (c, d))),
    );
}

/// Refined starts from the `k` best-conditioned pairs of `anchors` (by the
/// sine of the angle at which their circles cross): the mirror points of
/// bilateration on each pair that lie on the certified side, each refined
/// against all anchors ([`refine`], which keeps the side), with its cost;
/// only results that hold the side ([`Side`]).
pub fn alternatives(
    anchors: &[(Point, f64)],
    side: Side,
    k: usize,
    iterations: usize,
) -> Vec<(Point, f64)> {
    let [o, p, _] = side.reference;
    let mut out = Vec::new();
    if k == 0 || anchors.len() < 3 {
        return out;
    }
    let len = dist(o, p);
    let s = if side.side < 0.0 { -1.0 } else { 1.0 };
    let scale = anchors.iter().fold(len, |m, &(_, d)| m.max(d));
    // A start must be where `refine` accepts it.
    let start_ok = |z: Point| s * orient(o, p, z) / len >= 2.0 * side_margin(scale);
    let m = anchors.len().min(16);
    let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
    for a in 0..m {
        for b in a + 1..m {
            let ((ca, da), (cb, db)) = (anchors[a], anchors[b]);
            let base = dist(ca, cb);
            if !(base > 0.0 && da > 0.0 && db > 0.0) {
                continue;
            }
            let (_, y) = local_coordinates(base, da, db);
            let sin = base * y / (da * db);
            if sin.is_finite() {
                pairs.push((sin, a, b));
            }
        }
    }
    pairs.sort_by(|x, y| y.0.total_cmp(&x.0));
    for &(_, a, b) in pairs.iter().take(k) {
        let ((ca, da), (cb, db)) = (anchors[a], anchors[b]);
        let (x, y) = local_coordinates(dist(ca, cb), da, db);
        for mirror in [1.0, -1.0] {
            let z = place(ca, cb, mirror, x, y);
            if !(z[0].is_finite() && z[1].is_finite() && start_ok(z)) {
                continue;
            }
            let z = refine(z, anchors, o, p, side.side, iterations);
            if z[0].is_finite() && z[1].is_finite() && side.holds(z) {
                out.push((z, local_cost(z, anchors)));
            }
        }
    }
    out
}

/// The refinement of `start` (on the certified side), or the cheapest of
/// [`alternatives`] when it costs less.
pub fn refine_best(
    start: Point,
    anchors: &[(Point, f64)],
    side: Side,
    k: usize,
    iterations: usize,
) -> Point {
    let [o, p, _] = side.reference;
    let mut best = refine(start, anchors, o, p, side.side, iterations);
    let mut best_cost = local_cost(best, anchors);
    for (z, c) in alternatives(anchors, side, k, iterations) {
        if c < best_cost {
            best = z;
            best_cost = c;
        }
    }
    best
}

impl<C: Criterion> Run<'_, C> {
    /// The refined estimate of a node placed at `start` on its certified
    /// side, given its placed neighbours `anchors`: [`refine_best`] with
    /// [`LocalizerOptions::placement_bases`](super::LocalizerOptions::placement_bases)
    /// pairs on networks of at most
    /// [`GlobalOptions::resolve_max_nodes`](crate::solve::options::GlobalOptions::resolve_max_nodes)
    /// nodes, one start on larger ones. `None` on a larger network when the
    /// reference is [`unsteady`] or the estimate is [`pinned`]: the
    /// reference is then not used for the
    /// placement, and another decides the node.
    pub(super) fn refine_from_starts(
        &self,
        start: Point,
        anchors: &[(Point, f64)],
        side: Side,
    ) -> Option<Point> {
        let opts = self.loc.options;
        let small = self.net.len() <= opts.global.resolve_max_nodes;
        // Large networks keep one start: their placements are well
        // conditioned by density, and the extra refinements would cost
        // most at the scale where the localization's time matters.
        let k = if small { opts.placement_bases } else { 0 };
        let z = refine_best(start, anchors, side, k, opts.refine_iterations);
        // Small networks re-solve everything placed so far, which corrects
        // such a placement before it is built on; large ones do not.
        let eps = self.net.eps();
        (small || !(unsteady(side, eps) || pinned(z, anchors, side, eps))).then_some(z)
    }
}

/// Whether q̂'s side of line ô–p̂ is within what the estimates' errors can
/// turn: q̂'s height above the line below 3 ε·|ô q̂| / |ô p̂|, the height a
/// rotation of the base by its ends' errors (each of the order of ε) moves
/// it at q̂'s distance. The side a verdict names relative to q is then
/// placed relative to a q̂ that may be across the line from where the
/// truth has q, and i lands in the mirror image of its truth
/// (docs/accuracy.md, "Where a large layout scrambles").
///
/// ```
/// use afala_core::localizer::place::{Side, unsteady};
/// // A base 0.6 long, q̂ 1 above it and 25 away: its side is unsteady.
/// let short = Side { reference: [[0.0, 0.0], [0.6, 0.0], [25.0, 1.0]], side: 1.0 };
/// assert!(unsteady(short, 0.2));
/// let long = Side { reference: [[0.0, 0.0], [15.0, 0.0], [10.0, 12.0]], side: 1.0 };
/// assert!(!unsteady(long, 0.2));
/// ```
pub fn unsteady(side: Side, eps: f64) -> bool {
    let [o, p, q] = side.reference;
    let len = dist(o, p);
    len > 0.0 && orient(o, p, q).abs() < 3.0 * eps * dist(o, q)
}

/// Whether the refined estimate `z` is held by its side rather than by its
/// anchors: within `eps` of line ô–p̂ and fitting its anchors worse than
/// `eps` (root mean square). A base a few ε long seen from a node 25 away
/// has an estimated direction the estimates do not fix, so q̂ may lie on
/// the side of ô–p̂ where the truth has not q; the certified side then
/// holds the node on the line, units from its truth, and the nodes placed
/// from it fold the layout (docs/accuracy.md, "Where a large layout
/// scrambles"). Declining such a placement decides nothing: the node waits
/// for another reference.
///
/// ```
/// use afala_core::localizer::place::{Side, pinned};
/// let side = Side { reference: [[0.0, 0.0], [1.0, 0.0], [0.5, 3.0]], side: 1.0 };
/// let truth = [10.0f64, -8.0];
/// let anchors: Vec<_> = [[0.0, 20.0], [20.0, 0.0], [-5.0, -20.0]]
///     .iter()
///     .map(|&c: &[f64; 2]| (c, (c[0] - truth[0]).hypot(c[1] - truth[1])))
///     .collect();
/// assert!(pinned([10.0, 1e-6], &anchors, side, 0.2));
/// assert!(!pinned(truth, &anchors, Side { side: -1.0, ..side }, 0.2));
/// ```
pub fn pinned(z: Point, anchors: &[(Point, f64)], side: Side, eps: f64) -> bool {
    let [o, p, _] = side.reference;
    let len = dist(o, p);
    if anchors.is_empty() || !(len > 0.0) {
        return false;
    }
    let height = orient(o, p, z).abs() / len;
    height < eps && local_cost(z, anchors) > eps * eps * anchors.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Anchors nearly on a line leave a mirror-image local minimum that a
    /// refinement started there cannot leave; a well-conditioned pair of
    /// anchors starts in the truth's basin.
    #[test]
    fn a_better_conditioned_pair_leaves_the_mirror_minimum() {
        let truth = [10.0, 6.0];
        let anchors: Vec<(Point, f64)> = [[0.0, 0.0], [10.0, 0.5], [20.0, 0.0], [-3.0, 10.0]]
            .iter()
            .map(|&c| (c, dist(c, truth)))
            .collect();
        // Certified base o = (0, 0), p = (−3, 10): the truth and its mirror
        // across the x-axis are both on its right.
        let side = Side {
            reference: [[0.0, 0.0], [-3.0, 10.0], [5.0, 2.0]],
            side: -1.0,
        };
        assert!(side.holds(truth) && side.holds([10.0, -6.0]));
        let start = [10.0, -6.0];
        let plain = refine(start, &anchors, [0.0, 0.0], [-3.0, 10.0], -1.0, 10);
        assert!(dist(plain, truth) > 5.0, "{plain:?}");
        let best = refine_best(start, &anchors, side, 4, 10);
        assert!(dist(best, truth) < 1e-6, "{best:?}");
        assert!(local_cost(best, &anchors) <= local_cost(plain, &anchors));
        // Without other pairs, the plain refinement.
        assert_eq!(refine_best(start, &anchors, side, 0, 10), plain);
    }

    /// Every alternative is on the certified side, even where the better
    /// minimum is not.
    #[test]
    fn alternatives_never_leave_the_certified_side() {
        let truth = [10.0, 6.0];
        let anchors: Vec<(Point, f64)> = [[0.0, 0.0], [10.0, 0.5], [20.0, 0.0], [-3.0, 10.0]]
            .iter()
            .map(|&c| (c, dist(c, truth)))
            .collect();
        // The certified side is below the x-axis: the truth is excluded.
        let side = Side {
            reference: [[0.0, 0.0], [20.0, 0.0], [5.0, 2.0]],
            side: -1.0,
        };
        let alts = alternatives(&anchors, side, 6, 10);
        assert!(!alts.is_empty());
        for (z, c) in alts {
            assert!(z[1] < 0.0 && side.holds(z), "{z:?}");
            assert!((local_cost(z, &anchors) - c).abs() < 1e-12);
        }
        let best = refine_best([10.0, -6.0], &anchors, side, 6, 10);
        assert!(best[1] < 0.0);
    }
}

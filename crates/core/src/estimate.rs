//! Estimates against the certified sides: whether a layout shows the side
//! each decision certifies ([`side_holds`]), and the least-squares
//! refinement of a placed node that keeps its side ([`refine`]). The
//! placement itself is bilateration ([`crate::bilateration`]).
//!
//! ```
//! use afala_core::estimate::refine;
//! // A node near (3, 4) refined against three exact distances, kept above
//! // the line (0, 0)–(10, 0).
//! let truth = [3.0_f64, 4.0];
//! let anchors: Vec<_> = [[0.0, 0.0], [10.0, 0.0], [5.0, 9.0]]
//!     .iter()
//!     .map(|&c: &[f64; 2]| (c, (c[0] - truth[0]).hypot(c[1] - truth[1])))
//!     .collect();
//! let z = refine([3.5, 3.0], &anchors, [0.0, 0.0], [10.0, 0.0], 1.0, 20);
//! assert!((z[0] - 3.0).abs() < 1e-6 && (z[1] - 4.0).abs() < 1e-6);
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use nalgebra::{Matrix2, Vector2};

use crate::Verdict;
use crate::bilateration::{norm, on_side, side_margin, side_scale};
use crate::point::{Point, orient};
use crate::provenance::Provenance;

/// True when the estimates of `j` and of its reference show the certified
/// side (docs/design.md §1: the orientation product equals the verdict's), with
/// both ĵ and q̂ at least [`side_margin`] off line ô–p̂. True for a node
/// without provenance (nothing certified); false when a point involved is
/// missing or the base is degenerate.
///
/// ```
/// use afala_core::estimate::side_holds;
/// use afala_core::localizer::Localizer;
/// use afala_core::methods::InitialTriangle;
/// use afala_core::network::{Edge, Network};
/// let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
/// let mut edges = Vec::new();
/// for a in 0..4 { for b in a + 1..4 {
///     let d = ((pts[a][0] - pts[b][0]) as f64).hypot(pts[a][1] - pts[b][1]);
///     edges.push(Edge { a, b, distance: d });
/// } }
/// let net = Network::new(4, 0.05, &edges)?;
/// let res = Localizer::default().localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
/// let prov = res.provenance(3).unwrap();
/// assert!(side_holds(&res.estimates, 3, Some(prov)));
/// // Mirror node 3 across line 0-1: its side no longer holds.
/// let mut est = res.estimates.clone();
/// let (o, p) = (est[0].unwrap(), est[1].unwrap());
/// est[3] = Some(afala_core::point::reflect(est[3].unwrap(), o, p));
/// assert!(!side_holds(&est, 3, Some(prov)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn side_holds(est: &[Option<Point>], j: usize, prov: Option<&Provenance>) -> bool {
    side_holds_by(|v| est.get(v).copied().flatten(), j, prov)
}

/// [`side_holds`] with the estimates given by a lookup `get(v)` (the
/// localizer keeps them in its own node table).
pub fn side_holds_by(
    get: impl Fn(usize) -> Option<Point>,
    j: usize,
    prov: Option<&Provenance>,
) -> bool {
    let Some(prov) = prov else {
        return true;
    };
    let [o, p, q] = prov.reference;
    let (Some(oh), Some(ph), Some(qh), Some(zj)) = (get(o), get(p), get(q), get(j)) else {
        return false;
    };
    let len = norm(oh, ph);
    if !(len > 0.0) {
        return false;
    }
    let sq = orient(oh, ph, qh) / len;
    let want = if prov.verdict == Verdict::Same {
        1.0
    } else {
        -1.0
    };
    sq.abs() >= side_margin(side_scale([oh, ph, qh], zj))
        && on_side([oh, ph, qh], sq.signum() * want, zj)
}

/// Least-squares refinement of `start` against measured distances to placed
/// neighbours, keeping the estimate on the given side of line `o`–`p`.
///
/// Minimizes `Σ (|z − c_j| − d_j)²` over `anchors = [(c_j, d_j)]` by
/// damped Gauss–Newton (at most `iterations` steps). A step that would cross
/// the line (come closer than [`side_margin`]) or not lower the cost is
/// halved, up to 30 times, and dropped if it still fails; so the result is
/// never worse than `start` in cost and always on `start`'s side.
pub fn refine(
    start: Point,
    anchors: &[(Point, f64)],
    o: Point,
    p: Point,
    side: f64,
    iterations: usize,
) -> Point {
    let len = (p[0] - o[0]).hypot(p[1] - o[1]);
    if anchors.len() < 2 || len <= 0.0 || !len.is_finite() {
        return start;
    }
    let s = if side < 0.0 { -1.0 } else { 1.0 };
    let scale = anchors.iter().fold(len, |m, &(_, d)| m.max(d));
    let margin = side_margin(scale);
    let on_side = |z: Point| s * orient(o, p, z) / len >= margin;
    if !on_side(start) {
        return start;
    }
    // Plain √(dx² + dy²) rather than `hypot` in the two inner loops (most
    // of the refinement's time went to hypot's overflow guard): inputs are
    // validated to at most 1e150, so the squares stay below 1e303, far from
    // overflow, and the refinement only moves an estimate, it certifies
    // nothing.
    let norm = |dx: f64, dy: f64| (dx * dx + dy * dy).sqrt();
    let cost = |z: Point| -> f64 {
        anchors
            .iter()
            .map(|&(c, d)| {
                let r = norm(z[0] - c[0], z[1] - c[1]) - d;
                r * r
            })
            .sum()
    };
    let mut z = start;
    let mut f = cost(z);
    for _ in 0..iterations {
        let mut jtj = Matrix2::<f64>::zeros();
        let mut jtr = Vector2::<f64>::zeros();
        for &(c, d) in anchors {
            let (dx, dy) = (z[0] - c[0], z[1] - c[1]);
            let dist = norm(dx, dy);
            if dist <= margin {
                continue; // gradient undefined at the anchor itself
            }
            let j = Vector2::new(dx / dist, dy / dist);
            jtj += j * j.transpose();
            jtr += j * (dist - d);
        }
        // Levenberg damping keeps the 2×2 system solvable when the anchors
        // are (nearly) collinear with z.
        let damping = 1e-9 * (jtj.trace() + 1.0);
        let Some(step) = (jtj + Matrix2::identity() * damping)
            .try_inverse()
            .map(|inv| -(inv * jtr))
        else {
            break;
        };
        if !(step.x.is_finite() && step.y.is_finite()) {
            break;
        }
        let mut t = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            let cand = [z[0] + t * step.x, z[1] + t * step.y];
            if on_side(cand) {
                let fc = cost(cand);
                if fc < f {
                    z = cand;
                    f = fc;
                    accepted = true;
                    break;
                }
            }
            t *= 0.5;
        }
        if !accepted || t * step.norm() < 1e-12 * scale {
            break;
        }
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::dist;

    #[test]
    fn refine_recovers_the_point_and_keeps_the_side() {
        let truth = [3.0, 4.0];
        let anchors: Vec<(Point, f64)> = [[0.0, 0.0], [10.0, 0.0], [5.0, 9.0], [-2.0, 7.0]]
            .iter()
            .map(|&c| (c, dist(c, truth)))
            .collect();
        let z = refine([3.5, 3.0], &anchors, [0.0, 0.0], [10.0, 0.0], 1.0, 20);
        assert!(dist(z, truth) < 1e-6, "{z:?}");
        // Asked to stay below the axis, it cannot cross to the truth.
        let start = [3.0, -4.0];
        let z = refine(start, &anchors, [0.0, 0.0], [10.0, 0.0], -1.0, 20);
        assert!(z[1] < 0.0, "{z:?}");
        // Too few anchors: unchanged.
        assert_eq!(
            refine(start, &anchors[..1], [0.0, 0.0], [10.0, 0.0], -1.0, 20),
            start
        );
    }
}

//! `tla`: iterative trilateration after Eren et al., "Rigidity, computation,
//! and randomization in network localization" (INFOCOM 2004).
//!
//! Starting from the initial triangle, a node is localized as soon as it has
//! at least three localized neighbours whose estimates are not collinear; its
//! position is the least-squares fit to the measured distances to all of its
//! localized neighbours. There is no flip check of any kind, so a node whose
//! anchors are nearly collinear can be placed on the mirror side: that is the
//! behaviour the paper compares against. TLA makes no side decision, so its
//! `references` record the anchors the position came from, at the time it was
//! computed (`anchor_reference`): a flip is then i landing on the wrong
//! side of the best-conditioned anchor pair.
//!
//! This module also holds the small pieces of plane geometry shared by the
//! baselines (`sela`, `robust-quad`): the initial frame, least-squares
//! trilateration and bilateration candidates.

use crate::methods::{InitialTriangle, Method, MethodError, Outcome, Point};
use crate::network::{Network, NodeId};

/// Iterative trilateration (Eren et al. 2004). No flip check.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Tla;

impl Tla {
    /// The method.
    pub fn new() -> Self {
        Self
    }
}

impl Method for Tla {
    fn name(&self) -> &'static str {
        "tla"
    }

    fn localize(
        &self,
        network: &Network,
        initial: InitialTriangle,
    ) -> Result<Outcome, MethodError> {
        let (tri, mut est) = initial_frame(network, initial)?;
        let mut refs: Vec<Option<[NodeId; 3]>> = vec![None; network.len()];
        trilaterate_to_fixed_point(network, &mut est, &mut refs);
        Ok(Outcome {
            initial: tri,
            estimates: est,
            references: refs,
        })
    }
}

/// Trilaterates every unlocalized node with ≥ 3 localized, non-collinear
/// neighbours, repeatedly, until no more can be placed; records each new
/// node's reference. Returns whether any node was placed. Shared by `tla`
/// and `sela` (whose trilateration phase is exactly this).
pub(crate) fn trilaterate_to_fixed_point(
    network: &Network,
    est: &mut [Option<Point>],
    refs: &mut [Option<[NodeId; 3]>],
) -> bool {
    let mut any = false;
    loop {
        let mut changed = false;
        for i in 0..network.len() {
            if est[i].is_some() {
                continue;
            }
            let anchors = localized_anchors(network, est, i);
            if anchors.len() < 3 || collinear(&anchors) {
                continue;
            }
            if let Some(x) = trilaterate(&anchors, None) {
                est[i] = Some(x);
                refs[i] = anchor_reference(network, est, i, x);
                changed = true;
            }
        }
        if !changed {
            return any;
        }
        any = true;
    }
}

/// The initial triangle's ids (shared selection, [`crate::triangle`]) and
/// the estimate vector with o, p, q placed in the frame o = (0,0),
/// p = (d̂_op, 0), q above the x-axis ([`crate::triangle::frame`]).
pub(crate) fn initial_frame(
    network: &Network,
    initial: InitialTriangle,
) -> Result<([NodeId; 3], Vec<Option<Point>>), MethodError> {
    let tri = crate::triangle::choose_triangle(network, initial)?;
    let pts = crate::triangle::frame(network, tri).ok_or(MethodError::DegenerateTriangle(tri))?;
    let mut est = vec![None; network.len()];
    for (k, &v) in tri.iter().enumerate() {
        est[v] = Some(pts[k]);
    }
    Ok((tri, est))
}

/// The reference of a trilaterated node, from the estimates at the time of
/// its fit: (o, p) is the pair of localized neighbours (the fit's anchors)
/// whose triangle with the estimate `x` has the largest area (the
/// best-conditioned base), and q the localized node adjacent to both o and p
/// (other than i) farthest from line o–p, so that q's side is well defined
/// even when all of i's anchors are nearly collinear (the case where
/// trilateration flips). `None` with fewer than two anchors or no such q.
pub(crate) fn anchor_reference(
    network: &Network,
    est: &[Option<Point>],
    i: NodeId,
    x: Point,
) -> Option<[NodeId; 3]> {
    let loc: Vec<(NodeId, Point)> = network
        .neighbors(i)
        .iter()
        .filter_map(|&(j, _)| Some((j, est[j]?)))
        .filter(|&(j, _)| j != i)
        .collect();
    let area = |a: Point, b: Point, c: Point| {
        ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs()
    };
    let mut best: Option<(f64, usize, usize)> = None;
    for a in 0..loc.len() {
        for b in a + 1..loc.len() {
            let v = area(loc[a].1, loc[b].1, x);
            if best.is_none_or(|(w, _, _)| v > w) {
                best = Some((v, a, b));
            }
        }
    }
    let (_, a, b) = best?;
    let ((o, po), (p, pp)) = (loc[a], loc[b]);
    let mut far: Option<(f64, NodeId)> = None;
    for &(q, _) in network.neighbors(o) {
        if q == i || q == p || !network.adjacent(p, q) {
            continue;
        }
        let Some(pq) = est[q] else { continue };
        let h = area(po, pp, pq);
        if far.is_none_or(|(w, _)| h > w) {
            far = Some((h, q));
        }
    }
    Some([o, p, far?.1])
}

/// Localized neighbours of `i`: (estimate, measured distance), by id.
pub(crate) fn localized_anchors(
    network: &Network,
    est: &[Option<Point>],
    i: NodeId,
) -> Vec<(Point, f64)> {
    network
        .neighbors(i)
        .iter()
        .filter_map(|&(j, d)| est[j].map(|p| (p, d)))
        .collect()
}

/// True when the anchor positions are (numerically) collinear: the smaller
/// principal axis of their scatter is below 1e-9 of the larger (or of 1).
pub(crate) fn collinear(anchors: &[(Point, f64)]) -> bool {
    if anchors.len() < 3 {
        return true;
    }
    let k = anchors.len() as f64;
    let (mx, my) = anchors
        .iter()
        .fold((0.0, 0.0), |(sx, sy), (p, _)| (sx + p[0], sy + p[1]));
    let (mx, my) = (mx / k, my / k);
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for (p, _) in anchors {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        sxx += dx * dx;
        sxy += dx * dy;
        syy += dy * dy;
    }
    let tr = sxx + syy;
    let det = sxx * syy - sxy * sxy;
    let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
    let (hi, lo) = (tr / 2.0 + disc, (tr / 2.0 - disc).max(0.0));
    lo.sqrt() <= 1e-9 * hi.sqrt().max(1.0)
}

/// Least-squares position from anchors (position, measured distance): the
/// linearized solution (or `start`), refined by damped Gauss–Newton on
/// Σ (|x − a_j| − d_j)². `None` when the linear system is singular and no
/// start is given, or the result is not finite.
pub(crate) fn trilaterate(anchors: &[(Point, f64)], start: Option<Point>) -> Option<Point> {
    let mut x = match start {
        Some(s) => s,
        None => linear_solution(anchors)?,
    };
    let cost = |x: Point| -> f64 {
        anchors
            .iter()
            .map(|(a, d)| {
                let r = ((x[0] - a[0]).powi(2) + (x[1] - a[1]).powi(2)).sqrt() - d;
                r * r
            })
            .sum()
    };
    let mut c = cost(x);
    for _ in 0..30 {
        // Normal equations J^T J dx = -J^T r.
        let (mut h00, mut h01, mut h11, mut g0, mut g1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for (a, d) in anchors {
            let (dx, dy) = (x[0] - a[0], x[1] - a[1]);
            let rho = (dx * dx + dy * dy).sqrt();
            if rho < 1e-12 {
                continue;
            }
            let (jx, jy) = (dx / rho, dy / rho);
            let r = rho - d;
            h00 += jx * jx;
            h01 += jx * jy;
            h11 += jy * jy;
            g0 += jx * r;
            g1 += jy * r;
        }
        let det = h00 * h11 - h01 * h01;
        if det.abs() < 1e-14 {
            break;
        }
        let sx = -(h11 * g0 - h01 * g1) / det;
        let sy = -(-h01 * g0 + h00 * g1) / det;
        let mut t = 1.0;
        let mut improved = false;
        for _ in 0..20 {
            let cand = [x[0] + t * sx, x[1] + t * sy];
            let cc = cost(cand);
            if cc <= c {
                x = cand;
                c = cc;
                improved = true;
                break;
            }
            t *= 0.5;
        }
        if !improved || (sx * sx + sy * sy).sqrt() * t < 1e-10 {
            break;
        }
    }
    (x[0].is_finite() && x[1].is_finite()).then_some(x)
}

/// Linearized least squares: subtracting the mean of the circle equations
/// |x − a_j|² = d_j² leaves a linear system in x.
fn linear_solution(anchors: &[(Point, f64)]) -> Option<Point> {
    let k = anchors.len() as f64;
    if anchors.len() < 3 {
        return None;
    }
    let (mut ax, mut ay, mut b) = (0.0, 0.0, 0.0);
    for (a, d) in anchors {
        ax += a[0];
        ay += a[1];
        b += d * d - (a[0] * a[0] + a[1] * a[1]);
    }
    let (ax, ay, b) = (ax / k, ay / k, b / k);
    let (mut m00, mut m01, mut m11, mut v0, mut v1) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (a, d) in anchors {
        // 2 (a_j − ā)·x = |a_j|² − d_j² + mean(d² − |a|²)
        let (r0, r1) = (2.0 * (a[0] - ax), 2.0 * (a[1] - ay));
        let rhs = (a[0] * a[0] + a[1] * a[1]) - d * d + b;
        m00 += r0 * r0;
        m01 += r0 * r1;
        m11 += r1 * r1;
        v0 += r0 * rhs;
        v1 += r1 * rhs;
    }
    let det = m00 * m11 - m01 * m01;
    if det.abs() <= 1e-12 * (m00 * m11).max(1e-300) {
        return None;
    }
    let x = [(m11 * v0 - m01 * v1) / det, (-m01 * v0 + m00 * v1) / det];
    (x[0].is_finite() && x[1].is_finite()).then_some(x)
}

/// The two bilateration candidates for a node at measured distances `d_o`,
/// `d_p` from the estimates `o`, `p`: (left of o→p, right of o→p). When the
/// circles do not meet (noise), both collapse onto the line o–p. `None` when
/// o and p coincide.
pub(crate) fn bilaterate(o: Point, p: Point, d_o: f64, d_p: f64) -> Option<(Point, Point)> {
    let (ux, uy) = (p[0] - o[0], p[1] - o[1]);
    let base = (ux * ux + uy * uy).sqrt();
    if base < 1e-12 {
        return None;
    }
    let (ux, uy) = (ux / base, uy / base);
    let (x, y) = crate::bilateration::local_coordinates(base, d_o, d_p);
    let left = [o[0] + x * ux - y * uy, o[1] + x * uy + y * ux];
    let right = [o[0] + x * ux + y * uy, o[1] + x * uy - y * ux];
    Some((left, right))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn full(points: &[Point], r: f64) -> Network {
        Network::from_positions(points, r, 0.0).unwrap()
    }

    #[test]
    fn trilateration_recovers_exact_positions() {
        let pts = [
            [0.0, 0.0],
            [10.0, 0.0],
            [4.0, 8.0],
            [6.0, 3.0],
            [12.0, 9.0],
            [-3.0, 5.0],
        ];
        let net = full(&pts, 100.0);
        let out = Tla
            .localize(&net, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        assert_eq!(out.localized(), 6);
        for (i, p) in pts.iter().enumerate() {
            let e = out.estimates[i].unwrap();
            assert!(
                (e[0] - p[0]).abs() < 1e-7 && (e[1] - p[1]).abs() < 1e-7,
                "{i}: {e:?}"
            );
        }
    }

    #[test]
    fn two_neighbours_are_not_enough() {
        let pts = [[0.0, 0.0], [10.0, 0.0], [4.0, 8.0], [20.0, 3.0]];
        // node 3 sees only 1 and ... nothing else within 11
        let net = full(&pts, 11.0);
        let out = Tla
            .localize(&net, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        assert_eq!(out.localized(), 3);
        assert!(out.estimates[3].is_none());
    }

    #[test]
    fn collinear_anchors_are_refused() {
        let a = [([0.0, 0.0], 1.0), ([1.0, 0.0], 1.0), ([2.0, 0.0], 1.0)];
        assert!(collinear(&a));
        let b = [([0.0, 0.0], 1.0), ([1.0, 0.0], 1.0), ([2.0, 0.1], 1.0)];
        assert!(!collinear(&b));
    }

    #[test]
    fn bad_triangle_is_an_error() {
        let pts = [[0.0, 0.0], [10.0, 0.0], [40.0, 8.0]];
        let net = full(&pts, 11.0);
        assert!(matches!(
            Tla.localize(&net, InitialTriangle::Given([0, 1, 2])),
            Err(MethodError::BadTriangle(_))
        ));
        assert!(matches!(
            Tla.localize(&net, InitialTriangle::Given([0, 1, 7])),
            Err(MethodError::UnknownNode { .. })
        ));
    }
}

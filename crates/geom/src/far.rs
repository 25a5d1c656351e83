//! The set every point of which is closer than `a` to every vertex of a
//! hull, `⋂_v D°(v, a)`, as an inner convex polygon: what
//! [`Region::within_reach`](crate::Region::within_reach) removes, since a
//! point there is closer than `a` to all of the region
//! (docs/geometry.md §9).

use std::f64::consts::PI;

use crate::arc::inscribed_step;
use crate::hull::convex_hull;

/// At most this many rays (sound at any count).
const MAX_RAYS: usize = 1024;

/// A convex, counter-clockwise polygon inside `⋂_{v ∈ hull} D°(v, a)`, or
/// `None` when none is found (removing nothing is always sound).
///
/// From the centre c of the hull's bounding box, each of N rays is followed
/// to the first circle of radius `a − m` (m: the margin) it leaves: that
/// point lies in every closed disk of radius `a − m`, hence (with the
/// rounding of its computation, a few ulps of the scale, far below m)
/// strictly inside every open disk of radius a. The hull of such points
/// lies in the convex intersection. `None` when c itself is not inside
/// (the intersection is then thin or empty).
pub(crate) fn near_all_inner(hull: &[[f64; 2]], a: f64, m: f64, tau: f64) -> Option<Vec<[f64; 2]>> {
    let r = a - m;
    if hull.is_empty() || r.is_nan() || r <= 0.0 || !r.is_finite() {
        return None;
    }
    let (lo, hi) = crate::planar::bbox(hull);
    let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    let reach = hull
        .iter()
        .map(|v| (c[0] - v[0]).hypot(c[1] - v[1]))
        .fold(0.0f64, f64::max);
    if reach >= r * (1.0 - 1e-9) {
        return None;
    }
    let n = ((2.0 * PI / inscribed_step(r, tau)).ceil() as usize).clamp(8, MAX_RAYS);
    let r2 = r * r;
    let points: Vec<[f64; 2]> = (0..n)
        .map(|k| {
            let t = 2.0 * PI * k as f64 / n as f64;
            let u = [t.cos(), t.sin()];
            // Exit of c + s u from D(v, r): s = −u·w + √((u·w)² − |w|² + r²), w = c − v.
            let exit = |v: &[f64; 2]| {
                let w = [c[0] - v[0], c[1] - v[1]];
                let uw = u[0] * w[0] + u[1] * w[1];
                let disc = uw * uw - (w[0] * w[0] + w[1] * w[1]) + r2;
                -uw + disc.max(0.0).sqrt()
            };
            // The least exit: the minimum of a set, the same number in any
            // order of comparison (four running minima vectorize).
            let mut acc = [f64::INFINITY; 4];
            let mut chunks = hull.chunks_exact(4);
            for four in &mut chunks {
                for (a, v) in acc.iter_mut().zip(four) {
                    let x = exit(v);
                    *a = if x < *a { x } else { *a };
                }
            }
            let least = chunks
                .remainder()
                .iter()
                .map(exit)
                .fold(acc[0].min(acc[1]).min(acc[2].min(acc[3])), f64::min);
            let s = least.max(0.0);
            [c[0] + s * u[0], c[1] + s * u[1]]
        })
        .collect();
    let poly = convex_hull(points);
    (poly.len() >= 3).then_some(poly)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clip::inside_convex;
    use crate::testing::uniform;

    #[test]
    fn every_point_inside_is_closer_than_a_to_every_vertex() {
        let mut next = uniform(9);
        let mut found = 0;
        for _ in 0..60 {
            let c = [40.0 * next() - 20.0, 40.0 * next()];
            let hull = convex_hull(
                (0..6)
                    .map(|_| [c[0] + 4.0 * next(), c[1] + 3.0 * next()])
                    .collect(),
            );
            let a = 1.0 + 20.0 * next();
            let Some(poly) = near_all_inner(&hull, a, 1e-9, 0.01) else {
                continue;
            };
            found += 1;
            let (lo, hi) = crate::planar::bbox(&poly);
            for _ in 0..400 {
                let z = [
                    lo[0] + (hi[0] - lo[0]) * next(),
                    lo[1] + (hi[1] - lo[1]) * next(),
                ];
                if inside_convex(&poly, z) {
                    for v in &hull {
                        assert!((z[0] - v[0]).hypot(z[1] - v[1]) < a, "{z:?} vs {v:?}");
                    }
                }
            }
            // Vertices on the boundary of the intersection (within τ).
            for p in &poly {
                let far = hull
                    .iter()
                    .map(|v| (p[0] - v[0]).hypot(p[1] - v[1]))
                    .fold(0.0f64, f64::max);
                assert!(far < a && far > a - 0.1, "{far} vs {a}");
            }
        }
        assert!(found > 20, "{found}");
        assert!(near_all_inner(&[[0.0, 0.0], [10.0, 0.0]], 4.0, 0.0, 0.01).is_none());
    }
}

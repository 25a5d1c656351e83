//! The outer Minkowski dilation of a convex polygon by a disk: half-planes
//! whose intersection contains `conv(hull) ⊕ disk(b)` grown by a margin, the part
//! of [`Region::within_reach`](crate::Region::within_reach) that bounds
//! how far a point can be from a region (docs/geometry.md §9).

use std::f64::consts::PI;

use crate::arc::circumscribed_step;
use crate::clip::HalfPlane;

/// At most this many support directions (the polygon is sound at any
/// count; the cap only bounds the work on degenerate tolerances).
const MAX_DIRECTIONS: usize = 1024;

/// The f64 rounding allowance, in units of f64's epsilon.
const U: f64 = f64::EPSILON;

/// Edge normals closer than this (radians) to a direction already taken
/// are dropped (a duplicate adds nothing).
const NORMAL_GAP: f64 = 1e-6;

/// Whether angle `t` is within `gap` of one of `sorted` (ascending), both
/// sides of the wrap at 2π counted: exactly what testing every angle
/// would say. Rounded subtraction is monotone, so `(t − l) mod 2π` is
/// least at the nearest angle below t or the largest one, and greatest at
/// the nearest above or the smallest: only those four can be nearest.
/// Every angle is in [0, 2π] (both callers reduce them).
fn near_sorted(sorted: &[f64], t: f64, gap: f64) -> bool {
    let Some(last) = sorted.len().checked_sub(1) else {
        return false;
    };
    let above = sorted.partition_point(|&l| l <= t);
    [above.wrapping_sub(1), above, 0, last]
        .into_iter()
        .filter(|&j| j <= last)
        .any(|j| {
            let d = wrap(t - sorted[j]);
            d < gap || 2.0 * PI - d < gap
        })
}

/// `x.rem_euclid(2π)` for x in [−2π, 2π], without the division: there the
/// remainder is x itself (exact), plus 2π when negative, which is what
/// `rem_euclid` computes. At x = ±2π the two differ (0 and 2π, or
/// 0 and −0), and both ends are within any gap > 0 of the wrap, so
/// [`near_sorted`] answers the same.
fn wrap(x: f64) -> f64 {
    if x < 0.0 { x + 2.0 * PI } else { x }
}

/// A shared table of unit vectors.
type Directions = std::rc::Rc<[[f64; 2]]>;

/// The unit vectors at angles `2πk/n`, k < n, computed as
/// `(cos t, sin t)` of `t = (2π/n)·k`, the same numbers
/// [`dilation_outer`] would compute each time: kept per n for the thread
/// (a localization builds thousands of dilations with the same few n).
fn spaced_directions(n: usize) -> Directions {
    thread_local! {
        static TABLES: std::cell::RefCell<Vec<Option<Directions>>> =
            const { std::cell::RefCell::new(Vec::new()) };
    }
    TABLES.with(|tables| {
        let mut tables = tables.borrow_mut();
        if tables.len() <= n {
            tables.resize(n + 1, None);
        }
        tables[n]
            .get_or_insert_with(|| {
                let delta = 2.0 * PI / n as f64;
                (0..n)
                    .map(|k| {
                        let t = delta * k as f64;
                        [t.cos(), t.sin()]
                    })
                    .collect()
            })
            .clone()
    })
}

/// `max_v u·v` over the (non-empty) hull: the maximum of a set, so the
/// same number in any order of comparison; four running maxima let the
/// compiler use vector instructions.
fn support_of(hull: &[[f64; 2]], u: [f64; 2]) -> f64 {
    let mut acc = [f64::NEG_INFINITY; 4];
    let mut chunks = hull.chunks_exact(4);
    for c in &mut chunks {
        for (a, v) in acc.iter_mut().zip(c) {
            let x = u[0] * v[0] + u[1] * v[1];
            *a = if x > *a { x } else { *a };
        }
    }
    let mut best = acc[0].max(acc[1]).max(acc[2].max(acc[3]));
    for v in chunks.remainder() {
        best = best.max(u[0] * v[0] + u[1] * v[1]);
    }
    best
}

/// Support half-planes whose intersection contains `conv(hull) ⊕ disk(b +
/// m)`: `{x : u·x ≤ max_v u·v + b + m + e}` over N equally spaced
/// directions u and the hull's edge normals, with N chosen so that their
/// intersection strays at most `tau` beyond the rounded corners (`(b +
/// m)(1/cos(π/N) − 1) ≤ τ`). Each half-plane holds the dilation by itself,
/// so their intersection does at any N and whatever the directions'
/// accuracy; `e` covers the rounding of the offsets and of the clip's own
/// side tests (docs/geometry.md §9). No vertex is computed: the meets of
/// nearly parallel support lines are ill-conditioned, and a polygon built
/// from them could cut off part of the dilation (fuzz finding 10). `None`
/// when `hull` is empty.
pub(crate) fn dilation_outer(
    hull: &[[f64; 2]],
    b: f64,
    m: f64,
    tau: f64,
    scale: f64,
) -> Option<Vec<HalfPlane>> {
    if hull.is_empty() || !b.is_finite() {
        return None;
    }
    let r = b + m;
    // The half-angle step of a circumscribed polygon of sagitta τ.
    let step = circumscribed_step(r, tau).min(PI / 4.0);
    let n = ((2.0 * PI / step).ceil() as usize).clamp(8, MAX_DIRECTIONS);
    let delta = 2.0 * PI / n as f64;
    // The normals of the hull's edges (both signs: an extra half-plane is
    // always sound), which make the flat sides exact, and the equally
    // spaced directions not within δ/8 of a normal. The angles taken are
    // also kept sorted, so that "near an angle taken" looks at four angles,
    // not all (the half-planes stay in the order they are taken).
    let mut kept: Vec<f64> = Vec::with_capacity(2 * hull.len());
    let mut normals: Vec<f64> = Vec::with_capacity(2 * hull.len());
    for k in 0..hull.len() {
        let (a, b) = (hull[k], hull[(k + 1) % hull.len()]);
        if a != b {
            let t = (b[1] - a[1]).atan2(b[0] - a[0]);
            for normal in [t - 0.5 * PI, t + 0.5 * PI] {
                let normal = normal.rem_euclid(2.0 * PI);
                if !near_sorted(&normals, normal, NORMAL_GAP) {
                    let at = normals.partition_point(|&l| l <= normal);
                    normals.insert(at, normal);
                    kept.push(normal);
                }
            }
        }
    }
    // Two spaced directions are δ apart (n ≥ 8, so also across the wrap),
    // far more than δ/8: only the normals can be near one.
    let mut dirs: Vec<[f64; 2]> = kept.iter().map(|t| [t.cos(), t.sin()]).collect();
    let table = spaced_directions(n);
    for (k, &u) in table.iter().enumerate() {
        let t = delta * k as f64;
        if !near_sorted(&normals, t, delta / 8.0) {
            dirs.push(u);
        }
    }
    let support: Vec<f64> = dirs.iter().map(|&u| support_of(hull, u)).collect();
    let h_max = support.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    // |u| = 1 ± 2U, so a point v + z of the dilation has u·(v + z) ≤
    // u·v + r(1 + 2U); each dot product (here and in the clip's side test
    // at a point of size ≤ scale) is off by at most 2U of its terms' size.
    let e = 8.0 * U * (h_max + scale + r) + 1e-12 * scale;
    Some(
        dirs.into_iter()
            .zip(support)
            .map(|(u, h)| (u, h + r + e))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bounds::point_segment_distance;
    use crate::clip::clip_to_halfplanes;
    use crate::testing::uniform;

    fn holds(planes: &[HalfPlane], z: [f64; 2]) -> bool {
        planes.iter().all(|&(u, h)| u[0] * z[0] + u[1] * z[1] <= h)
    }

    /// The four-angle test says what a scan of every angle says, near the
    /// wrap and on exact ties too.
    #[test]
    fn near_sorted_agrees_with_a_scan() {
        let mut next = uniform(11);
        for round in 0..300 {
            let count = round % 12;
            let mut angles: Vec<f64> = (0..count)
                .map(|k| match k % 4 {
                    0 => 2.0 * PI * next(),
                    1 => 2.0 * PI * (1.0 - 1e-9 * next()),
                    2 => 1e-9 * next(),
                    _ => 2.0 * PI,
                })
                .collect();
            angles.sort_unstable_by(f64::total_cmp);
            for _ in 0..50 {
                let t = match round % 3 {
                    0 => 2.0 * PI * next(),
                    1 => 1e-7 * next(),
                    _ => 2.0 * PI - 1e-7 * next(),
                };
                let gap = [1e-6, 1e-8, 0.1][round % 3];
                let scan = angles.iter().any(|&l| {
                    let d = (t - l).rem_euclid(2.0 * PI);
                    d < gap || 2.0 * PI - d < gap
                });
                assert_eq!(near_sorted(&angles, t, gap), scan, "{t} {gap} {angles:?}");
                for &l in &angles {
                    assert!(near_sorted(&angles, l, gap));
                }
            }
        }
    }

    #[test]
    fn holds_every_point_within_b_of_the_hull_and_little_more() {
        let mut next = uniform(5);
        for _ in 0..50 {
            let c = [40.0 * next() - 20.0, 40.0 * next()];
            let hull = crate::hull::convex_hull(
                (0..6)
                    .map(|_| [c[0] + 3.0 * next(), c[1] + 2.0 * next()])
                    .collect(),
            );
            let b = 0.5 + 20.0 * next();
            let tau = 0.01;
            let planes = dilation_outer(&hull, b, 0.0, tau, 40.0).unwrap();
            let big = 1e3;
            let square = [[-big, -big], [big, -big], [big, big], [-big, big]];
            let poly = clip_to_halfplanes(&square, &planes);
            for _ in 0..400 {
                // A point of the hull plus a vector of length ≤ b.
                let (s, t) = (next(), next());
                let v = [hull[0], hull[hull.len() / 2]];
                let base = [
                    v[0][0] + s * (v[1][0] - v[0][0]),
                    v[0][1] + s * (v[1][1] - v[0][1]),
                ];
                let (rho, th) = (b * next().sqrt(), 2.0 * PI * t);
                let z = [base[0] + rho * th.cos(), base[1] + rho * th.sin()];
                assert!(holds(&planes, z), "{z:?} outside");
            }
            // The vertices stray at most about τ beyond distance b (up to 2τ).
            for p in &poly {
                let d = (0..hull.len())
                    .map(|k| point_segment_distance(*p, hull[k], hull[(k + 1) % hull.len()]))
                    .fold(f64::INFINITY, f64::min);
                assert!(d <= b + 2.0 * tau + 1e-9, "{d} vs {b}");
            }
        }
        assert!(dilation_outer(&[], 1.0, 0.0, 0.01, 1.0).is_none());
    }
}

//! [`DistanceBounds`]: an interval certified to contain every distance
//! between two regions.

use serde::{Deserialize, Serialize};

/// Every |x − y| with x in one region and y in the other lies in
/// `[min, max]`.
///
/// ```
/// use afala_geom::DistanceBounds;
/// let b = DistanceBounds { min: 3.0, max: 9.0 };
/// assert!(b.meets(8.0, 12.0));
/// assert!(!b.meets(9.5, 12.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DistanceBounds {
    /// Lower bound on every distance (≤ the true least distance).
    pub min: f64,
    /// Upper bound on every distance (≥ the true greatest distance).
    pub max: f64,
}

impl DistanceBounds {
    /// True when `[min, max]` meets the closed interval `[lo, hi]`.
    pub fn meets(&self, lo: f64, hi: f64) -> bool {
        self.min <= hi && lo <= self.max
    }

    /// True when `value` lies in `[min, max]`.
    pub fn contains(&self, value: f64) -> bool {
        self.min <= value && value <= self.max
    }
}

use parry2d_f64::math::{Pose, Vector};
use parry2d_f64::query::details::distance_segment_segment;
use parry2d_f64::shape::Segment;

use crate::Region;

/// Allowance for f64 rounding in the distance computations themselves:
/// a distance between coordinates of magnitude ≤ scale is computed with
/// error of a few ulps of the scale.
const ROUNDING: f64 = 1e-12;

impl DistanceBounds {
    /// Certified bounds on `|x − y|` over `x ∈ a`, `y ∈ b`, where `a` and `b`
    /// contain the exact regions; `None` when either is empty.
    ///
    /// `max` is the largest distance between convex-hull vertices (a convex
    /// function on a polygon pair peaks at vertices), `min` is 0 when the
    /// polygons meet and otherwise the least boundary-to-boundary distance
    /// (parry2d-f64 segment queries). Both are then widened by a rounding
    /// allowance, so `min ≤` the true least and `max ≥` the true greatest
    /// distance between the exact regions.
    ///
    /// ```
    /// use afala_geom::{DistanceBounds, Region, Ring, Side, SweptRing, Tolerance};
    /// let eps = 0.1;
    /// let q = Region::new(&Ring::new([0.0, 0.0], 10.0, eps)?,
    ///     &SweptRing::new(12.0 - eps, 12.0 + eps, 10.0, eps)?, Side::Upper, Tolerance::default())?;
    /// let i = q.mirrored();
    /// let b = DistanceBounds::between(&q, &i).expect("both non-empty");
    /// // q ≈ (6, 8) and its mirror ≈ (6, −8): distance ≈ 16.
    /// assert!(b.min < 16.0 && 16.0 < b.max && b.max - b.min < 1.5);
    /// # Ok::<(), afala_geom::GeomError>(())
    /// ```
    pub fn between(a: &Region, b: &Region) -> Option<DistanceBounds> {
        if a.is_empty() || b.is_empty() {
            return None;
        }
        let slack = ROUNDING * a.scale().max(b.scale()).max(1.0);
        let mut max2: f64 = 0.0;
        for u in a.hull() {
            for v in b.hull() {
                max2 = max2.max((u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2));
            }
        }
        let max = max2.sqrt() + slack;
        let min = (min_distance(a, b, slack) - slack).max(0.0);
        Some(DistanceBounds { min, max })
    }
}

/// Least distance between the two polygon sets: 0 when they meet. Any
/// value `≤ slack` may come back as 0 (the caller subtracts `slack`).
fn min_distance(a: &Region, b: &Region, slack: f64) -> f64 {
    let (Some((amin, amax)), Some((bmin, bmax))) = (a.bounding_box(), b.bounding_box()) else {
        return f64::INFINITY;
    };
    let boxes_overlap =
        amin[0] <= bmax[0] && bmin[0] <= amax[0] && amin[1] <= bmax[1] && bmin[1] <= amax[1];
    // Any vertex pair bounds the minimum from above: start pruning from a
    // near pair found in linear time (a's vertex nearest b's box, b's
    // vertex nearest it, and back).
    let centre = [0.5 * (bmin[0] + bmax[0]), 0.5 * (bmin[1] + bmax[1])];
    let u = nearest_start(a.segments(), centre);
    let v = nearest_start(b.segments(), u);
    let u = nearest_start(a.segments(), v);
    let mut best = (u[0] - v[0]).hypot(u[1] - v[1]);
    // Only segments whose box comes closer than `best` to the other region's
    // box can hold the minimum.
    let near = |segs: &[Seg], lo: [f64; 2], hi: [f64; 2], best: f64| -> Vec<(Aabb, Seg)> {
        segs.iter()
            .filter_map(|s| {
                let b = seg_box(s);
                (box_distance2(b.0, b.1, lo, hi) < best * best).then_some((b, *s))
            })
            .collect()
    };
    let near_a = near(a.segments(), bmin, bmax, best);
    let near_b = near(b.segments(), amin, amax, best);
    let identity = Pose::IDENTITY;
    for ((lo_a, hi_a), sa) in &near_a {
        for ((lo_b, hi_b), sb) in &near_b {
            if box_distance2(*lo_a, *hi_a, *lo_b, *hi_b) >= best * best {
                continue;
            }
            let d = distance_segment_segment(
                &identity,
                &Segment::new(
                    Vector::new(sa[0][0], sa[0][1]),
                    Vector::new(sa[1][0], sa[1][1]),
                ),
                &Segment::new(
                    Vector::new(sb[0][0], sb[0][1]),
                    Vector::new(sb[1][0], sb[1][1]),
                ),
            );
            if d < best {
                best = d;
                if best <= 2.0 * slack {
                    return 0.0;
                }
            }
        }
    }
    // The boundaries do not meet (they are more than 2·slack apart). Then
    // every connected piece of one boundary lies wholly inside or wholly
    // outside the other region, and no boundary point of one lies on the
    // other's boundary: testing the interior of the other with the first
    // point of every chain of segments finds any piece inside it.
    if boxes_overlap && (inside_any(a, b) || inside_any(b, a)) {
        return 0.0;
    }
    best
}

/// The segment start nearest to `z` (`z` itself when there are none).
fn nearest_start(segs: &[Seg], z: [f64; 2]) -> [f64; 2] {
    let mut best = (f64::INFINITY, z);
    for s in segs {
        let d2 = (s[0][0] - z[0]).powi(2) + (s[0][1] - z[1]).powi(2);
        if d2 < best.0 {
            best = (d2, s[0]);
        }
    }
    best.1
}

/// True when the first point of some chain of `a`'s segments (a segment
/// that does not start where the previous one ended) lies inside `b`.
/// Every connected piece of `a`'s boundary holds such a point: the first
/// of its segments in list order either opens the list or follows a
/// segment of another piece, which cannot end on this one.
fn inside_any(a: &Region, b: &Region) -> bool {
    let Some((lo, hi)) = b.bounding_box() else {
        return false;
    };
    let segs = a.segments();
    (0..segs.len()).any(|k| {
        let p = segs[k][0];
        (k == 0 || segs[k - 1][1] != p)
            && p[0] >= lo[0]
            && p[0] <= hi[0]
            && p[1] >= lo[1]
            && p[1] <= hi[1]
            && b.contains_off_boundary(p)
    })
}

/// Squared distance between two axis-aligned boxes.
fn box_distance2(lo_a: [f64; 2], hi_a: [f64; 2], lo_b: [f64; 2], hi_b: [f64; 2]) -> f64 {
    let dx = (lo_b[0] - hi_a[0]).max(lo_a[0] - hi_b[0]).max(0.0);
    let dy = (lo_b[1] - hi_a[1]).max(lo_a[1] - hi_b[1]).max(0.0);
    dx * dx + dy * dy
}

/// A boundary segment.
type Seg = [[f64; 2]; 2];
/// An axis-aligned box `(min, max)`.
type Aabb = ([f64; 2], [f64; 2]);

fn seg_box(s: &Seg) -> Aabb {
    (
        [s[0][0].min(s[1][0]), s[0][1].min(s[1][1])],
        [s[0][0].max(s[1][0]), s[0][1].max(s[1][1])],
    )
}

/// Distance from `z` to the segment `p`–`q`.
pub(crate) fn point_segment_distance(z: [f64; 2], p: [f64; 2], q: [f64; 2]) -> f64 {
    let d = [q[0] - p[0], q[1] - p[1]];
    let len2 = d[0] * d[0] + d[1] * d[1];
    let t = if len2 > 0.0 {
        (((z[0] - p[0]) * d[0] + (z[1] - p[1]) * d[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (z[0] - p[0] - t * d[0]).hypot(z[1] - p[1] - t * d[1])
}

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

use crate::planar::{Aabb, disjoint, segment_box};
use crate::{Reach, Region};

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
        let slack = slack(a, b);
        let max = max_distance(a, b, slack);
        let min = (min_distance(a, b, slack) - slack).max(0.0);
        Some(DistanceBounds { min, max })
    }

    /// Whether some distance in [`DistanceBounds::between`]`(a, b)` could
    /// satisfy `reach` (false when either region is empty): the same
    /// answer as `between(a, b).is_some_and(|d| reach.meets(d.min, d.max))`,
    /// with the least distance, the costly half, computed only when the
    /// greatest does not settle it (never for an "at least" bound).
    ///
    /// ```
    /// use afala_geom::{Band, DistanceBounds, Reach, Region, Ring, Side, SweptRing, Tolerance};
    /// let eps = 0.1;
    /// let q = Region::new(&Ring::new([0.0, 0.0], 10.0, eps)?,
    ///     &SweptRing::new(12.0 - eps, 12.0 + eps, 10.0, eps)?, Side::Upper, Tolerance::default())?;
    /// let i = q.mirrored();
    /// // About 16 apart.
    /// assert!(DistanceBounds::meet(&q, &i, Reach::AtLeast(15.0)));
    /// assert!(!DistanceBounds::meet(&q, &i, Reach::AtLeast(18.0)));
    /// assert!(!DistanceBounds::meet(&q, &i, Reach::Band(Band::around(5.0, eps)?)));
    /// # Ok::<(), afala_geom::GeomError>(())
    /// ```
    pub fn meet(a: &Region, b: &Region, reach: Reach) -> bool {
        if a.is_empty() || b.is_empty() {
            return false;
        }
        let slack = slack(a, b);
        match reach {
            Reach::AtLeast(d) => reaches(a, b, slack, d),
            Reach::Band(band) => {
                reaches(a, b, slack, band.inner())
                    && (least(a, b, slack, band.outer()) - slack).max(0.0) <= band.outer()
            }
        }
    }
}

/// The rounding allowance of a pair of regions.
fn slack(a: &Region, b: &Region) -> f64 {
    ROUNDING * a.scale().max(b.scale()).max(1.0)
}

/// The largest distance between the hulls' vertices, widened by `slack`.
fn max_distance(a: &Region, b: &Region, slack: f64) -> f64 {
    let mut max2: f64 = 0.0;
    for u in a.hull() {
        for v in b.hull() {
            max2 = max2.max((u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2));
        }
    }
    max2.sqrt() + slack
}

/// `max_distance(a, b, slack) >= limit`, stopping at the first vertex pair
/// that settles it: the running maximum only grows, and `√· + slack` is
/// monotone in floating point, so the answer is the same bit for bit.
fn reaches(a: &Region, b: &Region, slack: f64, limit: f64) -> bool {
    let mut max2: f64 = 0.0;
    for u in a.hull() {
        for v in b.hull() {
            let d2 = (u[0] - v[0]).powi(2) + (u[1] - v[1]).powi(2);
            if d2 > max2 {
                max2 = d2;
                if max2.sqrt() + slack >= limit {
                    return true;
                }
            }
        }
    }
    max2.sqrt() + slack >= limit
}

/// Least distance between the two polygon sets: 0 when they meet. Any
/// value `≤ slack` may come back as 0 (the caller subtracts `slack`).
fn min_distance(a: &Region, b: &Region, slack: f64) -> f64 {
    least(a, b, slack, f64::NEG_INFINITY)
}

/// [`min_distance`], or, once `(d − slack).max(0) ≤ limit` is settled for
/// the least distance d, any value that settles it the same way: a
/// running best at or below the limit is returned at once (the least
/// is no larger), and segments too far apart to come within the limit
/// are skipped (their distance exceeds it whatever the rounding). With
/// `limit = −∞` nothing is settled early: the least distance itself.
fn least(a: &Region, b: &Region, slack: f64, limit: f64) -> f64 {
    let (Some((amin, amax)), Some((bmin, bmax))) = (a.bounding_box(), b.bounding_box()) else {
        return f64::INFINITY;
    };
    let boxes_overlap = !disjoint((amin, amax), (bmin, bmax));
    // Any vertex pair bounds the minimum from above: start pruning from a
    // near pair found in linear time (a's vertex nearest b's box, b's
    // vertex nearest it, and back).
    let centre = [0.5 * (bmin[0] + bmax[0]), 0.5 * (bmin[1] + bmax[1])];
    let u = nearest_start(a.segments(), centre);
    let v = nearest_start(b.segments(), u);
    let u = nearest_start(a.segments(), v);
    let mut best = (u[0] - v[0]).hypot(u[1] - v[1]);
    let settled = |best: f64| (best - slack).max(0.0) <= limit;
    if settled(best) {
        return best;
    }
    // Beyond this no pair can settle the limit nor come within 2·slack
    // (the 10⁻⁹ covers the rounding of box and segment distances).
    let reach = if limit.is_finite() {
        (limit + slack).max(2.0 * slack) * (1.0 + 1e-9)
    } else {
        f64::INFINITY
    };
    // Only segments whose box comes closer than `best` to the other region's
    // box can hold the minimum.
    let near = |segs: &[Seg], lo: [f64; 2], hi: [f64; 2], best: f64| -> Vec<(Aabb, Seg)> {
        let best = best.min(reach);
        segs.iter()
            .filter_map(|s| {
                let b = segment_box(s[0], s[1]);
                (box_distance2(b.0, b.1, lo, hi) < best * best).then_some((b, *s))
            })
            .collect()
    };
    let near_a = near(a.segments(), bmin, bmax, best);
    let near_b = near(b.segments(), amin, amax, best);
    let identity = Pose::IDENTITY;
    for ((lo_a, hi_a), sa) in &near_a {
        for ((lo_b, hi_b), sb) in &near_b {
            let cap = best.min(reach);
            if box_distance2(*lo_a, *hi_a, *lo_b, *hi_b) >= cap * cap {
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
                if settled(best) {
                    return best;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Side;
    use crate::testing::{Exact, configurations};

    /// Least and greatest distance over all pairs of sampled exact points.
    fn sampled_extremes(a: &[[f64; 2]], b: &[[f64; 2]]) -> (f64, f64) {
        let mut out = (f64::INFINITY, 0.0f64);
        for u in a {
            for v in b {
                let d = (u[0] - v[0]).hypot(u[1] - v[1]);
                out = (out.0.min(d), out.1.max(d));
            }
        }
        out
    }

    #[test]
    fn bounds_enclose_sampled_distances() {
        let all = configurations();
        for (k, a) in all.iter().enumerate() {
            // Each region against the next one on both sides of the axis,
            // and against itself.
            let b = &all[(k + 1) % all.len()];
            let b_other = Exact {
                side: b.side.opposite(),
                ..*b
            };
            for other in [a, b, &b_other] {
                let (ra, rb) = (a.region(), other.region());
                let bounds = DistanceBounds::between(&ra, &rb).expect("both feasible");
                let (lo, hi) = sampled_extremes(&a.samples(8), &other.samples(8));
                assert!(
                    bounds.min <= lo,
                    "{a:?} vs {other:?}: {bounds:?} above {lo}"
                );
                assert!(
                    bounds.max >= hi,
                    "{a:?} vs {other:?}: {bounds:?} below {hi}"
                );
                assert!(bounds.min >= 0.0 && bounds.min <= bounds.max);
            }
        }
    }

    /// `meet` stops early but answers as `between` does, for thresholds
    /// at, just inside and just outside both bounds, on plain regions and
    /// on cut ones (with holes).
    #[test]
    fn meet_answers_as_between_at_every_threshold() {
        use crate::{Band, Tolerance};
        let all = configurations();
        let mut regions: Vec<Region> = all.iter().map(|e| e.region()).collect();
        for (k, e) in all.iter().enumerate() {
            let (r, g) = (e.region(), all[(k + 2) % all.len()].region());
            let d = DistanceBounds::between(&r, &g).unwrap();
            let far = Reach::AtLeast(0.5 * (d.min + d.max));
            regions.push(r.within_reach(&g, far, Tolerance::default(), e.width()));
        }
        regions.retain(|r| !r.is_empty());
        let (mut checked, mut met) = (0, 0);
        for (k, a) in regions.iter().enumerate() {
            for b in [
                &regions[(k + 1) % regions.len()],
                &regions[(k + 7) % regions.len()].mirrored(),
            ] {
                let d = DistanceBounds::between(a, b).unwrap();
                let mut ts = vec![0.0, 0.5 * (d.min + d.max), 2.0 * d.max];
                for t in [d.min, d.max] {
                    ts.extend([t, t.next_up(), t.next_down().max(0.0), 1.001 * t, 0.999 * t]);
                }
                for &lo in &ts {
                    assert_eq!(DistanceBounds::meet(a, b, Reach::AtLeast(lo)), d.max >= lo);
                    for &hi in ts.iter().filter(|&&hi| hi >= lo) {
                        let band = Band::between(lo, hi).unwrap();
                        let want = d.meets(lo, hi);
                        assert_eq!(
                            DistanceBounds::meet(a, b, Reach::Band(band)),
                            want,
                            "{d:?} [{lo}, {hi}]"
                        );
                        checked += 1;
                        met += want as usize;
                    }
                }
            }
        }
        // Both answers occur often.
        assert!(
            met > checked / 10 && met + checked / 10 < checked,
            "{met} of {checked}"
        );
    }

    #[test]
    fn a_region_meets_itself() {
        for e in configurations() {
            let r = e.region();
            let b = DistanceBounds::between(&r, &r).unwrap();
            assert_eq!(b.min, 0.0, "{e:?}");
            assert!(b.max > 0.0);
        }
    }

    #[test]
    fn bounds_are_symmetric_and_mirror_invariant() {
        let (a, b) = (
            Exact::new(0.2, 20.1, 18.0, 15.2, Side::Upper).region(),
            Exact::new(0.2, 20.1, 17.3, 12.0, Side::Lower).region(),
        );
        let ab = DistanceBounds::between(&a, &b).unwrap();
        let ba = DistanceBounds::between(&b, &a).unwrap();
        let mirrored = DistanceBounds::between(&a.mirrored(), &b.mirrored()).unwrap();
        for other in [ba, mirrored] {
            assert!((ab.min - other.min).abs() < 1e-9 && (ab.max - other.max).abs() < 1e-9);
        }
    }

    /// A wide region around a point and a thin one around the same point:
    /// their boundaries do not meet, yet the thin one lies inside the wide
    /// one, so the least distance is 0.
    #[test]
    fn nested_regions_are_at_distance_zero() {
        let z = [12.0, 9.0];
        let wide = Exact::around(1.0, 20.0, z).region();
        let thin = Exact::around(0.01, 20.0, z).region();
        for (a, b) in [(&wide, &thin), (&thin, &wide)] {
            let bounds = DistanceBounds::between(a, b).unwrap();
            assert_eq!(bounds.min, 0.0);
        }
    }

    #[test]
    fn degenerate_inputs() {
        let feasible = Exact::new(0.2, 20.1, 18.0, 15.2, Side::Upper).region();
        let empty = Exact::new(0.2, 20.1, 3.0, 3.0, Side::Upper).region();
        assert!(empty.is_empty());
        assert_eq!(DistanceBounds::between(&feasible, &empty), None);
        assert_eq!(DistanceBounds::between(&empty, &feasible), None);
        assert_eq!(
            DistanceBounds::between(&Region::empty(), &Region::empty()),
            None
        );
        // ε = 0: point boxes, the bounds pinch the true distance.
        let bilaterate = |a: f64, b: f64| {
            let x = (a * a - b * b + 400.0) / 40.0;
            [x, (a * a - x * x).sqrt()]
        };
        let (p, q) = (bilaterate(13.0, 11.0), bilaterate(15.0, 9.0));
        let truth = (p[0] - q[0]).hypot(p[1] + q[1]);
        let b = DistanceBounds::between(
            &Exact::new(0.0, 20.0, 13.0, 11.0, Side::Upper).region(),
            &Exact::new(0.0, 20.0, 15.0, 9.0, Side::Lower).region(),
        )
        .unwrap();
        assert!(
            b.contains(truth) && b.max - b.min < 1e-6,
            "{b:?} vs {truth}"
        );
        // A point on line o–p belongs to both sides: distance 0 across it.
        let on_axis = Exact::new(0.0, 20.0, 12.0, 8.0, Side::Upper).region();
        let b = DistanceBounds::between(&on_axis, &on_axis.mirrored()).unwrap();
        assert_eq!(b.min, 0.0);
        // √ of the rounding allowance on y²: about 10⁻⁶ here.
        assert!(b.max < 1e-5, "{b:?}");
    }

    #[test]
    fn interval_tests_are_closed() {
        let b = DistanceBounds { min: 3.0, max: 9.0 };
        assert!(b.meets(9.0, 12.0) && b.meets(0.0, 3.0) && b.meets(4.0, 5.0));
        assert!(!b.meets(9.0 + 1e-12, 12.0) && !b.meets(0.0, 3.0 - 1e-12));
        assert!(b.contains(3.0) && b.contains(9.0) && !b.contains(9.5));
    }

    #[test]
    fn distances_to_segments_and_boxes() {
        let (p, q) = ([0.0, 0.0], [4.0, 0.0]);
        assert_eq!(point_segment_distance([2.0, 3.0], p, q), 3.0);
        assert_eq!(point_segment_distance([7.0, 4.0], p, q), 5.0);
        assert_eq!(point_segment_distance([-3.0, -4.0], p, q), 5.0);
        // A degenerate segment is its point.
        assert_eq!(point_segment_distance([3.0, 4.0], p, p), 5.0);
        let unit = ([0.0, 0.0], [1.0, 1.0]);
        assert_eq!(box_distance2(unit.0, unit.1, [0.5, 0.5], [3.0, 3.0]), 0.0);
        assert_eq!(box_distance2(unit.0, unit.1, [4.0, 5.0], [6.0, 6.0]), 25.0);
        assert_eq!(box_distance2([4.0, 5.0], [6.0, 6.0], unit.0, unit.1), 25.0);
    }
}

//! The planar primitives that clipping, region building and the distance
//! queries share: the orientation determinant and axis-aligned boxes.
//!
//! One home each, so every caller rounds the same way: a box computed here
//! for a segment is bit-identical wherever it is computed.

/// An axis-aligned box `(min, max)`.
pub(crate) type Aabb = ([f64; 2], [f64; 2]);

/// Twice the signed area of the triangle `o, a, b`: positive when
/// `o → a → b` turns counter-clockwise, zero when collinear.
pub(crate) fn cross(o: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// The bounding box of `points`; `([∞, ∞], [−∞, −∞])` when there are none
/// (a box every other box is disjoint from).
pub(crate) fn bbox<'a>(points: impl IntoIterator<Item = &'a [f64; 2]>) -> Aabb {
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for p in points {
        for k in 0..2 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    (min, max)
}

/// The bounding box of the segment `p`–`q`.
pub(crate) fn segment_box(p: [f64; 2], q: [f64; 2]) -> Aabb {
    (
        [p[0].min(q[0]), p[1].min(q[1])],
        [p[0].max(q[0]), p[1].max(q[1])],
    )
}

/// True when the closed boxes `a` and `b` have no point in common.
pub(crate) fn disjoint(a: Aabb, b: Aabb) -> bool {
    a.1[0] < b.0[0] || a.0[0] > b.1[0] || a.1[1] < b.0[1] || a.0[1] > b.1[1]
}

/// The point at distance `rho` from the origin and `t` from `(x, 0)` in the
/// closed upper half-plane (`lower`: its mirror image), or `None` when no
/// such point exists or `rho` or `x` is 0. The samplers of the exact
/// regions (tests, the tightness example, the verification crate) place
/// their points with it.
///
/// ```
/// use afala_geom::apex;
/// let z = apex(5.0, 5.0, 6.0, false).unwrap();
/// assert!((z[0].hypot(z[1]) - 5.0).abs() < 1e-12);
/// assert!(((z[0] - 5.0).hypot(z[1]) - 6.0).abs() < 1e-12);
/// assert!(z[1] > 0.0);
/// assert_eq!(apex(1.0, 10.0, 1.0, false), None); // too far apart
/// ```
pub fn apex(rho: f64, x: f64, t: f64, lower: bool) -> Option<[f64; 2]> {
    if rho == 0.0 || x == 0.0 {
        return None;
    }
    let f = (rho * rho + x * x - t * t) / (2.0 * rho * x);
    if !(-1.0..=1.0).contains(&f) {
        return None;
    }
    let th = f.acos();
    let y = rho * th.sin();
    Some([rho * th.cos(), if lower { -y } else { y }])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cross_is_the_orientation() {
        let (o, a) = ([0.0, 0.0], [1.0, 0.0]);
        assert_eq!(cross(o, a, [0.0, 1.0]), 1.0);
        assert_eq!(cross(o, a, [0.0, -2.0]), -2.0);
        assert_eq!(cross(o, a, [5.0, 0.0]), 0.0);
    }

    #[test]
    fn bbox_holds_every_point() {
        let pts = [[1.0, -2.0], [-3.0, 4.0], [0.5, 0.5]];
        assert_eq!(bbox(&pts), ([-3.0, -2.0], [1.0, 4.0]));
        let (min, max) = bbox(&[]);
        assert!(min[0] > max[0] && min[1] > max[1]);
        assert!(disjoint((min, max), ([0.0, 0.0], [1.0, 1.0])));
    }

    #[test]
    fn closed_boxes_that_touch_are_not_disjoint() {
        let unit = ([0.0, 0.0], [1.0, 1.0]);
        assert!(!disjoint(unit, ([1.0, 1.0], [2.0, 2.0])));
        assert!(disjoint(unit, ([1.0 + 1e-12, 0.0], [2.0, 1.0])));
        assert!(disjoint(unit, ([0.0, -2.0], [1.0, -1e-300])));
        assert_eq!(
            segment_box([2.0, -1.0], [-1.0, 3.0]),
            ([-1.0, -1.0], [2.0, 3.0])
        );
    }
}

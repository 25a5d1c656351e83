//! Bilateration: a node's position in the local frame of a reference
//! (o, p) from its two distances, mapped into the network frame through the
//! estimates ô, p̂ and the decided side, and kept on that side.
//!
//! The one home of the bilateration formula and of the side margin. It
//! reads points only (no network, no provenance), so the criteria, the
//! triangle rule, the localizer and the estimation all use it without a
//! module cycle. Estimates never feed back into decisions (those use
//! measured distances only); they only place a node once its side is
//! certified. What this module guarantees is the *side*: the estimate of
//! `i` lies strictly on the side of line ô–p̂ that the verdict names
//! relative to q̂, at least [`side_margin`] away from the line, so the
//! estimated orientation product of docs/design.md §1 equals the certified
//! true one.
//!
//! ```
//! use afala_core::bilateration::{local_coordinates, place};
//! use afala_core::point::orient;
//! // o = (0,0), p = (10,0); i at distance 5√2 from both: (5, ±5).
//! let (x, y) = local_coordinates(10.0, 50f64.sqrt(), 50f64.sqrt());
//! assert!((x - 5.0).abs() < 1e-12 && (y - 5.0).abs() < 1e-9);
//! // The same triangle in a rotated network frame, on the negative side.
//! let (o, p) = ([1.0, 1.0], [1.0, 11.0]);
//! let i = place(o, p, -1.0, x, y);
//! assert!(orient(o, p, i) < 0.0);
//! assert!((i[0] - 6.0).abs() < 1e-9 && (i[1] - 6.0).abs() < 1e-9);
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::point::{Point, orient};

/// Local coordinates of `i` from d̂_op, d̂_oi, d̂_pi in the frame o = origin,
/// p on +x: `x = (d̂_oi² − d̂_pi² + d̂_op²) / (2 d̂_op)` and
/// `y = √max(0, d̂_oi² − x²) ≥ 0` (the side is chosen by the caller).
/// Requires `op > 0`.
pub fn local_coordinates(op: f64, oi: f64, pi: f64) -> (f64, f64) {
    let (x, y2) = apex(op, oi, pi);
    (x, y2.max(0.0).sqrt())
}

/// The upper intersection of the circles |z| = `a` and |z − (op, 0)| = `b`
/// (the nominal point of bilateration), or `None` when they do not meet.
///
/// ```
/// use afala_core::bilateration::circle_intersection;
/// assert_eq!(circle_intersection(5.0, 3.0, 4.0), Some((1.8, 2.4)));
/// assert_eq!(circle_intersection(10.0, 3.0, 4.0), None); // too far apart
/// ```
pub fn circle_intersection(op: f64, a: f64, b: f64) -> Option<(f64, f64)> {
    let (x, y2) = apex(op, a, b);
    (y2 >= 0.0).then(|| (x, y2.sqrt()))
}

/// The apex of the triangle with base `op` on the x-axis and sides `a` (from
/// o) and `b` (from p): its x and y². The one home of the bilateration
/// formula.
fn apex(op: f64, a: f64, b: f64) -> (f64, f64) {
    let x = (a * a - b * b + op * op) / (2.0 * op);
    (x, a * a - x * x)
}

/// The least distance from line ô–p̂ at which a placed estimate is kept,
/// relative to the configuration's length `scale`: `1e-9 · scale`. Below it
/// the sign of the orientation could be lost to rounding.
pub fn side_margin(scale: f64) -> f64 {
    1e-9 * scale.max(f64::MIN_POSITIVE)
}

/// Maps local coordinates `(x, |y|)` into the network frame: `ô + x·u +
/// side·|y|·v`, where `u` is the unit vector from `ô` to `p̂`, `v` is `u`
/// turned a quarter to the left, and `side` is `+1` (left of ô → p̂) or
/// `−1`. The result is kept at least [`side_margin`] from the line on the
/// requested side, even when `y` is 0 (tangent circles).
///
/// `o` and `p` must differ.
pub fn place(o: Point, p: Point, side: f64, x: f64, y: f64) -> Point {
    let (dx, dy) = (p[0] - o[0], p[1] - o[1]);
    let len = dx.hypot(dy);
    let (ux, uy) = (dx / len, dy / len);
    let (vx, vy) = (-uy, ux);
    let s = if side < 0.0 { -1.0 } else { 1.0 };
    let scale = len + x.abs() + y.abs();
    let margin = side_margin(scale);
    let mut h = y.abs().max(2.0 * margin);
    loop {
        let z = [o[0] + x * ux + s * h * vx, o[1] + x * uy + s * h * vy];
        // Distance of z from the line, with the sign of its side.
        if s * orient(o, p, z) / len >= margin || !h.is_finite() {
            return z;
        }
        h *= 2.0;
    }
}

/// The scale of [`side_margin`] for `z` against the reference ô, p̂, q̂:
/// `|p̂ − ô| + |q̂ − ô| + |z − ô|`.
pub(crate) fn side_scale([o, p, q]: [Point; 3], z: Point) -> f64 {
    norm(o, p) + norm(q, o) + norm(z, o)
}

/// |a − b| by the square root (not `hypot`:
/// [`side_holds`](crate::estimate::side_holds) runs for every node after
/// every solve step).
pub(crate) fn norm(a: Point, b: Point) -> f64 {
    ((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1])).sqrt()
}

/// Whether `z` is on side `side` (+1: left of ô → p̂, −1: right) of line
/// ô–p̂ by at least [`side_margin`] at the scale of the reference and `z`:
/// the test [`side_holds`](crate::estimate::side_holds) applies to a
/// placed node, for a point not yet placed.
///
/// ```
/// use afala_core::bilateration::on_side;
/// let reference = [[0.0, 0.0], [10.0, 0.0], [5.0, 3.0]];
/// assert!(on_side(reference, 1.0, [4.0, 2.0]));
/// assert!(!on_side(reference, -1.0, [4.0, 2.0]));
/// assert!(!on_side(reference, 1.0, [4.0, 0.0]));
/// ```
pub fn on_side(reference: [Point; 3], side: f64, z: Point) -> bool {
    let [o, p, _] = reference;
    let len = norm(o, p);
    let s = if side < 0.0 { -1.0 } else { 1.0 };
    len > 0.0 && s * orient(o, p, z) / len >= side_margin(side_scale(reference, z))
}

/// `z` moved away from line ô–p̂, perpendicular to it and just far enough,
/// onto side `side` by the margin of [`on_side`] (unchanged when it is
/// there already, or when the base is degenerate). A bilateration of
/// tangent circles puts a node on the line itself, within rounding, and
/// [`place`]'s margin is measured without q̂; this is what makes a newly
/// placed node pass [`side_holds`](crate::estimate::side_holds). The
/// move is of the order of 10⁻⁹ of the configuration.
///
/// ```
/// use afala_core::bilateration::{on_side, onto_side};
/// let reference = [[0.0, 0.0], [10.0, 0.0], [5.0, 30.0]];
/// let z = onto_side(reference, -1.0, [4.0, 1e-12]);
/// assert!(on_side(reference, -1.0, z) && (z[1] + 1e-12).abs() < 1e-6);
/// assert_eq!(onto_side(reference, 1.0, [4.0, 2.0]), [4.0, 2.0]);
/// ```
pub fn onto_side(reference: [Point; 3], side: f64, z: Point) -> Point {
    let [o, p, _] = reference;
    let len = norm(o, p);
    if on_side(reference, side, z) || !(len > 0.0 && len.is_finite()) {
        return z;
    }
    let s = if side < 0.0 { -1.0 } else { 1.0 };
    let (ux, uy) = ((p[0] - o[0]) / len, (p[1] - o[1]) / len);
    let (vx, vy) = (-s * uy, s * ux);
    // The signed distance of z from the line on the wanted side, and a
    // step that doubles until the margin is met.
    let d = s * orient(o, p, z) / len;
    let mut h = side_margin(side_scale(reference, z)).max(f64::MIN_POSITIVE);
    for _ in 0..64 {
        let lift = h - d;
        let w = [z[0] + lift * vx, z[1] + lift * vy];
        if on_side(reference, side, w) {
            return w;
        }
        h *= 2.0;
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_circles_still_land_off_the_line() {
        let (x, y) = local_coordinates(10.0, 4.0, 6.0);
        assert_eq!((x, y), (4.0, 0.0));
        for side in [1.0, -1.0] {
            let z = place([0.0, 0.0], [10.0, 0.0], side, x, y);
            assert!(side * orient([0.0, 0.0], [10.0, 0.0], z) > 0.0);
        }
        // Far from the origin, where absolute rounding is larger.
        let (o, p) = ([1e6, 1e6], [1e6 + 3.0, 1e6 + 4.0]);
        let z = place(o, p, -1.0, 2.0, 0.0);
        assert!(orient(o, p, z) < 0.0);
    }
}

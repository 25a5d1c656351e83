//! The plane: points, distances, orientation and reflection.
//!
//! One home for these, used by every other module (the localizer, the
//! methods, the simulator and the verification crate).
//!
//! ```
//! use afala_core::point::{dist, orient};
//! let (o, p) = ([0.0, 0.0], [4.0, 0.0]);
//! assert_eq!(dist(o, [3.0, 4.0]), 5.0);
//! assert!(orient(o, p, [1.0, 1.0]) > 0.0); // left of o → p
//! assert!(orient(o, p, [1.0, -1.0]) < 0.0);
//! ```

/// A position in the plane.
pub type Point = [f64; 2];

/// Euclidean distance (`hypot`: no overflow for any finite input).
pub fn dist(a: Point, b: Point) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Twice the signed area of triangle (a, b, c): positive when c is to the
/// left of the directed line a → b. The side of a node relative to a
/// reference line (docs/design.md §1) is the sign of this.
pub fn orient(a: Point, b: Point, c: Point) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// `x` reflected across the line through `a` and `b` (`a ≠ b`): the mirror
/// image a flip would put a node at, used to build flipped
/// configurations in tests and diagnostics. Non-finite when `a = b`.
///
/// ```
/// use afala_core::point::{orient, reflect};
/// let (a, b) = ([0.0, 0.0], [4.0, 0.0]);
/// assert_eq!(reflect([1.0, 2.0], a, b), [1.0, -2.0]);
/// assert!(orient(a, b, reflect([3.0, 1.0], a, b)) < 0.0);
/// ```
pub fn reflect(x: Point, a: Point, b: Point) -> Point {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let t = ((x[0] - a[0]) * dx + (x[1] - a[1]) * dy) / (dx * dx + dy * dy);
    let foot = [a[0] + t * dx, a[1] + t * dy];
    [2.0 * foot[0] - x[0], 2.0 * foot[1] - x[1]]
}

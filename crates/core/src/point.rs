//! The plane: points, distances and orientation.
//!
//! One home for these three, used by every other module (the localizer, the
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

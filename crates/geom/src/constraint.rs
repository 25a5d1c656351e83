//! [`Reach`]: what one measurement says about the distance from a node to
//! a point of a region, the constraint a region imposes on its neighbours.

use crate::Band;

/// The distances a node x may have to *some* point y of a region
/// (the true position of the other node): within a measured band, or at
/// least a lower bound (two nodes that are not linked, Theorem 1's D).
///
/// [`Region::within_reach`](crate::Region::within_reach) keeps the part of
/// a region that satisfies it (an outer approximation of
/// `{x : ∃ y ∈ from, |x − y| ∈ band}` or `{x : maxdist(x, from) ≥ D}`).
///
/// ```
/// use afala_geom::{Band, Reach};
/// let linked = Reach::Band(Band::around(12.0, 0.5)?);
/// assert!(linked.admits(12.4) && !linked.admits(11.0));
/// let apart = Reach::AtLeast(20.0);
/// assert!(apart.admits(25.0) && !apart.admits(19.0));
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reach {
    /// The distance lies in the band (a measured link).
    Band(Band),
    /// The distance is at least this (no link: out of range).
    AtLeast(f64),
}

impl Reach {
    /// True when the distance `r` satisfies the constraint.
    pub fn admits(&self, r: f64) -> bool {
        match *self {
            Reach::Band(b) => b.admits(r),
            Reach::AtLeast(d) => r >= d,
        }
    }

    /// The least distance allowed (0 when the constraint allows 0).
    pub fn inner(&self) -> f64 {
        match *self {
            Reach::Band(b) => b.inner(),
            Reach::AtLeast(d) => d.max(0.0),
        }
    }

    /// The greatest distance allowed, `None` when unbounded.
    pub fn outer(&self) -> Option<f64> {
        match *self {
            Reach::Band(b) => Some(b.outer()),
            Reach::AtLeast(_) => None,
        }
    }

    /// Whether distances anywhere in `[min, max]` could satisfy it: false
    /// only when certain that none does.
    pub fn meets(&self, min: f64, max: f64) -> bool {
        match *self {
            Reach::Band(b) => min <= b.outer() && b.inner() <= max,
            Reach::AtLeast(d) => max >= d,
        }
    }
}

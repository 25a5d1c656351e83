//! [`Band`]: the distances one measurement allows.

use crate::error::{GeomError, non_negative};

/// A measured distance `d` with error bound ε: the true distance lies in
/// `[max(0, d − ε), d + ε]`. [`Ring`](crate::Ring) and
/// [`SweptRing`](crate::SweptRing) are both built from one; its ends are
/// their radii.
///
/// ```
/// use afala_geom::Ring;
/// let band = Ring::new([0.0, 0.0], 10.0, 0.5)?.band();
/// assert_eq!((band.distance(), band.eps()), (10.0, 0.5));
/// assert_eq!((band.inner(), band.outer()), (9.5, 10.5));
/// assert!(band.admits(10.5) && !band.admits(9.4));
/// // A distance below ε: the band reaches 0.
/// assert_eq!(Ring::new([0.0, 0.0], 0.2, 0.5)?.band().inner(), 0.0);
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    distance: f64,
    eps: f64,
}

impl Band {
    /// A band for `distance` (named `what` in errors) and `eps`.
    pub(crate) fn new(what: &'static str, distance: f64, eps: f64) -> Result<Self, GeomError> {
        non_negative(what, distance)?;
        non_negative("eps", eps)?;
        Ok(Self { distance, eps })
    }

    /// The measured distance.
    pub fn distance(&self) -> f64 {
        self.distance
    }

    /// The error bound ε.
    pub fn eps(&self) -> f64 {
        self.eps
    }

    /// The least distance allowed, `max(0, d − ε)`.
    pub fn inner(&self) -> f64 {
        (self.distance - self.eps).max(0.0)
    }

    /// The greatest distance allowed, `d + ε`.
    pub fn outer(&self) -> f64 {
        self.distance + self.eps
    }

    /// True when `r` lies in `[inner, outer]`.
    pub fn admits(&self, r: f64) -> bool {
        self.inner() <= r && r <= self.outer()
    }
}

//! [`Ring`]: the set of points whose distance to a centre lies in one
//! measurement's [`Band`].

use crate::band::Band;
use crate::error::{GeomError, finite};

/// `Ring(c, [lo, hi]) = { z : lo ≤ |z − c| ≤ hi }`: where a node can be when
/// its distance to a node at `c` is known to lie in `[lo, hi]` — for a
/// reading `d` within ±ε, `[max(0, d − ε), d + ε]`.
///
/// ```
/// use afala_geom::{Band, Ring};
/// let ring = Ring::new([0.0, 0.0], 10.0, 0.5)?;
/// assert_eq!((ring.band().inner(), ring.band().outer()), (9.5, 10.5));
/// assert!(ring.contains([0.0, 10.2]));
/// assert!(!ring.contains([0.0, 9.0]));
/// // The same ring from an interval, and an asymmetric one.
/// assert!(Ring::with_band([0.0, 0.0], Band::between(9.5, 10.5)?)?.contains([0.0, 10.2]));
/// let long = Ring::with_band([0.0, 0.0], Band::between(8.0, 10.5)?)?;
/// assert!(long.contains([0.0, 9.0]));
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ring {
    center: [f64; 2],
    band: Band,
}

impl Ring {
    /// A ring around `center` for measured distance `distance` and bound `eps`.
    ///
    /// # Errors
    /// [`GeomError`] when a value is not finite or `distance`/`eps` is negative.
    pub fn new(center: [f64; 2], distance: f64, eps: f64) -> Result<Self, GeomError> {
        Self::with_band(center, Band::reading("ring distance", distance, eps)?)
    }

    /// A ring around `center` whose radii are `band`'s ends.
    ///
    /// # Errors
    /// [`GeomError`] when a coordinate of `center` is not finite.
    pub fn with_band(center: [f64; 2], band: Band) -> Result<Self, GeomError> {
        finite("ring centre x", center[0])?;
        finite("ring centre y", center[1])?;
        Ok(Self { center, band })
    }

    /// The centre.
    pub fn center(&self) -> [f64; 2] {
        self.center
    }

    /// The distances from the centre the ring allows: its radii.
    pub fn band(&self) -> Band {
        self.band
    }

    /// Exact membership (closed ring).
    pub fn contains(&self, z: [f64; 2]) -> bool {
        let r = (z[0] - self.center[0]).hypot(z[1] - self.center[1]);
        self.band.admits(r)
    }
}

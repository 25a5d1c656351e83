//! [`SweptRing`]: the union of rings whose centre slides along a segment.

use crate::band::Band;
use crate::error::{GeomError, finite};

/// `SR(S, d) = ∪_{c ∈ S} Ring(c, d)` for the segment `S = [from, to] × {0}`
/// on the x-axis of the local frame: where a node can be when its measured
/// distance to `p` is `d` and `p` itself is only known to lie on `S`.
///
/// Exactly, `SR(S, d) = Capsule(S, d + ε) \ (D°(s⁻, d − ε) ∩ D°(s⁺, d − ε))`:
/// for a fixed z, `c ↦ |z − c|` is continuous on S with range
/// `[dist(z, S), max(|z − s⁻|, |z − s⁺|)]`, and z is in the union iff that
/// range meets `[d − ε, d + ε]`. This is strictly larger than the paper's two
/// end rings `Ring(s⁻, d) ∪ Ring(s⁺, d)`: points above the middle of S are
/// in it.
///
/// ```
/// use afala_geom::{Ring, SweptRing};
/// let sr = SweptRing::new(9.0, 11.0, 5.0, 0.05)?;
/// let above_middle = [10.0, 5.0];
/// assert!(sr.contains(above_middle));
/// // ...which neither end ring contains:
/// assert!(!Ring::new([9.0, 0.0], 5.0, 0.05)?.contains(above_middle));
/// assert!(!Ring::new([11.0, 0.0], 5.0, 0.05)?.contains(above_middle));
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweptRing {
    from: f64,
    to: f64,
    band: Band,
}

impl SweptRing {
    /// Rings of measured distance `distance` (bound `eps`) centred on every
    /// point `(x, 0)` with `from ≤ x ≤ to`.
    ///
    /// # Errors
    /// [`GeomError`] when a value is not finite, `distance` or `eps` is
    /// negative, or `from > to`.
    pub fn new(from: f64, to: f64, distance: f64, eps: f64) -> Result<Self, GeomError> {
        finite("segment start", from)?;
        finite("segment end", to)?;
        let band = Band::new("swept ring distance", distance, eps)?;
        if from > to {
            return Err(GeomError::OutOfRange {
                what: "segment end",
                requirement: "≥ the segment start",
                value: to,
            });
        }
        Ok(Self { from, to, band })
    }

    /// Segment start s⁻.
    pub fn from(&self) -> f64 {
        self.from
    }

    /// Segment end s⁺.
    pub fn to(&self) -> f64 {
        self.to
    }

    /// The distances from a point of the segment the swept ring allows:
    /// `inner()` is the radius of the removed lens disks, `outer()` the
    /// capsule's.
    pub fn band(&self) -> Band {
        self.band
    }

    /// Exact membership.
    pub fn contains(&self, z: [f64; 2]) -> bool {
        let nearest_x = z[0].clamp(self.from, self.to);
        let near = (z[0] - nearest_x).hypot(z[1]);
        let far = (z[0] - self.from)
            .hypot(z[1])
            .max((z[0] - self.to).hypot(z[1]));
        near <= self.band.outer() && far >= self.band.inner()
    }
}

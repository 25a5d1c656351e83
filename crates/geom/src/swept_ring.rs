//! [`SweptRing`]: the union of rings whose centre slides along a segment.

use crate::band::Band;
use crate::error::{GeomError, finite};

/// `SR(S, b) = ∪_{c ∈ S} Ring(c, b)` for the segment `S = [from, to] × {0}`
/// on the x-axis of the local frame and a band `b = [b⁻, b⁺]`: where a node
/// can be when its distance to `p` lies in `b` and `p` itself is only known
/// to lie on `S` (S is the band of d_op: [d̂_op − ε, d̂_op + ε] for a reading,
/// [lo_op, hi_op] for an interval).
///
/// Exactly, `SR(S, b) = Capsule(S, b⁺) \ (D°(s⁻, b⁻) ∩ D°(s⁺, b⁻))`:
/// for a fixed z, `c ↦ |z − c|` is continuous on S with range
/// `[dist(z, S), max(|z − s⁻|, |z − s⁺|)]`, and z is in the union iff that
/// range meets `b`. This is strictly larger than the paper's two
/// end rings `Ring(s⁻, d) ∪ Ring(s⁺, d)`: points above the middle of S are
/// in it.
///
/// ```
/// use afala_geom::{Band, Ring, SweptRing};
/// let sr = SweptRing::new(9.0, 11.0, 5.0, 0.05)?;
/// let above_middle = [10.0, 5.0];
/// assert!(sr.contains(above_middle));
/// // ...which neither end ring contains:
/// assert!(!Ring::new([9.0, 0.0], 5.0, 0.05)?.contains(above_middle));
/// assert!(!Ring::new([11.0, 0.0], 5.0, 0.05)?.contains(above_middle));
/// // S and the distance to p given as intervals of their own widths.
/// let skewed = SweptRing::over(Band::between(9.0, 11.0)?, Band::between(4.0, 5.05)?);
/// assert!(skewed.contains(above_middle) && skewed.contains([10.0, 4.2]));
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweptRing {
    from: f64,
    to: f64,
    /// The error scale of S, for the polygonization tolerance.
    segment_half_width: f64,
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
        let band = Band::reading("swept ring distance", distance, eps)?;
        if from > to {
            return Err(GeomError::OutOfRange {
                what: "segment end",
                requirement: "≥ the segment start",
                value: to,
            });
        }
        Ok(Self {
            from,
            to,
            segment_half_width: 0.5 * (to - from),
            band,
        })
    }

    /// Rings of radii `band` centred on every point of the segment
    /// `[segment.inner(), segment.outer()] × {0}`: p's distance to o lies in
    /// `segment`, its distance to the node in `band`. The segment keeps
    /// the band's half-width (ε for a reading of d_op, where
    /// [`SweptRing::new`] has to recompute it as `(to − from) / 2`), so
    /// symmetric input polygonizes at exactly ε.
    pub fn over(segment: Band, band: Band) -> Self {
        Self {
            from: segment.inner(),
            to: segment.outer(),
            segment_half_width: segment.half_width(),
            band,
        }
    }

    /// Segment start s⁻.
    pub fn from(&self) -> f64 {
        self.from
    }

    /// Segment end s⁺.
    pub fn to(&self) -> f64 {
        self.to
    }

    /// The error scale of the segment: ε for a reading of d_op,
    /// `(to − from) / 2` otherwise.
    pub fn segment_half_width(&self) -> f64 {
        self.segment_half_width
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

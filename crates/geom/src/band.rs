//! [`Band`]: the distances one measurement allows.

use crate::error::{GeomError, non_negative};

/// The interval `[inner, outer]` of distances one measurement allows, with
/// `0 ≤ inner ≤ outer`, both finite. [`Ring`](crate::Ring) and
/// [`SweptRing`](crate::SweptRing) are built from one; its ends are their
/// radii, and the segment S a swept ring slides along is one too.
///
/// Two ways to get one:
/// - [`Band::around`]: a reading `d` within ±ε, `[max(0, d − ε), d + ε]`;
/// - [`Band::between`]: an interval `[lo, hi]` known directly (an
///   asymmetric error, a non-line-of-sight allowance, a derived bound).
///
/// A band also carries its *half-width*, the error scale the region
/// builder polygonizes against: ε for a reading (exactly the ε given, so a
/// symmetric input builds bit-identical regions however it is spelt) and
/// `(hi − lo) / 2` for an interval.
///
/// ```
/// use afala_geom::Band;
/// let band = Band::around(10.0, 0.5)?;
/// assert_eq!((band.inner(), band.outer(), band.half_width()), (9.5, 10.5, 0.5));
/// assert!(band.admits(10.5) && !band.admits(9.4));
/// // A distance below ε: the band reaches 0, its half-width stays ε.
/// assert_eq!(Band::around(0.2, 0.5)?.inner(), 0.0);
/// // An interval, e.g. a reading that may be long but never short.
/// let nlos = Band::between(8.0, 10.5)?;
/// assert_eq!((nlos.inner(), nlos.outer(), nlos.half_width()), (8.0, 10.5, 1.25));
/// assert!(Band::between(3.0, 2.0).is_err());
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    inner: f64,
    outer: f64,
    half_width: f64,
}

impl Band {
    /// The band of a reading `distance` within ±`eps`:
    /// `[max(0, d − ε), d + ε]`, half-width ε.
    ///
    /// # Errors
    /// [`GeomError`] when a value is negative, not finite or above
    /// [`MAX_VALUE`](crate::MAX_VALUE).
    pub fn around(distance: f64, eps: f64) -> Result<Self, GeomError> {
        Self::reading("distance", distance, eps)
    }

    /// The band `[lo, hi]`, half-width `(hi − lo) / 2`.
    ///
    /// # Errors
    /// [`GeomError`] when a bound is negative, not finite or above
    /// [`MAX_VALUE`](crate::MAX_VALUE), or `lo > hi`.
    pub fn between(lo: f64, hi: f64) -> Result<Self, GeomError> {
        non_negative("band lower end", lo)?;
        non_negative("band upper end", hi)?;
        if lo > hi {
            return Err(GeomError::OutOfRange {
                what: "band upper end",
                requirement: "≥ the band's lower end",
                value: hi,
            });
        }
        Ok(Self {
            inner: lo,
            outer: hi,
            half_width: 0.5 * (hi - lo),
        })
    }

    /// [`Band::around`] with the reading named `what` in errors.
    pub(crate) fn reading(what: &'static str, distance: f64, eps: f64) -> Result<Self, GeomError> {
        non_negative(what, distance)?;
        non_negative("eps", eps)?;
        // d + ε of two values ≤ 10¹⁵⁰ stays finite.
        Ok(Self {
            inner: (distance - eps).max(0.0),
            outer: distance + eps,
            half_width: eps,
        })
    }

    /// The least distance allowed (`max(0, d − ε)` for a reading).
    pub fn inner(&self) -> f64 {
        self.inner
    }

    /// The greatest distance allowed (`d + ε` for a reading).
    pub fn outer(&self) -> f64 {
        self.outer
    }

    /// The error scale: ε for a reading, `(hi − lo) / 2` for an interval.
    pub fn half_width(&self) -> f64 {
        self.half_width
    }

    /// True when `r` lies in `[inner, outer]`.
    pub fn admits(&self, r: f64) -> bool {
        self.inner <= r && r <= self.outer
    }

    /// The band's three numbers as bits: equal keys mean equal bands (for
    /// caches that must return bit-identical results).
    pub fn to_bits(&self) -> [u64; 3] {
        [
            self.inner.to_bits(),
            self.outer.to_bits(),
            self.half_width.to_bits(),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reading_and_its_interval_allow_the_same_distances() {
        for (d, eps) in [(10.0, 0.5), (20.1, 0.2), (0.3, 0.5), (7.0, 0.0)] {
            let r = Band::around(d, eps).unwrap();
            let i = Band::between((d - eps).max(0.0), d + eps).unwrap();
            assert_eq!((r.inner(), r.outer()), (i.inner(), i.outer()));
            assert_eq!(r.half_width(), eps);
        }
    }

    #[test]
    fn bad_ends_are_named() {
        assert!(matches!(
            Band::between(-1.0, 2.0),
            Err(GeomError::OutOfRange {
                what: "band lower end",
                ..
            })
        ));
        assert!(matches!(
            Band::between(1.0, f64::NAN),
            Err(GeomError::NotFinite {
                what: "band upper end",
                ..
            })
        ));
        assert!(Band::between(2.0, 2.0).is_ok(), "an exact distance");
    }
}

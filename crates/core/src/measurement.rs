//! [`Measurement`]: one measured distance as the input states it — a
//! reading within ± the error bound, or an interval — and its one serde
//! shape (a number, or a two-element array `[lo, hi]`).
//!
//! The interval itself, once validated, is geometry's [`Band`] (the one
//! home of "the distances one measurement allows"); this type only keeps
//! how it was given, so that output repeats the input exactly.

use std::fmt;

use afala_geom::{Band, ShortFloat};
use serde::de::{self, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use thiserror::Error;

/// One measured distance.
///
/// On the wire a [`Reading`](Measurement::Reading) is a bare number and an
/// [`Interval`](Measurement::Interval) a two-element array:
///
/// ```
/// use afala_core::Measurement;
/// let read: Measurement = serde_json::from_str("20.1")?;
/// let iv: Measurement = serde_json::from_str("[19.9, 20.5]")?;
/// assert_eq!((read, iv), (Measurement::Reading(20.1), Measurement::Interval([19.9, 20.5])));
/// assert_eq!(serde_json::to_string(&iv)?, "[19.9,20.5]");
/// // A reading is ± the bound it is told; an interval carries its own.
/// let band = read.band(Some(0.2)).unwrap();
/// assert_eq!((band.inner(), band.outer()), (20.1 - 0.2, 20.1 + 0.2));
/// assert_eq!(iv.band(None).unwrap().outer(), 20.5);
/// assert!(read.band(None).is_err()); // no bound for a reading
/// assert!(serde_json::from_str::<Measurement>("[1, 2, 3]").is_err());
/// # Ok::<(), serde_json::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Measurement {
    /// A reading d̂: the true distance lies in `[max(0, d̂ − ε), d̂ + ε]` for
    /// the bound ε it comes with.
    Reading(f64),
    /// The true distance lies in `[lo, hi]`.
    Interval([f64; 2]),
}

/// Why a [`Measurement`] cannot be used. The caller names the item (a
/// configuration field, an edge).
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum MeasurementError {
    /// A value is NaN or infinite.
    #[error("must be a finite number, got {0}")]
    NotFinite(f64),
    /// A value is negative.
    #[error("must not be negative, got {}", ShortFloat(*.0))]
    Negative(f64),
    /// A value exceeds [`afala_geom::MAX_VALUE`].
    #[error(
        "= {} is too large: values above 1e150 would overflow the geometry's squared distances",
        ShortFloat(*.0)
    )]
    TooLarge(f64),
    /// An interval whose lower end exceeds its upper end.
    #[error("is the interval [{lo}, {hi}], whose lower end exceeds its upper end")]
    Reversed {
        /// The lower end given.
        lo: f64,
        /// The upper end given.
        hi: f64,
    },
    /// A reading without an error bound to go with it.
    #[error("is a reading but no eps was given: give \"eps\" or the interval [lo, hi]")]
    MissingEps,
}

/// A value's own problem, if any: finite, ≥ 0, ≤ [`afala_geom::MAX_VALUE`].
pub(crate) fn check_value(value: f64) -> Result<f64, MeasurementError> {
    if !value.is_finite() {
        Err(MeasurementError::NotFinite(value))
    } else if value < 0.0 {
        Err(MeasurementError::Negative(value))
    } else if value > afala_geom::MAX_VALUE {
        Err(MeasurementError::TooLarge(value))
    } else {
        Ok(value)
    }
}

impl From<f64> for Measurement {
    fn from(d: f64) -> Self {
        Measurement::Reading(d)
    }
}

impl From<[f64; 2]> for Measurement {
    fn from(iv: [f64; 2]) -> Self {
        Measurement::Interval(iv)
    }
}

impl Measurement {
    /// Checks the values alone: each finite, ≥ 0 and ≤ 10¹⁵⁰, and
    /// `lo ≤ hi`.
    ///
    /// # Errors
    /// [`MeasurementError`] for the first offending value.
    pub fn validate(self) -> Result<(), MeasurementError> {
        match self {
            Measurement::Reading(d) => check_value(d).map(|_| ()),
            Measurement::Interval([lo, hi]) => {
                check_value(lo)?;
                check_value(hi)?;
                if lo > hi {
                    return Err(MeasurementError::Reversed { lo, hi });
                }
                Ok(())
            }
        }
    }

    /// The distances this measurement allows, a reading being ± `eps`.
    ///
    /// # Errors
    /// [`MeasurementError`] when [`Measurement::validate`] fails, when
    /// `eps` is itself invalid, or for a reading without `eps`.
    pub fn band(self, eps: Option<f64>) -> Result<Band, MeasurementError> {
        self.validate()?;
        let band = match self {
            Measurement::Reading(d) => {
                let eps = check_value(eps.ok_or(MeasurementError::MissingEps)?)?;
                Band::around(d, eps)
            }
            Measurement::Interval([lo, hi]) => Band::between(lo, hi),
        };
        // Unreachable after the checks above; reported, not unwrapped.
        band.map_err(|_| MeasurementError::NotFinite(f64::NAN))
    }

    /// The point value an estimate uses: the reading, or the interval's
    /// midpoint. Never used to decide a side.
    ///
    /// ```
    /// use afala_core::Measurement;
    /// assert_eq!(Measurement::Reading(7.0).estimate(), 7.0);
    /// assert_eq!(Measurement::Interval([6.0, 9.0]).estimate(), 7.5);
    /// ```
    pub fn estimate(self) -> f64 {
        match self {
            Measurement::Reading(d) => d,
            Measurement::Interval([lo, hi]) => 0.5 * (lo + hi),
        }
    }

    /// The largest number stated (the reading or the upper end): what a
    /// length scale is taken from.
    pub fn largest(self) -> f64 {
        match self {
            Measurement::Reading(d) => d,
            Measurement::Interval([lo, hi]) => lo.max(hi),
        }
    }

    /// True for a reading (which needs an ε).
    pub fn is_reading(self) -> bool {
        matches!(self, Measurement::Reading(_))
    }
}

impl fmt::Display for Measurement {
    /// `d` for a reading and `[lo, hi]` for an interval (valid JSON both).
    ///
    /// ```
    /// use afala_core::Measurement;
    /// assert_eq!(Measurement::Reading(18.0).to_string(), "18");
    /// assert_eq!(Measurement::Interval([1.5, 2.0]).to_string(), "[1.5, 2]");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        match self {
            Measurement::Reading(d) => write!(f, "{d}"),
            Measurement::Interval([lo, hi]) => write!(f, "[{lo}, {hi}]"),
        }
    }
}

impl Serialize for Measurement {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Measurement::Reading(d) => s.serialize_f64(*d),
            Measurement::Interval(iv) => iv.serialize(s),
        }
    }
}

impl<'de> Deserialize<'de> for Measurement {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(MeasurementVisitor)
    }
}

struct MeasurementVisitor;

impl<'de> Visitor<'de> for MeasurementVisitor {
    type Value = Measurement;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a distance: a number, or a two-element array [lo, hi]")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Measurement, E> {
        Ok(Measurement::Reading(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Measurement, E> {
        Ok(Measurement::Reading(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Measurement, E> {
        Ok(Measurement::Reading(v as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Measurement, A::Error> {
        let lo: f64 = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let hi: f64 = seq
            .next_element()?
            .ok_or_else(|| de::Error::invalid_length(1, &self))?;
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(3, &self));
        }
        Ok(Measurement::Interval([lo, hi]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wire_forms_round_trip() {
        for text in ["12.5", "[1.0,2.0]", "[0.0,0.0]"] {
            let m: Measurement = serde_json::from_str(text).unwrap();
            assert_eq!(serde_json::to_string(&m).unwrap(), text);
        }
        assert_eq!(
            serde_json::from_str::<Measurement>("3").unwrap(),
            Measurement::Reading(3.0)
        );
        for bad in ["[]", "[1]", "[1,2,3]", "\"x\"", "[1,\"a\"]", "{}"] {
            let e = serde_json::from_str::<Measurement>(bad).unwrap_err();
            assert!(
                e.to_string().contains("distance") || e.is_data(),
                "{bad}: {e}"
            );
        }
    }

    #[test]
    fn bad_values_are_typed() {
        use Measurement::*;
        use MeasurementError as E;
        assert_eq!(
            Interval([2.0, 1.0]).validate(),
            Err(E::Reversed { lo: 2.0, hi: 1.0 })
        );
        assert_eq!(Interval([-1.0, 1.0]).validate(), Err(E::Negative(-1.0)));
        assert!(matches!(
            Interval([0.0, f64::NAN]).validate(),
            Err(E::NotFinite(_))
        ));
        assert_eq!(Reading(1e200).validate(), Err(E::TooLarge(1e200)));
        assert_eq!(Reading(1.0).band(None), Err(E::MissingEps));
        assert_eq!(Reading(1.0).band(Some(-0.1)), Err(E::Negative(-0.1)));
        assert!(Interval([1.0, 1.0]).band(None).is_ok(), "an exact distance");
    }
}

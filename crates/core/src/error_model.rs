//! [`ErrorModel`]: how a raw range reading turns into a certified interval
//! of the true distance.
//!
//! Two laws for the error `e = d̂ − d` of a line-of-sight reading, and one
//! allowance for non-line-of-sight (NLOS) links:
//!
//! - **constant**: `|e| ≤ ε`;
//! - **affine**: `|e| ≤ a + b·d` (the usual UWB datasheet form, "± a
//!   plus b of the distance"), with `0 ≤ b < 1`;
//! - **NLOS allowance** `b_nlos ≥ 0`: a reading may additionally be long by
//!   up to `b_nlos`, never short (a reflected path is longer than the
//!   direct one).
//!
//! **The affine interval.** The bound depends on the *true* d, which is
//! unknown; the sound interval is the set of every d the reading allows:
//! `d̂ − d ≤ a + b·d + b_nlos` and `d − d̂ ≤ a + b·d`, i.e.
//! `d ∈ [(d̂ − a − b_nlos)/(1 + b), (d̂ + a)/(1 − b)]` (lower end clamped at
//! 0). Reading the bound at d̂ instead (`d̂ ± (a + b·d̂)`) would be unsound
//! for the upper end: a true d above d̂ has a larger allowance. Both ends
//! are rounded outwards (a relative 4u and an absolute 10⁻¹² of the
//! reading), so floating point never narrows the interval.

use serde::{Deserialize, Serialize};

use crate::Measurement;
use crate::measurement::{MeasurementError, check_value};

/// The line-of-sight error law.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ErrorLaw {
    /// `|d̂ − d| ≤ eps`.
    Constant {
        /// The bound.
        eps: f64,
    },
    /// `|d̂ − d| ≤ a + b·d`, `0 ≤ b < 1`.
    Affine {
        /// The constant part.
        a: f64,
        /// The part proportional to the true distance.
        b: f64,
    },
}

/// An error model: a line-of-sight law and an NLOS allowance.
///
/// JSON (the network's `"error_model"`):
/// `{"law": {"affine": {"a": 0.1, "b": 0.01}}, "nlos": 1.5}`.
///
/// ```
/// use afala_core::error_model::{ErrorLaw, ErrorModel};
/// use afala_core::Measurement;
/// let m = ErrorModel { law: ErrorLaw::Affine { a: 0.1, b: 0.01 }, nlos: 0.0 };
/// let Measurement::Interval([lo, hi]) = m.interval(20.0)? else { unreachable!() };
/// // d ∈ [(20 − 0.1)/1.01, (20 + 0.1)/0.99]: wider above, as the law says.
/// assert!(lo <= 19.9 / 1.01 && hi >= 20.1 / 0.99);
/// assert!((lo - 19.9 / 1.01).abs() < 1e-9 && (hi - 20.1 / 0.99).abs() < 1e-9);
/// // An NLOS allowance lowers the lower end only.
/// let nlos = ErrorModel { nlos: 2.0, ..m };
/// let Measurement::Interval([lo2, hi2]) = nlos.interval(20.0)? else { unreachable!() };
/// assert!(lo2 < lo - 1.9 && hi2 == hi);
/// let json = r#"{"law":{"affine":{"a":0.1,"b":0.01}},"nlos":2.0}"#;
/// assert_eq!(serde_json::from_str::<ErrorModel>(json).unwrap(), nlos);
/// # Ok::<(), afala_core::MeasurementError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ErrorModel {
    /// The line-of-sight law.
    pub law: ErrorLaw,
    /// How much longer than the truth (beyond the law) a reading may be.
    #[serde(default)]
    pub nlos: f64,
}

/// f64's unit roundoff, for the outward rounding.
const U: f64 = f64::EPSILON;

impl ErrorModel {
    /// Checks the parameters: finite, ≥ 0, and `b < 1` for the affine law.
    ///
    /// # Errors
    /// [`MeasurementError`] for the first offending parameter
    /// (`b ≥ 1` is reported as [`MeasurementError::TooLarge`]).
    pub fn validate(&self) -> Result<(), MeasurementError> {
        check_value(self.nlos)?;
        match self.law {
            ErrorLaw::Constant { eps } => check_value(eps).map(|_| ()),
            ErrorLaw::Affine { a, b } => {
                check_value(a)?;
                check_value(b)?;
                if b >= 1.0 {
                    return Err(MeasurementError::TooLarge(b));
                }
                Ok(())
            }
        }
    }

    /// The interval of true distances a reading `d̂` allows (see the
    /// module documentation for the derivation).
    ///
    /// # Errors
    /// [`MeasurementError`] for an invalid model or reading.
    pub fn interval(&self, reading: f64) -> Result<Measurement, MeasurementError> {
        self.validate()?;
        check_value(reading)?;
        let pad = 1e-12 * reading;
        let (lo, hi) = match self.law {
            ErrorLaw::Constant { eps } => (reading - eps - self.nlos, reading + eps),
            ErrorLaw::Affine { a, b } => (
                (reading - a - self.nlos) / (1.0 + b),
                (reading + a) / (1.0 - b),
            ),
        };
        // A few roundings of values ≤ the reading: 4u relative and 10⁻¹²
        // of the reading absolute cover them with room to spare.
        let (lo, hi) = (lo * (1.0 - 4.0 * U) - pad, hi * (1.0 + 4.0 * U) + pad);
        let m = Measurement::Interval([lo.max(0.0), hi]);
        m.validate()?;
        Ok(m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every reading the model allows for a true d (errors at the law's
    /// extremes, NLOS bias at 0 and at its allowance) gives an interval
    /// holding d.
    #[test]
    fn intervals_hold_every_allowed_truth() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for k in 0..20_000 {
            let law = if k % 2 == 0 {
                ErrorLaw::Constant { eps: 2.0 * next() }
            } else {
                ErrorLaw::Affine {
                    a: 0.5 * next(),
                    b: 0.2 * next(),
                }
            };
            let model = ErrorModel {
                law,
                nlos: if k % 3 == 0 { 0.0 } else { 3.0 * next() },
            };
            let d = 60.0 * next();
            let bound = match law {
                ErrorLaw::Constant { eps } => eps,
                ErrorLaw::Affine { a, b } => a + b * d,
            };
            let e = [-1.0, 1.0, 2.0 * next() - 1.0][k % 3] * bound;
            let bias = [0.0, model.nlos, model.nlos * next()][(k / 3) % 3];
            let reading = (d + e + bias).max(0.0);
            let Measurement::Interval([lo, hi]) = model.interval(reading).unwrap() else {
                panic!("an interval")
            };
            assert!(
                lo <= d && d <= hi,
                "{model:?}: d {d} read {reading} → [{lo}, {hi}]"
            );
        }
    }

    #[test]
    fn bad_parameters_are_errors() {
        let affine = |a, b| ErrorModel {
            law: ErrorLaw::Affine { a, b },
            nlos: 0.0,
        };
        assert_eq!(
            affine(0.1, 1.0).validate(),
            Err(MeasurementError::TooLarge(1.0))
        );
        assert_eq!(
            affine(-0.1, 0.0).validate(),
            Err(MeasurementError::Negative(-0.1))
        );
        let nlos = ErrorModel {
            nlos: f64::NAN,
            ..affine(0.1, 0.0)
        };
        assert!(nlos.validate().is_err());
        assert!(affine(0.1, 0.01).interval(-1.0).is_err());
    }
}

//! [`ShortFloat`]: a number as people read it in a message, never hundreds
//! of digits long.

use std::fmt;

/// Displays an `f64` in the shortest form that reads back to the same
/// value: plain decimals for magnitudes in `[1e-5, 1e16)` (and 0), the
/// exponent form beyond, as JSON writers do. Rust's `{}` prints 1e300 with
/// 301 digits; error messages that echo an input use this instead.
///
/// ```
/// use afala_geom::ShortFloat;
/// assert_eq!(ShortFloat(20.1).to_string(), "20.1");
/// assert_eq!(ShortFloat(1e300).to_string(), "1e300");
/// assert_eq!(ShortFloat(-2.5e-7).to_string(), "-2.5e-7");
/// assert_eq!(ShortFloat(f64::NAN).to_string(), "NaN");
/// assert_eq!("1e300".parse::<f64>(), Ok(1e300));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShortFloat(pub f64);

impl fmt::Display for ShortFloat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        let plain = v == 0.0 || !v.is_finite() || (1e-5..1e16).contains(&v.abs());
        if plain {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

#[cfg(test)]
mod tests {
    use super::ShortFloat;

    #[test]
    fn round_trips_and_stays_short() {
        for v in [
            0.0,
            -0.0,
            1.0,
            0.1,
            1e-5,
            9.99e-6,
            1e15,
            1e16,
            1e150,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
        ] {
            let s = ShortFloat(v).to_string();
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{s}");
            assert!(s.len() <= 24, "{s}");
        }
        assert_eq!(ShortFloat(f64::INFINITY).to_string(), "inf");
    }
}

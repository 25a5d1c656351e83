//! UAVs at different heights (2.5-D): from a 3-D range reading and two
//! altitudes, each known within its own bound (a barometer), the certified
//! interval of the *horizontal* distance, so that localization runs in the
//! horizontal plane with the same guarantee.
//!
//! # The interval
//!
//! Node a flies at true height `z_a ∈ [h_a − e_a, h_a + e_a]`, node b at
//! `z_b ∈ [h_b − e_b, h_b + e_b]`. The true height difference
//! `Δh = |z_a − z_b|` lies in
//! `[Δh_min, Δh_max] = [max(0, |h_a − h_b| − (e_a + e_b)), |h_a − h_b| + e_a + e_b]`.
//! A 3-D reading says the true 3-D distance `d ∈ [lo, hi]`, and the
//! horizontal distance is `g = √(d² − Δh²)`; over every allowed `(d, Δh)`
//! with `d ≥ Δh`:
//!
//! `g ∈ [√max(0, lo² − Δh_max²), √(hi² − Δh_min²)]`,
//!
//! both ends taken outward in floating point (docs/geometry.md §8 gives the
//! margin). When `hi < Δh_min` no true configuration exists: the edge is
//! **inconsistent** and reported ([`AltitudeError::Inconsistent`]), never
//! dropped.
//!
//! # Non-neighbours (Theorem 1)
//!
//! Links are made by 3-D distance (`d ≤ min(r_a, r_b)`), so a
//! non-neighbour pair may be horizontally much closer than the ranges.
//! With `M_q` the largest height difference node q can have from any node
//! ([`NodeAltitude::max_difference`]), a 3-D lower bound `L` on a
//! non-neighbour's distance becomes the horizontal bound
//! [`horizontal_floor`]`(L, M_q)` = `√max(0, L² − M_q²)`, rounded down
//! (the proof is in docs/geometry.md §8).
//!
//! # Where this holds, and where not
//!
//! It needs every true height within its stated bound, the reading's
//! interval to hold the true 3-D distance, and the plane of the positions
//! to be horizontal (heights measured along the normal of that plane). It
//! certifies the side of every accepted node *in the horizontal plane*; it
//! says nothing about a full 3-D reflection (a mirror through a tilted
//! plane), which the altitude bounds are what rule out.
//!
//! ```
//! use afala_core::altitude::{Altitude, horizontal_interval};
//! let (a, b) = (Altitude { h: 10.0, eps: 0.3 }, Altitude { h: 4.0, eps: 0.3 });
//! // True: horizontal 8, heights 10 and 4 → 3-D distance 10.
//! let [lo, hi] = horizontal_interval([9.9, 10.1], a, b)?;
//! assert!(lo <= 8.0 && 8.0 <= hi);
//! assert!((lo - (9.9f64.powi(2) - 6.6f64.powi(2)).sqrt()).abs() < 1e-9);
//! assert!((hi - (10.1f64.powi(2) - 5.4f64.powi(2)).sqrt()).abs() < 1e-9);
//! // A reading shorter than the height difference can be is inconsistent.
//! assert!(horizontal_interval([3.0, 5.0], a, b).is_err());
//! # Ok::<(), afala_core::altitude::AltitudeError>(())
//! ```

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::measurement::{MeasurementError, check_value};

/// f64's unit roundoff, for the outward rounding.
const U: f64 = f64::EPSILON;

/// One node's altitude: `h` (any sign) and the bound `eps ≥ 0` of its
/// error. JSON: `{"h": 12.0, "eps": 0.5}`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Altitude {
    /// Measured height.
    pub h: f64,
    /// Bound on |true height − h|.
    pub eps: f64,
}

/// Why altitudes or a 3-D reading cannot be used. The network names the
/// node or edge.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum AltitudeError {
    /// The height is NaN, infinite or beyond ±10¹⁵⁰.
    #[error("altitude h = {0} must be a finite number of magnitude <= 1e150")]
    BadHeight(f64),
    /// The bound is negative, NaN, infinite or too large.
    #[error("altitude eps {0}")]
    BadEps(MeasurementError),
    /// The reading's interval is invalid.
    #[error("3-D reading {0}")]
    BadReading(MeasurementError),
    /// The reading cannot reach the height difference: no true
    /// configuration gives it.
    #[error(
        "the 3-D reading allows at most {hi} but the altitudes differ by at least {dh_min}: inconsistent"
    )]
    Inconsistent {
        /// The reading's upper end.
        hi: f64,
        /// The least height difference the altitudes allow.
        dh_min: f64,
    },
}

impl Altitude {
    /// Checks `h` (finite, |h| ≤ 10¹⁵⁰) and `eps` (finite, ≥ 0, ≤ 10¹⁵⁰).
    ///
    /// # Errors
    /// [`AltitudeError::BadHeight`] or [`AltitudeError::BadEps`].
    pub fn validate(self) -> Result<(), AltitudeError> {
        if !(self.h.is_finite() && self.h.abs() <= afala_geom::MAX_VALUE) {
            return Err(AltitudeError::BadHeight(self.h));
        }
        check_value(self.eps).map_err(AltitudeError::BadEps)?;
        Ok(())
    }

    /// The lowest true height allowed, rounded down.
    fn lowest(self) -> f64 {
        down(self.h - self.eps)
    }

    /// The highest true height allowed, rounded up.
    fn highest(self) -> f64 {
        up(self.h + self.eps)
    }
}

/// `x` moved outward by a relative 2u and an absolute tiny amount: below
/// every real number `x` rounds (one operation).
fn down(x: f64) -> f64 {
    x - 2.0 * U * x.abs() - f64::MIN_POSITIVE
}

/// See [`down`]; above.
fn up(x: f64) -> f64 {
    x + 2.0 * U * x.abs() + f64::MIN_POSITIVE
}

/// The interval `[Δh_min, Δh_max]` of the true height difference, both
/// ends outward (Δh_min ≥ 0).
///
/// ```
/// use afala_core::altitude::{Altitude, height_difference};
/// let [lo, hi] = height_difference(Altitude { h: 3.0, eps: 0.5 }, Altitude { h: 1.0, eps: 0.25 });
/// assert!(lo <= 1.25 && (lo - 1.25).abs() < 1e-12 && hi >= 2.75 && (hi - 2.75).abs() < 1e-12);
/// // Overlapping bands: the heights may be equal.
/// assert_eq!(height_difference(Altitude { h: 3.0, eps: 1.0 }, Altitude { h: 2.0, eps: 0.5 })[0], 0.0);
/// ```
pub fn height_difference(a: Altitude, b: Altitude) -> [f64; 2] {
    // Δh ranges over |z_a − z_b| with z in each band: the gap between the
    // bands (0 when they overlap) up to the farthest ends.
    let gap = (down(a.lowest() - b.highest())).max(down(b.lowest() - a.highest()));
    let far = up(a.highest() - b.lowest()).max(up(b.highest() - a.lowest()));
    [gap.max(0.0), far.max(0.0)]
}

/// `√max(0, d² − m²)` rounded down (`d`, `m` ≥ 0): the least horizontal
/// distance of two nodes at 3-D distance ≥ `d` whose heights differ by at
/// most `m`.
///
/// ```
/// use afala_core::altitude::horizontal_floor;
/// assert!(horizontal_floor(5.0, 3.0) <= 4.0 && horizontal_floor(5.0, 3.0) > 4.0 - 1e-12);
/// assert_eq!(horizontal_floor(2.0, 3.0), 0.0);
/// ```
pub fn horizontal_floor(d: f64, m: f64) -> f64 {
    if d.is_nan() || d <= 0.0 {
        return d.max(0.0);
    }
    // Squares rounded down / up by 2u each, the difference by u, the root
    // by u: 8u relative below covers them (docs/geometry.md §8).
    let diff = d * d * (1.0 - 2.0 * U) - m * m * (1.0 + 2.0 * U);
    if diff <= 0.0 {
        return 0.0;
    }
    (diff * (1.0 - 2.0 * U)).sqrt() * (1.0 - 2.0 * U)
}

/// `√(d² − m²)` rounded up (`d ≥ m ≥ 0`): the largest horizontal distance
/// of two nodes at 3-D distance ≤ `d` whose heights differ by at least `m`.
fn horizontal_ceil(d: f64, m: f64) -> f64 {
    let diff = d * d * (1.0 + 2.0 * U) - m * m * (1.0 - 2.0 * U);
    (diff.max(0.0) * (1.0 + 2.0 * U)).sqrt() * (1.0 + 2.0 * U) + f64::MIN_POSITIVE
}

/// The certified interval of the horizontal distance of a and b from the
/// interval `[lo, hi]` of their 3-D distance (see the module docs).
///
/// # Errors
/// [`AltitudeError`] for an invalid altitude or reading, or
/// [`AltitudeError::Inconsistent`] when `hi < Δh_min`.
pub fn horizontal_interval(
    reading: [f64; 2],
    a: Altitude,
    b: Altitude,
) -> Result<[f64; 2], AltitudeError> {
    a.validate()?;
    b.validate()?;
    crate::Measurement::Interval(reading)
        .validate()
        .map_err(AltitudeError::BadReading)?;
    let [lo, hi] = reading;
    let [dh_min, dh_max] = height_difference(a, b);
    if hi < dh_min {
        return Err(AltitudeError::Inconsistent { hi, dh_min });
    }
    let upper = horizontal_ceil(hi, dh_min).min(up(hi));
    Ok([horizontal_floor(lo, dh_max), upper])
}

/// The point estimate of a horizontal distance: `√max(0, d̂² − Δh²)` with
/// the measured heights, clamped into `[lo, hi]`. For estimates only;
/// never used to decide a side.
pub fn horizontal_estimate(reading: f64, a: Altitude, b: Altitude, [lo, hi]: [f64; 2]) -> f64 {
    let dh = a.h - b.h;
    (reading * reading - dh * dh).max(0.0).sqrt().clamp(lo, hi)
}

/// Per node, `M_q`: the largest height difference node q can have from any
/// node of the network (rounded up), the allowance of Theorem 1's
/// horizontal bound ([`horizontal_floor`]).
#[derive(Debug, Clone, PartialEq)]
pub struct NodeAltitude {
    max_difference: Vec<f64>,
}

impl NodeAltitude {
    /// `M_q = max(highest_q − lowest_all, highest_all − lowest_q)` for every
    /// node (`altitudes` validated).
    pub fn new(altitudes: &[Altitude]) -> Self {
        let lowest = altitudes
            .iter()
            .map(|a| a.lowest())
            .fold(f64::INFINITY, f64::min);
        let highest = altitudes
            .iter()
            .map(|a| a.highest())
            .fold(f64::NEG_INFINITY, f64::max);
        Self {
            max_difference: altitudes
                .iter()
                .map(|a| up(a.highest() - lowest).max(up(highest - a.lowest())))
                .collect(),
        }
    }

    /// `M_q`.
    ///
    /// ```
    /// use afala_core::altitude::{Altitude, NodeAltitude};
    /// let m = NodeAltitude::new(&[Altitude { h: 0.0, eps: 0.5 }, Altitude { h: 10.0, eps: 0.5 }, Altitude { h: 5.0, eps: 0.0 }]);
    /// assert!(m.max_difference(2) >= 5.5 && m.max_difference(0) >= 11.0);
    /// ```
    ///
    /// # Panics
    /// If `q` is out of range.
    pub fn max_difference(&self, q: usize) -> f64 {
        self.max_difference[q]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(mut state: u64) -> impl FnMut() -> f64 {
        move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// For random truths, altitudes within their bounds and readings within
    /// their intervals, the horizontal interval holds the true horizontal
    /// distance; also at the extremes (errors at ± their bounds, ends of the
    /// reading's interval at the truth).
    #[test]
    fn the_interval_holds_the_true_horizontal_distance() {
        let mut next = lcg(7);
        for k in 0..100_000 {
            let scale = [1e-3, 1.0, 40.0, 1e6][k % 4];
            let g = scale * next();
            let (za, zb) = (scale * (next() - 0.5), scale * (next() - 0.5));
            let d = (g * g + (za - zb) * (za - zb)).sqrt();
            let (ea, eb) = (0.1 * scale * next(), 0.1 * scale * next());
            let pick = |e: f64, r: f64| match k % 3 {
                0 => e,
                1 => -e,
                _ => e * (2.0 * r - 1.0),
            };
            let a = Altitude {
                h: za + pick(ea, next()),
                eps: ea,
            };
            let b = Altitude {
                h: zb - pick(eb, next()),
                eps: eb,
            };
            let (below, above) = if k % 5 == 0 {
                (0.0, 0.0)
            } else {
                (0.05 * scale * next(), 0.05 * scale * next())
            };
            let reading = [(d - below).max(0.0), d + above];
            let [lo, hi] = horizontal_interval(reading, a, b).unwrap();
            assert!(
                lo <= g && g <= hi,
                "g {g} d {d} z {za} {zb} {a:?} {b:?} {reading:?} → [{lo}, {hi}]"
            );
        }
    }

    #[test]
    fn bad_altitudes_and_readings_are_errors() {
        let ok = Altitude { h: 1.0, eps: 0.1 };
        let neg = Altitude { h: 1.0, eps: -0.1 };
        assert!(matches!(
            horizontal_interval([1.0, 2.0], ok, neg),
            Err(AltitudeError::BadEps(MeasurementError::Negative(_)))
        ));
        let nan = Altitude {
            h: f64::NAN,
            eps: 0.1,
        };
        assert!(matches!(
            horizontal_interval([1.0, 2.0], nan, ok),
            Err(AltitudeError::BadHeight(_))
        ));
        assert!(matches!(
            horizontal_interval([2.0, 1.0], ok, ok),
            Err(AltitudeError::BadReading(MeasurementError::Reversed { .. }))
        ));
        let high = Altitude { h: 11.0, eps: 0.1 };
        assert!(matches!(
            horizontal_interval([5.0, 9.0], ok, high),
            Err(AltitudeError::Inconsistent { hi: 9.0, .. })
        ));
        // Exactly reachable: a horizontal distance of (about) 0.
        let [lo, hi] = horizontal_interval([9.8, 9.8], ok, high).unwrap();
        assert!(lo == 0.0 && hi < 1e-6);
    }

    #[test]
    fn floor_is_below_the_exact_value() {
        let mut next = lcg(3);
        for _ in 0..50_000 {
            let (d, m) = (100.0 * next(), 100.0 * next());
            let f = horizontal_floor(d, m);
            // Exact in f64 up to a few ulps; the floor must not exceed the
            // value computed in higher precision via the product form.
            let exact = if d > m {
                ((d - m) * (d + m)).sqrt()
            } else {
                0.0
            };
            assert!(f <= exact * (1.0 + 1e-15) && f >= exact * (1.0 - 1e-13) - 1e-5);
        }
    }
}

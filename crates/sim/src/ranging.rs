//! Realistic ranging for the simulator: an error that grows with distance,
//! non-line-of-sight (NLOS) links that read long, and UAVs at different
//! heights. The simulator **draws** its readings from the same
//! [`ErrorModel`] it tells the method, so every reading lies within the
//! interval the method is told (docs/design.md §2a).
//!
//! For a link of true (3-D) distance `d` at measurement time:
//!
//! - **line of sight**: the bound is `β(d) = e_max` ([`LosLaw::Constant`],
//!   the paper's model) or `β(d) = a + b·d` ([`LosLaw::Affine`]); the error
//!   is a Gaussian of `σ(d) = β(d) · δ / e_max` clipped to `±β(d)` (the
//!   paper's ratio of δ to its clip, carried to every distance; σ = β
//!   with the default e_max = δ);
//! - **NLOS**: a fraction of the links, drawn independently, read long by
//!   a bias uniform in `[0, b_nlos]`; the method is told the allowance
//!   `b_nlos` on every link (it does not know which links are NLOS);
//! - **motion** as before (Lemmas 1–2, uniform in `[−d_max, d_max]`);
//! - **altitudes** (2.5-D): true heights uniform in `[0, H]`, read by a
//!   barometer with an error uniform in `[−E, E]`; nodes are linked by 3-D
//!   distance ≤ min(r_a, r_b), readings are 3-D, and the method gets the
//!   altitudes with their bound E ([`afala_core::altitude`]).
//!
//! Randomness: streams 0–2 of the instance seed as before (positions,
//! line-of-sight errors, motion), 3 for the NLOS draws and 4 for the
//! heights; a default [`Ranging`] draws nothing from 3 and 4 and gives
//! bit-for-bit the paper's instance.
//!
//! ```
//! use afala_sim::instance::{Instance, InstanceConfig};
//! use afala_sim::ranging::{LosLaw, Ranging};
//! let mut cfg = InstanceConfig::new(100, 30.0, 0.1);
//! cfg.ranging = Ranging { law: LosLaw::Affine { a: 0.1, b: 0.01 }, nlos_fraction: 0.1,
//!     nlos_bias: 1.0, ..Ranging::default() };
//! let inst = Instance::generate(&cfg, 1)?;
//! // Every true distance lies in the interval the method is told.
//! for e in inst.network.edges() {
//!     let Some(afala_core::Measurement::Interval([lo, hi])) = inst.network.measurement(e.a, e.b)
//!         else { unreachable!() };
//!     let d = inst.scenario.distance(e.a, e.b);
//!     assert!(lo <= d && d <= hi);
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use afala_core::altitude::Altitude;
use afala_core::error_model::{ErrorLaw, ErrorModel};

use crate::measurement::{MeasurementModel, uniform};
use crate::{SimError, bad};

/// The line-of-sight error law of the simulator.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LosLaw {
    /// `|e| ≤ e_max` (the paper's).
    #[default]
    Constant,
    /// `|e| ≤ a + b·d`, `0 ≤ b < 1`.
    Affine {
        /// The constant part.
        a: f64,
        /// The part proportional to the true distance.
        b: f64,
    },
}

/// A line-of-sight law that is not `constant` or `affine:A,B`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{given:?}: expected `constant` or `affine:A,B` (e.g. affine:0.1,0.01)")]
pub struct LosLawParseError {
    /// The text as given.
    pub given: String,
}

/// The text form of `afala simulate --error-model` and of Python's
/// `afala.simulate(error_model=…)`: `constant` or `affine:A,B`. Only the
/// form is checked here; the values are checked by [`Ranging::validate`].
///
/// ```
/// use afala_sim::ranging::LosLaw;
/// assert_eq!("constant".parse(), Ok(LosLaw::Constant));
/// assert_eq!("affine:0.1, 0.01".parse(), Ok(LosLaw::Affine { a: 0.1, b: 0.01 }));
/// let err = "affine:0.1".parse::<LosLaw>().unwrap_err();
/// assert_eq!(err.to_string(), r#""affine:0.1": expected `constant` or `affine:A,B` (e.g. affine:0.1,0.01)"#);
/// ```
impl std::str::FromStr for LosLaw {
    type Err = LosLawParseError;

    fn from_str(s: &str) -> Result<Self, LosLawParseError> {
        if s == "constant" {
            return Ok(LosLaw::Constant);
        }
        let usage = || LosLawParseError {
            given: s.to_string(),
        };
        let rest = s.strip_prefix("affine:").ok_or_else(usage)?;
        let (a, b) = rest.split_once(',').ok_or_else(usage)?;
        let num = |t: &str| t.trim().parse::<f64>().map_err(|_| usage());
        Ok(LosLaw::Affine {
            a: num(a)?,
            b: num(b)?,
        })
    }
}

/// Heights of the nodes (2.5-D).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AltitudeSpread {
    /// True heights are uniform in `[0, spread]`.
    pub spread: f64,
    /// Barometer error bound: readings within ± `eps` of the truth.
    pub eps: f64,
}

impl AltitudeSpread {
    /// The heights of `afala simulate --altitude-spread H --altitude-eps E`
    /// (and Python's `altitude_spread`, `altitude_eps`): none without a
    /// spread, the barometer bound 0 when not given.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for a bound without a spread.
    ///
    /// ```
    /// use afala_sim::ranging::AltitudeSpread;
    /// assert_eq!(AltitudeSpread::from_options(Some(10.0), None)?,
    ///     Some(AltitudeSpread { spread: 10.0, eps: 0.0 }));
    /// assert_eq!(AltitudeSpread::from_options(None, None)?, None);
    /// assert!(AltitudeSpread::from_options(None, Some(0.3)).is_err());
    /// # Ok::<(), afala_sim::SimError>(())
    /// ```
    pub fn from_options(spread: Option<f64>, eps: Option<f64>) -> Result<Option<Self>, SimError> {
        match (spread, eps) {
            (Some(spread), eps) => Ok(Some(Self {
                spread,
                eps: eps.unwrap_or(0.0),
            })),
            (None, None) => Ok(None),
            (None, Some(eps)) => Err(bad("altitude-eps", eps, "needs altitude-spread")),
        }
    }
}

/// The ranging model of an instance beyond the paper's (see the module
/// docs). The default is the paper's: constant law, no NLOS, flat.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Ranging {
    /// Line-of-sight law.
    pub law: LosLaw,
    /// Fraction of the links that are NLOS, in [0, 1].
    pub nlos_fraction: f64,
    /// Largest NLOS bias `b_nlos ≥ 0` (the allowance the method is told).
    pub nlos_bias: f64,
    /// Heights, when the nodes fly at different altitudes.
    pub altitude: Option<AltitudeSpread>,
}

/// Why the Cramér–Rao bound is not defined under a model, if it is not.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoVariance {
    /// NLOS biases: the errors are biased and not Gaussian.
    Biased,
    /// Horizontal readings carry altitude errors shared between links.
    Altitudes,
}

impl Ranging {
    /// True for the paper's model (nothing beyond δ, e_max, d_max).
    pub fn is_paper(&self) -> bool {
        *self == Self::default()
    }

    /// Checks the parameters.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] naming the parameter.
    pub fn validate(&self) -> Result<(), SimError> {
        let nonneg = |name, v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(())
            } else {
                Err(bad(name, v, "must be a finite number >= 0"))
            }
        };
        if let LosLaw::Affine { a, b } = self.law {
            nonneg("error-model a", a)?;
            nonneg("error-model b", b)?;
            if b >= 1.0 {
                return Err(bad("error-model b", b, "must be < 1"));
            }
        }
        if !(0.0..=1.0).contains(&self.nlos_fraction) {
            return Err(bad(
                "nlos-fraction",
                self.nlos_fraction,
                "must be in [0, 1]",
            ));
        }
        nonneg("nlos-bias", self.nlos_bias)?;
        if let Some(alt) = self.altitude {
            nonneg("altitude-spread", alt.spread)?;
            nonneg("altitude-eps", alt.eps)?;
        }
        Ok(())
    }

    /// The model the method is told, `None` when ± ε says it all (the
    /// constant law without NLOS allowance).
    pub fn error_model(&self, e_max: f64) -> Option<ErrorModel> {
        let law = match self.law {
            LosLaw::Constant if self.nlos_bias == 0.0 => return None,
            LosLaw::Constant => ErrorLaw::Constant { eps: e_max },
            LosLaw::Affine { a, b } => ErrorLaw::Affine { a, b },
        };
        Some(ErrorModel {
            law,
            nlos: self.nlos_bias,
        })
    }

    /// The line-of-sight bound β(d).
    pub fn los_bound(&self, d: f64, e_max: f64) -> f64 {
        match self.law {
            LosLaw::Constant => e_max,
            LosLaw::Affine { a, b } => a + b * d,
        }
    }

    /// The Gaussian σ(d) = β(d) · δ / e_max (0 when e_max = 0).
    pub fn sigma(&self, d: f64, delta: f64, e_max: f64) -> f64 {
        if e_max > 0.0 {
            self.los_bound(d, e_max) * (delta / e_max)
        } else {
            0.0
        }
    }

    /// Why no per-link variance exists, if none does.
    pub fn no_variance(&self) -> Option<NoVariance> {
        if self.altitude.is_some() {
            Some(NoVariance::Altitudes)
        } else if self.nlos_fraction > 0.0 && self.nlos_bias > 0.0 {
            Some(NoVariance::Biased)
        } else {
            None
        }
    }

    /// One reading of a link whose true distance at measurement time is
    /// `d`: the clipped Gaussian, then (from `nlos_rng`) the NLOS bias on
    /// a fraction of the links. Within `[d − β(d), d + β(d) + b_nlos]`
    /// and ≥ 0.
    pub fn read(
        &self,
        d: f64,
        (delta, e_max): (f64, f64),
        err_rng: &mut impl Rng,
        nlos_rng: &mut impl Rng,
    ) -> Result<f64, SimError> {
        let beta = self.los_bound(d, e_max);
        let los = MeasurementModel::with_clip(self.sigma(d, delta, e_max), beta)?;
        let e = los.error(err_rng);
        let bias = if self.nlos_fraction > 0.0 && nlos_rng.random::<f64>() < self.nlos_fraction {
            uniform(0.0, self.nlos_bias, nlos_rng)
        } else {
            0.0
        };
        Ok((d + e + bias).abs())
    }

    /// Draws the true heights and their barometer readings (one pair per
    /// node): `(truth, told)`.
    pub fn heights(
        alt: AltitudeSpread,
        nodes: usize,
        rng: &mut impl Rng,
    ) -> (Vec<f64>, Vec<Altitude>) {
        let truth: Vec<f64> = (0..nodes).map(|_| uniform(0.0, alt.spread, rng)).collect();
        let told = truth
            .iter()
            .map(|&z| Altitude {
                h: z + uniform(-alt.eps, alt.eps, rng),
                eps: alt.eps,
            })
            .collect();
        (truth, told)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// Readings stay within the model's bounds at every distance, NLOS
    /// links read long, and the interval the model derives holds the truth.
    #[test]
    fn readings_lie_in_the_told_interval() {
        let r = Ranging {
            law: LosLaw::Affine { a: 0.1, b: 0.02 },
            nlos_fraction: 0.3,
            nlos_bias: 1.5,
            altitude: None,
        };
        r.validate().unwrap();
        let model = r.error_model(0.1).unwrap();
        let (mut e_rng, mut n_rng) = (ChaCha8Rng::seed_from_u64(1), ChaCha8Rng::seed_from_u64(2));
        let mut long = 0;
        for k in 0..20_000 {
            let d = (k % 400) as f64 * 0.1;
            let read = r.read(d, (0.2, 0.1), &mut e_rng, &mut n_rng).unwrap();
            let beta = 0.1 + 0.02 * d;
            assert!(read >= 0.0 && read - d <= beta + 1.5 + 1e-12 && d - read <= beta + 1e-12);
            long += usize::from(read - d > beta);
            let afala_core::Measurement::Interval([lo, hi]) = model.interval(read).unwrap() else {
                panic!("an interval")
            };
            assert!(lo <= d && d <= hi, "{d} {read} [{lo}, {hi}]");
        }
        // About 30 % NLOS, most of them beyond the LOS bound.
        assert!((3_000..6_500).contains(&long), "{long}");
    }

    #[test]
    fn the_paper_model_needs_no_error_model_and_bad_values_are_refused() {
        assert!(Ranging::default().is_paper());
        assert_eq!(Ranging::default().error_model(0.5), None);
        let bad_b = Ranging {
            law: LosLaw::Affine { a: 0.1, b: 1.0 },
            ..Ranging::default()
        };
        assert!(bad_b.validate().is_err());
        let bad_f = Ranging {
            nlos_fraction: 1.5,
            ..Ranging::default()
        };
        assert!(bad_f.validate().is_err());
        let bad_e = Ranging {
            altitude: Some(AltitudeSpread {
                spread: 10.0,
                eps: -0.1,
            }),
            ..Ranging::default()
        };
        assert!(bad_e.validate().is_err());
    }
}

//! Fault models beyond the paper's: links that are never measured and
//! readings beyond their bound, seeded and reproducible, with the list of
//! what was injected (docs/faults.md).
//!
//! * **Link loss**: each in-range link is dropped with probability
//!   `link_loss` (packet collisions, occlusion, duty cycling). A dropped
//!   pair is within range but absent from the network, which breaks the
//!   paper's reading of absent pairs (Theorem 1's "not measured ⇒ farther
//!   than the range"); `"absent": "unknown"` is the sound reading then.
//! * **Outliers**: each kept link's reading is replaced, with probability
//!   `outliers`, by the true distance moved by a magnitude drawn uniformly
//!   in `outlier_magnitude` (long, short or either sign; a short reading
//!   is clamped at 0). A magnitude above the bound ε puts the reading
//!   outside its interval, which no decision of the method is built for.
//!
//! Every link draws the same four numbers whatever the rates (loss, outlier,
//! magnitude, sign), from its own stream of the instance seed, so a higher
//! rate faults a superset of the links a lower one does: sweeps over the
//! rate compare nested fault sets.
//!
//! ```
//! use afala_sim::faults::{FaultKind, FaultModel};
//! use afala_core::network::Edge;
//! use rand::SeedableRng;
//! let model = FaultModel { link_loss: 0.5, ..FaultModel::default() };
//! let mut edges: Vec<Edge> = (1..40).map(|b| Edge { a: 0, b, distance: 5.0 }).collect();
//! let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
//! let faults = model.inject(&mut edges, |_, _| 5.0, &mut rng)?;
//! assert_eq!(edges.len() + faults.len(), 39);
//! assert!(faults.iter().all(|f| f.kind == FaultKind::Dropped));
//! # Ok::<(), afala_sim::SimError>(())
//! ```

use rand::{Rng, RngExt};
use serde::{Deserialize, Serialize};

use afala_core::network::{Edge, NodeId};

use crate::{SimError, bad};

/// Which way an outlier moves the reading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutlierSign {
    /// Longer than the truth (non-line-of-sight, multipath).
    #[default]
    Long,
    /// Shorter than the truth.
    Short,
    /// Either, with equal probability.
    Both,
}

impl OutlierSign {
    /// Every sign, in the order of their names.
    pub const ALL: [OutlierSign; 3] = [OutlierSign::Long, OutlierSign::Short, OutlierSign::Both];

    /// The name on the command line and in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            OutlierSign::Long => "long",
            OutlierSign::Short => "short",
            OutlierSign::Both => "both",
        }
    }
}

impl std::str::FromStr for OutlierSign {
    type Err = SimError;

    fn from_str(s: &str) -> Result<Self, SimError> {
        Self::ALL
            .into_iter()
            .find(|v| v.as_str() == s)
            .ok_or_else(|| bad("outlier-sign", s, "must be long, short or both"))
    }
}

/// The faults injected into an instance's links (all rates 0: none, the
/// paper's model).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultModel {
    /// Fraction of in-range links never measured, in [0, 1].
    #[serde(default)]
    pub link_loss: f64,
    /// Fraction of the measured links whose reading is an outlier, in
    /// [0, 1].
    #[serde(default)]
    pub outliers: f64,
    /// Which way outliers go.
    #[serde(default)]
    pub outlier_sign: OutlierSign,
    /// The range `[lo, hi]` of an outlier's deviation from the truth.
    #[serde(default = "default_magnitude")]
    pub outlier_magnitude: [f64; 2],
}

fn default_magnitude() -> [f64; 2] {
    [3.0, 10.0]
}

impl Default for FaultModel {
    fn default() -> Self {
        Self {
            link_loss: 0.0,
            outliers: 0.0,
            outlier_sign: OutlierSign::default(),
            outlier_magnitude: default_magnitude(),
        }
    }
}

/// What happened to one link.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FaultKind {
    /// Within range, never measured.
    Dropped,
    /// Measured as `reading` (the truth is [`Fault::truth`]).
    Outlier {
        /// The reading reported instead.
        reading: f64,
    },
}

/// One injected fault.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fault {
    /// One end.
    pub a: NodeId,
    /// The other end.
    pub b: NodeId,
    /// The true distance.
    pub truth: f64,
    /// What was done.
    #[serde(flatten)]
    pub kind: FaultKind,
}

impl FaultModel {
    /// True when the model injects nothing (left out of JSON).
    pub fn is_none(&self) -> bool {
        self.link_loss == 0.0 && self.outliers == 0.0
    }

    /// Checks every parameter, naming the first bad one.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for a rate outside [0, 1] or a magnitude
    /// range that is not finite, ≥ 0 and ordered.
    pub fn validate(&self) -> Result<(), SimError> {
        for (name, v) in [("link-loss", self.link_loss), ("outliers", self.outliers)] {
            if !(0.0..=1.0).contains(&v) {
                return Err(bad(name, v, "must be a fraction in [0, 1]"));
            }
        }
        let [lo, hi] = self.outlier_magnitude;
        if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi) {
            return Err(bad(
                "outlier-magnitude",
                format!("{lo},{hi}"),
                "must be LO,HI with 0 <= LO <= HI, both finite",
            ));
        }
        Ok(())
    }

    /// Drops and corrupts `edges` in place (their order kept), `truth`
    /// giving each pair's true distance; returns the faults in link order.
    ///
    /// # Errors
    /// See [`FaultModel::validate`].
    pub fn inject(
        &self,
        edges: &mut Vec<Edge>,
        truth: impl Fn(NodeId, NodeId) -> f64,
        rng: &mut impl Rng,
    ) -> Result<Vec<Fault>, SimError> {
        self.validate()?;
        let mut faults = Vec::new();
        edges.retain_mut(|e| {
            let (u_loss, u_out, u_mag, u_sign): (f64, f64, f64, f64) =
                (rng.random(), rng.random(), rng.random(), rng.random());
            let t = truth(e.a, e.b);
            let fault = |kind| Fault {
                a: e.a,
                b: e.b,
                truth: t,
                kind,
            };
            if u_loss < self.link_loss {
                faults.push(fault(FaultKind::Dropped));
                return false;
            }
            if u_out < self.outliers {
                let reading = self.outlier(t, u_mag, u_sign);
                e.distance = reading;
                faults.push(fault(FaultKind::Outlier { reading }));
            }
            true
        });
        Ok(faults)
    }

    /// Makes exactly `count` distinct links of `edges` outliers (all of
    /// them when there are fewer), with this model's sign and magnitude
    /// (its rates are not read): a fault count within a declared budget,
    /// where [`FaultModel::inject`] gives a rate. Returns the faults in the
    /// order drawn.
    ///
    /// ```
    /// use afala_sim::faults::{FaultModel, OutlierSign};
    /// use afala_core::network::Edge;
    /// use rand::SeedableRng;
    /// let model = FaultModel { outlier_sign: OutlierSign::Both, ..FaultModel::default() };
    /// let mut edges: Vec<Edge> = (1..40).map(|b| Edge { a: 0, b, distance: 5.0 }).collect();
    /// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    /// let faults = model.inject_count(2, &mut edges, |_, _| 5.0, &mut rng)?;
    /// assert_eq!(faults.len(), 2);
    /// assert_eq!(edges.iter().filter(|e| e.distance != 5.0).count(), 2);
    /// # Ok::<(), afala_sim::SimError>(())
    /// ```
    ///
    /// # Errors
    /// See [`FaultModel::validate`].
    pub fn inject_count(
        &self,
        count: usize,
        edges: &mut [Edge],
        truth: impl Fn(NodeId, NodeId) -> f64,
        rng: &mut impl Rng,
    ) -> Result<Vec<Fault>, SimError> {
        self.validate()?;
        let mut order: Vec<usize> = (0..edges.len()).collect();
        // A partial Fisher–Yates shuffle: the first `count` are distinct.
        let count = count.min(edges.len());
        for k in 0..count {
            let j = rng.random_range(k..order.len());
            order.swap(k, j);
        }
        let mut faults = Vec::with_capacity(count);
        for &k in &order[..count] {
            let e = &mut edges[k];
            let t = truth(e.a, e.b);
            let reading = self.outlier(t, rng.random(), rng.random());
            e.distance = reading;
            faults.push(Fault {
                a: e.a,
                b: e.b,
                truth: t,
                kind: FaultKind::Outlier { reading },
            });
        }
        Ok(faults)
    }

    /// The outlier reading of a link of true length `t` from the uniform
    /// draws `u_mag` (magnitude) and `u_sign` (sign, for
    /// [`OutlierSign::Both`]); a short reading is clamped at 0.
    fn outlier(&self, t: f64, u_mag: f64, u_sign: f64) -> f64 {
        let [lo, hi] = self.outlier_magnitude;
        let m = lo + (hi - lo) * u_mag;
        let long = match self.outlier_sign {
            OutlierSign::Long => true,
            OutlierSign::Short => false,
            OutlierSign::Both => u_sign < 0.5,
        };
        if long { t + m } else { (t - m).max(0.0) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn links() -> Vec<Edge> {
        (0..400)
            .map(|k| Edge {
                a: k / 20,
                b: 20 + k % 20,
                distance: 10.0,
            })
            .collect()
    }

    fn run(model: FaultModel, seed: u64) -> (Vec<Edge>, Vec<Fault>) {
        let mut edges = links();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let faults = model.inject(&mut edges, |_, _| 10.0, &mut rng).unwrap();
        (edges, faults)
    }

    #[test]
    fn faults_are_reproducible_nested_and_beyond_the_magnitude() {
        let low = FaultModel {
            link_loss: 0.05,
            outliers: 0.05,
            outlier_sign: OutlierSign::Both,
            outlier_magnitude: [3.0, 5.0],
        };
        let high = FaultModel {
            link_loss: 0.2,
            ..low
        };
        assert_eq!(run(low, 4), run(low, 4));
        assert_ne!(run(low, 4), run(low, 5));
        let (kept, faults) = run(low, 4);
        assert_eq!(
            kept.len()
                + faults
                    .iter()
                    .filter(|f| f.kind == FaultKind::Dropped)
                    .count(),
            400
        );
        let dropped = |fs: &[Fault]| -> Vec<(usize, usize)> {
            fs.iter()
                .filter(|f| f.kind == FaultKind::Dropped)
                .map(|f| (f.a, f.b))
                .collect()
        };
        let (_, more) = run(high, 4);
        assert!(dropped(&faults).iter().all(|p| dropped(&more).contains(p)));
        assert!(dropped(&more).len() > dropped(&faults).len());
        let mut signs = [false; 2];
        for f in &faults {
            if let FaultKind::Outlier { reading } = f.kind {
                let dev = reading - f.truth;
                assert!((3.0..=5.0).contains(&dev.abs()), "{dev}");
                signs[usize::from(dev > 0.0)] = true;
                assert!(
                    kept.iter()
                        .any(|e| (e.a, e.b) == (f.a, f.b) && e.distance == reading)
                );
            }
        }
        assert_eq!(signs, [true, true], "both signs drawn");
    }

    #[test]
    fn a_count_faults_exactly_that_many_distinct_links() {
        let model = FaultModel {
            outlier_sign: OutlierSign::Short,
            outlier_magnitude: [3.0, 4.0],
            ..FaultModel::default()
        };
        let mut edges = links();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let faults = model
            .inject_count(7, &mut edges, |_, _| 10.0, &mut rng)
            .unwrap();
        let mut pairs: Vec<_> = faults.iter().map(|f| (f.a, f.b)).collect();
        pairs.sort_unstable();
        pairs.dedup();
        assert_eq!(pairs.len(), 7);
        let changed: Vec<_> = edges.iter().filter(|e| e.distance != 10.0).collect();
        assert_eq!(changed.len(), 7);
        assert!(changed.iter().all(|e| (6.0..=7.0).contains(&e.distance)));
        let mut few = links()[..3].to_vec();
        let all = model
            .inject_count(5, &mut few, |_, _| 10.0, &mut rng)
            .unwrap();
        assert_eq!(all.len(), 3);
    }

    #[test]
    fn no_model_changes_nothing_and_bad_parameters_are_named() {
        let (kept, faults) = run(FaultModel::default(), 1);
        assert_eq!(kept, links());
        assert!(faults.is_empty() && FaultModel::default().is_none());
        let bad = FaultModel {
            outliers: 1.5,
            ..FaultModel::default()
        };
        assert!(bad.validate().unwrap_err().to_string().contains("outliers"));
        let bad = FaultModel {
            outlier_magnitude: [5.0, 3.0],
            ..FaultModel::default()
        };
        assert!(
            bad.validate()
                .unwrap_err()
                .to_string()
                .contains("outlier-magnitude")
        );
        assert_eq!("short".parse::<OutlierSign>().unwrap(), OutlierSign::Short);
        assert!("sideways".parse::<OutlierSign>().is_err());
    }
}

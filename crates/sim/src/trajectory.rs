//! Moving swarms: random-waypoint trajectories inside the square, and one
//! seeded tracking run that compares `afala track` (the
//! [`Tracker`](afala_core::tracker::Tracker), certified intervals carried
//! across epochs) with a fresh `localize` of every epoch
//! (docs/tracking.md).
//!
//! Each node starts uniformly in the square and flies towards a waypoint
//! drawn uniformly in it, at most `speed` per epoch, drawing the next
//! waypoint on arrival; so every displacement between two epochs is at
//! most `speed`, the motion bound the tracker is told. Each epoch measures
//! every pair within `radius` (d̂ = |d + e|, e the clipped Gaussian of
//! [`MeasurementModel`]), and drops each such link with probability
//! `link_loss`, drawn afresh every epoch.
//!
//! ```
//! use afala_sim::trajectory::{TrackingConfig, random_waypoint};
//! let path = random_waypoint(5, 100.0, 0.2, 3, 7);
//! assert_eq!((path.len(), path[0].len()), (4, 5)); // epochs 0..=3
//! let step = |k: usize, v: usize| (path[k + 1][v][0] - path[k][v][0]).hypot(path[k + 1][v][1] - path[k][v][1]);
//! assert!((0..3).all(|k| (0..5).all(|v| step(k, v) <= 0.2)));
//! let cfg = TrackingConfig { nodes: 40, radius: 40.0, epochs: 2, ..TrackingConfig::default() };
//! let epochs = cfg.run(3)?;
//! assert_eq!(epochs.len(), 3);
//! assert!(epochs.iter().all(|e| e.track.flips == 0 && e.snapshot.flips == 0));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::time::Instant;

use afala_core::Outcome;
use afala_core::Point;
use afala_core::localizer::{Localization, LocalizerOptions};
use afala_core::methods::{InitialTriangle, MethodKind, TriangleChoice};
use afala_core::network::{AbsentReading, Edge, Network};
use afala_core::settings::AfalaSettings;
use afala_core::tracker::Motion;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::SimError;
use crate::accuracy::{BoundMemo, Noise, accuracy_memo};
use crate::flip::flips;
use crate::instance::DEFAULT_CRLB_MAX_NODES;
use crate::measurement::{MeasurementModel, uniform};
use crate::seed::mix;
use afala_estimate::crlb::ErrorVariance;

/// A random-waypoint trajectory: `epochs + 1` snapshots of `nodes`
/// positions in `[0, side]²`, each node moving at most `speed` per epoch
/// (a hair less, so that rounding never takes a step past the bound).
pub fn random_waypoint(
    nodes: usize,
    side: f64,
    speed: f64,
    epochs: usize,
    seed: u64,
) -> Vec<Vec<Point>> {
    let mut rng = ChaCha8Rng::seed_from_u64(mix(seed ^ 0x7472_616a));
    let draw = |rng: &mut ChaCha8Rng| [uniform(0.0, side, rng), uniform(0.0, side, rng)];
    let mut at: Vec<Point> = (0..nodes).map(|_| draw(&mut rng)).collect();
    let mut goal: Vec<Point> = (0..nodes).map(|_| draw(&mut rng)).collect();
    let step = speed * (1.0 - 1e-9);
    let mut path = vec![at.clone()];
    for _ in 0..epochs {
        for v in 0..nodes {
            let (dx, dy) = (goal[v][0] - at[v][0], goal[v][1] - at[v][1]);
            let left = dx.hypot(dy);
            if left <= step {
                at[v] = goal[v];
                goal[v] = draw(&mut rng);
            } else {
                let f = step / left;
                at[v] = [at[v][0] + f * dx, at[v][1] + f * dy];
            }
        }
        path.push(at.clone());
    }
    path
}

/// One tracking simulation's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TrackingConfig {
    /// Node count.
    pub nodes: usize,
    /// Side of the square.
    pub side: f64,
    /// Communication radius.
    pub radius: f64,
    /// Standard deviation δ of the measurement error.
    pub delta: f64,
    /// Clip and bound ε of the measurement error.
    pub eps: f64,
    /// Epochs after the first (the run has `epochs + 1`).
    pub epochs: usize,
    /// Largest displacement per epoch.
    pub speed: f64,
    /// Fraction of in-range links missing in each epoch.
    pub link_loss: f64,
    /// How both methods read the pairs missing from an epoch (the paper's
    /// out of range by default; `unknown` keeps the guarantee under loss).
    #[serde(default)]
    pub absent: AbsentReading,
    /// The `afala` settings of both the tracker and the fresh localizations.
    pub afala: AfalaSettings,
}

impl Default for TrackingConfig {
    /// The issue's setting: 100 nodes in 100 × 100, r = 20, δ = ε = 1, 50
    /// epochs at 0.2 per epoch, no link loss.
    fn default() -> Self {
        Self {
            nodes: 100,
            side: 100.0,
            radius: 20.0,
            delta: 1.0,
            eps: 1.0,
            epochs: 50,
            speed: 0.2,
            link_loss: 0.0,
            absent: AbsentReading::default(),
            afala: AfalaSettings::default(),
        }
    }
}

/// What one method did in one epoch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpochSide {
    /// Localized nodes (initial triangle included).
    pub localized: usize,
    /// `localized / nodes`.
    pub fraction: f64,
    /// Flipped nodes (exact test, [`crate::flip`]).
    pub flips: usize,
    /// RMS error after the rigid fit of all localized nodes.
    pub rms_fit: Option<f64>,
    /// The Cramér–Rao bound of the epoch's measured graph (σ² of the
    /// clipped Gaussian) over the localized nodes it determines rigidly
    /// ([`crate::accuracy`]); `None` below three such nodes.
    pub crlb: Option<f64>,
    /// Wall time of the epoch's localization, seconds.
    pub seconds: f64,
    /// Nodes whose side was carried from the previous epoch
    /// ([`Theorem::Carried`](afala_core::provenance::Theorem::Carried)):
    /// 0 for a fresh localization.
    #[serde(default)]
    pub carried: usize,
}

/// One epoch of a tracking run: the tracker, a fresh localization and
/// SELA run on the epoch alone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpochMetrics {
    /// The epoch, from 0.
    pub epoch: usize,
    /// Links measured this epoch.
    pub links: usize,
    /// `afala track`.
    pub track: EpochSide,
    /// `afala localize` of this epoch alone.
    pub snapshot: EpochSide,
    /// SELA on this epoch alone, from the special initial triangle (`None`
    /// when it finds none).
    pub sela: Option<EpochSide>,
}

impl TrackingConfig {
    /// Checks every parameter before anything is drawn, and returns the
    /// measurement model: at least three nodes (the initial triangle), a
    /// finite side and radius > 0, δ and ε finite and ≥ 0, at least one
    /// epoch after the first, a speed the tracker accepts as a motion
    /// bound ([`Motion::validate`]) and a link loss in [0, 1).
    ///
    /// ```
    /// use afala_sim::trajectory::TrackingConfig;
    /// assert!(TrackingConfig::default().validate().is_ok());
    /// let bad = TrackingConfig { side: f64::NAN, ..TrackingConfig::default() };
    /// assert!(bad.validate().unwrap_err().to_string().contains("side"));
    /// ```
    ///
    /// # Errors
    /// [`SimError::BadParameter`] naming the first bad parameter.
    pub fn validate(&self) -> Result<MeasurementModel, SimError> {
        let positive = |name, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(crate::bad(name, value, "must be a finite number > 0"))
            }
        };
        if self.nodes < 3 {
            return Err(crate::bad(
                "nodes",
                self.nodes,
                "need at least three nodes (the initial triangle)",
            ));
        }
        positive("side", self.side)?;
        positive("radius", self.radius)?;
        let model = MeasurementModel::with_clip(self.delta, self.eps)?;
        if self.epochs == 0 {
            return Err(crate::bad(
                "epochs",
                self.epochs,
                "need at least one epoch after the first",
            ));
        }
        if Motion::Global(self.speed).validate(self.nodes).is_err() {
            return Err(crate::bad(
                "speed",
                self.speed,
                "must be a finite number >= 0 (at most 1e150)",
            ));
        }
        if !(0.0..1.0).contains(&self.link_loss) {
            return Err(crate::bad("link_loss", self.link_loss, "must be in [0, 1)"));
        }
        Ok(model)
    }

    /// Runs the simulation with `seed`: every epoch tracked, localized
    /// afresh and localized by SELA.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for parameters out of range
    /// ([`TrackingConfig::validate`]); a network, method or tracking error
    /// (none for valid parameters but a [`SimError::Method`] when an epoch
    /// has no initial triangle).
    pub fn run(&self, seed: u64) -> Result<Vec<EpochMetrics>, SimError> {
        let model = self.validate()?;
        let path = random_waypoint(self.nodes, self.side, self.speed, self.epochs, seed);
        let mut rng = ChaCha8Rng::seed_from_u64(mix(seed ^ 0x6d65_6173));
        let options: LocalizerOptions = self.afala.into();
        let mut tracker = afala_estimate::tracker(self.nodes, self.eps, options)?;
        let fresh = afala_estimate::localizer(options);
        let sela = afala_estimate::build(MethodKind::Sela, self.radius, options);
        let sela_start = InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed,
            range: Some(self.radius),
        };
        let noise =
            Noise::Common(ErrorVariance::new(self.delta, self.eps, 0.0).map_or(0.0, |v| v.total()));
        let mut out = Vec::with_capacity(path.len());
        for (epoch, truth) in path.iter().enumerate() {
            let mut edges = Vec::new();
            for a in 0..self.nodes {
                for b in a + 1..self.nodes {
                    let d = (truth[a][0] - truth[b][0]).hypot(truth[a][1] - truth[b][1]);
                    if d > self.radius {
                        continue;
                    }
                    let lost = self.link_loss > 0.0 && uniform(0.0, 1.0, &mut rng) < self.link_loss;
                    let distance = model.measure(d, 0.0, &mut rng);
                    if !lost {
                        edges.push(Edge { a, b, distance });
                    }
                }
            }
            let net = Network::new(self.nodes, self.eps, &edges)?.with_absent(self.absent, &[])?;
            let start = Instant::now();
            let tracked = tracker
                .update_network(&net, &Motion::Global(self.speed))
                .map_err(|e| match e {
                    afala_core::tracker::TrackUpdateError::Epoch(e) => SimError::Method(e.source),
                    other => crate::bad("tracking", other, "the readings could not be fused"),
                })?;
            let track_seconds = start.elapsed().as_secs_f64();
            let start = Instant::now();
            let single = fresh.localize(&net)?;
            let snapshot_seconds = start.elapsed().as_secs_f64();
            let start = Instant::now();
            let by_sela = sela.localize(&net, sela_start);
            let sela_seconds = start.elapsed().as_secs_f64();
            // Every method's bound on the same measured graph (the carried
            // intervals are no Gaussian readings); one memo per epoch.
            let judge = Judge {
                truth,
                net: &net,
                noise: &noise,
                memo: BoundMemo::default(),
            };
            out.push(EpochMetrics {
                epoch,
                links: edges.len(),
                track: judge.side(&tracked.to_outcome(), track_seconds, carried(&tracked)),
                snapshot: judge.side(&single.to_outcome(), snapshot_seconds, 0),
                sela: by_sela.ok().map(|o| judge.side(&o, sela_seconds, 0)),
            });
        }
        Ok(out)
    }
}

/// One epoch's truth and measured graph, against which each method's
/// outcome is measured.
struct Judge<'a> {
    truth: &'a [Point],
    net: &'a Network,
    noise: &'a Noise,
    memo: BoundMemo,
}

impl Judge<'_> {
    /// The metrics of one outcome against the truth.
    fn side(&self, outcome: &Outcome, seconds: f64, carried: usize) -> EpochSide {
        let acc = accuracy_memo(
            self.truth,
            self.net,
            outcome,
            self.noise,
            f64::INFINITY,
            DEFAULT_CRLB_MAX_NODES,
            &self.memo,
        );
        let localized = outcome.estimates.iter().flatten().count();
        EpochSide {
            localized,
            fraction: localized as f64 / self.truth.len().max(1) as f64,
            flips: flips(self.truth, outcome).len(),
            rms_fit: acc.rms_fit,
            crlb: acc.crlb,
            seconds,
            carried,
        }
    }
}

/// How many of a localization's sides were carried from the previous epoch.
fn carried(loc: &Localization) -> usize {
    (0..loc.status.len())
        .filter(|&i| {
            loc.provenance(i)
                .is_some_and(|p| p.theorem == afala_core::provenance::Theorem::Carried)
        })
        .count()
}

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

use afala_core::Point;
use afala_core::localizer::{Localization, LocalizerOptions};
use afala_core::network::{AbsentReading, Edge, Network};
use afala_core::settings::AfalaSettings;
use afala_core::tracker::Motion;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::SimError;
use crate::accuracy::accuracy;
use crate::flip::flips;
use crate::measurement::{MeasurementModel, uniform};
use crate::seed::mix;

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
    /// Wall time of the epoch's localization, seconds.
    pub seconds: f64,
    /// Nodes whose side was carried from the previous epoch
    /// ([`Theorem::Carried`](afala_core::provenance::Theorem::Carried)):
    /// 0 for a fresh localization.
    #[serde(default)]
    pub carried: usize,
}

/// One epoch of a tracking run: the tracker and a fresh localization.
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
}

impl TrackingConfig {
    /// Runs the simulation with `seed`: every epoch tracked and localized
    /// afresh.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for parameters out of range; a network,
    /// method or tracking error (none for valid parameters but a
    /// [`SimError::Method`] when an epoch has no initial triangle).
    pub fn run(&self, seed: u64) -> Result<Vec<EpochMetrics>, SimError> {
        let bad = |name, value: f64| crate::bad(name, value, "out of range");
        if !(0.0..1.0).contains(&self.link_loss) {
            return Err(bad("link_loss", self.link_loss));
        }
        if !(self.speed.is_finite() && self.speed >= 0.0) {
            return Err(bad("speed", self.speed));
        }
        if !(self.radius.is_finite() && self.radius > 0.0) {
            return Err(bad("radius", self.radius));
        }
        let model = MeasurementModel::with_clip(self.delta, self.eps)?;
        let path = random_waypoint(self.nodes, self.side, self.speed, self.epochs, seed);
        let mut rng = ChaCha8Rng::seed_from_u64(mix(seed ^ 0x6d65_6173));
        let options: LocalizerOptions = self.afala.into();
        let mut tracker = afala_estimate::tracker(self.nodes, self.eps, options)?;
        let fresh = afala_estimate::localizer(options);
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
            let fused = tracker.network().unwrap_or(&net);
            out.push(EpochMetrics {
                epoch,
                links: edges.len(),
                track: side(truth, fused, &tracked, track_seconds),
                snapshot: side(truth, &net, &single, snapshot_seconds),
            });
        }
        Ok(out)
    }
}

/// The metrics of one localization against the truth.
fn side(truth: &[Point], net: &Network, loc: &Localization, seconds: f64) -> EpochSide {
    let outcome = loc.to_outcome();
    EpochSide {
        localized: loc.localized(),
        fraction: loc.fraction(),
        flips: flips(truth, &outcome).len(),
        rms_fit: accuracy(truth, net, &outcome, 0.0, f64::INFINITY, 0).rms_fit,
        seconds,
        carried: (0..loc.status.len())
            .filter(|&i| {
                loc.provenance(i)
                    .is_some_and(|p| p.theorem == afala_core::provenance::Theorem::Carried)
            })
            .count(),
    }
}

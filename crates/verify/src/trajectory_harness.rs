//! Moving swarms judged epoch by epoch: the trajectories of the no-flip
//! suite (`tests/trajectories.rs`, [`Trajectory`]) and the fuzz harness
//! over epoch streams ([`epoch_stream`]), both through
//! [`Tracker`](afala_core::tracker::Tracker), every epoch judged by
//! [`judge`] against that epoch's truth and fused network.
//!
//! ```
//! use afala_verify::trajectory_harness::Trajectory;
//! let case = Trajectory::draw(3, true);
//! let tally = case.run().unwrap_or_else(|e| panic!("{case:?}: {e}"));
//! assert_eq!(tally.epochs, case.epochs + 1);
//! ```

use afala_core::localizer::LocalizerOptions;
use afala_core::network::{AbsentReading, Edge, EdgeBound, EdgeSpec};
use afala_core::point::{Point, dist};
use afala_core::tracker::{Motion, TrackError, TrackUpdateError};
use afala_sim::trajectory::random_waypoint;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use thiserror::Error;

use crate::harness::Floats;
use crate::judge::{Broken, judge};

/// One moving swarm of the suite: random waypoints in the square, every
/// reading within ±ε of the epoch's truth, every node within its motion
/// bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trajectory {
    /// Node count.
    pub nodes: usize,
    /// Side of the square.
    pub side: f64,
    /// Communication radius: a pair is in range iff its distance is ≤ it.
    pub radius: f64,
    /// Error bound ε.
    pub eps: f64,
    /// Every error exactly ±ε (else uniform in [−ε, ε]).
    pub pinned: bool,
    /// Epochs after the first.
    pub epochs: usize,
    /// Largest displacement per epoch of the waypoint paths.
    pub speed: f64,
    /// Per-node motion bounds: node v flies its path scaled by s_v (0, or
    /// in [0.25, 1]) and is told s_v · speed; else every node is told
    /// `speed`.
    pub per_node: bool,
    /// Share of in-range links missing in each epoch; with loss, absent
    /// pairs are read as unknown (the reading that keeps the promise).
    pub link_loss: f64,
    /// The tracker is told the common range.
    pub ranges: bool,
    /// Carried intervals wider than this are forgotten.
    pub max_width: f64,
    /// Seed of the paths, the readings and the losses.
    pub seed: u64,
}

/// What a trajectory did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Tally {
    /// Epochs run (`epochs + 1`).
    pub epochs: usize,
    /// Epochs with no initial triangle (nothing localized, nothing judged).
    pub untriangulated: usize,
    /// Side decisions judged (localized nodes but the initial triangle),
    /// summed over the epochs.
    pub decided: usize,
}

/// How a trajectory broke the promise.
#[derive(Debug, Error)]
pub enum Failure {
    /// An epoch's localization broke the promise.
    #[error("epoch {epoch}: {source}")]
    Broken {
        /// The epoch.
        epoch: usize,
        /// How.
        source: Broken,
    },
    /// The tracker rejected readings that were all within their bounds.
    #[error("epoch {epoch}: valid readings rejected: {source}")]
    Rejected {
        /// The epoch.
        epoch: usize,
        /// What the tracker said.
        source: TrackError,
    },
    /// The generator moved a node farther than it told the tracker.
    #[error("epoch {epoch}: node {node} moved {moved} > its bound {bound}")]
    Generator {
        /// The epoch.
        epoch: usize,
        /// The node.
        node: usize,
        /// How far it moved.
        moved: f64,
        /// Its bound.
        bound: f64,
    },
}

impl Trajectory {
    /// The suite's case number `index`: 8–20 nodes in a square sized for
    /// an average degree of 5–11 at radius 10, ε in [0.01, 1], speed in
    /// [0.02, 1], 20–24 epochs after the first; with `link_loss`, 2–20 %
    /// of the links lost per epoch.
    pub fn draw(index: u64, link_loss: bool) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(index ^ 0x7472_616a_6563_746f);
        let nodes = rng.random_range(8..=20);
        let radius = 10.0;
        let degree: f64 = rng.random_range(5.0..11.0);
        // degree ≈ (n − 1) π r² / side²
        let side = radius * ((nodes - 1) as f64 * std::f64::consts::PI / degree).sqrt();
        Self {
            nodes,
            side,
            radius,
            eps: 10f64.powf(rng.random_range(-2.0..0.0)),
            pinned: rng.random_bool(0.3),
            epochs: rng.random_range(20..=24),
            speed: 10f64.powf(rng.random_range(-1.7..0.0)),
            per_node: rng.random_bool(0.5),
            link_loss: if link_loss {
                rng.random_range(0.02..0.2)
            } else {
                0.0
            },
            ranges: rng.random_bool(0.5),
            max_width: if rng.random_bool(0.25) {
                rng.random_range(2.0..10.0)
            } else {
                f64::INFINITY
            },
            seed: rng.random(),
        }
    }

    /// Tracks the swarm and judges every epoch.
    ///
    /// # Errors
    /// The first [`Failure`].
    pub fn run(&self) -> Result<Tally, Failure> {
        let n = self.nodes;
        let path = random_waypoint(n, self.side, self.speed, self.epochs, self.seed);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed ^ 0x6d65_6173);
        let scale: Vec<f64> = (0..n)
            .map(|_| match (self.per_node, rng.random_range(0..4)) {
                (false, _) => 1.0,
                (true, 0) => 0.0,
                (true, _) => rng.random_range(0.25..=1.0),
            })
            .collect();
        let bounds: Vec<f64> = scale.iter().map(|s| s * self.speed).collect();
        let motion = if self.per_node {
            Motion::PerNode(bounds.clone())
        } else {
            Motion::Global(self.speed)
        };
        // Node v at epoch k: its start plus s_v times the waypoint path's
        // displacement (a point between them: inside the square).
        let at = |k: usize, v: usize| -> Point {
            let (p0, pk) = (path[0][v], path[k][v]);
            [
                p0[0] + scale[v] * (pk[0] - p0[0]),
                p0[1] + scale[v] * (pk[1] - p0[1]),
            ]
        };
        let absent = if self.link_loss > 0.0 {
            AbsentReading::Unknown
        } else {
            AbsentReading::OutOfRange
        };
        let mut tracker = afala_estimate::tracker(n, self.eps, LocalizerOptions::default())
            .expect("valid parameters")
            .with_absent(absent)
            .with_max_width(self.max_width);
        if self.ranges {
            tracker = tracker
                .with_ranges(vec![self.radius; n])
                .expect("valid ranges");
        }
        let mut tally = Tally::default();
        let mut previous: Option<Vec<Point>> = None;
        for k in 0..=self.epochs {
            let truth: Vec<Point> = (0..n).map(|v| at(k, v)).collect();
            if let Some(before) = &previous {
                for v in 0..n {
                    let moved = dist(before[v], truth[v]);
                    if moved > bounds[v] {
                        return Err(Failure::Generator {
                            epoch: k,
                            node: v,
                            moved,
                            bound: bounds[v],
                        });
                    }
                }
            }
            let mut edges = Vec::new();
            for a in 0..n {
                for b in a + 1..n {
                    let d = dist(truth[a], truth[b]);
                    if d > self.radius || rng.random_bool(self.link_loss) {
                        continue;
                    }
                    let e = if self.pinned {
                        if rng.random_bool(0.5) {
                            self.eps
                        } else {
                            -self.eps
                        }
                    } else {
                        rng.random_range(-self.eps..=self.eps)
                    };
                    edges.push(EdgeSpec::from(Edge {
                        a,
                        b,
                        distance: (d + e).max(0.0),
                    }));
                }
            }
            tally.epochs += 1;
            match tracker.update(&edges, &motion) {
                Ok(loc) => {
                    let net = tracker.network().expect("a fused network");
                    judge(&truth, net, &loc, true)
                        .map_err(|source| Failure::Broken { epoch: k, source })?;
                    tally.decided += loc.localized().saturating_sub(3);
                }
                Err(TrackUpdateError::Epoch(_)) => tally.untriangulated += 1,
                Err(TrackUpdateError::Track(source)) => {
                    return Err(Failure::Rejected { epoch: k, source });
                }
            }
            previous = Some(truth);
        }
        Ok(tally)
    }
}

/// A value of [`Floats`] folded into [0, 1) (0 for NaN and infinities).
fn unit(f: &mut Floats) -> f64 {
    let x = f.next_f64().abs();
    if x.is_finite() { x.fract() } else { 0.0 }
}

/// The fuzz harness over epoch streams. The first byte picks the mode.
///
/// * Even: arbitrary streams — up to 24 nodes, any ε, up to 8 epochs of
///   any numbers, motions (global or per node, of any length) and readings
///   (any ends, unknown nodes, own bounds) into
///   [`Tracker::update_epoch`](afala_core::tracker::Tracker::update_epoch).
///   No panic; every localization has finite estimates and every
///   provenance matches the fused network and re-checks (decisions are
///   made on the fused intervals whatever the readings were).
/// * Odd: streams that respect their bounds — a truth drawn from the
///   bytes, every node within its motion bound, every reading within ±ε,
///   links lost (absent read as unknown) or kept as the bytes say. No
///   reading is rejected and every epoch passes [`judge`]: no flip.
///
/// Returns the side decisions checked (localized nodes but the initial
/// triangle, summed over the epochs), so that seeds can be shown to reach
/// the localizer.
pub fn epoch_stream(data: &[u8]) -> usize {
    let Some((&mode, rest)) = data.split_first() else {
        return 0;
    };
    let mut f = Floats::new(rest);
    if mode % 2 == 0 {
        arbitrary_stream(&mut f, mode)
    } else {
        bounded_stream(&mut f, mode)
    }
}

fn arbitrary_stream(f: &mut Floats, mode: u8) -> usize {
    let nodes = (f.next_f64().abs() as usize % 24).max(1);
    let eps = f.next_f64();
    let Ok(tracker) = afala_estimate::tracker(nodes, eps, LocalizerOptions::default()) else {
        return 0;
    };
    let absent = if mode & 2 != 0 {
        AbsentReading::Unknown
    } else {
        AbsentReading::OutOfRange
    };
    let mut tracker = tracker
        .with_absent(absent)
        .with_max_width(f.next_f64().abs());
    let mut epoch = 0u64;
    let mut decided = 0;
    for _ in 0..8 {
        // Mostly increasing numbers; sometimes any.
        let step = f.next_f64();
        epoch = if step.is_finite() && (0.0..16.0).contains(&step) {
            epoch.saturating_add(step as u64)
        } else {
            step.abs() as u64
        };
        let motion = if mode & 4 != 0 {
            let count = f.next_f64().abs() as usize % (nodes + 2);
            Motion::PerNode((0..count).map(|_| f.next_f64()).collect())
        } else {
            Motion::Global(f.next_f64())
        };
        let count = f.next_f64().abs() as usize % 40;
        let edges: Vec<EdgeSpec> = (0..count)
            .map(|_| {
                let a = f.next_f64().abs() as usize % (nodes + 1);
                let b = f.next_f64().abs() as usize % (nodes + 1);
                let edge = Edge {
                    a,
                    b,
                    distance: f.next_f64(),
                };
                if mode & 8 != 0 {
                    EdgeSpec::with_bound(edge, EdgeBound::Eps(f.next_f64()))
                } else {
                    EdgeSpec::from(edge)
                }
            })
            .collect();
        let Ok(loc) = tracker.update_epoch(epoch, &edges, &motion) else {
            continue;
        };
        let net = tracker.network().expect("a fused network");
        let bb = afala_core::bi_boundary::BiBoundary::new(net);
        for (i, e) in loc.estimates.iter().enumerate() {
            if let Some(p) = e {
                assert!(p[0].is_finite() && p[1].is_finite(), "estimate of {i}");
            }
            if let Some(prov) = loc.provenance(i) {
                assert!(prov.matches_network(net, &bb, i), "provenance of {i}");
                assert_eq!(prov.recheck(), Ok(true), "recheck of {i}");
            }
        }
        decided += loc.localized().saturating_sub(3);
    }
    decided
}

fn bounded_stream(f: &mut Floats, mode: u8) -> usize {
    let nodes = 3 + f.next_f64().abs() as usize % 10;
    let eps = 2.0 * unit(f);
    let radius = 5.0 + 35.0 * unit(f);
    let per_node = mode & 2 != 0;
    let absent = if mode & 4 != 0 {
        AbsentReading::Unknown
    } else {
        AbsentReading::OutOfRange
    };
    let mut truth: Vec<Point> = (0..nodes)
        .map(|_| [40.0 * unit(f), 40.0 * unit(f)])
        .collect();
    let mut tracker = afala_estimate::tracker(nodes, eps, LocalizerOptions::default())
        .expect("valid parameters")
        .with_absent(absent);
    let mut decided = 0;
    for k in 0..8 {
        if k > 0 && f.next_f64() == 0.0 {
            break; // exhausted input (or a zero): the stream ends
        }
        let bounds: Vec<f64> = if per_node {
            (0..nodes).map(|_| 2.0 * unit(f)).collect()
        } else {
            vec![2.0 * unit(f); nodes]
        };
        if k > 0 {
            for (v, p) in truth.iter_mut().enumerate() {
                let (r, angle) = (bounds[v] * unit(f), std::f64::consts::TAU * unit(f));
                let moved = [p[0] + r * angle.cos(), p[1] + r * angle.sin()];
                // Rounding may add an ulp: then the node stays.
                if dist(*p, moved) <= bounds[v] {
                    *p = moved;
                }
            }
        }
        let mut edges = Vec::new();
        for a in 0..nodes {
            for b in a + 1..nodes {
                let d = dist(truth[a], truth[b]);
                let lost = absent == AbsentReading::Unknown && unit(f) < 0.3;
                if d > radius || lost {
                    continue;
                }
                let e = eps * (2.0 * unit(f) - 1.0);
                edges.push(EdgeSpec::from(Edge {
                    a,
                    b,
                    distance: (d + e).max(0.0),
                }));
            }
        }
        let motion = if per_node {
            Motion::PerNode(bounds)
        } else {
            Motion::Global(bounds[0])
        };
        match tracker.update(&edges, &motion) {
            Ok(loc) => {
                let net = tracker.network().expect("a fused network");
                if let Err(e) = judge(&truth, net, &loc, true) {
                    panic!("epoch {k}: {e}");
                }
                decided += loc.localized().saturating_sub(3);
            }
            Err(TrackUpdateError::Epoch(_)) => {}
            Err(TrackUpdateError::Track(e)) => panic!("epoch {k}: valid readings rejected: {e}"),
        }
    }
    decided
}

//! The [`Tracker`]: a moving swarm localized epoch after epoch, each epoch
//! on the certified intervals carried from all earlier ones ([`Fusion`]).
//!
//! Each [`Tracker::update`] takes the epoch's readings and every node's
//! displacement bound since the previous epoch, fuses them into the pair
//! intervals, builds the epoch's network from the fused intervals (every
//! pair ever measured an interval edge, docs/geometry.md §12) and localizes
//! it with the tracker's [`Localizer`]. A side decided in the previous
//! epoch carries where neither the node nor its reference's q can have
//! crossed the reference line against the motion bounds
//! ([`carried_decisions`], docs/geometry.md §12 "Carried sides"); every
//! other side is decided again, on the fused network, so every decision
//! and its provenance re-checks against [`Tracker::network`] (a carried
//! one against the previous epoch's network too). The estimates are then moved by the rigid
//! motion (reflection allowed: it keeps every certified side, which is
//! relative to its reference) that brings the nodes localized in both
//! epochs closest to their previous estimates, so the frame stays
//! continuous across epochs.
//!
//! ```
//! use afala_core::localizer::Localizer;
//! use afala_core::network::{Edge, EdgeSpec};
//! use afala_core::tracker::{Motion, Tracker};
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0]];
//! let readings = |shift: f64, skip: Option<(usize, usize)>| {
//!     let mut edges = Vec::new();
//!     for a in 0..5 {
//!         for b in a + 1..5 {
//!             let (p, q) = (pts[a], pts[b]);
//!             let d = (p[0] - q[0] + if a == 0 { shift } else { 0.0 }).hypot(p[1] - q[1]);
//!             if d < 30.0 && skip != Some((a, b)) {
//!                 edges.push(EdgeSpec::from(Edge { a, b, distance: d }));
//!             }
//!         }
//!     }
//!     edges
//! };
//! let mut tracker = Tracker::new(5, 0.05, Localizer::default())?;
//! let first = tracker.update(&readings(0.0, None), &Motion::Global(0.0))?;
//! // Node 0 moves by 0.1; the link 0–3 is lost this epoch but carried.
//! let second = tracker.update(&readings(-0.1, Some((0, 3))), &Motion::Global(0.1))?;
//! assert_eq!(second.localized(), first.localized());
//! assert!(tracker.network().unwrap().measurement(0, 3).is_some());
//! let moved = second.estimates[1].unwrap();
//! let before = first.estimates[1].unwrap();
//! assert!((moved[0] - before[0]).hypot(moved[1] - before[1]) < 0.5); // one frame
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod carry;
mod fusion;
mod prior;

pub(crate) use carry::network_intervals;
pub use carry::{
    CarriedSide, Interval, carried_config, carried_decisions, height_lower, side_margin,
};
pub use fusion::{Fusion, Motion, TrackError};

use crate::criterion::{Criterion, Exact};
use crate::localizer::{Estimator, Localization, Localizer, Plain};
use crate::network::{AbsentReading, EdgeSpec, ErrorBound, Network, NetworkError, NodeId};
use crate::point::Point;
use crate::provenance::Provenance;
use crate::rigid::RigidMotion;
use crate::triangle::{InitialTriangle, MethodError};

/// Why an epoch could not be localized after its readings were fused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("epoch {epoch}: {source}")]
pub struct EpochError {
    /// The epoch (counted from 0).
    pub epoch: u64,
    /// What the localizer said.
    pub source: MethodError,
}

/// A localizer that carries certified intervals across epochs (module
/// docs). Generic over the criterion and estimator as [`Localizer`] is.
#[derive(Debug, Clone)]
pub struct Tracker<C = Exact, E = Plain> {
    localizer: Localizer<C, E>,
    eps: f64,
    ranges: Option<Vec<f64>>,
    absent: AbsentReading,
    initial: Option<InitialTriangle>,
    fusion: Fusion,
    network: Option<Network>,
    previous: Vec<Option<Point>>,
    /// The decisions of the last epoch, on [`Tracker::network`].
    decisions: Vec<Option<Provenance>>,
    /// Whether sides carry from epoch to epoch ([`Tracker::with_carry`]).
    carry: bool,
    prior: Option<prior::Prior>,
}

impl<C: Criterion, E: Estimator> Tracker<C, E> {
    /// A tracker of `nodes` nodes whose readings are within ±`eps` of the
    /// truth (within one epoch: ε may include the motion during the
    /// ranging round, Lemmas 1–2), localizing with `localizer`.
    ///
    /// # Errors
    /// [`NetworkError`] for a bad `eps` or node count, as [`Network::new`].
    pub fn new(nodes: usize, eps: f64, localizer: Localizer<C, E>) -> Result<Self, NetworkError> {
        Network::new(nodes, eps, &[])?;
        Ok(Self {
            localizer,
            eps,
            ranges: None,
            absent: AbsentReading::default(),
            initial: None,
            fusion: Fusion::new(nodes),
            network: None,
            previous: vec![None; nodes],
            decisions: Vec::new(),
            carry: true,
            prior: Some(prior::Prior::default()),
        })
    }

    /// Known communication ranges, one per node ([`Network::with_ranges`]).
    ///
    /// # Errors
    /// As [`Network::with_ranges`].
    pub fn with_ranges(mut self, ranges: Vec<f64>) -> Result<Self, NetworkError> {
        Network::new(self.fusion.nodes(), self.eps, &[])?.with_ranges(ranges.clone())?;
        self.ranges = Some(ranges);
        Ok(self)
    }

    /// How the epochs' unmeasured pairs are read ([`AbsentReading`]; the
    /// default reads them out of range, as the paper does). Under
    /// [`AbsentReading::Unknown`] a pair never measured is not read far
    /// apart, which keeps the guarantee when links drop.
    pub fn with_absent(mut self, absent: AbsentReading) -> Self {
        self.absent = absent;
        self
    }

    /// Every epoch from this initial triangle rule (default: the rules of
    /// [`Localizer::localize`]).
    pub fn with_initial(mut self, initial: InitialTriangle) -> Self {
        self.initial = Some(initial);
        self
    }

    /// Whether a side decided in one epoch carries to the next without
    /// being decided again where neither the node nor its reference's q
    /// can have crossed the reference line ([`carried_decisions`],
    /// docs/geometry.md §12; default: on). Off, every side is decided
    /// again.
    pub fn with_carry(mut self, carry: bool) -> Self {
        self.carry = carry;
        self
    }

    /// Carried intervals wider than `width` are forgotten
    /// ([`Fusion::with_max_width`]).
    pub fn with_max_width(mut self, width: f64) -> Self {
        self.fusion = self.fusion.with_max_width(width);
        self
    }

    /// Whether each epoch's estimates are pulled toward the previous
    /// epoch's by a random-walk Kalman step that keeps every certified
    /// side (default: yes; docs/tracking.md "The estimates"). Without it
    /// each epoch's estimates are its own solve's, moved into the frame.
    pub fn with_prior(mut self, on: bool) -> Self {
        self.prior = on.then(prior::Prior::default);
        self
    }

    /// The localizer.
    pub fn localizer(&self) -> &Localizer<C, E> {
        &self.localizer
    }

    /// The fused intervals.
    pub fn fusion(&self) -> &Fusion {
        &self.fusion
    }

    /// The network the last epoch was localized on (the fused intervals):
    /// its provenances re-check against it.
    pub fn network(&self) -> Option<&Network> {
        self.network.as_ref()
    }

    /// The number of epochs fused so far.
    pub fn epochs(&self) -> u64 {
        self.fusion.epochs()
    }

    /// One epoch: `edges` are its readings (each ± ε or with its own bound,
    /// as [`Network::from_edges`] reads them), `motion` every node's
    /// displacement bound since the previous epoch (ignored at the first).
    ///
    /// # Errors
    /// [`TrackError`] when the readings or the motion are invalid or a
    /// pair's intervals do not meet (nothing changes then);
    /// [`TrackUpdateError::Epoch`] when the fused network has no initial
    /// triangle (the readings are fused; the estimates are kept).
    pub fn update(
        &mut self,
        edges: &[EdgeSpec],
        motion: &Motion,
    ) -> Result<Localization, TrackUpdateError> {
        self.update_epoch(self.fusion.next_epoch(), edges, motion)
    }

    /// [`Tracker::update`] for the epoch numbered `epoch` (increasing, gaps
    /// allowed, as [`Fusion::update_epoch`]); errors name it.
    ///
    /// # Errors
    /// As [`Tracker::update`], and [`TrackError::EpochOrder`].
    pub fn update_epoch(
        &mut self,
        epoch: u64,
        edges: &[EdgeSpec],
        motion: &Motion,
    ) -> Result<Localization, TrackUpdateError> {
        let as_track = |source| TrackError::Network { epoch, source };
        let mut measured = Network::from_edges(
            self.fusion.nodes(),
            ErrorBound::Eps { eps: self.eps },
            edges,
        )
        .map_err(as_track)?;
        if let Some(r) = &self.ranges {
            measured = measured.with_ranges(r.clone()).map_err(as_track)?;
        }
        let measured = measured.with_absent(self.absent, &[]).map_err(as_track)?;
        self.update_network_epoch(epoch, &measured, motion)
    }

    /// [`Tracker::update`] with the epoch's readings as a network (its ε,
    /// own bounds and ranges as given; the tracker's ε builds the fused
    /// network).
    ///
    /// # Errors
    /// See [`Tracker::update`].
    pub fn update_network(
        &mut self,
        measured: &Network,
        motion: &Motion,
    ) -> Result<Localization, TrackUpdateError> {
        self.update_network_epoch(self.fusion.next_epoch(), measured, motion)
    }

    /// [`Tracker::update_network`] for the epoch numbered `epoch`.
    ///
    /// # Errors
    /// See [`Tracker::update_epoch`].
    pub fn update_network_epoch(
        &mut self,
        epoch: u64,
        measured: &Network,
        motion: &Motion,
    ) -> Result<Localization, TrackUpdateError> {
        self.fusion.update_epoch(epoch, measured, motion)?;
        let net = self
            .fusion
            .network(measured, self.eps)
            .map_err(|source| TrackError::Network { epoch, source })?;
        let carried = match &self.network {
            Some(before) if self.carry => carried_decisions(before, &self.decisions, &net, motion),
            _ => Vec::new(),
        };
        let result = self
            .localizer
            .localize_carried(&net, self.initial, &carried);
        self.network = Some(net);
        self.decisions.clear();
        let mut out = result.map_err(|source| EpochError { epoch, source })?;
        self.decisions = (0..out.status.len())
            .map(|i| out.provenance(i).cloned())
            .collect();
        self.keep_frame(&mut out.estimates);
        if let (Some(prior), Some(net)) = (&mut self.prior, &self.network) {
            prior.step(net, &mut out, &self.previous, motion, self.eps);
        }
        self.previous.clone_from(&out.estimates);
        Ok(out)
    }

    /// Moves `estimates` by the rigid motion that fits the nodes estimated
    /// now and in the previous epoch onto their previous estimates (none
    /// with fewer than three such nodes).
    fn keep_frame(&self, estimates: &mut [Option<Point>]) {
        let (from, to): (Vec<Point>, Vec<Point>) = estimates
            .iter()
            .zip(&self.previous)
            .filter_map(|(now, before)| Some(((*now)?, (*before)?)))
            .unzip();
        if from.len() < 3 {
            return;
        }
        if let Some(fit) = RigidMotion::fit(&from, &to) {
            for p in estimates.iter_mut().flatten() {
                *p = fit.apply(*p);
            }
        }
    }

    /// The estimate of `node` after the last epoch, in the tracker's frame.
    pub fn estimate(&self, node: NodeId) -> Option<Point> {
        self.previous.get(node).copied().flatten()
    }
}

/// Why [`Tracker::update`] failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrackUpdateError {
    /// The readings or motion bounds cannot be fused.
    #[error(transparent)]
    Track(#[from] TrackError),
    /// The fused network could not be localized.
    #[error(transparent)]
    Epoch(#[from] EpochError),
}

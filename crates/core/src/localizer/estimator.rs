//! [`Estimator`]: what a localization runs besides its certified
//! decisions, behind one trait, so that the search never depends on the
//! estimation it is run with.
//!
//! The decisions read measured distances only; an estimator moves
//! estimates and never crosses a certified side. It is asked three
//! things: an incremental re-solve of the placed nodes while a run grows
//! ([`Estimator::resolve`]), the dilution of a run from a further initial
//! triangle, by which the localizer chooses among runs
//! ([`Estimator::dilution`]), and the estimation of the kept run once the
//! decisions are done ([`Estimator::finish`]). [`Plain`] does none of them
//! (bilateration and the local refinement of the run only, no sparse
//! algebra); `afala_estimate::Global` is the side-keeping global solve,
//! the search past it and the Cramér–Rao dilution, what the CLI, the
//! simulator and Python run.
//!
//! ```
//! use afala_core::localizer::{Localizer, LocalizerOptions, Plain};
//! use afala_core::network::Network;
//! use afala_core::InitialTriangle;
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
//! let net = Network::from_positions(&pts, 30.0, 0.05)?;
//! let plain = Localizer::new(LocalizerOptions::default()).with_estimator(Plain);
//! let out = plain.localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
//! assert_eq!(out.localized(), 4);
//! assert!(out.global.is_none()); // no global solve ran
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt::Debug;

use super::{Localization, LocalizerOptions};
use crate::network::{Network, NodeId};
use crate::point::Point;
use crate::provenance::Provenance;

/// The estimation a [`Localizer`](super::Localizer) runs with its
/// decisions. Every method must keep each certified side (a node's estimate
/// on the side its provenance names, by the margin of
/// [`side_holds`](crate::estimate::side_holds)); none may change what is
/// localized.
pub trait Estimator: Debug {
    /// The estimates of every placed node after a joint re-solve of the
    /// nodes placed so far (`estimates[v]` is `None` for a node not
    /// placed), or `None` to leave them as they are. Called while a run
    /// grows, on the schedule of
    /// [`GlobalOptions::resolve_growth`](crate::solve::options::GlobalOptions::resolve_growth),
    /// with [`Refinement::Global`](super::Refinement::Global).
    fn resolve(
        &self,
        net: &Network,
        estimates: &[Option<Point>],
        provenance: &[Option<Provenance>],
        initial: [NodeId; 3],
        options: &LocalizerOptions,
    ) -> Option<Vec<Option<Point>>>;

    /// The dilution of a run's estimates (how much a unit of measurement
    /// error may move them; `afala_estimate::crlb::dilution`), `∞` when it cannot
    /// be bounded, or `None` when this estimator reads none. A run that
    /// localizes more (from a further initial triangle, or the joint run)
    /// replaces the kept one only with a dilution within
    /// [`LocalizerOptions::dilution_limit`]; with `None` the limit is not
    /// read, as when it is ∞ (every run is a complete certified
    /// localization, so the choice is one of accuracy, never of sides).
    fn dilution(&self, net: &Network, estimates: &[Option<Point>]) -> Option<f64>;

    /// The estimation of the kept localization `out` once its decisions are
    /// done, in place, with [`Refinement::Global`](super::Refinement::Global).
    /// `rerun` runs the same decisions again, from the same triangle, with
    /// the incremental re-solves (a second start; the same nodes, other
    /// estimates).
    fn finish(
        &self,
        net: &Network,
        out: &mut Localization,
        options: &LocalizerOptions,
        rerun: &mut dyn FnMut() -> Localization,
    );
}

/// No estimation beyond the run's bilateration and local refinement: no
/// re-solve, no dilution (the run that localizes the most is kept, as with
/// an infinite [`LocalizerOptions::dilution_limit`]), nothing at the end.
/// It needs no sparse algebra.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Plain;

impl Estimator for Plain {
    fn resolve(
        &self,
        _: &Network,
        _: &[Option<Point>],
        _: &[Option<Provenance>],
        _: [NodeId; 3],
        _: &LocalizerOptions,
    ) -> Option<Vec<Option<Point>>> {
        None
    }

    fn dilution(&self, _: &Network, _: &[Option<Point>]) -> Option<f64> {
        None
    }

    fn finish(
        &self,
        _: &Network,
        _: &mut Localization,
        _: &LocalizerOptions,
        _: &mut dyn FnMut() -> Localization,
    ) {
    }
}

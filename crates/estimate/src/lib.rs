//! Estimation for AFALA: what moves estimates after (and while) the
//! certified decisions of `afala-core` are made, and never a decision.
//!
//! * [`Global`], the [`Estimator`](afala_core::localizer::Estimator) that runs the side-keeping global solve
//!   ([`solve::global`]) with its incremental re-solves, the search past
//!   it (second start, MDS start [`solve::mds`], basin hops), the bounded
//!   solve, and the Cramér–Rao dilution ([`crlb`]) that chooses among
//!   runs;
//! * [`Localizer`], core's localizer with that estimator, built by
//!   [`localizer`] or [`with_criterion`]; [`Afala`], the `afala` method
//!   with it, and [`build`], every method by name with it.
//!
//! `afala-core` never depends on this crate: a program that only decides
//! sides (core's [`Localizer`](afala_core::localizer::Localizer) with the
//! [`Plain`](afala_core::localizer::Plain) estimator) compiles no sparse
//! algebra.
//!
//! ```
//! use afala_core::InitialTriangle;
//! use afala_core::localizer::LocalizerOptions;
//! use afala_core::network::Network;
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0]];
//! let net = Network::from_positions(&pts, 30.0, 0.05)?;
//! let out = afala_estimate::localizer(LocalizerOptions::default())
//!     .localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
//! assert!(out.global.is_some()); // the global solve ran
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod crlb;
mod global;
mod hop;
mod method;
pub mod solve;

pub use global::Global;
pub use method::{Afala, build};

use afala_core::criterion::{Criterion, Exact};
use afala_core::localizer::LocalizerOptions;

/// Core's localizer with the [`Global`] estimation: the one the CLI, the
/// simulator and Python run.
pub type Localizer<C = Exact> = afala_core::localizer::Localizer<C, Global>;

/// Core's [`Tracker`](afala_core::tracker::Tracker) with the [`Global`]
/// estimation: the one `afala track` and Python's `afala.Tracker` run.
pub type Tracker<C = Exact> = afala_core::tracker::Tracker<C, Global>;

/// A [`Tracker`] of `nodes` nodes at error bound `eps`, localizing with
/// [`localizer`]`(options)`.
///
/// ```
/// use afala_core::localizer::LocalizerOptions;
/// use afala_core::network::{Edge, EdgeSpec};
/// use afala_core::tracker::Motion;
/// let mut tracker = afala_estimate::tracker(3, 0.1, LocalizerOptions::default())?;
/// let e = |a, b, distance| EdgeSpec::from(Edge { a, b, distance });
/// let out = tracker.update(&[e(0, 1, 10.0), e(1, 2, 9.0), e(0, 2, 9.5)], &Motion::Global(0.0))?;
/// assert_eq!(out.localized(), 3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`NetworkError`](afala_core::network::NetworkError) for a bad `eps` or node count.
pub fn tracker(
    nodes: usize,
    eps: f64,
    options: LocalizerOptions,
) -> Result<Tracker, afala_core::network::NetworkError> {
    Tracker::new(nodes, eps, localizer(options))
}

/// The [`Localizer`] with core's default criterion
/// ([`Localizer::default_criterion`](afala_core::localizer::Localizer::default_criterion))
/// and `options`.
///
/// ```
/// use afala_core::localizer::LocalizerOptions;
/// let loc = afala_estimate::localizer(LocalizerOptions::default());
/// assert_eq!(loc.estimator(), &afala_estimate::Global);
/// ```
pub fn localizer(options: LocalizerOptions) -> Localizer {
    afala_core::localizer::Localizer::new(options).with_estimator(Global)
}

/// The [`Localizer`] with `criterion`, used as given, and `options`.
///
/// ```
/// use afala_core::criterion::{Criterion, Exact};
/// use afala_core::localizer::LocalizerOptions;
/// let loc = afala_estimate::with_criterion(Exact::default(), LocalizerOptions::default());
/// assert_eq!(loc.criterion().name(), "exact");
/// ```
pub fn with_criterion<C: Criterion>(criterion: C, options: LocalizerOptions) -> Localizer<C> {
    afala_core::localizer::Localizer::with_criterion(criterion, options).with_estimator(Global)
}

#[cfg(test)]
mod tests {
    use super::*;
    use afala_core::InitialTriangle;
    use afala_core::localizer::{Estimator, NodeStatus, Plain};
    use afala_core::network::Network;

    /// The estimator moves estimates, never a decision: with the same
    /// triangle, [`Plain`] and [`Global`] localize the same nodes from the
    /// same references with the same verdicts.
    #[test]
    fn the_estimator_changes_no_decision() {
        let pts = [
            [0.0, 0.0],
            [20.0, 0.0],
            [9.0, 16.0],
            [11.0, -9.0],
            [25.0, 12.0],
            [-6.0, 14.0],
            [30.0, -5.0],
            [4.0, 25.0],
        ];
        let net = Network::from_positions(&pts, 26.0, 0.1).unwrap();
        let tri = InitialTriangle::Given([0, 1, 2]);
        let global = localizer(LocalizerOptions::default())
            .localize_from(&net, tri)
            .unwrap();
        let plain = afala_core::localizer::Localizer::default()
            .localize_from(&net, tri)
            .unwrap();
        let decided = |s: &NodeStatus| match s {
            NodeStatus::Localized(p) => Some((p.reference, p.verdict)),
            _ => None,
        };
        assert!(global.localized() > 3);
        assert_eq!(global.localized(), plain.localized());
        for (g, p) in global.status.iter().zip(&plain.status) {
            assert_eq!(decided(g), decided(p));
        }
        assert!(global.global.is_some() && plain.global.is_none());
        assert!(Global.dilution(&net, &global.estimates).is_some());
        assert_eq!(Plain.dilution(&net, &plain.estimates), None);
    }
}

//! The judgement of one localization against its truth, shared by every
//! network suite (`tests/soundness.rs`, `tests/joint.rs`): no flip, every
//! recorded verdict the truth, no `Inconsistent` decision and no error on
//! valid measurements, and every provenance reading only the network's
//! measurements (optionally re-checked by its own criterion). The suites
//! turn a [`Broken`] into their case failure.
//!
//! ```
//! use afala_core::localizer::Localizer;
//! use afala_core::methods::{InitialTriangle, TriangleChoice};
//! use afala_verify::judge::judge;
//! use afala_verify::netgen::{ErrorModel, Heights, NetParams};
//! let tn = NetParams {
//!     nodes: 30, radius: 25.0, per_node_ranges: false, degree: 10.0, eps: 0.2,
//!     errors: ErrorModel::Uniform, collinear: 0, edge_of_range: 0,
//!     heights: Heights::Planar, seed: 7,
//! }
//! .generate()
//! .unwrap();
//! let initial = InitialTriangle::Choose {
//!     choice: TriangleChoice::Special, seed: 1, range: Some(tn.params.radius),
//! };
//! let loc = afala_estimate::localizer(Default::default()).localize_from(&tn.network, initial).unwrap();
//! let by = judge(&tn.positions, &tn.network, &loc, true).unwrap();
//! assert_eq!(by.one + by.two + by.three + by.four + 3, loc.localized());
//! ```

use afala_core::Verdict;
use afala_core::bi_boundary::BiBoundary;
use afala_core::localizer::Localization;
use afala_core::network::{Network, NodeId};
use afala_core::point::Point;
use afala_core::provenance::Theorem;
use thiserror::Error;

use crate::flip::{Flip, flips, wrong_verdicts};

/// How many of the localized non-initial nodes each theorem decided.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ByTheorem {
    /// Theorem 1 (q and i not linked).
    pub one: usize,
    /// Theorem 2 (q and i linked).
    pub two: usize,
    /// The joint criterion (docs/geometry.md §9).
    pub three: usize,
    /// Of `three`, those decided through the chain of joint neighbours
    /// (`Provenance::chain` not empty).
    pub chained: usize,
    /// The propagation criterion through the patch (docs/geometry.md §10).
    pub four: usize,
    /// Carried from the previous epoch of a tracked swarm
    /// (docs/geometry.md §12, "Carried sides").
    pub carried: usize,
}

/// How a localization broke the promise.
#[derive(Debug, Error)]
pub enum Broken {
    /// Nodes whose estimate is on the wrong side of their reference line.
    #[error("flipped nodes {0:?}")]
    Flipped(Vec<Flip>),
    /// Recorded verdicts that contradict the truth: (node, said, truth).
    #[error("wrong verdicts (node, said, truth) {0:?}")]
    WrongVerdicts(Vec<(NodeId, Verdict, Verdict)>),
    /// `Inconsistent` decisions although every measurement was valid.
    #[error("{0} Inconsistent decisions on valid measurements")]
    Inconsistent(u64),
    /// Criterion errors on valid measurements.
    #[error("{0} criterion errors on valid measurements")]
    Errors(u64),
    /// A provenance that reads something other than the network.
    #[error("the provenance of node {0} does not match the network")]
    Provenance(NodeId),
    /// A provenance its own criterion does not re-decide.
    #[error("the provenance of node {node} does not re-check: {why}")]
    Recheck {
        /// The node.
        node: NodeId,
        /// The criterion's answer.
        why: String,
    },
}

/// Judges `loc`, a localization of `net` whose true positions are `truth`:
/// `Ok` (with the nodes per theorem) only if it keeps the promise;
/// `recheck` also re-decides every provenance.
///
/// # Errors
/// The first [`Broken`] property found.
pub fn judge(
    truth: &[Point],
    net: &Network,
    loc: &Localization,
    recheck: bool,
) -> Result<ByTheorem, Broken> {
    let flipped = flips(truth, &loc.to_outcome());
    if !flipped.is_empty() {
        return Err(Broken::Flipped(flipped));
    }
    let wrong = wrong_verdicts(truth, loc);
    if !wrong.is_empty() {
        return Err(Broken::WrongVerdicts(wrong));
    }
    if loc.stats.inconsistent > 0 {
        return Err(Broken::Inconsistent(loc.stats.inconsistent));
    }
    if loc.stats.errors > 0 {
        return Err(Broken::Errors(loc.stats.errors));
    }
    let bb = BiBoundary::new(net);
    let mut by = ByTheorem::default();
    for i in 0..net.len() {
        let Some(prov) = loc.provenance(i) else {
            continue;
        };
        if !prov.matches_network(net, &bb, i) {
            return Err(Broken::Provenance(i));
        }
        if recheck {
            match prov.recheck() {
                Ok(true) => {}
                other => {
                    return Err(Broken::Recheck {
                        node: i,
                        why: format!("{other:?}"),
                    });
                }
            }
        }
        match prov.theorem {
            Theorem::One => by.one += 1,
            Theorem::Two => by.two += 1,
            Theorem::Three => by.three += 1,
            Theorem::Four => by.four += 1,
            Theorem::Carried => by.carried += 1,
        }
        by.chained += usize::from(!prov.chain.is_empty());
    }
    Ok(by)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::netgen::{ErrorModel, Heights, NetParams};

    use afala_core::methods::{InitialTriangle, TriangleChoice};

    /// The judge is not vacuous: a node moved across its reference line
    /// is caught.
    #[test]
    fn a_mirrored_node_is_a_flip() {
        let tn = NetParams {
            nodes: 30,
            radius: 25.0,
            per_node_ranges: false,
            degree: 10.0,
            eps: 0.2,
            errors: ErrorModel::Uniform,
            collinear: 0,
            edge_of_range: 0,
            heights: Heights::Planar,
            seed: 7,
        }
        .generate()
        .unwrap();
        let initial = InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed: 1,
            range: Some(tn.params.radius),
        };
        let mut loc = afala_estimate::localizer(Default::default())
            .localize_from(&tn.network, initial)
            .unwrap();
        assert!(judge(&tn.positions, &tn.network, &loc, true).is_ok());
        let i = (0..tn.network.len())
            .find(|&i| loc.provenance(i).is_some())
            .expect("a decided node");
        let [o, p, _] = loc.provenance(i).unwrap().reference;
        let (a, b, x) = (
            loc.estimates[o].unwrap(),
            loc.estimates[p].unwrap(),
            loc.estimates[i].unwrap(),
        );
        loc.estimates[i] = Some(afala_core::point::reflect(x, a, b));
        assert!(matches!(
            judge(&tn.positions, &tn.network, &loc, false),
            Err(Broken::Flipped(_))
        ));
    }
}

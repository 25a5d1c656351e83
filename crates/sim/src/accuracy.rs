//! Accuracy the way the localization literature measures it: the error
//! after the best rigid fit (rotation, translation, reflection) of *all*
//! localized nodes to the truth, against the Cramér–Rao lower bound of the
//! same graph and error model ([`afala_estimate::crlb`]).
//!
//! The paper's mean error (estimates aligned by the initial triangle only,
//! [`crate::metrics`]) is kept for the figures; it grows with the distance
//! from the triangle (a small rotation error of the triangle is a large
//! error far away), so it exaggerates good runs and hides real failures.
//!
//! * `rms_fit`, `mean_fit`, `max_fit`, `gross_fit`: over all localized
//!   nodes after their best rigid fit; `gross_fit` counts errors above the
//!   gross threshold (r/2).
//! * `crlb`: √(tr J⁺ / m) over the `rigid` localized nodes (the
//!   bilateration closure of the initial triangle,
//!   [`afala_estimate::solve::rigidity`]), σ² = clipped-Gaussian variance +
//!   d_max²/3. `None` with `crlb_absent` saying why.
//! * `ratio` = `rms_fit / crlb`, only when every localized node is rigid
//!   (the two are then over the same nodes).
//!
//! ```
//! use afala_sim::instance::{Instance, InstanceConfig};
//! use afala_sim::methods::MethodKind;
//! use afala_core::methods::TriangleChoice;
//! let inst = Instance::generate(&InstanceConfig::new(100, 30.0, 0.5), 1)?;
//! let run = inst.run(MethodKind::Afala, TriangleChoice::Special, 1)?;
//! let acc = run.metrics.accuracy;
//! assert!(acc.ratio.unwrap() > 0.5 && acc.ratio.unwrap() < 2.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use serde::{Deserialize, Serialize};

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use afala_core::methods::{Outcome, Point};
use afala_core::network::{Network, NodeId};
use afala_estimate::crlb::{CrlbError, crlb, crlb_per_link};
use afala_estimate::solve::rigidity::rigid_closure;

use crate::align::RigidMotion;
use crate::scenario::dist;

/// Why there is no bound.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CrlbAbsent {
    /// Fewer than three rigid nodes.
    TooFewRigidNodes,
    /// The rigid subgraph's Fisher information is singular at the truth
    /// (degenerate geometry), or the factorization failed.
    NotRigid,
    /// No measurement noise (σ = 0): the bound is 0 and a ratio is
    /// meaningless.
    ExactMeasurements,
    /// The network is larger than the limit given for the bound.
    TooLarge,
    /// NLOS links read long by a bias: the errors are biased and not
    /// Gaussian, and the Gaussian bound of the model does not apply.
    BiasedErrors,
    /// The horizontal distances come from 3-D readings and altitudes whose
    /// errors are shared by every link of a node: no independent per-link
    /// variance, so this bound is not the right one.
    Altitudes,
}

/// The measurement noise the bound is computed for.
#[derive(Debug, Clone, PartialEq)]
pub enum Noise {
    /// One variance σ² for every link.
    Common(f64),
    /// σ² of each link, in [`Network::edges`] order (an error growing with
    /// distance).
    PerLink(Vec<f64>),
    /// No bound is defined under this model, and why.
    Absent(CrlbAbsent),
}

/// The fit-based accuracy of one run (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Accuracy {
    /// RMS error after the rigid fit of all localized nodes.
    pub rms_fit: Option<f64>,
    /// Mean error after that fit.
    pub mean_fit: Option<f64>,
    /// Largest error after that fit.
    pub max_fit: f64,
    /// Localized nodes with error above the gross threshold after the fit.
    pub gross_fit: usize,
    /// Σ squared fit errors (for pooling).
    pub sq_sum: f64,
    /// Localized nodes in the fit.
    pub fitted: usize,
    /// Localized nodes that are rigidly determined.
    pub rigid: usize,
    /// √(tr J⁺ / rigid).
    pub crlb: Option<f64>,
    /// Why `crlb` is `None`.
    pub crlb_absent: Option<CrlbAbsent>,
    /// `rms_fit / crlb` when every localized node is rigid.
    pub ratio: Option<f64>,
}

/// The reason a bound could not be computed.
fn absent(e: CrlbError) -> CrlbAbsent {
    match e {
        CrlbError::TooSmall => CrlbAbsent::TooFewRigidNodes,
        CrlbError::Variance(_) => CrlbAbsent::ExactMeasurements,
        _ => CrlbAbsent::NotRigid,
    }
}

/// Computes the accuracy of `outcome` against `truth`; `variance` is σ² of
/// one measured distance; the bound is skipped (`TooLarge`) above
/// `crlb_max_nodes` rigid nodes.
pub fn accuracy(
    truth: &[Point],
    network: &Network,
    outcome: &Outcome,
    variance: f64,
    gross_threshold: f64,
    crlb_max_nodes: usize,
) -> Accuracy {
    accuracy_with(
        truth,
        network,
        outcome,
        &Noise::Common(variance),
        gross_threshold,
        crlb_max_nodes,
    )
}

/// The bounds computed for one instance, per set of rigid nodes: the
/// bound is a function of the truth, the links, the noise and that set
/// alone, so methods that leave the same nodes rigid (on dense networks,
/// every method all of them) share one selected inverse instead of each
/// computing it. Clones share the store.
///
/// ```
/// use afala_sim::accuracy::{BoundMemo, accuracy_memo, accuracy_with};
/// use afala_sim::instance::{Instance, InstanceConfig};
/// use afala_sim::methods::MethodKind;
/// use afala_core::methods::{Method, TriangleChoice};
/// let inst = Instance::generate(&InstanceConfig::new(60, 30.0, 0.5), 1)?;
/// let run = inst.run(MethodKind::Afala, TriangleChoice::Special, 1)?;
/// let memo = BoundMemo::default();
/// let (truth, net, noise) = (&inst.scenario.positions, &inst.network, inst.noise());
/// let first = accuracy_memo(truth, net, &run.outcome, &noise, 15.0, 3000, &memo);
/// let again = accuracy_memo(truth, net, &run.outcome, &noise, 15.0, 3000, &memo);
/// assert_eq!((memo.len(), first.crlb), (1, again.crlb));
/// assert_eq!(first, accuracy_with(truth, net, &run.outcome, &noise, 15.0, 3000));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Default)]
pub struct BoundMemo(Arc<Mutex<Bounds>>);

/// √(tr J⁺ / m), or why there is none, per rigid set.
type Bounds = HashMap<Vec<bool>, Result<f64, CrlbAbsent>>;

impl BoundMemo {
    /// Bounds stored.
    pub fn len(&self) -> usize {
        self.0.lock().map_or(0, |m| m.len())
    }

    /// Whether none is stored.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The bound of `rigid`, computed by `bound` unless stored (computed
    /// outside the lock: another thread may compute the same one, which
    /// costs time, never a different answer).
    fn get_or(
        &self,
        rigid: &[bool],
        bound: impl FnOnce() -> Result<f64, CrlbAbsent>,
    ) -> Result<f64, CrlbAbsent> {
        if let Some(&b) = self.0.lock().ok().as_ref().and_then(|m| m.get(rigid)) {
            return b;
        }
        let b = bound();
        if let Ok(mut m) = self.0.lock() {
            m.insert(rigid.to_vec(), b);
        }
        b
    }
}

/// [`accuracy`] under any [`Noise`]: the bound with per-link variances, or
/// absent with the model's reason.
pub fn accuracy_with(
    truth: &[Point],
    network: &Network,
    outcome: &Outcome,
    noise: &Noise,
    gross_threshold: f64,
    crlb_max_nodes: usize,
) -> Accuracy {
    let memo = BoundMemo::default();
    accuracy_memo(
        truth,
        network,
        outcome,
        noise,
        gross_threshold,
        crlb_max_nodes,
        &memo,
    )
}

/// [`accuracy_with`], reading and storing the bound in `memo` (one per
/// instance: the truth, links and noise must be the same on every call).
pub fn accuracy_memo(
    truth: &[Point],
    network: &Network,
    outcome: &Outcome,
    noise: &Noise,
    gross_threshold: f64,
    crlb_max_nodes: usize,
    memo: &BoundMemo,
) -> Accuracy {
    let ids: Vec<NodeId> = (0..truth.len())
        .filter(|&i| outcome.estimates.get(i).copied().flatten().is_some())
        .collect();
    let from: Vec<Point> = ids.iter().filter_map(|&i| outcome.estimates[i]).collect();
    let to: Vec<Point> = ids.iter().map(|&i| truth[i]).collect();
    let mut acc = Accuracy::default();
    if let Some(fit) = RigidMotion::fit(&from, &to) {
        let errs: Vec<f64> = from
            .iter()
            .zip(&to)
            .map(|(&e, &t)| dist(fit.apply(e), t))
            .collect();
        let k = errs.len() as f64;
        acc.fitted = errs.len();
        acc.sq_sum = errs.iter().map(|e| e * e).sum();
        acc.rms_fit = Some((acc.sq_sum / k).sqrt());
        acc.mean_fit = Some(errs.iter().sum::<f64>() / k);
        acc.max_fit = errs.iter().copied().fold(0.0, f64::max);
        acc.gross_fit = errs.iter().filter(|&&e| e > gross_threshold).count();
    }
    let placed: Vec<bool> = (0..truth.len())
        .map(|i| outcome.estimates.get(i).copied().flatten().is_some())
        .collect();
    let rigid = rigid_closure(network, &placed, outcome.initial);
    acc.rigid = rigid.iter().filter(|&&r| r).count();
    let links: Vec<(NodeId, NodeId)> = network.edges().map(|e| (e.a, e.b)).collect();
    let exact = |v: f64| v.is_nan() || v <= 0.0;
    let bound = match noise {
        _ if acc.rigid < 3 => Err(CrlbAbsent::TooFewRigidNodes),
        Noise::Absent(why) => Err(*why),
        Noise::Common(v) if exact(*v) => Err(CrlbAbsent::ExactMeasurements),
        Noise::PerLink(v) if v.iter().all(|&v| exact(v)) => Err(CrlbAbsent::ExactMeasurements),
        _ if acc.rigid > crlb_max_nodes => Err(CrlbAbsent::TooLarge),
        Noise::Common(v) => memo.get_or(&rigid, || {
            crlb(truth, &links, &rigid, *v)
                .map(|b| b.rms)
                .map_err(absent)
        }),
        Noise::PerLink(v) => memo.get_or(&rigid, || {
            crlb_per_link(truth, &links, v, &rigid)
                .map(|b| b.rms)
                .map_err(absent)
        }),
    };
    match bound {
        Ok(rms) => {
            acc.crlb = Some(rms);
            if acc.rigid == acc.fitted && rms > 0.0 {
                acc.ratio = acc.rms_fit.map(|r| r / rms);
            }
        }
        Err(why) => acc.crlb_absent = Some(why),
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use afala_core::network::Edge;

    #[test]
    fn a_rigid_motion_of_the_truth_has_no_error_and_a_known_bound() {
        let truth = [
            [0.0, 0.0],
            [10.0, 0.0],
            [5.0, 8.0],
            [5.0, -3.0],
            [12.0, 7.0],
        ];
        let mut edges = Vec::new();
        for a in 0..5 {
            for b in a + 1..5 {
                edges.push(Edge {
                    a,
                    b,
                    distance: dist(truth[a], truth[b]),
                });
            }
        }
        let net = Network::new(5, 0.1, &edges).unwrap();
        // Estimates: the truth mirrored and shifted.
        let est: Vec<Option<Point>> = truth
            .iter()
            .map(|p| Some([-p[0] + 3.0, p[1] + 1.0]))
            .collect();
        let outcome = Outcome {
            initial: [0, 1, 2],
            estimates: est,
            references: vec![None; 5],
        };
        let a = accuracy(&truth, &net, &outcome, 0.01, 5.0, usize::MAX);
        assert!(a.rms_fit.unwrap() < 1e-12 && a.gross_fit == 0);
        assert_eq!(a.rigid, 5);
        assert!(a.crlb.unwrap() > 0.0 && a.ratio.unwrap() < 1e-9);
        // One node moved by 4: the best fit does at least as well as the
        // exact motion (RMS 4/√5) and cannot absorb it.
        let mut moved = outcome.clone();
        moved.estimates[4] = Some([-12.0 + 3.0 + 4.0, 8.0]);
        let b = accuracy(&truth, &net, &moved, 0.01, 5.0, usize::MAX);
        assert!(b.rms_fit.unwrap() > 0.1 && b.rms_fit.unwrap() <= 4.0 / 5f64.sqrt() + 1e-12);
        // Bound skipped, with the reason.
        let c = accuracy(&truth, &net, &outcome, 0.0, 5.0, usize::MAX);
        assert_eq!(
            (c.crlb, c.crlb_absent),
            (None, Some(CrlbAbsent::ExactMeasurements))
        );
        let d = accuracy(&truth, &net, &outcome, 0.01, 5.0, 4);
        assert_eq!(d.crlb_absent, Some(CrlbAbsent::TooLarge));
    }
}

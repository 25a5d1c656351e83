//! Metrics of one localization (docs/design.md §1, §5).
//!
//! * **localized**, **fraction**: localized nodes, the initial triangle
//!   included, over all nodes.
//! * **mean error**: mean |estimate − truth| over localized nodes that are
//!   not in the initial triangle, after aligning the estimates to the truth
//!   ([`crate::align`]); `None` when there are none.
//! * **flips**: a localized non-initial node i with reference (o, p, q) is
//!   flipped when sign(orient(o, p, i))·sign(orient(o, p, q)) differs between
//!   the true positions and the estimates (a product of signs, so the test
//!   does not depend on the frame or on a global reflection).
//!
//!   The trilaterating baselines (`tla`, `sela`'s trilaterated nodes,
//!   `robust-quad`) make no side decision but report the anchors their fit
//!   came from, at the time of the fit, as the reference (see
//!   `afala_core::methods::tla`): a flip is then i landing on the wrong side
//!   of its best-conditioned anchor pair.
//!
//!   *Nodes without any reference* (a method that reports none): the test is
//!   applied to a reference built after the fact from i's localized
//!   neighbours: (o, p) is the pair of localized neighbours whose triangle
//!   with i has the largest true area, and q the other localized neighbour
//!   farthest (in truth) from line o–p. A node with fewer than three
//!   localized neighbours is not tested. This undercounts: neighbours
//!   localized *after* i were placed relative to i, so a mirrored i and its
//!   followers look consistent; methods should report references.
//! * **gross**: localized non-initial nodes with error above a threshold
//!   (the simulator uses r/2): placements that are wrong whatever their
//!   reference, counted the same way for every method.
//! * **self-check**: the links whose estimated length is outside their
//!   measured interval, the worst of them and whether the layout is bent
//!   ([`afala_core::solve::self_check`]): what a user without the truth can
//!   see of a wrong layout, computed on the aligned estimates (the region
//!   is in the truth frame).

use serde::{Deserialize, Serialize};

use afala_core::methods::{Outcome, Point};
use afala_core::network::{Network, NodeId};

use afala_core::point::{dist, orient};
use afala_core::solve::self_check::SelfCheck;

use crate::accuracy::Accuracy;
use crate::flip::orient_sign;

/// The metrics of one run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Number of nodes.
    pub nodes: usize,
    /// Localized nodes, the initial triangle included.
    pub localized: usize,
    /// `localized / nodes`.
    pub fraction: f64,
    /// Mean error over localized non-initial nodes.
    pub mean_error: Option<f64>,
    /// Sum of those errors (for pooling over instances).
    pub error_sum: f64,
    /// Number of localized non-initial nodes.
    pub evaluated: usize,
    /// Flipped nodes.
    pub flips: usize,
    /// Nodes with error above the gross threshold.
    pub gross: usize,
    /// Largest error (0 when none).
    pub max_error: f64,
    /// Error after the rigid fit of all localized nodes, against the
    /// Cramér–Rao bound ([`crate::accuracy`]).
    #[serde(default)]
    pub accuracy: Accuracy,
    /// The self-check of the layout, without the truth.
    #[serde(default)]
    pub self_check: SelfCheck,
}

/// True when i's side of line o–p relative to q differs between truth and
/// estimates. Degenerate truth (i or q exactly on the line) is not a flip.
pub fn is_flipped(
    truth: &[Point],
    est: &[Option<Point>],
    [o, p, q]: [NodeId; 3],
    i: NodeId,
) -> bool {
    let t = orient_sign(truth[o], truth[p], truth[i]) * orient_sign(truth[o], truth[p], truth[q]);
    if t == 0 {
        return false;
    }
    let (Some(eo), Some(ep), Some(eq), Some(ei)) = (est[o], est[p], est[q], est[i]) else {
        return false;
    };
    let e = orient_sign(eo, ep, ei) * orient_sign(eo, ep, eq);
    e != t
}

/// The after-the-fact reference of a node without one (see the module
/// docs), or `None` with fewer than three localized neighbours.
pub fn local_reference(
    truth: &[Point],
    est: &[Option<Point>],
    network: &Network,
    i: NodeId,
) -> Option<[NodeId; 3]> {
    let loc: Vec<NodeId> = network
        .neighbors(i)
        .iter()
        .map(|&(j, _)| j)
        .filter(|&j| est[j].is_some())
        .collect();
    if loc.len() < 3 {
        return None;
    }
    let mut best: Option<(f64, NodeId, NodeId)> = None;
    for (x, &o) in loc.iter().enumerate() {
        for &p in &loc[x + 1..] {
            let a = orient(truth[o], truth[p], truth[i]).abs();
            if best.is_none_or(|(b, _, _)| a > b) {
                best = Some((a, o, p));
            }
        }
    }
    let (_, o, p) = best?;
    let mut far: Option<(f64, NodeId)> = None;
    for &q in &loc {
        if q == o || q == p {
            continue;
        }
        let a = orient(truth[o], truth[p], truth[q]).abs();
        if far.is_none_or(|(b, _)| a > b) {
            far = Some((a, q));
        }
    }
    Some([o, p, far?.1])
}

/// True when localized non-initial node `i` is flipped: against its own
/// reference, or the after-the-fact [`local_reference`] when it has none.
pub fn node_flipped(truth: &[Point], network: &Network, outcome: &Outcome, i: NodeId) -> bool {
    if outcome.estimates[i].is_none() || outcome.initial.contains(&i) {
        return false;
    }
    let reference = outcome
        .references
        .get(i)
        .copied()
        .flatten()
        .or_else(|| local_reference(truth, &outcome.estimates, network, i));
    reference.is_some_and(|r| is_flipped(truth, &outcome.estimates, r, i))
}

/// The flipped nodes of `outcome`, by id.
pub fn flipped_nodes(truth: &[Point], network: &Network, outcome: &Outcome) -> Vec<NodeId> {
    (0..truth.len())
        .filter(|&i| node_flipped(truth, network, outcome, i))
        .collect()
}

/// Computes the metrics of `outcome` (estimates in the method's frame) with
/// `aligned` (the same estimates in the truth frame), against `truth`.
pub fn evaluate(
    truth: &[Point],
    network: &Network,
    outcome: &Outcome,
    aligned: &[Option<Point>],
    gross_threshold: f64,
) -> Metrics {
    let nodes = truth.len();
    let localized = aligned.iter().filter(|e| e.is_some()).count();
    let (mut error_sum, mut evaluated, mut flips, mut gross, mut max_error) =
        (0.0, 0, 0, 0, 0.0f64);
    for i in 0..nodes {
        let Some(e) = aligned[i] else { continue };
        if outcome.initial.contains(&i) {
            continue;
        }
        let err = dist(e, truth[i]);
        error_sum += err;
        evaluated += 1;
        max_error = max_error.max(err);
        if err > gross_threshold {
            gross += 1;
        }
        if node_flipped(truth, network, outcome, i) {
            flips += 1;
        }
    }
    Metrics {
        nodes,
        localized,
        fraction: if nodes == 0 {
            0.0
        } else {
            localized as f64 / nodes as f64
        },
        mean_error: (evaluated > 0).then(|| error_sum / evaluated as f64),
        error_sum,
        evaluated,
        flips,
        gross,
        max_error,
        accuracy: Accuracy::default(),
        self_check: SelfCheck::of(network, aligned),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use afala_core::network::Edge;

    fn network(truth: &[Point]) -> Network {
        let mut edges = Vec::new();
        for a in 0..truth.len() {
            for b in a + 1..truth.len() {
                edges.push(Edge {
                    a,
                    b,
                    distance: dist(truth[a], truth[b]),
                });
            }
        }
        Network::new(truth.len(), 0.0, &edges).unwrap()
    }

    #[test]
    fn a_constructed_flip_is_counted() {
        // Node 3 truly below line 0-1 (q = 2 above): estimate mirrored above.
        let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [5.0, -3.0], [6.0, 4.0]];
        let net = network(&truth);
        let mut est: Vec<Option<Point>> = truth.iter().map(|&p| Some(p)).collect();
        est[3] = Some([5.0, 3.0]);
        let outcome = Outcome {
            initial: [0, 1, 2],
            estimates: est.clone(),
            references: vec![None, None, None, Some([0, 1, 2]), Some([0, 1, 2])],
        };
        let m = evaluate(&truth, &net, &outcome, &est, 5.0);
        assert_eq!(m.flips, 1);
        assert_eq!(m.localized, 5);
        assert_eq!(m.evaluated, 2);
        assert!((m.mean_error.unwrap() - 3.0).abs() < 1e-12);
        assert_eq!(m.gross, 1);
        assert!((m.fraction - 1.0).abs() < 1e-12);
    }

    #[test]
    fn flips_are_frame_and_reflection_invariant() {
        let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [5.0, -3.0]];
        let net = network(&truth);
        // Estimates: the truth reflected (y -> -y) and shifted: no flip.
        let est: Vec<Option<Point>> = truth.iter().map(|p| Some([p[0] + 3.0, -p[1]])).collect();
        let outcome = Outcome {
            initial: [0, 1, 2],
            estimates: est.clone(),
            references: vec![None, None, None, Some([0, 1, 2])],
        };
        assert_eq!(evaluate(&truth, &net, &outcome, &est, 5.0).flips, 0);
    }

    #[test]
    fn reference_less_nodes_use_the_local_reference() {
        // Node 4 is localized by a method without references, mirrored
        // across its best base 0-1.
        let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, 9.0], [9.0, 8.0], [5.0, -6.0]];
        let net = network(&truth);
        let mut est: Vec<Option<Point>> = truth.iter().map(|&p| Some(p)).collect();
        est[4] = Some([5.0, 6.0]);
        let outcome = Outcome {
            initial: [0, 1, 2],
            estimates: est.clone(),
            // Node 3 has a reference (else its own local reference would
            // contain the mirrored node 4 and count too).
            references: vec![None, None, None, Some([0, 1, 2]), None],
        };
        let r = local_reference(&truth, &est, &net, 4).unwrap();
        assert_eq!(r, [0, 3, 1]); // largest area (0,3,4); 1 farthest from 0-3
        let m = evaluate(&truth, &net, &outcome, &est, 100.0);
        assert_eq!(m.flips, 1);
        // Unflipped version: none.
        let est2: Vec<Option<Point>> = truth.iter().map(|&p| Some(p)).collect();
        let outcome2 = Outcome {
            estimates: est2.clone(),
            ..outcome
        };
        assert_eq!(evaluate(&truth, &net, &outcome2, &est2, 100.0).flips, 0);
    }

    #[test]
    fn nothing_localized_beyond_the_triangle() {
        let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [50.0, 50.0]];
        let net = network(&truth);
        let mut est: Vec<Option<Point>> = truth.iter().map(|&p| Some(p)).collect();
        est[3] = None;
        let outcome = Outcome {
            initial: [0, 1, 2],
            estimates: est.clone(),
            references: vec![None; 4],
        };
        let m = evaluate(&truth, &net, &outcome, &est, 1.0);
        assert_eq!(m.localized, 3);
        assert_eq!(m.mean_error, None);
        assert_eq!(m.flips, 0);
        assert!((m.fraction - 0.75).abs() < 1e-12);
    }
}

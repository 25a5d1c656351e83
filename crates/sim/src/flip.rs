//! The flip test of docs/design.md §1, with exact orientation signs: the one
//! home of the test, used by the simulator's metrics and by the
//! verification suites.
//!
//! ```
//! use afala_sim::flip::{flips, orient_sign};
//! use afala_core::Outcome;
//! assert_eq!(orient_sign([0.0, 0.0], [1.0, 0.0], [0.5, 1e-300]), 1);
//! // Node 3 is truly below line 0–1 like q = 2, but estimated above it: flipped.
//! let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, -5.0], [3.0, -2.0]];
//! let out = Outcome {
//!     initial: [0, 1, 2],
//!     estimates: vec![Some([0.0, 0.0]), Some([10.0, 0.0]), Some([5.0, -5.0]), Some([3.0, 2.0])],
//!     references: vec![None, None, None, Some([0, 1, 2])],
//! };
//! assert_eq!(flips(&truth, &out).len(), 1);
//! ```
//!
//! A localized node i with reference (o, p, q) is flipped when
//! `sign(orient(o, p, i)) · sign(orient(o, p, q))` differs between the true
//! positions and the estimates. The true signs are computed exactly
//! (Shewchuk's adaptive predicates), so a node a hair off line o–p is judged
//! correctly; true degeneracy (i or q exactly on the line) is not a flip, as
//! in `afala_sim::metrics`. The estimate's sign is also exact: an estimate
//! on line ô–p̂ (sign 0) counts as a flip.

use afala_core::Verdict;
use afala_core::localizer::Localization;
use afala_core::network::NodeId;
use afala_core::{Outcome, Point};

/// Exact sign of twice the signed area of (a, b, c).
pub fn orient_sign(a: Point, b: Point, c: Point) -> i8 {
    let v = robust::orient2d(
        robust::Coord { x: a[0], y: a[1] },
        robust::Coord { x: b[0], y: b[1] },
        robust::Coord { x: c[0], y: c[1] },
    );
    if v > 0.0 {
        1
    } else if v < 0.0 {
        -1
    } else {
        0
    }
}

/// The true relation of i to q across line o–p: `Some(Same)`,
/// `Some(Opposite)`, or `None` when i or q lies exactly on the line.
pub fn true_relation(truth: &[Point], [o, p, q]: [NodeId; 3], i: NodeId) -> Option<Verdict> {
    let t = orient_sign(truth[o], truth[p], truth[i]) * orient_sign(truth[o], truth[p], truth[q]);
    match t {
        1 => Some(Verdict::Same),
        -1 => Some(Verdict::Opposite),
        _ => None,
    }
}

/// A flipped node, with what went wrong.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Flip {
    /// The node.
    pub node: NodeId,
    /// Its reference (o, p, q).
    pub reference: [NodeId; 3],
    /// The true relation of i to q.
    pub truth: Verdict,
    /// The relation in the estimates (`Ambiguous` for an estimate on the
    /// line).
    pub estimated: Verdict,
}

/// Every flipped node of an outcome (docs/design.md §1).
pub fn flips(truth: &[Point], outcome: &Outcome) -> Vec<Flip> {
    let mut out = Vec::new();
    for (i, est) in outcome.estimates.iter().enumerate() {
        let (Some(ei), Some(Some(reference))) = (est, outcome.references.get(i)) else {
            continue;
        };
        if outcome.initial.contains(&i) {
            continue;
        }
        let [o, p, q] = *reference;
        let Some(t) = true_relation(truth, *reference, i) else {
            continue;
        };
        let (Some(eo), Some(ep), Some(eq)) = (
            outcome.estimates[o],
            outcome.estimates[p],
            outcome.estimates[q],
        ) else {
            continue;
        };
        let e = orient_sign(eo, ep, *ei) * orient_sign(eo, ep, eq);
        let estimated = match e {
            1 => Verdict::Same,
            -1 => Verdict::Opposite,
            _ => Verdict::Ambiguous,
        };
        if estimated != t {
            out.push(Flip {
                node: i,
                reference: *reference,
                truth: t,
                estimated,
            });
        }
    }
    out
}

/// Nodes whose recorded verdict contradicts the truth (independent of the
/// estimates): the decision itself was wrong.
pub fn wrong_verdicts(truth: &[Point], loc: &Localization) -> Vec<(NodeId, Verdict, Verdict)> {
    let mut out = Vec::new();
    for i in 0..loc.status.len() {
        let Some(prov) = loc.provenance(i) else {
            continue;
        };
        if let Some(t) = true_relation(truth, prov.reference, i)
            && t != prov.verdict
        {
            out.push((i, prov.verdict, t));
        }
    }
    out
}

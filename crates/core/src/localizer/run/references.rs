//! The references the joint and patch hooks try for a node: one home for
//! their enumeration, so both see the same ones in the same order.

use super::Run;
use crate::ThirdConstraint;
use crate::criterion::Criterion;
use crate::localizer::screen::{Candidate, norm};
use crate::network::NodeId;
use crate::point::orient;
use crate::provenance::JointUse;

/// A reference of a node for the joint and patch hooks.
pub(super) struct Reference {
    /// o, p, q and their measured distances, as the single checks take them.
    pub cand: Candidate,
    /// The latest localization step among o, p and q.
    pub newest: u32,
}

impl<C: Criterion> Run<'_, C> {
    /// `i`'s references: base pairs (o, p) of its localized neighbours
    /// (the first [`LocalizerOptions::max_base_neighbors`](crate::localizer::LocalizerOptions::max_base_neighbors)
    /// placed, earliest first), each with every localized common neighbour
    /// q clearly off line ô–p̂ whose constraint to i is a measurement or a
    /// bound D > 0.
    pub(super) fn references(&self, i: NodeId) -> Vec<Reference> {
        let net = self.net;
        let mut base: Vec<(NodeId, f64, u32)> = net
            .neighbors(i)
            .iter()
            .filter_map(|&(j, d)| {
                let step = self.nodes[j].step();
                (step != 0).then_some((j, d, step))
            })
            .collect();
        base.sort_unstable_by_key(|&(j, _, step)| (step, j));
        base.truncate(self.loc.options.max_base_neighbors.max(2));
        let mut out = Vec::new();
        for a in 0..base.len() {
            for b in a + 1..base.len() {
                let ((o, oi, step_o), (p, pi, step_p)) = (base[a], base[b]);
                let Some((op, oh, ph)) = self.usable_base(o, p) else {
                    continue;
                };
                let base_len = norm(ph[0] - oh[0], ph[1] - oh[1]);
                for (q, oq, pq) in net.common_neighbors(o, p) {
                    if q == i || self.nodes[q].step() == 0 {
                        continue;
                    }
                    let Some(qh) = self.est(q) else { continue };
                    let oq_len = norm(qh[0] - oh[0], qh[1] - oh[1]);
                    if !(orient(oh, ph, qh).abs() > 1e-9 * base_len * oq_len) {
                        continue;
                    }
                    // D ≤ 0 (or NaN) excludes nothing.
                    let third = match JointUse::pair_constraint(net, |v| self.max_d1[v], q, i) {
                        Some(ThirdConstraint::Measured(m)) => ThirdConstraint::qi(m.estimate()),
                        Some(ThirdConstraint::RangeLower(d)) if d > 0.0 => {
                            ThirdConstraint::RangeLower(d)
                        }
                        _ => continue,
                    };
                    out.push(Reference {
                        cand: Candidate {
                            score: 0.0,
                            swapped: false,
                            o,
                            p,
                            q,
                            op,
                            oq,
                            pq,
                            oi,
                            pi,
                            third,
                        },
                        newest: step_o.max(step_p).max(self.nodes[q].step()),
                    });
                }
            }
        }
        out
    }
}

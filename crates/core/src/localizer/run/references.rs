//! The references the joint and patch stages try for a node: one home for
//! their enumeration, so both see the same ones in the same order.

use super::Run;
use crate::criterion::Criterion;
use crate::localizer::screen::{Candidate, norm};
use crate::network::NodeId;
use crate::point::orient;
use crate::provenance::JointUse;
use crate::{Measurement, ThirdConstraint};

/// A reference of a node for the joint and patch stages.
pub(super) struct Reference {
    /// o, p, q and their measured distances, as the single checks take them.
    pub cand: Candidate,
    /// The latest localization step among o, p and q.
    pub newest: u32,
    /// For a q measured to one base end only: the measurement to the
    /// other replaced by the interval the measurements imply
    /// ([`JointUse::implied_through_any`]), as `[o–q, p–q]`.
    pub implied: Option<[Measurement; 2]>,
}

impl<C: Criterion> Run<'_, C> {
    /// `i`'s references: base pairs (o, p) of its localized neighbours
    /// (the first [`LocalizerOptions::max_base_neighbors`](crate::localizer::LocalizerOptions::max_base_neighbors)
    /// placed, earliest first), each with every localized common neighbour
    /// q clearly off line ô–p̂ whose constraint to i is a measurement or a
    /// bound D > 0. With `half_linked`, also each localized q measured to
    /// one base end only whose distance to the other the measurements
    /// bound ([`Reference::implied`]; the patch's frame needs q only to
    /// name the side, and its region holds the true q all the same).
    pub(super) fn references(&self, i: NodeId, half_linked: bool) -> Vec<Reference> {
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
                let common = net
                    .common_neighbors(o, p)
                    .map(|(q, oq, pq)| (q, oq, pq, None));
                let half = half_linked
                    .then(|| self.half_linked_qs(o, p, i))
                    .into_iter()
                    .flatten();
                for (q, oq, pq, implied) in common.chain(half) {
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
                        implied,
                    });
                }
            }
        }
        out
    }

    /// The localized nodes measured to exactly one of o and p, with their
    /// distances to both (the missing one the midpoint of its implied
    /// interval, which only orders and places) and both as measurements.
    fn half_linked_qs(
        &self,
        o: NodeId,
        p: NodeId,
        i: NodeId,
    ) -> Vec<(NodeId, f64, f64, Option<[Measurement; 2]>)> {
        let net = self.net;
        let mut out = Vec::new();
        for (a, b) in [(o, p), (p, o)] {
            for &(q, d) in net.neighbors(a) {
                if q == b || q == i || self.nodes[q].step() == 0 || net.distance(b, q).is_some() {
                    continue;
                }
                let (Some(known), Some(implied)) = (
                    net.measurement(a, q),
                    JointUse::implied_through_any(net, |v| self.max_d1[v], b, q),
                ) else {
                    continue;
                };
                let mid = implied.estimate();
                out.push(if a == o {
                    (q, d, mid, Some([known, implied]))
                } else {
                    (q, mid, d, Some([implied, known]))
                });
            }
        }
        out
    }
}

//! The localizer's hook for the joint criterion ([`Joint`]): where a
//! visit's single checks decided nothing, the node's references whose
//! neighbourhood changed since its last visit are tried with every w
//! linked to o and p, localized or not
//! ([`JointOptions::unlocalized_neighbors`](crate::localizer::JointOptions::unlocalized_neighbors);
//! docs/coverage.md "Joint criterion").

use super::{Found, Run, Via};
use crate::criterion::{Criterion, Exact, Joint, JointNeighbor};
use crate::localizer::screen::{Candidate, norm};
use crate::network::NodeId;
use crate::point::orient;
use crate::provenance::JointUse;
use crate::{Decision, ThirdConstraint, Verdict};

impl<C: Criterion> Run<'_, C> {
    /// Tries the joint criterion on `i`'s references (base pairs of its
    /// localized neighbours, q a localized common neighbour of the base
    /// clearly off line ô–p̂) where o, p, q or some w was localized after
    /// clock `t`, within the node's joint budget; the first decision found.
    pub(super) fn decide_joint(&mut self, i: NodeId, t: u32) -> Option<Found> {
        let opts = self.loc.options;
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
        base.truncate(opts.max_base_neighbors.max(2));
        let joint = Joint {
            chain: opts.joint.chain,
            ..Joint::default()
        };
        let mut ws: Vec<(NodeId, JointNeighbor, u32)> = Vec::new();
        for a in 0..base.len() {
            for b in a + 1..base.len() {
                let ((o, oi, step_o), (p, pi, step_p)) = (base[a], base[b]);
                let Some((op, oh, ph)) = self.usable_base(o, p) else {
                    continue;
                };
                let base_len = norm(ph[0] - oh[0], ph[1] - oh[1]);
                // Every w the criterion may use; q must be localized too,
                // since i is placed on a side of q's estimate.
                let allowed =
                    |v: NodeId| opts.joint.unlocalized_neighbors || self.nodes[v].step() != 0;
                let common: Vec<(NodeId, f64, f64)> = net
                    .common_neighbors(o, p)
                    .filter(|&(v, _, _)| v != i && allowed(v))
                    .collect();
                // With half-linked neighbours, a w linked to i and to one of
                // o and p only (its other distance implied,
                // `JointUse::implied_band`); a half-linked w not linked to i
                // adds too little to pay for its sets (docs/coverage.md).
                let mut candidates: Vec<NodeId> = common.iter().map(|&(v, _, _)| v).collect();
                if opts.joint.half_linked_neighbors {
                    let linked = |a: NodeId, v: NodeId| net.distance(a, v).is_some();
                    candidates.extend(net.neighbors(i).iter().map(|&(v, _)| v).filter(|&v| {
                        v != o && v != p && allowed(v) && (linked(o, v) != linked(p, v))
                    }));
                }
                for &(q, oq, pq) in &common {
                    if self.nodes[q].step() == 0 {
                        continue;
                    }
                    let Some(qh) = self.est(q) else { continue };
                    let oq_len = norm(qh[0] - oh[0], qh[1] - oh[1]);
                    if !(orient(oh, ph, qh).abs() > 1e-9 * base_len * oq_len) {
                        continue;
                    }
                    // D ≤ 0 excludes nothing.
                    let third = JointUse::pair_constraint(net, |v| self.max_d1[v], q, i)
                        .filter(|t| !matches!(t, ThirdConstraint::RangeLower(d) if !(*d > 0.0)));
                    let Some(third) = third else {
                        continue;
                    };
                    let newest = step_o.max(step_p).max(self.nodes[q].step());
                    ws.clear();
                    for &w in &candidates {
                        if w == q {
                            continue;
                        }
                        let n = JointUse::neighbor_with(net, |v| self.max_d1[v], [o, p, q], i, w);
                        if let Some(n) = n {
                            ws.push((w, n, self.nodes[w].step()));
                        }
                    }
                    if ws.is_empty() || (newest <= t && ws.iter().all(|&(_, _, s)| s <= t)) {
                        continue;
                    }
                    // Neighbours linked to i first (a band constrains more
                    // than a lower bound), those linked to both o and p
                    // before half-linked ones, then the most recently
                    // localized, the waiting ones (step 0) last.
                    ws.sort_by_key(|&(w, n, s)| {
                        (
                            !matches!(n.wi, ThirdConstraint::Measured(_)),
                            net.distance(o, w).is_none() || net.distance(p, w).is_none(),
                            std::cmp::Reverse(s),
                            w,
                        )
                    });
                    ws.truncate(opts.joint.max_neighbors.max(1));
                    if self.nodes[i].joint_checks as usize >= opts.joint.max_checks_per_node {
                        return None;
                    }
                    self.nodes[i].joint_checks += 1;
                    self.stats.joint_checks += 1;
                    let cand = Candidate {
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
                        third: match third {
                            ThirdConstraint::Measured(m) => ThirdConstraint::qi(m.estimate()),
                            t => t,
                        },
                    };
                    let Ok(cfg) = self.config(i, &cand) else {
                        self.stats.errors += 1;
                        continue;
                    };
                    let neighbors: Vec<JointNeighbor> = ws.iter().map(|&(_, n, _)| n).collect();
                    let Ok(d) = joint.decide_cached(&cfg, &neighbors, &mut self.joint_cache) else {
                        self.stats.errors += 1;
                        continue;
                    };
                    if !matches!(d.verdict, Verdict::Same | Verdict::Opposite) {
                        continue;
                    }
                    let Some(z) = self.estimate(i, &cand, d.verdict) else {
                        self.stats.errors += 1;
                        continue;
                    };
                    // The single check's bounds, for the provenance.
                    let single = Exact::default().decide(&cfg).ok();
                    let decision = Decision {
                        verdict: d.verdict,
                        same: single.and_then(|s| s.same),
                        opposite: single.and_then(|s| s.opposite),
                    };
                    let use_of = |k: usize| JointUse {
                        node: ws[k].0,
                        neighbor: ws[k].1,
                    };
                    let used = d.by.map(use_of);
                    let chain = d.chain.iter().map(|&k| use_of(k)).collect();
                    self.stats.joint_decided += 1;
                    return Some((cand, cfg, decision, z, Via::Joint(used, chain)));
                }
            }
        }
        None
    }
}

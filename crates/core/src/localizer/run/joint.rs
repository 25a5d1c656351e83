//! The joint criterion ([`Joint`]) as an escalating stage of the
//! [`Pipeline`](crate::localizer::pipeline::Pipeline): where a visit's
//! single checks decided nothing, the node's references whose
//! neighbourhood changed since its last visit are tried with every w
//! linked to o and p, localized or not
//! ([`JointOptions::unlocalized_neighbors`](crate::localizer::JointOptions::unlocalized_neighbors);
//! docs/coverage.md "Joint criterion").

use super::Run;
use crate::criterion::{Criterion, Exact, Joint, JointCache, JointNeighbor};
use crate::localizer::pipeline::{Found, Stage};
use crate::localizer::screen::Candidate;
use crate::network::NodeId;
use crate::provenance::{JointUse, Theorem};
use crate::{Decision, ThirdConstraint, Verdict};

/// The joint criterion as a stage. Its cache holds the criterion's sets
/// that do not depend on the node decided (w's cut halves per
/// (o, p, q, w), i's cut regions per configuration); its state, the joint
/// checks spent per node (against
/// [`JointOptions::max_checks_per_node`](crate::localizer::JointOptions::max_checks_per_node)).
pub(in crate::localizer) struct JointStage;

impl<C: Criterion> Stage<C> for JointStage {
    type Cache = JointCache;
    type State = Vec<u32>;

    fn escalating(&self) -> bool {
        true
    }

    fn start(&self, nodes: usize) -> Vec<u32> {
        vec![0; nodes]
    }

    fn visit(
        &self,
        run: &mut Run<'_, C>,
        i: NodeId,
        since: u32,
        cache: &mut JointCache,
        checks: &mut Vec<u32>,
    ) -> Option<Found> {
        run.decide_joint(i, since, cache, checks)
    }
}

impl<C: Criterion> Run<'_, C> {
    /// Tries the joint criterion on `i`'s references (base pairs of its
    /// localized neighbours, q a localized common neighbour of the base
    /// clearly off line ô–p̂) where o, p, q or some w was localized after
    /// clock `t`, within the node's joint budget; the first decision found.
    fn decide_joint(
        &mut self,
        i: NodeId,
        t: u32,
        cache: &mut JointCache,
        checks: &mut [u32],
    ) -> Option<Found> {
        let opts = self.loc.options;
        let net = self.net;
        let joint = Joint {
            chain: opts.joint.chain,
            ..Joint::default()
        };
        let mut ws: Vec<(NodeId, JointNeighbor, u32)> = Vec::new();
        // Every w the criterion may use for the current base.
        let mut candidates: Vec<NodeId> = Vec::new();
        let mut current: Option<(NodeId, NodeId)> = None;
        for reference in self.references(i, false) {
            let Candidate { o, p, q, .. } = reference.cand;
            let newest = reference.newest;
            if current != Some((o, p)) {
                current = Some((o, p));
                candidates = self.joint_candidates(i, o, p);
            }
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
            if checks[i] as usize >= opts.joint.max_checks_per_node {
                return None;
            }
            checks[i] += 1;
            self.stats.joint_checks += 1;
            let cand = reference.cand;
            let Ok(cfg) = self.config(i, &cand) else {
                self.stats.errors += 1;
                continue;
            };
            let neighbors: Vec<JointNeighbor> = ws.iter().map(|&(_, n, _)| n).collect();
            let Ok(d) = joint.decide_cached(&cfg, &neighbors, cache) else {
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
            let mut found = Found::new(&cand, cfg, decision, Theorem::Three, z);
            found.provenance.joint = d.by.map(use_of);
            found.provenance.chain = d.chain.iter().map(|&k| use_of(k)).collect();
            self.stats.joint_decided += 1;
            return Some(found);
        }
        None
    }

    /// The nodes w that may be joint neighbours of `i` for the base (o, p):
    /// common neighbours of o and p (localized ones, and waiting ones with
    /// [`JointOptions::unlocalized_neighbors`](crate::localizer::JointOptions::unlocalized_neighbors)),
    /// and with [`JointOptions::half_linked_neighbors`](crate::localizer::JointOptions::half_linked_neighbors)
    /// the neighbours of i linked to one of o and p only (the other
    /// distance implied, `JointUse::implied_band`; a half-linked w not
    /// linked to i adds too little to pay for its sets, docs/coverage.md).
    fn joint_candidates(&self, i: NodeId, o: NodeId, p: NodeId) -> Vec<NodeId> {
        let opts = self.loc.options.joint;
        let net = self.net;
        let allowed = |v: NodeId| opts.unlocalized_neighbors || self.nodes[v].step() != 0;
        let mut candidates: Vec<NodeId> = net
            .common_neighbors(o, p)
            .map(|(v, _, _)| v)
            .filter(|&v| v != i && allowed(v))
            .collect();
        if opts.half_linked_neighbors {
            let linked = |a: NodeId, v: NodeId| net.distance(a, v).is_some();
            candidates.extend(
                net.neighbors(i)
                    .iter()
                    .map(|&(v, _)| v)
                    .filter(|&v| v != o && v != p && allowed(v) && (linked(o, v) != linked(p, v))),
            );
        }
        candidates
    }
}

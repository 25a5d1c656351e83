//! The propagation criterion ([`Propagation`]) as an escalating stage of
//! the [`Pipeline`](crate::localizer::pipeline::Pipeline): when the
//! worklist runs dry, each waiting node with a base is tried once more
//! with the patch of nodes around its reference (docs/coverage.md "The
//! patch").

use std::collections::HashMap;

use super::Run;
use crate::bilateration::local_coordinates;
use crate::criterion::{Criterion, Exact, Propagation};
use crate::localizer::pipeline::{Found, Stage};
use crate::localizer::screen::Candidate;
use crate::network::NodeId;
use crate::provenance::{JointUse, PatchUse, Theorem};
use crate::{Decision, Verdict};

/// The patch as a stage. Its cache holds the verdict per (i, o, p, q)
/// (a function of the network's measurements alone: the patch of a
/// reference is read off the network, never off estimates).
pub(in crate::localizer) struct PatchStage;

/// What the patch keeps for one run, per node.
pub(in crate::localizer) struct PatchState {
    /// Patch checks spent (against
    /// [`JointOptions::patch_checks_per_node`](crate::localizer::JointOptions::patch_checks_per_node)).
    checks: Vec<u32>,
    /// The clock at the node's last try (0 = never).
    tried: Vec<u32>,
}

impl<C: Criterion> Stage<C> for PatchStage {
    type Cache = HashMap<[NodeId; 4], Verdict>;
    type State = PatchState;

    fn escalating(&self) -> bool {
        true
    }

    fn start(&self, nodes: usize) -> PatchState {
        PatchState {
            checks: vec![0; nodes],
            tried: vec![0; nodes],
        }
    }

    fn dry(
        &self,
        run: &mut Run<'_, C>,
        cache: &mut Self::Cache,
        state: &mut PatchState,
    ) -> Option<(NodeId, Found)> {
        run.decide_stalled(cache, state)
    }
}

impl<C: Criterion> Run<'_, C> {
    /// One stalled node decided by the patch, if any: waiting nodes with
    /// two localized neighbours whose surroundings changed since their
    /// last try, the best-connected first.
    fn decide_stalled(
        &mut self,
        verdicts: &mut HashMap<[NodeId; 4], Verdict>,
        state: &mut PatchState,
    ) -> Option<(NodeId, Found)> {
        let mut waiting: Vec<NodeId> = (0..self.net.len())
            .filter(|&i| {
                let n = &self.nodes[i];
                n.placed.is_none() && n.localized_neighbors >= 2 && self.patch_changed(i, state)
            })
            .collect();
        waiting.sort_by_key(|&i| (std::cmp::Reverse(self.nodes[i].localized_neighbors), i));
        for i in waiting {
            state.tried[i] = self.clock;
            if let Some(found) = self.decide_patch(i, verdicts, &mut state.checks) {
                return Some((i, found));
            }
        }
        None
    }

    /// Whether a node within two hops of `i` was placed since `i`'s last
    /// patch try (its references and patches are made of such nodes).
    fn patch_changed(&self, i: NodeId, state: &PatchState) -> bool {
        let tried = state.tried[i];
        if tried == 0 {
            return true;
        }
        let newer = |v: NodeId| self.nodes[v].step() > tried;
        self.net
            .neighbors(i)
            .iter()
            .any(|&(j, _)| newer(j) || self.net.neighbors(j).iter().any(|&(k, _)| newer(k)))
    }

    /// Tries the propagation criterion on `i`'s references (as the joint
    /// stage enumerates them), within the node's patch budget.
    fn decide_patch(
        &mut self,
        i: NodeId,
        verdicts: &mut HashMap<[NodeId; 4], Verdict>,
        checks: &mut [u32],
    ) -> Option<Found> {
        let opts = self.loc.options;
        let net = self.net;
        let criterion = Propagation::default();
        for reference in self.references(i, opts.joint.patch_half_linked_q) {
            let cand = reference.cand;
            let Candidate {
                o,
                p,
                q,
                op,
                oi,
                pi,
                ..
            } = cand;
            // A base that places i badly: i nearly on line o–p, or the
            // base short against i's distances. The side would be
            // certified, but bilateration from such a base puts i far
            // off, and the nodes placed from it after it
            // (docs/accuracy.md, "The patch's placements").
            let (_, y) = local_coordinates(op, oi, pi);
            if !(op * y.abs() >= opts.joint.patch_min_sin * oi * pi) {
                continue;
            }
            // Asked before (this run or another of the same
            // network): the same patch, the same verdict.
            let key = [i, o, p, q];
            if verdicts.get(&key).is_some_and(|v| !v.is_decided()) {
                continue;
            }
            if checks[i] as usize >= opts.joint.patch_checks_per_node {
                return None;
            }
            checks[i] += 1;
            self.stats.patch_checks += 1;
            let Ok(cfg) = self.config_implied(i, &cand, reference.implied) else {
                self.stats.errors += 1;
                continue;
            };
            let members = self.patch_members([o, p, q, i]);
            let patch = PatchUse::patch_with(net, |v| self.max_d1[v], [o, p, q], i, &members);
            let Some(patch) = patch else {
                self.stats.errors += 1;
                continue;
            };
            let verdict = match verdicts.get(&key) {
                Some(&v) => v,
                None => {
                    let Ok(v) = criterion.decide(&cfg, &patch) else {
                        self.stats.errors += 1;
                        continue;
                    };
                    verdicts.insert(key, v);
                    v
                }
            };
            if !verdict.is_decided() {
                continue;
            }
            let Some(z) = self.estimate(i, &cand, verdict) else {
                self.stats.errors += 1;
                continue;
            };
            let single = Exact::default().decide(&cfg).ok();
            let decision = Decision {
                verdict,
                same: single.and_then(|s| s.same),
                opposite: single.and_then(|s| s.opposite),
            };
            self.stats.patch_decided += 1;
            let mut found = Found::new(&cand, cfg, decision, Theorem::Four, z);
            found.provenance.patch = Some(PatchUse { members, patch });
            return Some(found);
        }
        None
    }

    /// The members of a reference's patch, in tiers, at most
    /// [`JointOptions::patch_members`](crate::localizer::JointOptions::patch_members)
    /// (localized or waiting: the criterion reads measurements only):
    /// first the nodes measured to o or p and to i, q or both base ends
    /// (those linked to i first, then to both base ends, then to q); then,
    /// for each of [`JointOptions::patch_hops`](crate::localizer::JointOptions::patch_hops),
    /// nodes measured to neither base end whose distances to both the
    /// measurements bound ([`JointUse::implied_through_any`]): in the first
    /// hop those linked to i or q, in later ones those linked to two
    /// members already chosen (i first, then q, then the most links).
    fn patch_members(&self, [o, p, q, i]: [NodeId; 4]) -> Vec<NodeId> {
        let net = self.net;
        let linked = |a: NodeId, b: NodeId| net.distance(a, b).is_some();
        let cap = self.loc.options.joint.patch_members;
        let mut near: Vec<NodeId> = net
            .neighbors(o)
            .iter()
            .chain(net.neighbors(p))
            .map(|&(v, _)| v)
            .filter(|&v| ![o, p, q, i].contains(&v))
            .filter(|&v| linked(v, i) || linked(v, q) || (linked(v, o) && linked(v, p)))
            .collect();
        near.sort_unstable();
        near.dedup();
        if self.loc.options.joint.patch_hops > 0 {
            // Measured to one base end and to two of these.
            let ends: Vec<NodeId> = [q, i].into_iter().chain(near.iter().copied()).collect();
            let mut more: Vec<NodeId> = net
                .neighbors(o)
                .iter()
                .chain(net.neighbors(p))
                .map(|&(v, _)| v)
                .filter(|&v| ![o, p].contains(&v) && !ends.contains(&v))
                .filter(|&v| ends.iter().filter(|&&u| linked(u, v)).count() >= 2)
                .collect();
            near.append(&mut more);
            near.sort_unstable();
            near.dedup();
        }
        near.sort_by_key(|&v| {
            (
                !linked(v, i),
                !(linked(v, o) && linked(v, p)),
                !linked(v, q),
                v,
            )
        });
        near.truncate(cap);
        let bounded = |v: NodeId| {
            [o, p]
                .into_iter()
                .all(|a| JointUse::implied_through_any(net, |u| self.max_d1[u], a, v).is_some())
        };
        // Every tier is found before any is cut to the cap: a node of a
        // later tier linked to i constrains it more than one of the first
        // linked to q alone.
        let mut pool: Vec<NodeId> = Vec::new();
        for hop in 0..self.loc.options.joint.patch_hops {
            let ends: Vec<NodeId> = [q, i]
                .into_iter()
                .chain(near.iter().copied())
                .chain(pool.iter().copied())
                .collect();
            let sources: &[NodeId] = if hop == 0 { &[i, q] } else { &ends };
            let mut tier: Vec<NodeId> = sources
                .iter()
                .flat_map(|&u| net.neighbors(u).iter().map(|&(v, _)| v))
                .filter(|&v| ![o, p, q, i].contains(&v) && !linked(v, o) && !linked(v, p))
                .filter(|v| !near.contains(v) && !pool.contains(v))
                .filter(|&v| hop == 0 || ends.iter().filter(|&&u| linked(u, v)).count() >= 2)
                .collect();
            tier.sort_unstable();
            tier.dedup();
            tier.retain(|&v| bounded(v));
            pool.append(&mut tier);
        }
        let ends: Vec<NodeId> = [q, i]
            .into_iter()
            .chain(near.iter().copied())
            .chain(pool.iter().copied())
            .collect();
        let links = |v: NodeId| ends.iter().filter(|&&u| linked(u, v)).count();
        pool.sort_by_key(|&v| (!linked(v, i), !linked(v, q), std::cmp::Reverse(links(v)), v));
        pool.truncate(cap - near.len());
        near.append(&mut pool);
        near
    }
}

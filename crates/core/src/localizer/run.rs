//! The worklist of one localization run: announce, visit, check, accept.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::place::Side;
use super::screen::{Base, Candidate, Screen, norm, screen};
use super::{
    Estimator, JointMode, Localization, LocalizeStats, Localizer, NodeStatus, Refinement,
    UnlocalizedReason,
};
use crate::bi_boundary::range_lower;
use crate::bilateration::{local_coordinates, onto_side, place};
use crate::criterion::{CheckCache, Criterion, JointCache};
use crate::network::{Network, NodeId};
use crate::point::{Point, orient};
use crate::provenance::{JointUse, PatchUse, Provenance, Theorem};
use crate::{Decision, LocalConfig, Measurement, ThirdConstraint, Verdict};

/// What the run knows of one node.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct NodeState {
    /// The estimate and the localization step that placed it (1 = the
    /// initial triangle); `None` while unlocalized.
    pub placed: Option<(Point, u32)>,
    /// Value of the run's clock at the node's last visit (0 = never).
    pub last_visit: u32,
    /// Localized neighbours.
    pub localized_neighbors: u32,
    /// Some reference was enumerated for it.
    pub seen: bool,
    /// Some reference came out inconsistent.
    pub inconsistent: bool,
    /// Criterion calls spent on it so far (against
    /// [`LocalizerOptions::max_checks_per_node`](super::LocalizerOptions::max_checks_per_node)).
    pub checks: u32,
    /// Joint checks spent on it so far (against
    /// [`JointOptions::max_checks_per_node`](super::JointOptions::max_checks_per_node)).
    pub joint_checks: u32,
    /// Patch checks spent on it so far (against
    /// [`JointOptions::patch_checks_per_node`](super::JointOptions::patch_checks_per_node)).
    pub patch_checks: u32,
    /// The clock at its last try by the patch hook (0 = never).
    pub patch_tried: u32,
    /// The clock and localized-neighbour count of its latest heap entry: a
    /// second entry with both equal would be popped after it and skipped
    /// as stale, so it is not pushed (a dense network's 2-hop
    /// announcements would otherwise push each node once per common
    /// localized neighbour).
    pub queued: (u32, u32),
}

impl NodeState {
    /// The localization step (0 = unlocalized).
    pub fn step(&self) -> u32 {
        self.placed.map_or(0, |(_, s)| s)
    }

    pub fn estimate(&self) -> Option<Point> {
        self.placed.map(|(z, _)| z)
    }
}

mod joint;
mod patch;
mod references;

/// A decided reference, ready to be accepted.
type Found = (Candidate, LocalConfig, Decision, Point, Via);

/// Which criterion decided a reference.
#[derive(Debug, Clone)]
enum Via {
    /// The run's criterion (Theorems 1–2).
    Single,
    /// The joint criterion, with the neighbour w that excluded the side
    /// (`None`: i's region cut by q alone was empty) and those whose cuts
    /// came before it.
    Joint(Option<JointUse>, Vec<JointUse>),
    /// The propagation criterion, with the patch it excluded the side by.
    Patch(PatchUse),
}

/// The single checks' decisions per (i, o, p, q) with the configuration
/// asked ([`Run::single_verdicts`]).
pub(super) type SingleVerdicts = std::collections::HashMap<[NodeId; 4], (LocalConfig, Decision)>;

pub(super) struct Run<'a, C: Criterion> {
    pub loc: &'a Localizer<C, dyn Estimator + 'a>,
    pub net: &'a Network,
    /// L = max D¹ − ε per node (per edge: the largest lower end; D_qi needs
    /// nothing else of the bi-boundary model).
    pub(super) max_d1: Vec<Option<f64>>,
    eps: f64,
    tri: [NodeId; 3],
    pub nodes: Vec<NodeState>,
    pub provenance: Vec<Option<Provenance>>,
    clock: u32,
    /// Nodes to visit: (localized neighbours, FIFO order, clock of the
    /// change that queued it, node). An entry is stale once the node was
    /// visited at or after that clock.
    heap: BinaryHeap<(u32, Reverse<u64>, u32, NodeId)>,
    seq: u64,
    pub(super) stats: LocalizeStats,
    // Scratch, reused across visits.
    pub(super) base: Vec<(NodeId, f64, u32)>,
    cands: Vec<Candidate>,
    pub anchors: Vec<(Point, f64)>,
    /// `mark[j] == stamp` iff j is a neighbour of the node being visited,
    /// at measured distance `mark_d[j]`.
    mark: Vec<u64>,
    mark_d: Vec<f64>,
    stamp: u64,
    /// R_q of recent references (many nodes are checked against the same
    /// one in quick succession).
    cache: C::Cache,
    /// The joint criterion's sets that do not depend on the node decided
    /// (w's cut halves per (o, p, q, w), i's cut regions per
    /// configuration), built once per localization.
    pub(super) joint_cache: JointCache,
    /// The patch's verdicts per (i, o, p, q) (functions of the network's
    /// measurements alone, shared by the runs of one localization).
    pub(super) patch_verdicts: std::collections::HashMap<[NodeId; 4], Verdict>,
    /// The single checks' decisions per (i, o, p, q), with the
    /// configuration each was decided on: a later search (a retry of the
    /// node, another run of the same localization) that asks the same
    /// configuration again gets the decision the criterion gave.
    pub(super) single_verdicts: SingleVerdicts,
    /// Placed nodes, and the count at which the next incremental global
    /// re-solve runs ([`Refinement::Global`]).
    placed: usize,
    next_resolve: usize,
    /// Whether the incremental re-solves run (with [`Refinement::Global`],
    /// except in the second start of [`Localizer::localize`](super::Localizer::localize)).
    pub(super) incremental: bool,
    /// Whether the joint hook runs after undecided visits.
    pub(super) joint: bool,
}

impl<'a, C: Criterion> Run<'a, C> {
    pub fn new(
        loc: &'a Localizer<C, dyn Estimator + 'a>,
        net: &'a Network,
        tri: [NodeId; 3],
        placed: [Point; 3],
    ) -> Self {
        let n = net.len();
        let mut run = Self {
            loc,
            net,
            max_d1: (0..n).map(|v| net.max_neighbor_lower(v)).collect(),
            eps: net.eps(),
            tri,
            nodes: vec![NodeState::default(); n],
            provenance: vec![None; n],
            clock: 1,
            heap: BinaryHeap::new(),
            seq: 0,
            stats: LocalizeStats::default(),
            base: Vec::new(),
            cands: Vec::new(),
            anchors: Vec::new(),
            mark: vec![0; n],
            mark_d: vec![0.0; n],
            stamp: 0,
            cache: C::Cache::default(),
            joint_cache: JointCache::default(),
            patch_verdicts: std::collections::HashMap::new(),
            single_verdicts: SingleVerdicts::default(),
            incremental: loc.options.refinement == Refinement::Global,
            joint: loc.options.joint.mode == JointMode::Every,
            placed: 3,
            next_resolve: 8,
        };
        for (&v, &z) in tri.iter().zip(placed.iter()) {
            run.nodes[v].placed = Some((z, 1));
        }
        for v in tri {
            run.announce(v);
        }
        run
    }

    /// The estimate of `j`, if placed.
    pub fn est(&self, j: NodeId) -> Option<Point> {
        self.nodes[j].estimate()
    }

    /// Tells the nodes whose references the newly localized `v` can be part
    /// of: its neighbours (v as o, p or q) and the neighbours of its
    /// localized neighbours (v as q of a base (o, p) of theirs). Each is
    /// queued for a visit, which tries exactly the references that are new.
    fn announce(&mut self, v: NodeId) {
        for &(j, _) in self.net.neighbors(v) {
            let node = &mut self.nodes[j];
            if node.placed.is_none() {
                node.localized_neighbors += 1;
                self.queue(j);
            }
        }
        for &(o, _) in self.net.neighbors(v) {
            if self.nodes[o].placed.is_some() {
                for &(j, _) in self.net.neighbors(o) {
                    self.queue(j);
                }
            }
        }
    }

    /// Queues `j` for a visit if it is waiting and has a base.
    fn queue(&mut self, j: NodeId) {
        let node = &mut self.nodes[j];
        let entry = (self.clock, node.localized_neighbors);
        if node.placed.is_none()
            && node.localized_neighbors >= 2
            && node.last_visit < self.clock
            && node.queued != entry
        {
            node.queued = entry;
            self.seq += 1;
            self.heap
                .push((node.localized_neighbors, Reverse(self.seq), self.clock, j));
        }
    }

    /// Visits queued nodes until none is left: every node is retried
    /// whenever a reference of it appears, so when this returns no waiting
    /// node has an untried reference (within its budget and the bases of
    /// [`LocalizerOptions::max_base_neighbors`](super::LocalizerOptions::max_base_neighbors)).
    pub fn run(&mut self) {
        loop {
            while let Some((_, _, queued, i)) = self.heap.pop() {
                let node = &self.nodes[i];
                if node.placed.is_some() || node.last_visit >= queued {
                    continue;
                }
                self.visit(i);
            }
            // Dry: the patch may decide a stalled node, whose placement
            // queues its neighbours again.
            if !(self.joint && self.loc.options.joint.patch) {
                break;
            }
            match self.decide_stalled() {
                Some((i, found)) => self.accept(i, found),
                None => break,
            }
        }
    }

    /// Tries the new references of `i`, clearly decisive ones at once, the
    /// rest best-ranked first, and places `i` on the first decided one.
    fn visit(&mut self, i: NodeId) {
        self.stats.visits += 1;
        let t = self.nodes[i].last_visit;
        self.nodes[i].last_visit = self.clock;
        let mut cands = std::mem::take(&mut self.cands);
        cands.clear();
        let found = match self.new_references(i, t, &mut cands) {
            Some(found) => Some(found),
            None => self.decide_ranked(i, &mut cands),
        };
        let found = match found {
            None if self.joint => self.decide_joint(i, t),
            found => found,
        };
        self.cands = cands;
        if let Some(found) = found {
            self.accept(i, found);
        }
    }

    /// Enumerates the references of `i` with at least one member localized
    /// after clock `t` into `cands`, screened and scored. A reference scoring
    /// at least [`LocalizerOptions::early_score`](super::LocalizerOptions::early_score)
    /// is checked at once (in dense networks it almost always decides, and
    /// ranking everything would cost more than the check); the first one
    /// that decides ends the enumeration and is returned.
    fn new_references(&mut self, i: NodeId, t: u32, cands: &mut Vec<Candidate>) -> Option<Found> {
        let net = self.net;
        let opts = self.loc.options;
        let stamp = self.mark_neighbors(i);
        let mut base = std::mem::take(&mut self.base);
        base.clear();
        base.extend(net.neighbors(i).iter().filter_map(|&(j, d)| {
            let step = self.nodes[j].step();
            (step != 0).then_some((j, d, step))
        }));
        base.sort_unstable_by_key(|&(j, _, step)| (step, j));
        base.truncate(opts.max_base_neighbors.max(2));
        let mut found = None;
        // Every pair of localized neighbours, in both orders: the regions
        // of (o, p) and (p, o) are different outer approximations of the
        // same set (p's uncertainty is swept, o's is not), and either may
        // decide. The earlier-localized end as o is tried first.
        let pairs = (0..base.len())
            .flat_map(|a| (a + 1..base.len()).map(move |b| (a, b)))
            .flat_map(|(a, b)| [(a, b, false), (b, a, true)]);
        'pairs: for (a, b, swapped) in pairs {
            let (o, oi, step_o) = base[a];
            let (p, pi, step_p) = base[b];
            let Some((op, oh, ph)) = self.usable_base(o, p) else {
                continue;
            };
            let base_len = norm(ph[0] - oh[0], ph[1] - oh[1]);
            let base_new = step_o.max(step_p) > t;
            let geometry = Base::new(op, oi, pi);
            for (q, oq, pq) in net.common_neighbors(o, p) {
                let step_q = self.nodes[q].step();
                if step_q == 0 || q == i || !(base_new || step_q > t) {
                    continue;
                }
                self.nodes[i].seen = true;
                self.stats.candidates += 1;
                let Some(qh) = self.est(q) else { continue };
                // q̂ must be clearly off line ô–p̂ to define a side.
                let oq_len = norm(qh[0] - oh[0], qh[1] - oh[1]);
                if !(orient(oh, ph, qh).abs() > 1e-9 * base_len * oq_len) {
                    continue;
                }
                let Some(third) = self.third_constraint(q, i, stamp) else {
                    // D_qi ≤ 0 excludes nothing.
                    self.stats.screened += 1;
                    continue;
                };
                let score = match screen(&geometry, oq, pq, third, self.eps) {
                    Screen::SurelyAmbiguous => {
                        self.stats.screened += 1;
                        continue;
                    }
                    Screen::Score(s) => s,
                };
                let cand = Candidate {
                    score,
                    swapped,
                    o,
                    p,
                    q,
                    op,
                    oq,
                    pq,
                    oi,
                    pi,
                    third,
                };
                if !swapped && score >= opts.early_score && self.within_budget(i) {
                    if let Some(f) = self.check(i, &cand) {
                        found = Some(f);
                        break 'pairs;
                    }
                } else {
                    cands.push(cand);
                }
            }
        }
        self.base = base;
        found
    }

    /// Decides `i` from its candidate references, best score first (ties in
    /// enumeration order), those with the base in localization order before
    /// the swapped ones, within the node's budget of criterion calls;
    /// references the budget leaves untried are counted
    /// ([`LocalizeStats::over_budget`](super::LocalizeStats::over_budget)).
    fn decide_ranked(&mut self, i: NodeId, cands: &mut [Candidate]) -> Option<Found> {
        cands.sort_by(|a, b| a.swapped.cmp(&b.swapped).then(b.score.total_cmp(&a.score)));
        for (k, cand) in cands.iter().enumerate() {
            if !self.within_budget(i) {
                self.stats.over_budget += (cands.len() - k) as u64;
                return None;
            }
            if let Some(found) = self.check(i, cand) {
                return Some(found);
            }
        }
        None
    }

    /// Whether `i` may still be checked.
    fn within_budget(&self, i: NodeId) -> bool {
        (self.nodes[i].checks as usize) < self.loc.options.max_checks_per_node
    }

    /// Marks i's neighbours for O(1) lookup of d̂_qi; returns the stamp
    /// that [`Run::third_constraint`] takes.
    pub(super) fn mark_neighbors(&mut self, i: NodeId) -> u64 {
        self.stamp += 1;
        for &(j, d) in self.net.neighbors(i) {
            self.mark[j] = self.stamp;
            self.mark_d[j] = d;
        }
        self.stamp
    }

    /// d̂_op and the estimates ô, p̂ when (o, p) can be a base: measured,
    /// with a positive lower end (d̂_op > ε for a reading), both placed and
    /// apart.
    pub(super) fn usable_base(&self, o: NodeId, p: NodeId) -> Option<(f64, Point, Point)> {
        let op = self.net.distance(o, p)?;
        // o and p must be apart by every distance the measurement allows
        // (a configuration whose d_op may be 0 fixes no frame).
        let apart = match self.net.measurement(o, p)? {
            Measurement::Reading(d) => d > self.eps,
            Measurement::Interval([lo, _]) => lo > 0.0,
        };
        if !apart {
            return None;
        }
        let (oh, ph) = (self.est(o)?, self.est(p)?);
        (norm(ph[0] - oh[0], ph[1] - oh[1]) > 0.0).then_some((op, oh, ph))
    }

    /// Theorem 2's d̂_qi when i–q was measured (i's neighbours are marked
    /// with `stamp`), else Theorem 1's bound; `None` when it is ≤ 0.
    pub(super) fn third_constraint(
        &self,
        q: NodeId,
        i: NodeId,
        stamp: u64,
    ) -> Option<ThirdConstraint> {
        if self.mark[q] == stamp {
            return Some(ThirdConstraint::qi(self.mark_d[q]));
        }
        let ranges = (self.net.range(q), self.net.range(i));
        match range_lower(ranges, (self.max_d1[q], self.max_d1[i])) {
            Some(d) if d > 0.0 => Some(ThirdConstraint::RangeLower(d)),
            _ => None,
        }
    }

    /// The configuration of `cand` for node `i`: readings ± ε, or, on a
    /// network whose edges carry their own bounds, each edge's interval.
    pub(super) fn config(
        &self,
        i: NodeId,
        cand: &Candidate,
    ) -> Result<LocalConfig, crate::ConfigError> {
        self.config_implied(i, cand, None)
    }

    /// [`Run::config`], with o–q and p–q given (`implied`: a q measured to
    /// one base end only, the other's interval implied).
    pub(super) fn config_implied(
        &self,
        i: NodeId,
        cand: &Candidate,
        implied: Option<[Measurement; 2]>,
    ) -> Result<LocalConfig, crate::ConfigError> {
        if !self.net.has_edge_bounds() && implied.is_none() {
            return LocalConfig::new(
                self.eps, cand.op, cand.oq, cand.pq, cand.oi, cand.pi, cand.third,
            );
        }
        let (o, p, q) = (cand.o, cand.p, cand.q);
        let m = |a, b, d: f64| self.net.measurement(a, b).unwrap_or(d.into());
        let [oq, pq] = implied.unwrap_or([m(o, q, cand.oq), m(p, q, cand.pq)]);
        let third = match cand.third {
            ThirdConstraint::Measured(d) => ThirdConstraint::Measured(m(q, i, d.estimate())),
            t @ ThirdConstraint::RangeLower(_) => t,
        };
        LocalConfig::from_measurements(
            Some(self.eps),
            [m(o, p, cand.op), oq, pq, m(o, i, cand.oi), m(p, i, cand.pi)],
            third,
        )
    }

    /// Runs the criterion on one reference; `Some` when it decides a side.
    fn check(&mut self, i: NodeId, cand: &Candidate) -> Option<Found> {
        let Ok(cfg) = self.config(i, cand) else {
            self.stats.errors += 1;
            return None;
        };
        self.stats.checks += 1;
        self.nodes[i].checks += 1;
        let key = [i, cand.o, cand.p, cand.q];
        let decided = match self.single_verdicts.get(&key) {
            Some(&(asked, decision)) if asked == cfg => Ok(decision),
            _ => {
                let decided = self.loc.criterion.decide_cached(&cfg, &mut self.cache);
                if let Ok(decision) = decided {
                    self.single_verdicts.insert(key, (cfg, decision));
                }
                decided
            }
        };
        match decided {
            Ok(decision) => match decision.verdict {
                Verdict::Same | Verdict::Opposite => match self.estimate(i, cand, decision.verdict)
                {
                    Some(z) => Some((*cand, cfg, decision, z, Via::Single)),
                    None => {
                        self.stats.errors += 1;
                        None
                    }
                },
                Verdict::Ambiguous => {
                    self.stats.ambiguous += 1;
                    None
                }
                Verdict::Inconsistent => {
                    self.stats.inconsistent += 1;
                    self.nodes[i].inconsistent = true;
                    None
                }
            },
            Err(_) => {
                self.stats.errors += 1;
                None
            }
        }
    }

    /// The placed neighbours of `i` with their measured distances: the
    /// anchors of its refinement.
    pub fn anchors_of(&self, i: NodeId, anchors: &mut Vec<(Point, f64)>) {
        super::place::anchors_of(self.net, |j| self.est(j), i, anchors);
    }

    /// The estimate of `i` from a decided reference: bilateration placed on
    /// the decided side, then (optionally) refined. `None` when it is not
    /// finite (absurdly large inputs); the reference is then not used.
    pub(super) fn estimate(
        &mut self,
        i: NodeId,
        cand: &Candidate,
        verdict: Verdict,
    ) -> Option<Point> {
        let (oh, ph, qh) = (self.est(cand.o)?, self.est(cand.p)?, self.est(cand.q)?);
        let q_side = orient(oh, ph, qh).signum();
        let side = match verdict {
            Verdict::Same => q_side,
            _ => -q_side,
        };
        let (x, y) = local_coordinates(cand.op, cand.oi, cand.pi);
        let mut z = place(oh, ph, side, x, y);
        if !(z[0].is_finite() && z[1].is_finite()) {
            return None;
        }
        if self.loc.options.refine && self.loc.options.refinement != Refinement::None {
            let mut anchors = std::mem::take(&mut self.anchors);
            self.anchors_of(i, &mut anchors);
            let refined = self.refine_from_starts(
                z,
                &anchors,
                Side {
                    reference: [oh, ph, qh],
                    side,
                },
            );
            self.anchors = anchors;
            if refined[0].is_finite() && refined[1].is_finite() {
                z = refined;
            }
        }
        // On the certified side by the margin every later check uses.
        let z = onto_side([oh, ph, qh], side, z);
        (z[0].is_finite() && z[1].is_finite()).then_some(z)
    }

    fn accept(&mut self, i: NodeId, (cand, cfg, decision, z, via): Found) {
        self.clock += 1;
        self.nodes[i].placed = Some((z, self.clock));
        self.provenance[i] = Some(Provenance {
            reference: [cand.o, cand.p, cand.q],
            theorem: match via {
                Via::Joint(..) => Theorem::Three,
                Via::Patch(_) => Theorem::Four,
                Via::Single => Theorem::of(&cfg),
            },
            verdict: decision.verdict,
            same: decision.same,
            opposite: decision.opposite,
            config: cfg,
            step: self.clock,
            joint: match &via {
                Via::Joint(used, _) => *used,
                Via::Single | Via::Patch(_) => None,
            },
            chain: match &via {
                Via::Joint(_, chain) => chain.clone(),
                Via::Single | Via::Patch(_) => Vec::new(),
            },
            patch: match via {
                Via::Patch(used) => Some(used),
                Via::Single | Via::Joint(..) => None,
            },
        });
        self.announce(i);
        self.placed += 1;
        let opts = &self.loc.options;
        if self.incremental
            && self.placed >= self.next_resolve
            && self.placed <= opts.global.resolve_max_nodes
        {
            self.resolve();
        }
    }

    /// Incremental re-solve: the global side-keeping solve of everything
    /// placed so far, on a geometric schedule (every time the placed set
    /// has grown by [`GlobalOptions::resolve_growth`]), so that an
    /// ill-conditioned early placement is corrected by the redundancy of
    /// its later neighbours before the nodes placed from it turn it into a
    /// folded region (docs/accuracy.md). Moves keep every certified side.
    ///
    /// [`GlobalOptions::resolve_growth`]: crate::solve::global::GlobalOptions::resolve_growth
    fn resolve(&mut self) {
        let opts = self.loc.options.global;
        let est: Vec<Option<Point>> = self.nodes.iter().map(NodeState::estimate).collect();
        let solved = self.loc.estimator.resolve(
            self.net,
            &est,
            &self.provenance,
            self.tri,
            &self.loc.options,
        );
        for (node, z) in self.nodes.iter_mut().zip(solved.into_iter().flatten()) {
            if let (Some((_, step)), Some(z)) = (node.placed, z) {
                node.placed = Some((z, step));
            }
        }
        let grown = (self.placed as f64 * opts.resolve_growth.max(1.0)).ceil() as usize;
        self.next_resolve = grown.max(self.placed + 1);
    }

    pub fn finish(self) -> Localization {
        let reused_regions = self.cache.hits();
        let status = (0..self.net.len())
            .map(|i| {
                let node = &self.nodes[i];
                if self.tri.contains(&i) {
                    NodeStatus::Initial
                } else if let Some(p) = &self.provenance[i] {
                    NodeStatus::Localized(p.clone())
                } else if node.inconsistent {
                    NodeStatus::Unlocalized(UnlocalizedReason::Inconsistent)
                } else if node.seen {
                    NodeStatus::Unlocalized(UnlocalizedReason::AlwaysAmbiguous)
                } else {
                    NodeStatus::Unlocalized(UnlocalizedReason::TooFewLocalizedNeighbors)
                }
            })
            .collect();
        Localization {
            initial: self.tri,
            estimates: self.nodes.iter().map(NodeState::estimate).collect(),
            status,
            stats: LocalizeStats {
                reused_regions,
                ..self.stats
            },
            global: None,
        }
    }
}

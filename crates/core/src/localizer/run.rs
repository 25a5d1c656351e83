//! The worklist of one localization run: announce, visit, accept. What a
//! visit (and a dry worklist) tries is the [`Pipeline`]'s stages: the
//! single checks ([`single`]), the joint criterion ([`joint`]) and the
//! patch ([`patch`]).

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use super::pipeline::{Found, Pipeline};
use super::place::Side;
use super::screen::{Candidate, norm};
use super::suspects::Violation;
use super::{
    Estimator, JointMode, Localization, LocalizeStats, Localizer, NodeStatus, Refinement,
    UnlocalizedReason,
};
use crate::bi_boundary::absent_lower;
use crate::bilateration::{local_coordinates, onto_side, place};
use crate::criterion::Criterion;
use crate::network::{Network, NodeId};
use crate::point::{Point, orient};
use crate::provenance::Provenance;
use crate::{LocalConfig, Measurement, ThirdConstraint, Verdict};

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

mod carried;
mod joint;
mod patch;
mod references;
mod single;

pub(super) use carried::CarriedStage;
pub(super) use joint::JointStage;
pub(super) use patch::PatchStage;
pub(super) use single::SingleStage;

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
    /// Placed nodes, and the count at which the next incremental global
    /// re-solve runs ([`Refinement::Global`]).
    placed: usize,
    next_resolve: usize,
    /// Whether the incremental re-solves run (with [`Refinement::Global`],
    /// except in the second start of [`Localizer::localize`](super::Localizer::localize)).
    pub(super) incremental: bool,
    /// Whether the pipeline's escalating stages (the joint criterion, the
    /// patch) run.
    pub(super) joint: bool,
    /// The readings of each inconsistent reference met
    /// ([`suspects`](super::suspects)).
    pub(super) violations: Vec<Violation>,
    /// Readings no decision may rest on: the suspects of an earlier pass
    /// ([`Pipeline::banned`]).
    pub(super) banned: std::collections::HashSet<[NodeId; 2]>,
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
            incremental: loc.options.refinement == Refinement::Global,
            joint: loc.options.joint.mode == JointMode::Every,
            placed: 3,
            next_resolve: 8,
            violations: Vec::new(),
            banned: Default::default(),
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
    /// Each visit walks `pipeline`'s stages in order until one decides;
    /// when the worklist runs dry they may decide a stalled node, whose
    /// placement queues its neighbours again.
    pub fn run(&mut self, pipeline: &mut Pipeline<'_, C>) {
        if !pipeline.banned.is_empty() {
            self.ban(&pipeline.banned);
        }
        pipeline.start(self.net.len());
        loop {
            while let Some((_, _, queued, i)) = self.heap.pop() {
                let node = &self.nodes[i];
                if node.placed.is_some() || node.last_visit >= queued {
                    continue;
                }
                self.visit(i, pipeline);
            }
            match pipeline.dry(self, self.joint) {
                Some((i, found)) => self.accept(i, found),
                None => break,
            }
        }
        pipeline.finish(&mut self.stats);
    }

    /// Visits `i`: the first stage that decides it places it.
    fn visit(&mut self, i: NodeId, pipeline: &mut Pipeline<'_, C>) {
        self.stats.visits += 1;
        let t = self.nodes[i].last_visit;
        self.nodes[i].last_visit = self.clock;
        if let Some(found) = pipeline.visit(self, i, t, self.joint) {
            self.accept(i, found);
        }
    }

    /// Bans `banned`: no decision reads them. L keeps every link, so
    /// that a provenance still matches the network
    /// ([`Provenance::matches_network`]); under a fault budget the cases
    /// take D from the (K + 1)-th longest link anyway.
    fn ban(&mut self, banned: &std::collections::HashSet<[NodeId; 2]>) {
        self.banned = banned.clone();
    }

    /// Whether a reference of `i` reads a banned reading.
    pub(super) fn reads_banned(&self, i: NodeId, cand: &Candidate) -> bool {
        let (o, p, q) = (cand.o, cand.p, cand.q);
        !self.banned.is_empty()
            && [(o, p), (o, q), (p, q), (o, i), (p, i), (q, i)]
                .iter()
                .any(|&(a, b)| self.banned.contains(&crate::provenance::pair(a, b)))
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
        match absent_lower(self.net, |v| self.max_d1[v], q, i) {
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

    /// The placed neighbours of `i` with their measured distances: the
    /// anchors of its refinement.
    pub fn anchors_of(&self, i: NodeId, anchors: &mut Vec<(Point, f64)>) {
        super::place::anchors_of(self.net, |j| self.est(j), i, anchors);
    }

    /// The estimate of `i` from a decided reference: bilateration placed on
    /// the decided side, then (optionally) refined. `None` when it is not
    /// finite (absurdly large inputs), or when the refinement declines it
    /// ([`pinned`](super::place::pinned)); the reference is then not used.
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
        if self.loc.options.refinement != Refinement::None {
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
            let refined = refined?;
            if refined[0].is_finite() && refined[1].is_finite() {
                z = refined;
            }
        }
        // On the certified side by the margin every later check uses.
        let z = onto_side([oh, ph, qh], side, z);
        (z[0].is_finite() && z[1].is_finite()).then_some(z)
    }

    /// Places `i` as a stage decided it, at the next step.
    fn accept(&mut self, i: NodeId, found: Found) {
        let Found {
            mut provenance,
            estimate,
        } = found;
        self.clock += 1;
        self.nodes[i].placed = Some((estimate, self.clock));
        provenance.step = self.clock;
        self.provenance[i] = Some(provenance);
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
    /// [`GlobalOptions::resolve_growth`]: crate::solve::options::GlobalOptions::resolve_growth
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
            stats: self.stats,
            global: None,
            suspects: Vec::new(),
        }
    }
}

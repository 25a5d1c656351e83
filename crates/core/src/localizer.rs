//! The [`Localizer`]: Algorithm 1 of Guo et al. with certified decisions, a
//! worklist, and provenance for every node.
//!
//! # What it does
//!
//! 1. Choose the initial triangle (o, p, q) ([`crate::triangle`]) and place
//!    it: o at the origin, p on +x, q above.
//! 2. Repeatedly take an unlocalized node `i` with at least two localized
//!    neighbours and try references: every pair (o, p) of localized
//!    neighbours of `i` that are themselves neighbours (with d̂_op > ε), and
//!    every localized `q` adjacent to both o and p. Theorem 2 applies when
//!    i–q was measured, Theorem 1 (with D_qi from the
//!    [bi-boundary model](crate::bi_boundary)) otherwise. The first
//!    reference whose verdict is `Same` or `Opposite` places `i`
//!    ([`crate::estimate`]) and records its [`Provenance`].
//! 3. Decisions read **measured** distances only ([`Provenance::config`] is
//!    built from the network's edges), never distances between estimates.
//!    So with every measurement within ±ε of the truth and the link
//!    assumption of [`crate::bi_boundary`], no localized node is flipped.
//! 4. Estimates are refined by least squares against all localized
//!    neighbours when placed, and polished in
//!    [`LocalizerOptions::polish_passes`] passes at the end; every move keeps
//!    the certified side of the moved node and of every node whose reference
//!    contains it, so the estimated orientation products stay those the
//!    verdicts certify.
//!
//! # Work per node (design for large networks)
//!
//! * **Worklist.** A node is (re-)visited only when one of its neighbours
//!   gets localized; nodes with more localized neighbours go first (a
//!   max-heap on that count, FIFO among equals), because they have the most
//!   decisive references. When the worklist runs dry, up to
//!   [`LocalizerOptions::max_sweeps`] sweeps revisit the waiting nodes once
//!   each, to pick up Theorem 1 references whose `q` (a non-neighbour of
//!   `i`) was localized after `i`'s last visit.
//! * **Only new references.** A visit tries only references with at least
//!   one node localized since the node's previous visit; the others were
//!   decided before, and a decision is a deterministic function of measured
//!   data.
//! * **Screening.** Before the (expensive) certified criterion runs, each
//!   reference is screened with the nominal points (the ε = 0 solutions,
//!   which lie in the exact regions): when both sides' nominal q–i distances
//!   are compatible with the third constraint, neither side can be excluded
//!   and the reference is skipped as surely ambiguous. The rest are ranked by
//!   a cheap decisiveness score (how far the excluded side's nominal distance
//!   is from the constraint, over the regions' expected spread, which grows
//!   with ε and ill-conditioned bases). A reference scoring at least
//!   [`LocalizerOptions::early_score`] is checked at once, without waiting
//!   for the ranking: in dense networks the first such reference decides
//!   and the visit ends.
//! * **Region cache.** R_q depends only on the reference (o, p, q) and ε,
//!   and nodes checked against the same reference tend to come in quick
//!   succession: the last 16 R_q are kept ([`RegionCache`]) and reused,
//!   bit-identically (on a 2,000-node network, 602 of 2,013 checks reuse
//!   one; `LocalizeStats::reused_regions` counts them).
//! * **Caps** (documented losses, both tunable): at most
//!   [`LocalizerOptions::max_checks_per_visit`] criterion calls per visit, on
//!   the best-ranked new references; references beyond the cap are not tried
//!   later. Bases are formed from the first
//!   [`LocalizerOptions::max_base_neighbors`] localized neighbours in
//!   localization order (a set that only grows, so "new" stays exact); `q`
//!   ranges over all localized common neighbours of the base.
//!
//! A visit costs `O(m² · deg)` cheap steps for `m ≤ max_base_neighbors`
//! plus at most `max_checks_per_visit` criterion calls; scratch buffers are
//! reused across visits, so the whole run allocates `O(n + edges)`.
//!
//! Measured (one core, idle machine; r = 30, ε = 0.2, 200 nodes per
//! 100 × 100; `crates/cli/benches/scaling.sh`, docs/performance.md):
//! 1,000 nodes in 0.068 s, 10,000 in 0.83 s, 100,000 in 10.7 s (68 → 107 µs
//! per node), all localized, about one criterion call per node; the
//! criterion is 73 % of the instructions and the refinement 11 %. The
//! `localize` criterion benchmark (n = 200) has a median of 10.7 ms.
//!
//! ```
//! use afala_core::localizer::{Localizer, NodeStatus};
//! use afala_core::methods::InitialTriangle;
//! use afala_core::network::{Edge, Network};
//! // Five nodes with exact distances, ε = 0.05.
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0]];
//! let mut edges = Vec::new();
//! for a in 0..pts.len() {
//!     for b in a + 1..pts.len() {
//!         let d: f64 = ((pts[a][0] - pts[b][0]) as f64).hypot(pts[a][1] - pts[b][1]);
//!         if d < 25.0 { edges.push(Edge { a, b, distance: d }); }
//!     }
//! }
//! let net = Network::new(pts.len(), 0.05, &edges)?;
//! let result = Localizer::default().localize(&net, InitialTriangle::Given([0, 1, 2]))?;
//! assert!(matches!(result.status[0], NodeStatus::Initial));
//! for i in 3..pts.len() {
//!     if let Some(prov) = result.provenance(i) {
//!         println!("node {i} at {:?}: {:?} of {:?} by theorem {:?}",
//!                  result.estimates[i], prov.verdict, prov.reference, prov.theorem);
//!     } else {
//!         println!("node {i} unlocalized: {:?}", result.reason(i));
//!     }
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use serde::{Deserialize, Serialize};

use crate::bi_boundary::d_qi;
use crate::criterion::{Criterion, Exact, RegionCache};
use crate::estimate::{local_coordinates, orient, place, refine};
use crate::methods::{InitialTriangle, MethodError, Outcome, Point};
use crate::network::{Network, NodeId};
use crate::provenance::{Provenance, Theorem};
use crate::solve::global::{GlobalOptions, GlobalStats, solve_global};
use crate::triangle::{choose_triangle, frame};
use crate::{LocalConfig, ThirdConstraint, Verdict};

/// Tuning of the [`Localizer`]. The defaults are what the benchmarks and the
/// flip tests run with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LocalizerOptions {
    /// Refine each new estimate by least squares over all its localized
    /// neighbours, keeping the decided side ([`crate::estimate::refine`]).
    ///
    /// On by default, from these measurements (mean error over localized
    /// non-initial nodes after the best rigid fit of the initial triangle;
    /// 20 networks each, uniform nodes in 100 × 100, errors N(0, ε²) clipped
    /// to ±ε, special triangle; `refinement_effect` test in this module).
    /// "plain" is bilateration only, "refined" adds this refinement,
    /// "polish 2" adds two [`LocalizerOptions::polish_passes`] (the
    /// default):
    ///
    /// | n | r | ε | localized | plain | refined | polish 2 |
    /// |---|---|---|---|---|---|---|
    /// | 100 | 30 | 0.2 | 1.000 | 2.92 | 0.239 | 0.222 |
    /// | 100 | 20 | 0.2 | 0.934 | 7.22 | 0.733 | 0.704 |
    /// | 100 | 30 | 1.0 | 1.000 | 5.16 | 1.348 | 1.247 |
    /// | 150 | 20 | 0.5 | 0.995 | 8.08 | 1.145 | 1.098 |
    /// | 200 | 30 | 0.2 | 1.000 | 3.15 | 0.160 | 0.148 |
    /// | 100 | 40 | 2.0 | 1.000 | 5.74 | 1.667 | 1.478 |
    ///
    /// Plain bilateration chains errors from node to node (each estimate
    /// inherits its base's errors); refinement against every localized
    /// neighbour cuts the mean error 4–20×, polishing another 4–11 %. The
    /// localized fraction is the same (decisions never read estimates), and
    /// the certified sides are kept, so flips are unaffected. Both cost a few
    /// percent of the run time (the certified criterion dominates).
    pub refine: bool,
    /// Gauss–Newton iterations of the refinement.
    pub refine_iterations: usize,
    /// Criterion calls per visit, at most (≥ 1). Measured (`caps_variants`
    /// test, 20 networks each, errors N(0, ε²) clipped): with 6 calls
    /// n = 100, r = 20, ε = 2 localizes 0.647 of the nodes, with 12 (the
    /// default) 0.673, the same as uncapped; dense networks need ~1 call
    /// per node whatever the cap.
    pub max_checks_per_visit: usize,
    /// Localized neighbours (earliest localized first) that form bases.
    pub max_base_neighbors: usize,
    /// Sweeps over the waiting nodes when the worklist runs dry.
    pub max_sweeps: usize,
    /// A reference scoring at least this is checked as soon as it is found,
    /// instead of after ranking all of the visit's references (it almost
    /// always decides; ranking everything costs more than the check).
    pub early_score: f64,
    /// Passes of side-preserving re-refinement after localization ends
    /// (needs `refine`): every placed node, in localization order, is
    /// refined again against all its localized neighbours' current
    /// estimates; a move is kept only if it keeps the certified side of the
    /// node *and* of every node whose reference contains it. Initial nodes
    /// stay fixed (they define the frame).
    pub polish_passes: usize,
    /// What estimation runs after the certified decisions
    /// ([`Refinement`]; default [`Refinement::Global`]).
    pub refinement: Refinement,
    /// Tuning of the global solve ([`crate::solve::global`]).
    pub global: GlobalOptions,
}

/// Estimation after the certified decisions. None of them reads back into
/// a decision; all keep every certified side.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Refinement {
    /// Bilateration only (`refine` and `polish_passes` are ignored).
    None,
    /// Per-node refinement when placed and polishing at the end, as set by
    /// [`LocalizerOptions::refine`] and [`LocalizerOptions::polish_passes`].
    Local,
    /// `Local`, then the joint side-keeping least-squares solve of all
    /// rigidly determined nodes ([`crate::solve::global`]): positions near
    /// the Cramér–Rao bound (docs/accuracy.md).
    #[default]
    Global,
}

impl Default for LocalizerOptions {
    fn default() -> Self {
        Self {
            refine: true,
            refine_iterations: 10,
            max_checks_per_visit: 12,
            max_base_neighbors: 16,
            max_sweeps: 3,
            early_score: 3.0,
            polish_passes: 2,
            refinement: Refinement::Global,
            global: GlobalOptions::default(),
        }
    }
}

/// Why a node was left unlocalized.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnlocalizedReason {
    /// It never had a usable reference: fewer than two localized neighbours
    /// that are neighbours of each other (with d̂_op > ε) and share a
    /// localized neighbour q.
    TooFewLocalizedNeighbors,
    /// Every reference it was tried with was ambiguous (or screened as surely
    /// ambiguous): placing it could flip it.
    AlwaysAmbiguous,
    /// Some reference was inconsistent (its measurements contradict ε), and
    /// no other reference decided its side.
    Inconsistent,
}

impl UnlocalizedReason {
    /// The snake_case name used in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            UnlocalizedReason::TooFewLocalizedNeighbors => "too_few_localized_neighbors",
            UnlocalizedReason::AlwaysAmbiguous => "always_ambiguous",
            UnlocalizedReason::Inconsistent => "inconsistent",
        }
    }
}

/// The state of one node after localization.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeStatus {
    /// One of the initial triangle (o, p, q): placed by definition.
    Initial,
    /// Placed, with the decision that fixed its side.
    Localized(Provenance),
    /// Not placed.
    Unlocalized(UnlocalizedReason),
}

/// Counters of one run, for diagnostics and tuning.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct LocalizeStats {
    /// Node visits.
    pub visits: u64,
    /// New references enumerated.
    pub candidates: u64,
    /// References skipped as surely ambiguous by the nominal-point screen.
    pub screened: u64,
    /// Criterion calls.
    pub checks: u64,
    /// Calls that returned `Ambiguous`.
    pub ambiguous: u64,
    /// Calls that returned `Inconsistent`: a sign that some measurement is
    /// outside ±ε (then no guarantee holds for the network).
    pub inconsistent: u64,
    /// References dropped for an invalid configuration or a non-finite
    /// estimate (only with absurdly large inputs).
    pub errors: u64,
    /// Sweeps run after the worklist ran dry.
    pub sweeps: u64,
    /// Criterion calls that reused R_q of a recent call with the same
    /// reference instead of rebuilding it ([`RegionCache`]).
    #[serde(default)]
    pub reused_regions: u64,
}

/// The result of [`Localizer::localize`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Localization {
    /// The initial triangle (o, p, q).
    pub initial: [NodeId; 3],
    /// Estimate per node in the frame o = origin, p on +x, q above; `None`
    /// when not localized.
    pub estimates: Vec<Option<Point>>,
    /// Status per node.
    pub status: Vec<NodeStatus>,
    /// Counters.
    pub stats: LocalizeStats,
    /// What the global solve did (`None` when it did not run).
    #[serde(default)]
    pub global: Option<GlobalStats>,
}

impl Localization {
    /// Number of localized nodes, the initial triangle included.
    pub fn localized(&self) -> usize {
        self.estimates.iter().filter(|e| e.is_some()).count()
    }

    /// Localized fraction of all nodes.
    pub fn fraction(&self) -> f64 {
        self.localized() as f64 / self.estimates.len().max(1) as f64
    }

    /// The provenance of node `i` (`None` for the initial triangle,
    /// unlocalized nodes and ids out of range).
    pub fn provenance(&self, i: NodeId) -> Option<&Provenance> {
        match self.status.get(i) {
            Some(NodeStatus::Localized(p)) => Some(p),
            _ => None,
        }
    }

    /// Why node `i` is unlocalized (`None` when it is localized).
    pub fn reason(&self, i: NodeId) -> Option<UnlocalizedReason> {
        match self.status.get(i) {
            Some(NodeStatus::Unlocalized(r)) => Some(*r),
            _ => None,
        }
    }

    /// The unlocalized nodes with their reasons, in id order.
    pub fn unlocalized(&self) -> impl Iterator<Item = (NodeId, UnlocalizedReason)> + '_ {
        self.status.iter().enumerate().filter_map(|(i, s)| match s {
            NodeStatus::Unlocalized(r) => Some((i, *r)),
            _ => None,
        })
    }

    /// The method-independent [`Outcome`].
    pub fn to_outcome(&self) -> Outcome {
        Outcome {
            initial: self.initial,
            estimates: self.estimates.clone(),
            references: (0..self.status.len())
                .map(|i| self.provenance(i).map(|p| p.reference))
                .collect(),
        }
    }
}

/// Network localization without flips (see the module documentation).
///
/// Generic over the side-decision [`Criterion`] so that other criteria can be
/// plugged in for experiments; only [`Exact`] (the default) carries the
/// no-flip guarantee.
#[derive(Debug, Clone)]
pub struct Localizer<C = Exact> {
    criterion: C,
    options: LocalizerOptions,
}

impl Default for Localizer<Exact> {
    /// [`Exact`] with [`LocalizerOptions::default`].
    fn default() -> Self {
        Self::new(LocalizerOptions::default())
    }
}

impl Localizer<Exact> {
    /// A localizer with the certified [`Exact`] criterion.
    pub fn new(options: LocalizerOptions) -> Self {
        Self {
            criterion: Exact::default(),
            options,
        }
    }
}

impl<C: Criterion> Localizer<C> {
    /// A localizer with another criterion.
    pub fn with_criterion(criterion: C, options: LocalizerOptions) -> Self {
        Self { criterion, options }
    }

    /// The options.
    pub fn options(&self) -> &LocalizerOptions {
        &self.options
    }

    /// The criterion (for instance to read what an instrumented criterion
    /// recorded during [`Localizer::localize`]).
    ///
    /// ```
    /// use afala_core::criterion::{Criterion, Exact};
    /// use afala_core::localizer::{Localizer, LocalizerOptions};
    /// let loc = Localizer::with_criterion(Exact::default(), LocalizerOptions::default());
    /// assert_eq!(loc.criterion().name(), "exact");
    /// ```
    pub fn criterion(&self) -> &C {
        &self.criterion
    }

    /// Localizes `net` from the initial triangle `initial`.
    ///
    /// Deterministic: the same network, options and seed give the same
    /// result.
    ///
    /// # Errors
    /// [`MethodError`] when no usable initial triangle exists (see
    /// [`choose_triangle`]).
    pub fn localize(
        &self,
        net: &Network,
        initial: InitialTriangle,
    ) -> Result<Localization, MethodError> {
        let tri = choose_triangle(net, initial)?;
        let placed = frame(net, tri).ok_or(MethodError::DegenerateTriangle(tri))?;
        let mut run = Run::new(self, net, tri, placed);
        run.run();
        run.polish();
        let mut out = run.finish();
        if self.options.refinement == Refinement::Global {
            let provenance: Vec<_> = (0..out.status.len())
                .map(|i| out.provenance(i).copied())
                .collect();
            let (est, stats) = solve_global(
                net,
                &out.estimates,
                &provenance,
                out.initial,
                &self.options.global,
            );
            out.estimates = est;
            out.global = Some(stats);
        }
        Ok(out)
    }
}

/// One reference to try for the node being visited.
#[derive(Debug, Clone, Copy)]
struct Candidate {
    score: f64,
    o: NodeId,
    p: NodeId,
    q: NodeId,
    op: f64,
    oq: f64,
    pq: f64,
    oi: f64,
    pi: f64,
    third: ThirdConstraint,
}

struct Run<'a, C> {
    loc: &'a Localizer<C>,
    net: &'a Network,
    /// max D¹ per node (D_qi needs nothing else of the bi-boundary model).
    max_d1: Vec<Option<f64>>,
    eps: f64,
    tri: [NodeId; 3],
    est: Vec<Option<Point>>,
    /// Localization step (0 = unlocalized; 1 = initial triangle).
    order: Vec<u32>,
    /// Value of `clock` at the node's last visit (0 = never).
    last_visit: Vec<u32>,
    /// Localized neighbours.
    count: Vec<u32>,
    seen: Vec<bool>,
    inconsistent: Vec<bool>,
    provenance: Vec<Option<Provenance>>,
    clock: u32,
    heap: BinaryHeap<(u32, Reverse<u64>, NodeId)>,
    seq: u64,
    stats: LocalizeStats,
    // Scratch, reused across visits.
    base: Vec<(NodeId, f64, u32)>,
    cands: Vec<Candidate>,
    anchors: Vec<(Point, f64)>,
    /// `mark[j] == stamp` iff j is a neighbour of the node being visited,
    /// at measured distance `mark_d[j]`.
    mark: Vec<u64>,
    mark_d: Vec<f64>,
    stamp: u64,
    /// R_q of recent references (many nodes are checked against the same
    /// one in quick succession).
    cache: RegionCache,
    /// Placed nodes, and the count at which the next incremental global
    /// re-solve runs ([`Refinement::Global`]).
    placed: usize,
    next_resolve: usize,
}

impl<'a, C: Criterion> Run<'a, C> {
    fn new(loc: &'a Localizer<C>, net: &'a Network, tri: [NodeId; 3], placed: [Point; 3]) -> Self {
        let n = net.len();
        let mut run = Self {
            loc,
            net,
            max_d1: (0..n).map(|v| net.max_neighbor_distance(v)).collect(),
            eps: net.eps(),
            tri,
            est: vec![None; n],
            order: vec![0; n],
            last_visit: vec![0; n],
            count: vec![0; n],
            seen: vec![false; n],
            inconsistent: vec![false; n],
            provenance: vec![None; n],
            clock: 1,
            heap: BinaryHeap::new(),
            seq: 0,
            stats: LocalizeStats::default(),
            base: Vec::new(),
            cands: Vec::with_capacity(loc.options.max_checks_per_visit.max(1)),
            anchors: Vec::new(),
            mark: vec![0; n],
            mark_d: vec![0.0; n],
            stamp: 0,
            cache: RegionCache::default(),
            placed: 3,
            next_resolve: 8,
        };
        for (&v, &z) in tri.iter().zip(placed.iter()) {
            run.est[v] = Some(z);
            run.order[v] = 1;
        }
        for v in tri {
            run.announce(v);
        }
        run
    }

    /// Tells the neighbours of the newly localized `v`.
    fn announce(&mut self, v: NodeId) {
        for &(j, _) in self.net.neighbors(v) {
            if self.order[j] == 0 {
                self.count[j] += 1;
                if self.count[j] >= 2 {
                    self.seq += 1;
                    self.heap.push((self.count[j], Reverse(self.seq), j));
                }
            }
        }
    }

    fn run(&mut self) {
        let mut sweeps = 0;
        loop {
            while let Some((c, _, i)) = self.heap.pop() {
                if self.order[i] != 0 || c != self.count[i] || self.last_visit[i] == self.clock {
                    continue;
                }
                self.visit(i);
            }
            if sweeps >= self.loc.options.max_sweeps {
                break;
            }
            sweeps += 1;
            self.stats.sweeps += 1;
            let before = self.clock;
            for i in 0..self.net.len() {
                if self.order[i] == 0 && self.count[i] >= 2 && self.last_visit[i] < self.clock {
                    self.visit(i);
                }
            }
            if self.clock == before {
                break;
            }
        }
    }

    fn visit(&mut self, i: NodeId) {
        self.stats.visits += 1;
        let t = self.last_visit[i];
        self.last_visit[i] = self.clock;
        let net = self.net;
        let eps = self.eps;
        let opts = self.loc.options;
        let k_max = opts.max_checks_per_visit.max(1);
        let mut checks_left = k_max;

        // Mark i's neighbours for O(1) lookup of d̂_qi.
        self.stamp += 1;
        let stamp = self.stamp;
        for &(j, d) in net.neighbors(i) {
            self.mark[j] = stamp;
            self.mark_d[j] = d;
        }

        let mut base = std::mem::take(&mut self.base);
        base.clear();
        base.extend(
            net.neighbors(i)
                .iter()
                .filter(|&&(j, _)| self.order[j] != 0)
                .map(|&(j, d)| (j, d, self.order[j])),
        );
        base.sort_unstable_by_key(|&(j, _, ord)| (ord, j));
        base.truncate(opts.max_base_neighbors.max(2));
        let mut cands = std::mem::take(&mut self.cands);
        cands.clear();
        let mut accepted = None;

        'pairs: for a in 0..base.len() {
            for b in a + 1..base.len() {
                let (o, oi, ord_o) = base[a];
                let (p, pi, ord_p) = base[b];
                let Some(op) = net.distance(o, p) else {
                    continue;
                };
                if !(op > eps) {
                    continue;
                }
                let (Some(oh), Some(ph)) = (self.est[o], self.est[p]) else {
                    continue;
                };
                let base_len = norm(ph[0] - oh[0], ph[1] - oh[1]);
                if !(base_len > 0.0) {
                    continue;
                }
                let base_new = ord_o.max(ord_p) > t;
                let (xi, yi) = local_coordinates(op, oi, pi);
                let i_nominal = oi * oi - xi * xi >= 0.0;
                let sin_i = sine(op, yi, oi, pi);
                // Localized common neighbours q of o and p: merge the rows.
                let (no, np) = (net.neighbors(o), net.neighbors(p));
                let (mut x, mut y) = (0, 0);
                while x < no.len() && y < np.len() {
                    let (qa, oq) = no[x];
                    let (qb, pq) = np[y];
                    if qa < qb {
                        x += 1;
                        continue;
                    }
                    if qb < qa {
                        y += 1;
                        continue;
                    }
                    x += 1;
                    y += 1;
                    let q = qa;
                    let ord_q = self.order[q];
                    if ord_q == 0 || q == i || !(base_new || ord_q > t) {
                        continue;
                    }
                    self.seen[i] = true;
                    self.stats.candidates += 1;
                    let Some(qh) = self.est[q] else { continue };
                    // q̂ must be clearly off line ô–p̂ to define a side.
                    let oq_len = norm(qh[0] - oh[0], qh[1] - oh[1]);
                    if !(orient(oh, ph, qh).abs() > 1e-9 * base_len * oq_len) {
                        continue;
                    }
                    let third = if self.mark[q] == stamp {
                        ThirdConstraint::Measured(self.mark_d[q])
                    } else {
                        match (self.max_d1[q], self.max_d1[i]) {
                            (Some(a), Some(b)) if d_qi(a, b, eps) > 0.0 => {
                                ThirdConstraint::RangeLower(d_qi(a, b, eps))
                            }
                            // D_qi ≤ 0 excludes nothing.
                            _ => {
                                self.stats.screened += 1;
                                continue;
                            }
                        }
                    };
                    let (xq, yq) = local_coordinates(op, oq, pq);
                    let q_nominal = oq * oq - xq * xq >= 0.0;
                    let d_same = norm(xq - xi, yq - yi);
                    let d_opp = norm(xq - xi, yq + yi);
                    let scale = op.max(oq).max(pq).max(oi).max(pi);
                    let tiny = 1e-9 * scale;
                    let sin_q = sine(op, yq, oq, pq);
                    let spread =
                        eps * (2.0 + 1.0 / sin_q.max(1e-3) + 1.0 / sin_i.max(1e-3)) + 1e-12 * scale;
                    let nominal = i_nominal && q_nominal;
                    let score = match third {
                        ThirdConstraint::Measured(d) => {
                            let gap_s = (d_same - d).abs() - eps;
                            let gap_o = (d_opp - d).abs() - eps;
                            if nominal && gap_s < -tiny && gap_o < -tiny {
                                self.stats.screened += 1;
                                continue;
                            }
                            gap_s.max(gap_o) / spread
                        }
                        ThirdConstraint::RangeLower(big_d) => {
                            if nominal && d_same > big_d + tiny && d_opp > big_d + tiny {
                                self.stats.screened += 1;
                                continue;
                            }
                            (big_d - d_same.min(d_opp)) / spread
                        }
                    };
                    let score = if score.is_nan() {
                        f64::NEG_INFINITY
                    } else {
                        score
                    };
                    let cand = Candidate {
                        score,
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
                    if score >= opts.early_score {
                        // Clearly decisive: check now instead of ranking.
                        checks_left -= 1;
                        if let Some(found) = self.check(i, &cand) {
                            accepted = Some(found);
                            break 'pairs;
                        }
                        if checks_left == 0 {
                            break 'pairs;
                        }
                    } else if cands.len() < checks_left
                        || cands.last().is_some_and(|c| c.score < score)
                    {
                        insert_top(&mut cands, cand, checks_left);
                    }
                }
            }
        }
        if accepted.is_none() {
            cands.truncate(checks_left);
            for cand in &cands {
                if let Some(found) = self.check(i, cand) {
                    accepted = Some(found);
                    break;
                }
            }
        }
        self.base = base;
        self.cands = cands;
        if let Some((cand, cfg, decision, z)) = accepted {
            self.accept(i, cand, cfg, decision, z);
        }
    }

    /// Runs the criterion on one reference; `Some` when it decides a side.
    fn check(
        &mut self,
        i: NodeId,
        cand: &Candidate,
    ) -> Option<(Candidate, LocalConfig, crate::Decision, Point)> {
        let Ok(cfg) = LocalConfig::new(
            self.eps, cand.op, cand.oq, cand.pq, cand.oi, cand.pi, cand.third,
        ) else {
            self.stats.errors += 1;
            return None;
        };
        self.stats.checks += 1;
        match self.loc.criterion.decide_cached(&cfg, &mut self.cache) {
            Ok(decision) => match decision.verdict {
                Verdict::Same | Verdict::Opposite => match self.estimate(i, cand, decision.verdict)
                {
                    Some(z) => Some((*cand, cfg, decision, z)),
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
                    self.inconsistent[i] = true;
                    None
                }
            },
            Err(_) => {
                self.stats.errors += 1;
                None
            }
        }
    }

    /// The estimate of `i` from a decided reference: bilateration placed on
    /// the decided side, then (optionally) refined. `None` when it is not
    /// finite (absurdly large inputs); the reference is then not used.
    /// The placed neighbours of `i` with their measured distances: the
    /// anchors of its refinement.
    fn anchors_of(&self, i: NodeId, anchors: &mut Vec<(Point, f64)>) {
        anchors.clear();
        anchors.extend(
            self.net
                .neighbors(i)
                .iter()
                .filter_map(|&(j, d)| self.est[j].map(|c| (c, d))),
        );
    }

    fn estimate(&mut self, i: NodeId, cand: &Candidate, verdict: Verdict) -> Option<Point> {
        let (oh, ph, qh) = (self.est[cand.o]?, self.est[cand.p]?, self.est[cand.q]?);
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
            let refined = refine(
                z,
                &anchors,
                oh,
                ph,
                side,
                self.loc.options.refine_iterations,
            );
            self.anchors = anchors;
            if refined[0].is_finite() && refined[1].is_finite() {
                z = refined;
            }
        }
        Some(z)
    }

    fn accept(
        &mut self,
        i: NodeId,
        cand: Candidate,
        cfg: LocalConfig,
        decision: crate::Decision,
        z: Point,
    ) {
        self.clock += 1;
        self.est[i] = Some(z);
        self.order[i] = self.clock;
        self.provenance[i] = Some(Provenance {
            reference: [cand.o, cand.p, cand.q],
            theorem: Theorem::of(&cfg),
            verdict: decision.verdict,
            same: decision.same,
            opposite: decision.opposite,
            config: cfg,
            step: self.clock,
        });
        self.announce(i);
        self.placed += 1;
        if self.loc.options.refinement == Refinement::Global
            && self.placed >= self.next_resolve
            && self.placed <= self.loc.options.global.resolve_max_nodes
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
    fn resolve(&mut self) {
        let opts = self.loc.options.global;
        let (est, _) = solve_global(self.net, &self.est, &self.provenance, self.tri, &opts);
        self.est = est;
        let grown = (self.placed as f64 * opts.resolve_growth.max(1.0)).ceil() as usize;
        self.next_resolve = grown.max(self.placed + 1);
    }

    /// Side-preserving global re-refinement (see
    /// [`LocalizerOptions::polish_passes`]).
    fn polish(&mut self) {
        let opts = self.loc.options;
        if opts.polish_passes == 0 || !opts.refine || opts.refinement == Refinement::None {
            return;
        }
        let n = self.net.len();
        // Placed nodes in localization order, and for each node the nodes
        // whose reference contains it (compressed rows).
        let mut seq: Vec<NodeId> = (0..n).filter(|&i| self.provenance[i].is_some()).collect();
        seq.sort_unstable_by_key(|&i| self.order[i]);
        let mut dep_off = vec![0usize; n + 1];
        for &j in &seq {
            if let Some(p) = &self.provenance[j] {
                for v in p.reference {
                    dep_off[v + 1] += 1;
                }
            }
        }
        for v in 0..n {
            dep_off[v + 1] += dep_off[v];
        }
        let mut fill = dep_off.clone();
        let mut deps = vec![0usize; dep_off[n]];
        for &j in &seq {
            if let Some(p) = &self.provenance[j] {
                for v in p.reference {
                    deps[fill[v]] = j;
                    fill[v] += 1;
                }
            }
        }
        let mut anchors = std::mem::take(&mut self.anchors);
        for _ in 0..opts.polish_passes {
            for &i in &seq {
                let Some(prov) = self.provenance[i] else {
                    continue;
                };
                let [o, p, _] = prov.reference;
                let (Some(oh), Some(ph), Some(zi)) = (self.est[o], self.est[p], self.est[i]) else {
                    continue;
                };
                let side = orient(oh, ph, zi).signum();
                self.anchors_of(i, &mut anchors);
                let moved = refine(zi, &anchors, oh, ph, side, opts.refine_iterations);
                if moved == zi || !(moved[0].is_finite() && moved[1].is_finite()) {
                    continue;
                }
                self.est[i] = Some(moved);
                let ok = self.side_holds(i)
                    && deps[dep_off[i]..dep_off[i + 1]]
                        .iter()
                        .all(|&j| self.side_holds(j));
                if !ok {
                    self.est[i] = Some(zi);
                }
            }
        }
        self.anchors = anchors;
    }

    /// True when the estimates of `j` and its reference show the certified
    /// side (DESIGN.md §1: the orientation product equals the verdict's),
    /// with both points clearly off line ô–p̂.
    fn side_holds(&self, j: NodeId) -> bool {
        crate::estimate::side_holds(&self.est, j, self.provenance[j].as_ref())
    }

    fn finish(self) -> Localization {
        let status = (0..self.net.len())
            .map(|i| {
                if self.tri.contains(&i) {
                    NodeStatus::Initial
                } else if let Some(p) = self.provenance[i] {
                    NodeStatus::Localized(p)
                } else if self.inconsistent[i] {
                    NodeStatus::Unlocalized(UnlocalizedReason::Inconsistent)
                } else if self.seen[i] {
                    NodeStatus::Unlocalized(UnlocalizedReason::AlwaysAmbiguous)
                } else {
                    NodeStatus::Unlocalized(UnlocalizedReason::TooFewLocalizedNeighbors)
                }
            })
            .collect();
        let stats = LocalizeStats {
            reused_regions: self.cache.hits(),
            ..self.stats
        };
        Localization {
            initial: self.tri,
            estimates: self.est,
            status,
            stats,
            global: None,
        }
    }
}

/// Sine of the angle at the apex (x, y) of triangle o, p, apex:
/// `op · |y| / (|apex − o| · |apex − p|)`; 0 when degenerate.
fn sine(op: f64, y: f64, d_o: f64, d_p: f64) -> f64 {
    let den = d_o * d_p;
    if den > 0.0 {
        (op * y.abs() / den).min(1.0)
    } else {
        0.0
    }
}

/// Keeps `cands` sorted by descending score, at most `k` long; among equal
/// scores the earlier stays first (deterministic). Scores are never NaN.
fn insert_top(cands: &mut Vec<Candidate>, cand: Candidate, k: usize) {
    let pos = cands.partition_point(|c| c.score >= cand.score);
    if pos >= k {
        return;
    }
    if cands.len() >= k {
        cands.truncate(k - 1);
    }
    cands.insert(pos, cand);
}

/// Euclidean norm without `hypot`'s overflow guard (several times faster;
/// the inputs are measured distances and estimates, far from overflow, and
/// the result only ranks references).
#[inline]
fn norm(dx: f64, dy: f64) -> f64 {
    (dx * dx + dy * dy).sqrt()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::bi_boundary::BiBoundary;
    use crate::network::Edge;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// How measurement errors are drawn within ±ε.
    #[derive(Debug, Clone, Copy)]
    pub(crate) enum Errors {
        Uniform,
        /// Every error exactly +ε or −ε.
        Pinned,
        /// N(0, ε²) clipped to ±ε (the paper's δ = ε).
        ClippedNormal,
    }

    /// Uniform nodes in 100 × 100, common radius `r`, d̂ = |d + e|.
    pub(crate) fn random_network(
        n: usize,
        r: f64,
        eps: f64,
        errors: Errors,
        seed: u64,
    ) -> (Vec<Point>, Network) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let pts: Vec<Point> = (0..n)
            .map(|_| [rng.random_range(0.0..100.0), rng.random_range(0.0..100.0)])
            .collect();
        let mut edges = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
                if d <= r {
                    let e = match errors {
                        Errors::Uniform => rng.random_range(-1.0..=1.0) * eps,
                        Errors::Pinned => {
                            if rng.random_bool(0.5) {
                                eps
                            } else {
                                -eps
                            }
                        }
                        Errors::ClippedNormal => {
                            // Box–Muller.
                            let u1: f64 = rng.random_range(f64::MIN_POSITIVE..1.0);
                            let u2: f64 = rng.random_range(0.0..1.0);
                            let z = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
                            (eps * z).clamp(-eps, eps)
                        }
                    };
                    edges.push(Edge {
                        a,
                        b,
                        distance: (d + e).abs(),
                    });
                }
            }
        }
        let net = Network::new(n, eps, &edges).unwrap();
        (pts, net)
    }

    /// Flipped localized nodes (DESIGN.md §1).
    pub(crate) fn flips(truth: &[Point], result: &Localization) -> Vec<NodeId> {
        let mut out = Vec::new();
        for (i, est) in result.estimates.iter().enumerate() {
            let (Some(e), Some(prov)) = (est, result.provenance(i)) else {
                continue;
            };
            let [o, p, q] = prov.reference;
            let eo = |v: NodeId| result.estimates[v].unwrap();
            let t = orient(truth[o], truth[p], truth[i]).signum()
                * orient(truth[o], truth[p], truth[q]).signum();
            let s = orient(eo(o), eo(p), *e).signum() * orient(eo(o), eo(p), eo(q)).signum();
            if t != s {
                out.push(i);
            }
        }
        out
    }

    /// Mean error over localized non-initial nodes after the rigid motion
    /// (reflection allowed) that best fits the initial triangle.
    pub(crate) fn mean_error(truth: &[Point], result: &Localization) -> Option<f64> {
        let tri = result.initial;
        let a: Vec<Point> = tri.iter().map(|&v| result.estimates[v].unwrap()).collect();
        let b: Vec<Point> = tri.iter().map(|&v| truth[v]).collect();
        let best = [1.0, -1.0]
            .into_iter()
            .map(|refl| {
                let a: Vec<Point> = a.iter().map(|z| [z[0], refl * z[1]]).collect();
                let ca = centroid(&a);
                let cb = centroid(&b);
                let (mut sxx, mut sxy) = (0.0, 0.0);
                for (u, v) in a.iter().zip(&b) {
                    let (ux, uy) = (u[0] - ca[0], u[1] - ca[1]);
                    let (vx, vy) = (v[0] - cb[0], v[1] - cb[1]);
                    sxx += ux * vx + uy * vy;
                    sxy += ux * vy - uy * vx;
                }
                let th = sxy.atan2(sxx);
                let (c, s) = (th.cos(), th.sin());
                let map = move |z: Point| {
                    let (x, y) = (z[0] - ca[0], refl * z[1] - ca[1]);
                    [c * x - s * y + cb[0], s * x + c * y + cb[1]]
                };
                let res: f64 = tri
                    .iter()
                    .map(|&v| {
                        let m = map(result.estimates[v].unwrap());
                        (m[0] - truth[v][0]).hypot(m[1] - truth[v][1])
                    })
                    .sum();
                (res, map)
            })
            .min_by(|x, y| x.0.total_cmp(&y.0))
            .unwrap();
        let map = best.1;
        let errs: Vec<f64> = (0..truth.len())
            .filter(|v| !tri.contains(v))
            .filter_map(|v| {
                result.estimates[v].map(|z| {
                    let m = map(z);
                    (m[0] - truth[v][0]).hypot(m[1] - truth[v][1])
                })
            })
            .collect();
        (!errs.is_empty()).then(|| errs.iter().sum::<f64>() / errs.len() as f64)
    }

    fn centroid(z: &[Point]) -> Point {
        let k = z.len() as f64;
        [
            z.iter().map(|p| p[0]).sum::<f64>() / k,
            z.iter().map(|p| p[1]).sum::<f64>() / k,
        ]
    }

    fn special(seed: u64, r: f64) -> InitialTriangle {
        InitialTriangle::Choose {
            choice: crate::methods::TriangleChoice::Special,
            seed,
            range: Some(r),
        }
    }

    #[test]
    fn localizes_a_dense_network_without_flips() {
        let (truth, net) = random_network(100, 30.0, 0.2, Errors::Uniform, 1);
        let result = Localizer::default()
            .localize(&net, special(1, 30.0))
            .unwrap();
        assert!(flips(&truth, &result).is_empty());
        assert!(result.fraction() > 0.5, "{:?}", result.stats);
        let bb = BiBoundary::new(&net);
        for i in 0..net.len() {
            if let Some(p) = result.provenance(i) {
                assert!(p.matches_network(&net, &bb, i), "node {i}");
                assert!(p.recheck().unwrap(), "node {i}");
                assert!(p.verdict.is_decided());
            }
        }
        eprintln!(
            "fraction {:.3}, mean error {:?}, {:?}",
            result.fraction(),
            mean_error(&truth, &result),
            result.stats
        );
    }

    #[test]
    fn deterministic_given_a_seed() {
        let (_, net) = random_network(80, 25.0, 0.5, Errors::Uniform, 9);
        let tri = InitialTriangle::Choose {
            choice: crate::methods::TriangleChoice::Random,
            seed: 4,
            range: None,
        };
        let a = Localizer::default().localize(&net, tri).unwrap();
        let b = Localizer::default().localize(&net, tri).unwrap();
        assert_eq!(a, b);
    }

    /// The exact criterion without the region cache (only `decide`).
    struct Uncached(Exact);

    impl Criterion for Uncached {
        fn name(&self) -> &'static str {
            "exact, uncached"
        }

        fn decide(&self, cfg: &LocalConfig) -> Result<crate::Decision, crate::ConfigError> {
            self.0.decide(cfg)
        }
    }

    #[test]
    fn region_cache_changes_nothing_but_the_work() {
        for (seed, eps) in [(3, 0.2), (5, 1.0), (8, 0.02)] {
            let (_, net) = random_network(150, 30.0, eps, Errors::ClippedNormal, seed);
            let tri = InitialTriangle::Choose {
                choice: crate::methods::TriangleChoice::Special,
                seed,
                range: Some(30.0),
            };
            let cached = Localizer::default().localize(&net, tri).unwrap();
            let plain = Localizer::with_criterion(Uncached(Exact::default()), Default::default())
                .localize(&net, tri)
                .unwrap();
            assert_eq!(plain.stats.reused_regions, 0);
            assert!(cached.stats.reused_regions > 0, "{:?}", cached.stats);
            assert_eq!(cached.estimates, plain.estimates);
            assert_eq!(cached.status, plain.status);
            assert_eq!(
                LocalizeStats {
                    reused_regions: 0,
                    ..cached.stats
                },
                plain.stats
            );
        }
    }

    #[test]
    fn unlocalized_reasons() {
        // Triangle 0-1-2 plus node 3 adjacent to 0 only, and node 4 isolated.
        let pts: [Point; 5] = [
            [0.0, 0.0],
            [20.0, 0.0],
            [9.0, 16.0],
            [-8.0, 3.0],
            [80.0, 80.0],
        ];
        let mut edges = Vec::new();
        for (a, b) in [(0, 1), (0, 2), (1, 2), (0, 3)] {
            let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
            edges.push(Edge { a, b, distance: d });
        }
        let net = Network::new(5, 0.1, &edges).unwrap();
        let r = Localizer::default()
            .localize(&net, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        assert_eq!(r.localized(), 3);
        assert_eq!(
            r.reason(3),
            Some(UnlocalizedReason::TooFewLocalizedNeighbors)
        );
        assert_eq!(
            r.reason(4),
            Some(UnlocalizedReason::TooFewLocalizedNeighbors)
        );
        assert_eq!(r.unlocalized().count(), 2);
        assert_eq!(r.reason(0), None);
        assert_eq!(r.to_outcome().references, vec![None; 5]);
    }

    #[test]
    fn inconsistent_measurements_are_reported() {
        // Node 3 claims to be 1 from o and 1 from p, 20 apart: no point fits.
        let d = |a: Point, b: Point| (a[0] - b[0]).hypot(a[1] - b[1]);
        let (o, p, q) = ([0.0, 0.0], [20.0, 0.0], [10.0, 15.0]);
        let edges = [
            Edge {
                a: 0,
                b: 1,
                distance: d(o, p),
            },
            Edge {
                a: 0,
                b: 2,
                distance: d(o, q),
            },
            Edge {
                a: 1,
                b: 2,
                distance: d(p, q),
            },
            Edge {
                a: 0,
                b: 3,
                distance: 1.0,
            },
            Edge {
                a: 1,
                b: 3,
                distance: 1.0,
            },
            Edge {
                a: 2,
                b: 3,
                distance: 5.0,
            },
        ];
        let net = Network::new(4, 0.1, &edges).unwrap();
        let r = Localizer::default()
            .localize(&net, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        assert_eq!(
            r.reason(3),
            Some(UnlocalizedReason::Inconsistent),
            "{:?}",
            r.stats
        );
        assert!(r.stats.inconsistent >= 1);
    }

    /// The guarantee: over random bounded-error networks (several n, r, ε,
    /// error laws including errors pinned at ±ε, both triangle rules) no
    /// localized node is flipped, and every provenance re-checks with Exact
    /// and matches the measured data.
    #[test]
    fn no_flips_and_every_provenance_rechecks() {
        let mut runs = 0;
        let mut localized = 0;
        let mut total = 0;
        for (k, &(n, r)) in [(50, 30.0), (120, 20.0), (120, 40.0), (200, 30.0)]
            .iter()
            .enumerate()
        {
            for (e, &eps) in [0.0, 0.02, 0.2, 1.0, 3.0].iter().enumerate() {
                for (m, errors) in [Errors::Uniform, Errors::Pinned, Errors::ClippedNormal]
                    .into_iter()
                    .enumerate()
                {
                    let seed = (100 * k + 10 * e + m) as u64;
                    let (truth, net) = random_network(n, r, eps, errors, seed);
                    let bb = BiBoundary::new(&net);
                    for choice in [
                        crate::methods::TriangleChoice::Special,
                        crate::methods::TriangleChoice::Random,
                    ] {
                        let initial = InitialTriangle::Choose {
                            choice,
                            seed,
                            range: Some(r),
                        };
                        let Ok(result) = Localizer::default().localize(&net, initial) else {
                            continue;
                        };
                        runs += 1;
                        localized += result.localized();
                        total += n;
                        let flipped = flips(&truth, &result);
                        assert!(
                            flipped.is_empty(),
                            "n={n} r={r} eps={eps} {errors:?} {choice:?}: flipped {flipped:?}"
                        );
                        for i in 0..n {
                            if let Some(p) = result.provenance(i) {
                                assert!(p.matches_network(&net, &bb, i), "node {i}");
                                assert!(p.recheck().unwrap(), "node {i}: {p:?}");
                            }
                        }
                        assert_eq!(result.stats.inconsistent, 0, "errors are within ±ε");
                    }
                }
            }
        }
        assert!(runs >= 100, "{runs} runs");
        eprintln!("{runs} runs, localized {localized} of {total}");
    }

    #[test]
    fn huge_and_tiny_scales_stay_finite() {
        for scale in [1e-150, 1e-3, 1e150, 1e160, 1e300] {
            let (truth, net0) = random_network(40, 40.0, 0.0, Errors::Uniform, 3);
            let edges: Vec<Edge> = net0
                .edges()
                .map(|e| Edge {
                    distance: e.distance * scale,
                    ..e
                })
                .collect();
            let net = Network::new(40, 0.01 * scale, &edges).unwrap();
            let tri = InitialTriangle::Choose {
                choice: crate::methods::TriangleChoice::Random,
                seed: 0,
                range: None,
            };
            match Localizer::default().localize(&net, tri) {
                Ok(r) => {
                    for z in r.estimates.iter().flatten() {
                        assert!(z[0].is_finite() && z[1].is_finite(), "scale {scale}: {z:?}");
                    }
                    let scaled: Vec<Point> =
                        truth.iter().map(|z| [z[0] * scale, z[1] * scale]).collect();
                    // Tiny scales may leave everything ambiguous (the
                    // criterion's rounding margins dominate): safe.
                    assert!(flips(&scaled, &r).is_empty(), "scale {scale}");
                    eprintln!("scale {scale:e}: localized {}", r.localized());
                    // Above LocalConfig::MAX_VALUE every reference is rejected.
                    if (1e-3..=1e140).contains(&scale) {
                        assert!(r.localized() > 3, "scale {scale}: {:?}", r.stats);
                    }
                }
                Err(e) => assert!(scale > 1e150, "scale {scale}: {e}"),
            }
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(256))]
        /// Arbitrary (valid) networks with arbitrary distances and ε never
        /// make the localizer panic.
        #[test]
        fn never_panics_on_arbitrary_networks(
            n in 3usize..12,
            eps in proptest::prop_oneof![proptest::strategy::Just(0.0), 0.0f64..5.0, 1e6f64..1e9],
            raw in proptest::collection::vec((0usize..12, 0usize..12, proptest::prop_oneof![
                proptest::strategy::Just(0.0), 0.0f64..50.0, 1e-300f64..1e-200, 1e100f64..1e300]), 0..40),
            seed in 0u64..4,
        ) {
            let edges: Vec<Edge> = raw
                .into_iter()
                .filter(|&(a, b, _)| a < n && b < n && a != b)
                .filter({
                    let mut seen = std::collections::HashSet::new();
                    move |&(a, b, _)| seen.insert((a.min(b), a.max(b)))
                })
                .map(|(a, b, distance)| Edge { a: a.min(b), b: a.max(b), distance })
                .collect();
            let net = Network::new(n, eps, &edges).unwrap();
            let mut results = Vec::new();
            for choice in [crate::methods::TriangleChoice::Special, crate::methods::TriangleChoice::Random] {
                results.push(Localizer::default()
                    .localize(&net, InitialTriangle::Choose { choice, seed, range: None }));
            }
            results.push(Localizer::default().localize(&net, InitialTriangle::Given([0, 1, 2])));
            for r in results.into_iter().flatten() {
                for z in r.estimates.iter().flatten() {
                    proptest::prop_assert!(z[0].is_finite() && z[1].is_finite(), "{z:?}");
                }
                for i in 0..n {
                    if let Some(p) = r.provenance(i) {
                        proptest::prop_assert!(p.verdict.is_decided());
                    }
                }
            }
        }
    }

    /// Compares the default caps with (practically) uncapped search:
    /// `cargo test -p afala-core --lib caps_effect -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn caps_effect() {
        let uncapped = LocalizerOptions {
            max_checks_per_visit: 1000,
            max_base_neighbors: 1000,
            max_sweeps: 1000,
            early_score: f64::INFINITY,
            ..LocalizerOptions::default()
        };
        for (n, r, eps) in [
            (100, 20.0, 0.2),
            (100, 20.0, 1.0),
            (150, 20.0, 0.5),
            (100, 30.0, 2.0),
            (60, 25.0, 3.0),
        ] {
            let mut frac = [0.0; 2];
            let mut time = [0.0; 2];
            let mut checks = [0u64; 2];
            let runs = 20;
            for seed in 0..runs {
                let (truth, net) = random_network(n, r, eps, Errors::ClippedNormal, seed);
                for (k, opts) in [LocalizerOptions::default(), uncapped]
                    .into_iter()
                    .enumerate()
                {
                    let t0 = std::time::Instant::now();
                    let Ok(res) = Localizer::new(opts).localize(&net, special(seed, r)) else {
                        continue;
                    };
                    time[k] += t0.elapsed().as_secs_f64();
                    assert!(flips(&truth, &res).is_empty());
                    frac[k] += res.fraction() / runs as f64;
                    checks[k] += res.stats.checks;
                }
            }
            eprintln!(
                "n={n} r={r} eps={eps}: default frac {:.4} ({:.1} ms, {} checks)  uncapped frac {:.4} ({:.1} ms, {} checks)",
                frac[0],
                1e3 * time[0] / runs as f64,
                checks[0],
                frac[1],
                1e3 * time[1] / runs as f64,
                checks[1]
            );
        }
    }

    #[test]
    #[ignore]
    fn caps_variants() {
        let d = LocalizerOptions::default();
        let variants = [
            ("default", d),
            (
                "checks 12",
                LocalizerOptions {
                    max_checks_per_visit: 12,
                    ..d
                },
            ),
            (
                "checks 16",
                LocalizerOptions {
                    max_checks_per_visit: 16,
                    ..d
                },
            ),
            (
                "checks 24",
                LocalizerOptions {
                    max_checks_per_visit: 24,
                    ..d
                },
            ),
            (
                "checks 1000",
                LocalizerOptions {
                    max_checks_per_visit: 1000,
                    ..d
                },
            ),
        ];
        for (n, r, eps) in [(60, 25.0, 3.0), (100, 20.0, 2.0), (100, 25.0, 3.0)] {
            for (name, opts) in variants {
                let mut frac = 0.0;
                let mut checks = 0;
                for seed in 0..20 {
                    let (_, net) = random_network(n, r, eps, Errors::ClippedNormal, seed);
                    let Ok(res) = Localizer::new(opts).localize(&net, special(seed, r)) else {
                        continue;
                    };
                    frac += res.fraction() / 20.0;
                    checks += res.stats.checks;
                }
                eprintln!("n={n} r={r} eps={eps} {name}: frac {frac:.4}, {checks} checks");
            }
        }
    }

    /// Near-linear scaling at constant density (200 nodes per 100 × 100,
    /// r = 30, ε = 0.2): `cargo test -p afala-core --release --lib scaling -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn scaling() {
        for n in [200usize, 2_000, 20_000, 100_000] {
            let side = (n as f64 / 0.02).sqrt();
            let r = 30.0;
            let eps = 0.2;
            let mut rng = ChaCha8Rng::seed_from_u64(n as u64);
            let pts: Vec<Point> = (0..n)
                .map(|_| [rng.random_range(0.0..side), rng.random_range(0.0..side)])
                .collect();
            // Cell grid of side r: neighbours are in the 3 × 3 block.
            let cells = (side / r).ceil() as usize;
            let cell = |z: Point| {
                ((z[0] / r) as usize).min(cells - 1) + cells * ((z[1] / r) as usize).min(cells - 1)
            };
            let mut buckets = vec![Vec::new(); cells * cells];
            for (i, &z) in pts.iter().enumerate() {
                buckets[cell(z)].push(i);
            }
            let mut edges = Vec::new();
            for (a, &z) in pts.iter().enumerate() {
                let (cx, cy) = (
                    ((z[0] / r) as usize).min(cells - 1),
                    ((z[1] / r) as usize).min(cells - 1),
                );
                for dy in 0..3 {
                    for dx in 0..3 {
                        let (x, y) = ((cx + dx).wrapping_sub(1), (cy + dy).wrapping_sub(1));
                        if x >= cells || y >= cells {
                            continue;
                        }
                        for &b in &buckets[x + cells * y] {
                            if b > a {
                                let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
                                if d <= r {
                                    let e = rng.random_range(-eps..=eps);
                                    edges.push(Edge {
                                        a,
                                        b,
                                        distance: (d + e).abs(),
                                    });
                                }
                            }
                        }
                    }
                }
            }
            let net = Network::new(n, eps, &edges).unwrap();
            let t0 = std::time::Instant::now();
            let res = Localizer::default().localize(&net, special(1, r)).unwrap();
            let dt = t0.elapsed().as_secs_f64();
            assert!(flips(&pts, &res).is_empty());
            eprintln!(
                "n={n}: {} edges, localized {:.4}, {:.1} ms ({:.1} us/node), {:?}",
                net.edge_count(),
                res.fraction(),
                1e3 * dt,
                1e6 * dt / n as f64,
                res.stats
            );
        }
    }

    /// Prints localized fraction, flips and mean error with and without the
    /// refinement: `cargo test -p afala-core --release refinement_effect -- --ignored --nocapture`.
    #[test]
    #[ignore]
    fn refinement_effect() {
        let d = LocalizerOptions::default();
        let variants = [
            (
                "plain",
                LocalizerOptions {
                    refine: false,
                    polish_passes: 0,
                    ..d
                },
            ),
            (
                "refined",
                LocalizerOptions {
                    refine: true,
                    polish_passes: 0,
                    ..d
                },
            ),
            (
                "polish 2",
                LocalizerOptions {
                    refine: true,
                    polish_passes: 2,
                    ..d
                },
            ),
            (
                "polish 3",
                LocalizerOptions {
                    refine: true,
                    polish_passes: 3,
                    ..d
                },
            ),
        ];
        for (n, r, eps) in [
            (100, 30.0, 0.2),
            (100, 20.0, 0.2),
            (100, 30.0, 1.0),
            (150, 20.0, 0.5),
            (200, 30.0, 0.2),
            (100, 40.0, 2.0),
        ] {
            let mut sums = [(0.0, 0.0, 0usize); 4];
            for seed in 0..20 {
                let (truth, net) = random_network(n, r, eps, Errors::ClippedNormal, seed);
                for (k, (_, opts)) in variants.iter().enumerate() {
                    let Ok(res) = Localizer::new(*opts).localize(&net, special(seed, r)) else {
                        continue;
                    };
                    assert!(flips(&truth, &res).is_empty());
                    if let Some(e) = mean_error(&truth, &res) {
                        sums[k].0 += e;
                        sums[k].1 += res.fraction();
                        sums[k].2 += 1;
                    }
                }
            }
            let mut line = format!("n={n} r={r} eps={eps}:");
            for (k, (name, _)) in variants.iter().enumerate() {
                let s = sums[k];
                line += &format!(
                    "  {name} {:.3} (frac {:.3})",
                    s.0 / s.2 as f64,
                    s.1 / s.2 as f64
                );
            }
            eprintln!("{line}  [{} runs]", sums[0].2);
        }
    }
}

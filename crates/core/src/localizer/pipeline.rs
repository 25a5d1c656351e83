//! The decision pipeline: every way the run decides a node's side is a
//! [`Stage`], and the run walks an ordered list of them ([`Pipeline`]).
//!
//! A stage is the run-level face of a criterion: the criterion decides a
//! configuration ([`crate::criterion`]), the stage chooses which of a
//! node's references (and neighbours, patches) to ask it about, within
//! which budget, and turns a decided side into the node's
//! [`Provenance`]. The standard order is
//!
//! 1. the single checks (Theorems 1–2, the localizer's [`Criterion`]) at
//!    every visit;
//! 2. the joint criterion (Theorem 3) at a visit the single checks left
//!    undecided;
//! 3. the patch (Theorem 4) when the worklist runs dry;
//!
//! the last two are *escalating*: they run only in the runs
//! [`JointMode`](super::JointMode) names. A new criterion is a new stage
//! and one entry in [`Pipeline::standard`]; the run (its worklist,
//! acceptance and placement) does not change.
//!
//! The trait is crate-internal: a stage reads the run's state (estimates,
//! budgets, the worklist's clock), which is no public API. Experiments
//! plug in a [`Criterion`] through
//! [`Localizer::with_criterion`](super::Localizer::with_criterion).

use super::LocalizeStats;
use super::run::Run;
use crate::criterion::Criterion;
use crate::network::NodeId;
use crate::point::Point;
use crate::provenance::{Provenance, Theorem};
use crate::{Decision, LocalConfig};

use super::screen::Candidate;

/// A decided node, ready to be accepted: its provenance (the run sets
/// [`Provenance::step`] when it accepts it) and its estimate, placed on
/// the certified side.
#[derive(Debug, Clone)]
pub(super) struct Found {
    pub provenance: Provenance,
    pub estimate: Point,
}

impl Found {
    /// `i` placed at `estimate` by `decision` of `config`, the reference of
    /// `cand`, under `theorem`; no joint neighbour or patch (a stage that
    /// used them sets them).
    pub fn new(
        cand: &Candidate,
        config: LocalConfig,
        decision: Decision,
        theorem: Theorem,
        estimate: Point,
    ) -> Self {
        let provenance = Provenance {
            reference: [cand.o, cand.p, cand.q],
            theorem,
            verdict: decision.verdict,
            same: decision.same,
            opposite: decision.opposite,
            config,
            step: 0,
            joint: None,
            chain: Vec::new(),
            patch: None,
            faults: None,
            carried: None,
        };
        Self {
            provenance,
            estimate,
        }
    }
}

/// One way of deciding a node's side in a run (see the module
/// documentation).
///
/// Both hooks default to deciding nothing, so a stage implements the one
/// it acts in.
pub(super) trait Stage<C: Criterion> {
    /// What the stage keeps for every run of one localization: functions
    /// of the network's measurements alone (the verdict per reference,
    /// the joint criterion's sets), so that a later run asking again gets
    /// what it would compute.
    type Cache: Default;
    /// What the stage keeps for one run (budgets and tries per node,
    /// caches whose hits the run's statistics count).
    type State;

    /// Whether the stage runs only in the runs the localization
    /// escalates ([`JointMode`](super::JointMode)); the single checks run
    /// in every run.
    fn escalating(&self) -> bool {
        false
    }

    /// A fresh state for a run over `nodes` nodes.
    fn start(&self, nodes: usize) -> Self::State;

    /// Decides node `i` at a visit the stages before it left undecided;
    /// `since` is the clock of `i`'s previous visit (0: none), so a stage
    /// can try only what is new.
    fn visit(
        &self,
        run: &mut Run<'_, C>,
        i: NodeId,
        since: u32,
        cache: &mut Self::Cache,
        state: &mut Self::State,
    ) -> Option<Found> {
        let _ = (run, i, since, cache, state);
        None
    }

    /// Decides one waiting node when the worklist has run dry; its
    /// placement queues the nodes it gives references to again.
    fn dry(
        &self,
        run: &mut Run<'_, C>,
        cache: &mut Self::Cache,
        state: &mut Self::State,
    ) -> Option<(NodeId, Found)> {
        let _ = (run, cache, state);
        None
    }

    /// Writes what the run's statistics count of `state` at the run's end.
    fn finish(&self, state: &Self::State, stats: &mut LocalizeStats) {
        let _ = (state, stats);
    }
}

/// A stage with its cache and its current run's state, behind one object
/// type so that the pipeline can hold stages of different types.
trait Slotted<C: Criterion> {
    fn escalating(&self) -> bool;
    fn start(&mut self, nodes: usize);
    fn visit(&mut self, run: &mut Run<'_, C>, i: NodeId, since: u32) -> Option<Found>;
    fn dry(&mut self, run: &mut Run<'_, C>) -> Option<(NodeId, Found)>;
    fn finish(&mut self, stats: &mut LocalizeStats);
}

struct Slot<C: Criterion, S: Stage<C>> {
    stage: S,
    cache: S::Cache,
    state: Option<S::State>,
}

impl<C: Criterion, S: Stage<C>> Slotted<C> for Slot<C, S> {
    fn escalating(&self) -> bool {
        self.stage.escalating()
    }

    fn start(&mut self, nodes: usize) {
        self.state = Some(self.stage.start(nodes));
    }

    fn visit(&mut self, run: &mut Run<'_, C>, i: NodeId, since: u32) -> Option<Found> {
        let state = self.state.as_mut()?;
        self.stage.visit(run, i, since, &mut self.cache, state)
    }

    fn dry(&mut self, run: &mut Run<'_, C>) -> Option<(NodeId, Found)> {
        let state = self.state.as_mut()?;
        self.stage.dry(run, &mut self.cache, state)
    }

    fn finish(&mut self, stats: &mut LocalizeStats) {
        if let Some(state) = self.state.take() {
            self.stage.finish(&state, stats);
        }
    }
}

/// The ordered stages of one localization, with their caches: built once
/// per [`Localizer::localize`](super::Localizer::localize) and handed to
/// each of its runs, which walk the stages in order.
pub(super) struct Pipeline<'s, C: Criterion> {
    stages: Vec<Box<dyn Slotted<C> + 's>>,
    /// The inconsistencies of the measurements alone
    /// ([`network_violations`](super::suspects::network_violations)),
    /// found once for every run.
    pub violations: Vec<super::suspects::Violation>,
    /// Readings no decision of a run may rest on (the suspects of an
    /// earlier pass): the single checks skip the references reading them,
    /// and the joint criterion's and the patch's decisions, which read
    /// implied intervals too, are not taken while any is banned.
    pub banned: std::collections::HashSet<[NodeId; 2]>,
}

impl<'s, C: Criterion + 's> Pipeline<'s, C> {
    /// No stage: a run decides nothing beyond its initial triangle.
    pub fn empty() -> Self {
        Self {
            stages: Vec::new(),
            violations: Vec::new(),
            banned: Default::default(),
        }
    }

    /// The localizer's stages in their order: the single checks, the
    /// joint criterion, and the patch where
    /// [`JointOptions::patch`](super::JointOptions::patch) asks for it.
    /// Under a fault budget ([`LocalizerOptions::faults`](super::LocalizerOptions::faults))
    /// the single checks alone: their evidence is what the budget's
    /// cases blame.
    pub fn standard(options: &super::LocalizerOptions) -> Self {
        Self::empty().then_standard(options)
    }

    /// The pipeline with the stages of [`Pipeline::standard`] after its
    /// own.
    pub fn then_standard(self, options: &super::LocalizerOptions) -> Self {
        let single = self.then(super::run::SingleStage);
        if options.faults > 0 {
            return single;
        }
        let pipeline = single.then(super::run::JointStage);
        if options.joint.patch {
            pipeline.then(super::run::PatchStage)
        } else {
            pipeline
        }
    }

    /// The pipeline with `stage` last.
    pub fn then<S: Stage<C> + 's>(mut self, stage: S) -> Self {
        self.stages.push(Box::new(Slot::<C, S> {
            stage,
            cache: S::Cache::default(),
            state: None,
        }));
        self
    }
}

impl<C: Criterion> Pipeline<'_, C> {
    /// Starts a run over `nodes` nodes: fresh states, the caches kept.
    pub(super) fn start(&mut self, nodes: usize) {
        for stage in &mut self.stages {
            stage.start(nodes);
        }
    }

    /// The first decision of `i` at a visit, by the stages in order (the
    /// escalating ones when `escalate`).
    pub(super) fn visit(
        &mut self,
        run: &mut Run<'_, C>,
        i: NodeId,
        since: u32,
        escalate: bool,
    ) -> Option<Found> {
        let banned = !self.banned.is_empty();
        self.stages
            .iter_mut()
            .filter(|s| escalate || !s.escalating())
            .find_map(|s| s.visit(run, i, since))
            .filter(|f| !banned || single_theorem(f))
    }

    /// The first decision of a waiting node once the worklist is dry, by
    /// the stages in order (the escalating ones when `escalate`).
    pub(super) fn dry(&mut self, run: &mut Run<'_, C>, escalate: bool) -> Option<(NodeId, Found)> {
        let banned = !self.banned.is_empty();
        self.stages
            .iter_mut()
            .filter(|s| escalate || !s.escalating())
            .find_map(|s| s.dry(run))
            .filter(|(_, f)| !banned || single_theorem(f))
    }

    /// Ends a run: each stage writes its statistics.
    pub(super) fn finish(&mut self, stats: &mut LocalizeStats) {
        for stage in &mut self.stages {
            stage.finish(stats);
        }
    }
}

/// Whether a decision is a single check's (theorem 1 or 2).
fn single_theorem(found: &Found) -> bool {
    matches!(found.provenance.theorem, Theorem::One | Theorem::Two)
}

#[cfg(test)]
mod tests {
    use std::cell::Cell;

    use super::*;
    use crate::criterion::Exact;
    use crate::localizer::{Localization, Localizer, LocalizerOptions};
    use crate::network::{Edge, Network};
    use crate::triangle::frame;

    /// A stage that decides nothing and counts what it was asked.
    struct Counting<'c> {
        visits: &'c Cell<u64>,
        dries: &'c Cell<u64>,
        escalating: bool,
    }

    impl<C: Criterion> Stage<C> for Counting<'_> {
        type Cache = ();
        type State = ();

        fn escalating(&self) -> bool {
            self.escalating
        }

        fn start(&self, _: usize) {}

        fn visit(
            &self,
            _: &mut Run<'_, C>,
            _: NodeId,
            _: u32,
            _: &mut (),
            _: &mut (),
        ) -> Option<Found> {
            self.visits.set(self.visits.get() + 1);
            None
        }

        fn dry(&self, _: &mut Run<'_, C>, _: &mut (), _: &mut ()) -> Option<(NodeId, Found)> {
            self.dries.set(self.dries.get() + 1);
            None
        }
    }

    /// A 7 × 7 grid, 10 apart, linked within 15 (so the diagonals are
    /// measured), distances off by ±0.3 in a fixed pattern, ε = 0.4.
    fn grid() -> Network {
        let pts: Vec<[f64; 2]> = (0..49)
            .map(|k| [10.0 * (k % 7) as f64, 10.0 * (k / 7) as f64])
            .collect();
        let mut edges = Vec::new();
        for a in 0..pts.len() {
            for b in a + 1..pts.len() {
                let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
                if d <= 15.0 {
                    let noise = 0.3 * [1.0, -1.0, 0.5, -0.5, 0.0][(a * 7 + b) % 5];
                    edges.push(Edge {
                        a,
                        b,
                        distance: d + noise,
                    });
                }
            }
        }
        Network::new(pts.len(), 0.4, &edges).expect("valid network")
    }

    fn run_through(
        net: &Network,
        escalate: bool,
        pipeline: &mut Pipeline<'_, Exact>,
    ) -> Localization {
        let loc = Localizer::new(LocalizerOptions::default());
        let tri = [0, 1, 7];
        let placed = frame(net, tri).expect("a frame");
        loc.run(net, tri, placed, false, escalate, pipeline)
    }

    fn same(a: &Localization, b: &Localization) {
        assert_eq!(a.estimates, b.estimates);
        assert_eq!(format!("{:?}", a.status), format!("{:?}", b.status));
        assert_eq!(format!("{:?}", a.stats), format!("{:?}", b.stats));
    }

    #[test]
    fn an_extra_stage_plugs_in_without_changing_decisions() {
        let net = grid();
        let opts = LocalizerOptions::default();
        for escalate in [false, true] {
            let reference = run_through(&net, escalate, &mut Pipeline::standard(&opts));
            assert!(reference.localized() > 3);
            let (visits, dries) = (Cell::new(0), Cell::new(0));
            let counting = |escalating| Counting {
                visits: &visits,
                dries: &dries,
                escalating,
            };
            let mut last = Pipeline::standard(&opts).then(counting(false));
            same(&run_through(&net, escalate, &mut last), &reference);
            // Last, it is asked (at most) at every visit, and at least
            // once the worklist is dry.
            assert!(visits.get() <= reference.stats.visits && dries.get() > 0);
            // First, it is asked at every visit.
            visits.set(0);
            let mut first = Pipeline::empty()
                .then(counting(false))
                .then(crate::localizer::run::SingleStage)
                .then(crate::localizer::run::JointStage)
                .then(crate::localizer::run::PatchStage);
            let out = run_through(&net, escalate, &mut first);
            same(&out, &reference);
            assert_eq!(visits.get(), out.stats.visits);
            // Escalating, only in the escalated runs.
            let (visits_before, dries_before) = (visits.get(), dries.get());
            let mut escalating = Pipeline::standard(&opts).then(counting(true));
            same(&run_through(&net, escalate, &mut escalating), &reference);
            assert!(visits.get() == visits_before || escalate);
            assert_eq!(dries.get() > dries_before, escalate);
        }
    }

    #[test]
    fn without_stages_a_run_places_the_triangle_only() {
        let net = grid();
        let out = run_through(&net, true, &mut Pipeline::empty());
        assert_eq!(out.localized(), 3);
    }
}

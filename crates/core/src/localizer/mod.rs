//! The [`Localizer`]: Algorithm 1 of Guo et al. with certified decisions, a
//! worklist, and provenance for every node.
//!
//! # What it does
//!
//! 1. Choose the initial triangle (o, p, q) ([`crate::triangle`]) and place
//!    it: o at the origin, p on +x, q above. With
//!    [`LocalizerOptions::initial_triangles`] > 1 and a rule's triangle,
//!    steps 1–4 run again from further triangles of the rule among nodes
//!    no run localized, while nodes are left unlocalized; the run that
//!    localizes the most is kept whole (runs are never merged). With
//!    [`JointMode::Kept`] (the default) the kept run, if it left nodes
//!    unlocalized, is run once more with the joint criterion in step 2.
//! 2. Repeatedly take an unlocalized node `i` with at least two localized
//!    neighbours and try references: every pair (o, p) of localized
//!    neighbours of `i` that are themselves neighbours (with d̂_op > ε), and
//!    every localized `q` adjacent to both o and p. Theorem 2 applies when
//!    i–q was measured, Theorem 1 (with D_qi from the
//!    [bi-boundary model](crate::bi_boundary)) otherwise. The first
//!    reference whose verdict is `Same` or `Opposite` places `i`
//!    ([`crate::estimate`]) and records its [`Provenance`](crate::provenance::Provenance).
//! 3. Decisions read **measured** distances only ([`Provenance::config`](crate::provenance::Provenance::config) is
//!    built from the network's edges), never distances between estimates.
//!    So with every measurement within ±ε of the truth and the link
//!    assumption of [`crate::bi_boundary`], no localized node is flipped.
//! 4. Estimates are refined by least squares against all localized
//!    neighbours when placed, and polished in
//!    [`LocalizerOptions::polish_passes`] passes at the end; every move keeps
//!    the certified side of the moved node and of every node whose reference
//!    contains it, so the estimated orientation products stay those the
//!    verdicts certify.
//! 5. With [`Refinement::Global`] (the default) and the estimator
//!    `afala_estimate::Global` (the [`Plain`] default runs no solve), the
//!    side-keeping global solve, once from the local refinement;
//!    only where
//!    [`GlobalOptions::escalation`](crate::solve::options::GlobalOptions::escalation)
//!    asks (a sparse network, or links left outside their intervals) does
//!    the search go on: the decisions again with incremental re-solves
//!    (while the first 1,000 nodes are placed), and on networks of at most
//!    1,000 / 500 nodes the MDS start and basin hops; the lowest cost is
//!    kept (docs/accuracy.md).
//!
//! # The decision pipeline
//!
//! Every way a run decides a node is a stage of one ordered list, which
//! the run walks without knowing the stages: at each visit the single
//! checks (Theorems 1–2, the localizer's [`Criterion`]), then, where they
//! decided nothing, the joint criterion ([`Joint`](crate::criterion::Joint),
//! Theorem 3); when the worklist runs dry, the patch
//! ([`Propagation`](crate::criterion::Propagation), Theorem 4). The joint
//! criterion and the patch escalate: they run in the runs [`JointMode`]
//! names, the patch only with [`JointOptions::patch`]. Every stage decides
//! into one shape, the node's [`Provenance`](crate::provenance::Provenance),
//! and owns its cache, which the localization keeps for all its runs (the
//! caches are functions of the measurements alone). A new criterion is a
//! new stage and one entry in the list; no file of the run changes.
//!
//! # Work per node (design for large networks)
//!
//! * **Worklist.** A node is (re-)visited whenever a reference of it
//!   appears: when a neighbour gets localized (a new o, p or q) and when a
//!   neighbour of one of its localized neighbours does (a new q of a base
//!   it has). Nodes with more localized neighbours go first (a max-heap on
//!   that count, FIFO among equals), because they have the most decisive
//!   references. The run ends when no node is queued, so no waiting node
//!   has a reference it has not tried.
//! * **Only new references.** A visit tries only references with at least
//!   one node localized since the node's previous visit; the others were
//!   decided before, and a decision is a deterministic function of measured
//!   data.
//! * **Screening** ([`screen`]). Before the (expensive) certified criterion runs, each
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
//!   The others are tried best score first (ties in enumeration order),
//!   until one decides (docs/coverage.md measures the
//!   order).
//! * **Region cache.** R_q depends only on the reference (o, p, q) and ε,
//!   and nodes checked against the same reference tend to come in quick
//!   succession: the last 16 R_q are kept ([`RegionCache`](crate::criterion::RegionCache)) and reused,
//!   bit-identically (on a 2,000-node network, 602 of 2,013 checks reuse
//!   one; `LocalizeStats::reused_regions` counts them).
//! * **Budget and bases** (the only limits, both tunable): at most
//!   [`LocalizerOptions::max_checks_per_node`] criterion calls per node over
//!   the run (references left untried are counted in
//!   [`LocalizeStats::over_budget`]); bases are formed from the first
//!   [`LocalizerOptions::max_base_neighbors`] localized neighbours in
//!   localization order (a set that only grows, so "new" stays exact); `q`
//!   ranges over all localized common neighbours of the base.
//!   [`LocalizerOptions::audit`] counts, after the run, the decidable
//!   references the search skipped ([`LocalizeStats::skipped_decidable`]).
//!
//! A visit costs `O(m² · deg)` cheap steps for `m ≤ max_base_neighbors`
//! plus a criterion call per new reference that survives the screen, at
//! most `max_checks_per_node` per node in all; scratch buffers are
//! reused across visits, so the whole run allocates `O(n + edges)`.
//!
//! Measured costs and scaling: docs/performance.md.
//!
//! ```
//! use afala_core::localizer::{Localizer, NodeStatus};
//! use afala_core::InitialTriangle;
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
//! let result = Localizer::default().localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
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

mod audit;
mod estimator;
mod localization;
mod options;
mod pipeline;
pub mod place;
mod polish;
mod run;
pub mod screen;
mod suspects;

pub use estimator::{Estimator, Plain};
pub use localization::{Localization, LocalizeStats, NodeStatus, NodeView, UnlocalizedReason};
pub use options::{JointMode, JointOptions, LocalizerOptions, Refinement};
pub use suspects::{Suspect, SuspectWhy};

use crate::criterion::{Criterion, Exact};
use crate::network::{Network, NodeId};
use crate::point::Point;
use crate::triangle::{choose_among, choose_triangle, frame};
use crate::{InitialTriangle, MethodError};
use pipeline::Pipeline;
use run::Run;

/// Network localization without flips (see the module documentation).
///
/// Generic over the side-decision [`Criterion`] so that other criteria can be
/// plugged in for experiments; only [`Exact`] (the default) carries the
/// no-flip guarantee. Generic over the [`Estimator`] run with the
/// decisions ([`Plain`] by default: decisions and local placement alone;
/// `afala_estimate::Global` for the global solve), which moves estimates and never a decision.
#[derive(Debug, Clone)]
pub struct Localizer<C = Exact, E: ?Sized = Plain> {
    criterion: C,
    options: LocalizerOptions,
    // Last, so that a run can hold `&Localizer<C, dyn Estimator>`.
    estimator: E,
}

/// The run [`Localizer::first_run`] keeps: its initial triangle, frame,
/// result, and whether it ran the joint criterion (the second start runs
/// the same decisions again, so it must too).
struct Kept {
    tri: [NodeId; 3],
    placed: [Point; 3],
    out: Localization,
    joint: bool,
}

impl Default for Localizer<Exact> {
    /// [`Localizer::default_criterion`] with [`LocalizerOptions::default`]:
    /// the same localizer as [`Localizer::new`]`(LocalizerOptions::default())`.
    ///
    /// ```
    /// use afala_core::localizer::{Localizer, LocalizerOptions};
    /// let a = Localizer::default();
    /// let b = Localizer::with_criterion(Localizer::default_criterion(), LocalizerOptions::default());
    /// assert_eq!(format!("{a:?}"), format!("{b:?}"));
    /// ```
    fn default() -> Self {
        Self::new(LocalizerOptions::default())
    }
}

impl Localizer<Exact> {
    /// A localizer with [`Localizer::default_criterion`] and `options`.
    pub fn new(options: LocalizerOptions) -> Self {
        Self {
            criterion: Self::default_criterion(),
            options,
            estimator: Plain,
        }
    }

    /// The localizer's criterion: the certified [`Exact`] with S bisected
    /// once where a check is ambiguous ([`Exact::sliced`]`(1)`), where
    /// `Exact::default` (the one-configuration check) bisects twice. In a
    /// localization the patch on stalled nodes ([`JointOptions::patch`])
    /// decides what the second bisection would add, at less cost
    /// (docs/coverage.md, "The patch"). [`Localizer::default`] and
    /// [`Localizer::new`] use it; [`Localizer::with_criterion`] uses the
    /// one it is given.
    ///
    /// ```
    /// use afala_core::criterion::Exact;
    /// use afala_core::localizer::Localizer;
    /// assert_eq!(Localizer::default_criterion().slice_depth, 1);
    /// assert_eq!(Exact::default().slice_depth, 2);
    /// ```
    pub fn default_criterion() -> Exact {
        Exact::default().sliced(1)
    }
}

impl<C: Criterion> Localizer<C> {
    /// A localizer with another criterion, used as given: pass
    /// [`Localizer::default_criterion`] for the one [`Localizer::default`]
    /// uses (`Exact::default()` bisects S once more per ambiguous check).
    pub fn with_criterion(criterion: C, options: LocalizerOptions) -> Self {
        Self {
            criterion,
            options,
            estimator: Plain,
        }
    }
}

impl<C: Criterion, E: Estimator> Localizer<C, E> {
    /// The decisions, with the incremental re-solves when `incremental`
    /// (and the options ask for them), the local refinement and polish.
    ///
    /// `pipeline` holds the stages' caches between runs: they are
    /// functions of measurements alone, so the runs of one network share
    /// them bit for bit (the kept run's joint run and its second start
    /// check the same references).
    fn run(
        &self,
        net: &Network,
        tri: [NodeId; 3],
        placed: [Point; 3],
        incremental: bool,
        joint: bool,
        pipeline: &mut Pipeline<'_, C>,
    ) -> Localization {
        let mut run = Run::new(self, net, tri, placed);
        run.incremental &= incremental;
        run.joint |= joint;
        run.run(pipeline);
        let skipped = self.options.audit.then(|| run.skipped_decidable());
        run.polish();
        let mut violations = std::mem::take(&mut run.violations);
        let mut out = run.finish();
        out.stats.skipped_decidable = skipped;
        if !(violations.is_empty() && pipeline.violations.is_empty()) {
            violations.extend(pipeline.violations.iter().cloned());
            out.suspects =
                suspects::explain(&violations, |r| suspects::residual(net, &out.estimates, r));
        }
        out
    }

    /// The decisions from the initial triangle and, where
    /// [`LocalizerOptions::initial_triangles`] allows and nodes are left
    /// unlocalized, from further triangles of the same rule among nodes no
    /// run localized: the run with the most localized nodes (ties: the
    /// earlier) among the first and those within the dilution limit, with
    /// its triangle and frame. With [`JointMode::Kept`] that run is then
    /// run again with the joint criterion, and replaced by it if the joint
    /// run localizes more within the limit.
    fn first_run(
        &self,
        net: &Network,
        initial: InitialTriangle,
        cache: &mut Pipeline<'_, C>,
    ) -> Result<Kept, MethodError> {
        let tri = choose_triangle(net, initial)?;
        let placed = frame(net, tri).ok_or(MethodError::DegenerateTriangle(tri))?;
        let every = self.options.joint.mode == JointMode::Every;
        let mut best = Kept {
            tri,
            placed,
            out: self.run(net, tri, placed, false, every, cache),
            joint: every,
        };
        let mut further = 0;
        if let InitialTriangle::Choose { seed, .. } = initial {
            // Nodes no run has localized: where a further triangle may start.
            let mut unreached: Vec<bool> = best.out.estimates.iter().map(Option::is_none).collect();
            for t in 1..self.options.initial_triangles as u64 {
                if !unreached.contains(&true) {
                    break;
                }
                // A seed per try, spread over the u64s (SplitMix64's increment).
                let rule = initial.with_seed(seed ^ t.wrapping_mul(0x9E37_79B9_7F4A_7C15));
                let Ok(tri) = choose_among(net, rule, Some(&unreached)) else {
                    break;
                };
                let Some(placed) = frame(net, tri) else {
                    break;
                };
                let out = self.run(net, tri, placed, false, every, cache);
                further += 1;
                for (u, e) in unreached.iter_mut().zip(&out.estimates) {
                    *u &= e.is_none();
                }
                if self.replaces(net, &out, &best.out) {
                    best = Kept {
                        tri,
                        placed,
                        out,
                        joint: every,
                    };
                }
            }
        }
        if self.options.joint.mode == JointMode::Kept && best.out.localized() < net.len() {
            let out = self.run(net, best.tri, best.placed, false, true, cache);
            if self.replaces(net, &out, &best.out) {
                best.out = out;
                best.joint = true;
            }
        }
        best.out.stats.further_triangles = further;
        Ok(best)
    }

    /// Whether `run`, other than the first, replaces the run kept so far:
    /// it localizes more, and its dilution is within
    /// [`LocalizerOptions::dilution_limit`] (read up to
    /// [`LocalizerOptions::dilution_max_nodes`]). A run over a nearly
    /// flexible part of the graph may fit its measurements in a wrong fold
    /// (docs/coverage.md).
    fn replaces(&self, net: &Network, run: &Localization, kept: &Localization) -> bool {
        let limit = self.options.dilution_limit;
        let unread = limit.is_nan()
            || limit == f64::INFINITY
            || run.localized() > self.options.dilution_max_nodes;
        run.localized() > kept.localized()
            && (unread
                || (self.estimator)
                    .dilution(net, &run.estimates)
                    .is_none_or(|d| d <= limit))
    }

    /// The options.
    pub fn options(&self) -> &LocalizerOptions {
        &self.options
    }

    /// The criterion (for instance to read what an instrumented criterion
    /// recorded during [`Localizer::localize_from`]).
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

    /// The same localizer with another [`Estimator`] (the decisions are the
    /// same; only the estimates differ).
    ///
    /// ```
    /// use afala_core::localizer::{Localizer, Plain};
    /// let plain = Localizer::default().with_estimator(Plain);
    /// assert_eq!(plain.estimator(), &Plain);
    /// ```
    pub fn with_estimator<F: Estimator>(self, estimator: F) -> Localizer<C, F> {
        Localizer {
            criterion: self.criterion,
            options: self.options,
            estimator,
        }
    }

    /// The estimator.
    pub fn estimator(&self) -> &E {
        &self.estimator
    }

    /// Localizes `net` from the default initial triangle
    /// ([`InitialTriangle::DEFAULT_RULES`]): the paper's special triangle
    /// (every edge longer than 4/5 of the largest measured distance, acute,
    /// seed 0) and, when the network has none, any triangle that can fix a
    /// frame, drawn with seed 0. Pick the rule yourself with
    /// [`Localizer::localize_from`].
    ///
    /// ```
    /// use afala_core::localizer::Localizer;
    /// use afala_core::network::Network;
    /// // A right triangle: not acute, so the special rule finds none and
    /// // the random rule is used.
    /// let net = Network::from_distances(3, 0.1, [(0, 1, 10.0), (1, 2, 10.0), (0, 2, 200f64.sqrt())])?;
    /// let result = Localizer::default().localize(&net)?;
    /// assert_eq!(result.initial, [0, 2, 1]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`MethodError::NoTriangle`] when no rule finds a triangle.
    pub fn localize(&self, net: &Network) -> Result<Localization, MethodError> {
        let [first, rest @ ..] = InitialTriangle::DEFAULT_RULES;
        let mut result = self.localize_from(net, first);
        for rule in rest {
            match result {
                Err(MethodError::NoTriangle(_)) => result = self.localize_from(net, rule),
                _ => break,
            }
        }
        result
    }

    /// Localizes `net` from the initial triangle `initial`.
    ///
    /// Deterministic: the same network, options and seed give the same
    /// result.
    ///
    /// # Errors
    /// [`MethodError`] when no usable initial triangle exists (see
    /// [`choose_triangle`]).
    pub fn localize_from(
        &self,
        net: &Network,
        initial: InitialTriangle,
    ) -> Result<Localization, MethodError> {
        self.localize_through(net, initial, Pipeline::standard(&self.options))
    }

    /// [`Localizer::localize_from`] (or, with no `initial`,
    /// [`Localizer::localize`]) where some decisions are carried from the
    /// previous epoch of a tracked swarm: `carried[i]`, a
    /// [`Theorem::Carried`](crate::provenance::Theorem::Carried)
    /// provenance, places node i with its reference and verdict as soon as
    /// o, p and q are placed, before any criterion runs (docs/geometry.md
    /// §12, "Carried sides"). Only carried decisions that match `net` and
    /// re-check are taken; the caller vouches for what they rest on from
    /// the previous epoch (its intervals held the truth and its verdict
    /// was certified), as [`crate::tracker::Tracker`] does. Under a fault
    /// budget nothing is carried.
    ///
    /// ```
    /// use afala_core::localizer::Localizer;
    /// use afala_core::network::Network;
    /// let net = Network::from_distances(3, 0.1, [(0, 1, 10.0), (1, 2, 10.0), (0, 2, 200f64.sqrt())])?;
    /// let fresh = Localizer::default().localize(&net)?;
    /// let same = Localizer::default().localize_carried(&net, None, &[None, None, None])?;
    /// assert_eq!(fresh.estimates, same.estimates);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// As [`Localizer::localize_from`].
    pub fn localize_carried(
        &self,
        net: &Network,
        initial: Option<InitialTriangle>,
        carried: &[Option<crate::provenance::Provenance>],
    ) -> Result<Localization, MethodError> {
        let bb = crate::bi_boundary::BiBoundary::new(net);
        let checked: Vec<Option<crate::provenance::Provenance>> = (0..net.len())
            .map(|i| {
                let prov = carried.get(i)?.as_ref()?;
                let ok = prov.theorem == crate::provenance::Theorem::Carried
                    && prov.matches_network(net, &bb, i)
                    && prov.recheck() == Ok(true);
                ok.then(|| prov.clone())
            })
            .collect();
        let pipeline = || {
            if self.options.faults > 0 {
                Pipeline::standard(&self.options)
            } else {
                Pipeline::empty()
                    .then(run::CarriedStage { carried: &checked })
                    .then_standard(&self.options)
            }
        };
        if let Some(initial) = initial {
            return self.localize_through(net, initial, pipeline());
        }
        let [first, rest @ ..] = InitialTriangle::DEFAULT_RULES;
        let mut result = self.localize_through(net, first, pipeline());
        for rule in rest {
            match result {
                Err(MethodError::NoTriangle(_)) => {
                    result = self.localize_through(net, rule, pipeline())
                }
                _ => break,
            }
        }
        result
    }

    /// [`Localizer::localize_from`] through the stages of `cache`.
    fn localize_through(
        &self,
        net: &Network,
        initial: InitialTriangle,
        mut cache: Pipeline<'_, C>,
    ) -> Result<Localization, MethodError> {
        cache.violations = suspects::network_violations(net);
        let mut kept = self.first_run(net, initial, &mut cache)?;
        // Re-decide without the suspects what rested on them, while new
        // ones turn up (each pass bans more, so a few passes settle it).
        let mut found: Vec<Suspect> = kept.out.suspects.clone();
        for _ in 0..MAX_SUSPECT_PASSES {
            if !resting_on(net, &kept.out, &found) {
                break;
            }
            cache.banned.extend(found.iter().map(|s| [s.a, s.b]));
            kept = self.first_run(net, initial, &mut cache)?;
            merge(&mut found, &kept.out.suspects);
        }
        let Kept {
            tri,
            placed,
            mut out,
            joint,
        } = kept;
        if self.options.refinement == Refinement::Global {
            let mut rerun = || self.run(net, tri, placed, true, joint, &mut cache);
            self.estimator
                .finish(net, &mut out, &self.options, &mut rerun);
        }
        merge(&mut found, &out.suspects);
        uncertify(net, &mut out, &found);
        out.suspects = found;
        Ok(out)
    }
}

/// Passes of re-deciding without the suspects found so far.
const MAX_SUSPECT_PASSES: usize = 3;

/// The suspects as banned pairs.
fn banned_of(found: &[Suspect]) -> std::collections::HashSet<[NodeId; 2]> {
    found.iter().map(|s| [s.a, s.b]).collect()
}

/// Whether a localized node's decision rests on a reading of `found`.
fn resting_on(net: &Network, out: &Localization, found: &[Suspect]) -> bool {
    let banned = banned_of(found);
    (0..out.status.len()).any(|i| {
        out.provenance(i)
            .is_some_and(|p| suspects::rests_on(net, p, i, &banned))
    })
}

/// `more` added to `found`, one suspect per pair (the first reason kept),
/// sorted by pair.
fn merge(found: &mut Vec<Suspect>, more: &[Suspect]) {
    for s in more {
        if !found.iter().any(|f| (f.a, f.b) == (s.a, s.b)) {
            found.push(*s);
        }
    }
    found.sort_unstable();
}

/// Leaves unlocalized (as inconsistent) every node whose decision rests on
/// a suspect: a side certified from a reading found inconsistent is not
/// reported as certified.
fn uncertify(net: &Network, out: &mut Localization, found: &[Suspect]) {
    let banned = banned_of(found);
    for i in 0..out.status.len() {
        if out
            .provenance(i)
            .is_some_and(|p| suspects::rests_on(net, p, i, &banned))
        {
            out.status[i] = NodeStatus::Unlocalized(UnlocalizedReason::Inconsistent);
            out.estimates[i] = None;
        }
    }
}

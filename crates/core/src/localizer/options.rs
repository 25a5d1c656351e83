//! [`LocalizerOptions`]: the tuning of a [`Localizer`](super::Localizer).

use serde::{Deserialize, Serialize};

use crate::solve::options::GlobalOptions;

/// Tuning of the [`Localizer`](super::Localizer). The defaults are what the benchmarks and the
/// flip tests run with.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LocalizerOptions {
    /// Gauss–Newton iterations of the refinement.
    pub refine_iterations: usize,
    /// Besides the bilateration on its certified base, a newly placed node
    /// is also refined from the mirror points of this many
    /// best-conditioned pairs of its placed neighbours (those on the
    /// certified side only), and the lowest-cost result is kept (0: only
    /// the certified base; docs/accuracy.md). Only on networks of at most
    /// [`GlobalOptions::resolve_max_nodes`] nodes, like the other extra
    /// starts.
    pub placement_bases: usize,
    /// Criterion calls per node over the whole run, at most: the search's
    /// budget. Within it a node tries every reference it has, best-ranked
    /// first, and is retried whenever a new reference of it appears; the
    /// budget only bounds the work on nodes that stay ambiguous. References
    /// it leaves untried are counted in
    /// [`LocalizeStats::over_budget`](super::LocalizeStats::over_budget);
    /// measured in docs/coverage.md (on the Fig. 6 networks the default
    /// never binds).
    pub max_checks_per_node: usize,
    /// Localized neighbours (earliest localized first) that form bases.
    pub max_base_neighbors: usize,
    /// A reference scoring at least this is checked as soon as it is found,
    /// instead of after ranking all of the visit's references (it almost
    /// always decides; ranking everything costs more than the check).
    pub early_score: f64,
    /// Passes of side-preserving re-refinement after localization ends
    /// (none with [`Refinement::None`]): every placed node, in localization order, is
    /// refined again against all its localized neighbours' current
    /// estimates; a move is kept only if it keeps the certified side of the
    /// node *and* of every node whose reference contains it. Initial nodes
    /// stay fixed (they define the frame).
    pub polish_passes: usize,
    /// After the run, count the references of unlocalized nodes that the
    /// criterion decides (all of them, bases beyond
    /// [`LocalizerOptions::max_base_neighbors`] included):
    /// [`LocalizeStats::skipped_decidable`](super::LocalizeStats::skipped_decidable).
    /// A diagnostic of the search (0 means it missed nothing); it runs the
    /// criterion on every such reference, so it is off by default.
    pub audit: bool,
    /// What estimation runs after the certified decisions
    /// ([`Refinement`]; default [`Refinement::Global`]).
    pub refinement: Refinement,
    /// Tuning of the global solve ([`crate::solve::options`]; the solve is `afala_estimate::solve::global`).
    pub global: GlobalOptions,
    /// The joint criterion ([`crate::criterion::Joint`]) where the single
    /// checks leave a node ambiguous ([`JointOptions`]).
    pub joint: JointOptions,
    /// Initial triangles tried, at most, when the triangle is chosen by a
    /// rule ([`InitialTriangle::Choose`](crate::InitialTriangle::Choose))
    /// and a run leaves nodes unlocalized: each further one is drawn by the
    /// same rule among the triangles of nodes that no run so far
    /// localized, and the run that localizes the most nodes is kept (ties:
    /// the earlier) if its dilution (`afala_estimate::crlb::dilution`) is at most
    /// [`LocalizerOptions::dilution_limit`]. Each run is a whole certified
    /// localization from its own triangle, so the guarantee holds for the
    /// kept one as for any; runs are never merged. Default 8; 1 (and 0):
    /// the paper's single triangle (docs/coverage.md, "Several initial
    /// triangles"); the CLI and Python refuse 0 with a message.
    pub initial_triangles: usize,
    /// The largest dilution (`afala_estimate::crlb::dilution`) of a run from a
    /// further initial triangle that may replace the first run: a run that
    /// reaches more nodes over a nearly flexible part of the graph can fit
    /// its measurements in a wrong fold (docs/coverage.md). Default 3 (on
    /// the Fig. 6 networks the further runs that localize more have
    /// dilutions 0.76–1.64 from the 10th to the 90th percentile; the fold
    /// of docs/coverage.md has 5.2). NaN or ∞: no limit.
    pub dilution_limit: f64,
    /// The limit is read only for runs of at most this many localized
    /// nodes; a larger run from a further triangle is kept by its count
    /// alone. The dilution is a sparse Cramér–Rao bound, which costs far
    /// more than the localization on large graphs (measured in
    /// docs/performance.md). Default 500.
    pub dilution_max_nodes: usize,
    /// The fault budget K: how many readings may break their bound
    /// without a certified side being wrong. With K > 0 a decision of the
    /// single checks is accepted only if every set of at most K of its
    /// readings, blamed and replaced by what the rest of the network
    /// implies, still decides the same side or is inconsistent
    /// ([`FaultEvidence`](crate::provenance::FaultEvidence), recorded in
    /// [`Provenance::faults`](crate::provenance::Provenance::faults);
    /// docs/geometry.md §13); the joint criterion and the patch, which
    /// read more readings, do not run. Default 0: the promise assumes
    /// every reading within its bound.
    #[serde(skip_serializing_if = "is_zero")]
    pub faults: u32,
}

fn is_zero(k: &u32) -> bool {
    *k == 0
}

/// On which runs the localizer uses the joint criterion
/// ([`crate::criterion::Joint`]). Every run is a complete certified run,
/// so the mode only sets the work (docs/coverage.md, "The joint criterion
/// on the kept run").
///
/// ```
/// use afala_core::localizer::{JointMode, JointOptions};
///
/// assert_eq!(JointOptions::default().mode, JointMode::Kept);
/// assert_eq!("every".parse::<JointMode>(), Ok(JointMode::Every));
/// assert_eq!(JointMode::Off.as_str(), "off");
/// assert!("all".parse::<JointMode>().is_err());
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum JointMode {
    /// Single checks only.
    Off,
    /// The run kept among the initial triangles is run once more with the
    /// joint criterion, and replaces it if it localizes more (within
    /// [`LocalizerOptions::dilution_limit`]): the joint checks' cost once
    /// per network, where the single checks left a node unlocalized.
    #[default]
    Kept,
    /// Every run, from every initial triangle, uses it: a little more
    /// coverage at several times the cost of `Kept` on sparse networks.
    Every,
}

crate::names::by_name!(JointMode, "joint mode", {
    Off => "off",
    Kept => "kept",
    Every => "every",
});

/// When and how much the localizer runs the joint criterion
/// ([`crate::criterion::Joint`]): on the runs [`JointOptions::mode`]
/// names, after a visit's single checks decide nothing, on the node's
/// references whose neighbourhood changed since its last visit, within a
/// per-node budget. Sound whatever the numbers: they only bound the work.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct JointOptions {
    /// On which runs (default [`JointMode::Kept`]).
    pub mode: JointMode,
    /// Joint checks per node over one run, at most. Default 2: with the
    /// patch on stalled nodes ([`JointOptions::patch`]) the coverage of
    /// 16 checks is reached with 2 at much less cost (docs/coverage.md,
    /// "The patch"; without the patch, 16 was the smallest budget that
    /// reached the coverage targets at δ = 2 and δ = 3).
    pub max_checks_per_node: usize,
    /// Joint neighbours w tried per reference, at most (those linked to
    /// the node first, then the localized ones, the most recent first).
    pub max_neighbors: usize,
    /// Whether a joint neighbour w may be a node not yet localized. The
    /// criterion reads only w's measurements to o, p, q and i, never its
    /// estimate, so any w linked to o and p constrains i; at the frontier
    /// most of them are still waiting. Default true (docs/coverage.md,
    /// "Waiting nodes as joint neighbours").
    pub unlocalized_neighbors: bool,
    /// Whether a joint neighbour w linked to i may be linked to only one
    /// of o and p: its distance to the other is then the interval the
    /// triangle inequality and the absent link imply
    /// ([`JointUse::implied_band`](crate::provenance::JointUse::implied_band)),
    /// wide but true. Default true (docs/coverage.md, "Half-linked joint
    /// neighbours").
    pub half_linked_neighbors: bool,
    /// Whether the joint criterion also cuts i's region by the
    /// neighbours in turn ([`Joint::chain`](crate::criterion::Joint::chain)).
    /// Default true (docs/coverage.md, "The chain of joint neighbours").
    pub chain: bool,
    /// Whether a node still waiting when the worklist runs dry is tried
    /// with the propagation criterion over the patch around its
    /// references ([`Propagation`](crate::criterion::Propagation),
    /// theorem 4). Default true (docs/coverage.md, "The patch").
    pub patch: bool,
    /// Patch members besides q and i, at most (default 16: with the
    /// further tiers of [`JointOptions::patch_hops`] 12 decides less,
    /// docs/coverage.md "Members beyond the base").
    pub patch_members: usize,
    /// Tiers of patch members measured to neither base end (default 2:
    /// those linked to i or q, then those linked to two members;
    /// docs/coverage.md, "Members beyond the base").
    pub patch_hops: usize,
    /// Whether the patch also takes references whose q is measured to one
    /// base end only, the distance to the other implied (default true;
    /// docs/coverage.md, "Members beyond the base").
    pub patch_half_linked_q: bool,
    /// Patch checks per node over one run, at most (default 8; 4 loses 5
    /// points at r = 20, δ = 3).
    pub patch_checks_per_node: usize,
    /// The least sine of the angle at i between o and p of a base the
    /// patch places a node from (default 0.25): the side of a nearly
    /// collinear or short base is certified all the same, but bilateration
    /// from it puts the node far off (docs/accuracy.md, "The patch's
    /// placements").
    pub patch_min_sin: f64,
}

impl Default for JointOptions {
    fn default() -> Self {
        Self {
            mode: JointMode::default(),
            max_checks_per_node: 2,
            max_neighbors: 16,
            unlocalized_neighbors: true,
            half_linked_neighbors: true,
            chain: true,
            patch: true,
            patch_members: 16,
            patch_hops: 2,
            patch_half_linked_q: true,
            patch_checks_per_node: 8,
            patch_min_sin: 0.25,
        }
    }
}

/// Estimation after the certified decisions. None of them reads back into
/// a decision; all keep every certified side.
///
/// Per-node refinement cuts the mean error of plain bilateration 4–20×
/// and polishing another 4–11 % (bilateration chains errors from node to
/// node; refinement against every localized neighbour does not), at the
/// same localized fraction: decisions never read estimates
/// (`cargo run --release -p afala-experiments --bin refinement_effect`;
/// docs/accuracy.md).
///
/// ```
/// use afala_core::localizer::{LocalizerOptions, Refinement};
///
/// assert_eq!(LocalizerOptions::default().refinement, Refinement::Global);
/// assert_eq!("local".parse::<Refinement>(), Ok(Refinement::Local));
/// assert_eq!(Refinement::None.as_str(), "none");
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
#[serde(rename_all = "snake_case")]
pub enum Refinement {
    /// `Local`, then the joint side-keeping least-squares solve of all
    /// rigidly determined nodes (`afala_estimate::solve::global`, run by the
    /// `afala_estimate::Global` estimator; core's `Plain` runs none), also run
    /// incrementally while the first nodes are placed: positions near the
    /// Cramér–Rao bound (docs/accuracy.md).
    #[default]
    #[cfg_attr(
        feature = "clap",
        value(help = "Per-node refinement, polishing, then the joint side-keeping \
                      least-squares solve of all rigidly determined nodes")
    )]
    Global,
    /// Each new estimate refined by least squares over all its localized
    /// neighbours, keeping the decided side ([`crate::estimate::refine`];
    /// [`LocalizerOptions::refine_iterations`]), and polishing at the end
    /// ([`LocalizerOptions::polish_passes`]).
    #[cfg_attr(
        feature = "clap",
        value(
            help = "Per-node refinement and polishing only (the estimates before the \
                      global solve existed)"
        )
    )]
    Local,
    /// Bilateration only (`polish_passes` is ignored).
    #[cfg_attr(feature = "clap", value(help = "Bilateration only"))]
    None,
}

crate::names::by_name!(Refinement, "refine", {
    Global => "global",
    Local => "local",
    None => "none",
});

impl Default for LocalizerOptions {
    fn default() -> Self {
        Self {
            refine_iterations: 10,
            placement_bases: 4,
            max_checks_per_node: 1024,
            max_base_neighbors: 16,
            early_score: 3.0,
            polish_passes: 2,
            audit: false,
            refinement: Refinement::Global,
            global: GlobalOptions::default(),
            joint: JointOptions::default(),
            initial_triangles: 8,
            dilution_limit: 3.0,
            dilution_max_nodes: 500,
            faults: 0,
        }
    }
}

//! The settings and the report of the global solve, read by the
//! localizer's options and result ([`LocalizerOptions::global`],
//! [`Localization::global`]); the solve itself is in `afala-estimate`
//! (`afala_estimate::solve::global`), so that deciding sides compiles no
//! sparse algebra.
//!
//! [`LocalizerOptions::global`]: crate::localizer::LocalizerOptions::global
//! [`Localization::global`]: crate::localizer::Localization::global

use serde::{Deserialize, Serialize};

use crate::network::{Network, NodeId};
use crate::point::Point;

/// Tuning of the global solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GlobalOptions {
    /// Levenberg–Marquardt iterations, at most.
    pub max_iterations: usize,
    /// Stop when an accepted step lowers the cost by less than this
    /// fraction, or after two Gauss–Newton steps (full length, damping at
    /// most 10⁻³) whose gains, extrapolated geometrically, predict that
    /// the next one would. The default, 10⁻⁷ of the cost, is far below
    /// what the noise leaves: near the minimum a step's gain is the squared
    /// error it removes in the metric of JᵀJ, and the estimate's own
    /// statistical error there is ≈ σ² per unknown, so what is left is
    /// ≲ 10⁻³ of the estimate's error on every network of the figures
    /// (docs/accuracy.md).
    pub tolerance: f64,
    /// Halvings of a step that breaks a certified side before it is given
    /// up (and the damping raised).
    pub max_halvings: usize,
    /// The localizer re-solves everything placed so far each time the
    /// placed set has grown by this factor (≤ 1: after every node).
    pub resolve_growth: f64,
    /// … while at most this many nodes are placed (early ill-conditioned
    /// placements are what fold a network; past this size only the final
    /// solve runs, which keeps the cost near one solve at large n).
    pub resolve_max_nodes: usize,
    /// Systems of at most this many nodes are solved by factoring the whole
    /// normal matrix at every step; larger ones by preconditioned conjugate
    /// gradients (`afala_estimate::solve::normal`), whose cost grows like the
    /// number of links instead of the Cholesky fill.
    pub direct_max_nodes: usize,
    /// The iterative solve's preconditioner: the factor of the system over
    /// each node's this many shortest links.
    pub preconditioner_links: usize,
    /// The iterative solve stops at this relative residual …
    pub pcg_tolerance: f64,
    /// … or after this many iterations.
    pub pcg_max_iterations: usize,
    /// Networks are first localized without the incremental re-solves and
    /// solved; when the [`GlobalOptions::escalation`] asks: also localize
    /// with them, solve from there, and keep the lower-cost result when
    /// both placed the same nodes
    /// ([`crate::localizer::Localizer::localize`]).
    pub second_start: bool,
    /// On networks of at most [`GlobalOptions::resolve_max_nodes`] nodes,
    /// also solve from the MDS layout (`afala_estimate::solve::mds`), first
    /// without the sides, and keep the result if every certified side holds
    /// there and its cost is lower.
    pub mds_start: bool,
    /// Passes of stress majorization of the MDS layout before it is solved
    /// (`afala_estimate::solve::stress`; 0: the MDS layout alone).
    pub stress_sweeps: usize,
    /// On networks of at most [`GlobalOptions::hop_max_nodes`] nodes,
    /// after the starts: basin hops from this many nodes of largest
    /// residual cost and the nodes of their references (each, with the
    /// nodes placed from it, placed again on its certified side against
    /// the solved rest, solved again, kept if the cost is lower;
    /// docs/accuracy.md). 0: none.
    pub hop_nodes: usize,
    /// … trying, besides its placement from its certified base, at most
    /// this many other local minima of each …
    pub hop_starts: usize,
    /// … on networks of at most this many nodes (each trial is a global
    /// solve).
    pub hop_max_nodes: usize,
    /// The weight w of `afala_estimate::solve::options::solve_bounded`'s cost, Σ r² + w·Σ x², x a link
    /// length's excess beyond its measured interval; the localizer's last
    /// solve on networks of at most [`GlobalOptions::hop_max_nodes`] rigid
    /// nodes, like the hops (0: none). The measurements bound every error,
    /// and least squares alone leaves a share of the links outside their
    /// intervals: holding them in moves the estimate towards the truth,
    /// which lies inside all of them (docs/accuracy.md, "Within the
    /// intervals"). After it, each node with another local minimum of its
    /// own placement (at most [`GlobalOptions::hop_starts`] tried) is
    /// moved there alone and the bounded solve runs again, kept if its cost
    /// is lower ([`GlobalStats::bounded_hops`]; 0 `hop_starts`: none).
    pub interval_weight: f64,
    /// When the costlier search runs: the incremental re-solves
    /// ([`GlobalOptions::second_start`]) and, on networks of at most
    /// [`GlobalOptions::resolve_max_nodes`] and
    /// [`GlobalOptions::hop_max_nodes`] nodes, the MDS start and the hops.
    pub escalation: Escalation,
}

/// When the localizer searches beyond its first solve (the solve from the
/// decisions refined locally). Most networks are solved right by that one
/// solve; the search pays where the network is sparse or the solve shows a
/// layout the measurements exclude (docs/accuracy.md, "When to search
/// further", measures the default). The search runs when, after the first
/// solve ([`crate::solve::consistency::links_beyond`]):
///
/// * some link is outside its measured interval widened by
///   [`Escalation::far`] half-widths on each side, or
/// * more than [`Escalation::share`] of the links are outside it widened
///   by [`Escalation::slack`] half-widths, or
/// * the placed nodes have fewer than [`Escalation::sparse`] links each
///   and the layout does not fit every measurement exactly (to 10⁻⁹ of
///   it): a sparse layout rests on few redundant links, and a wrong basin
///   there can keep every link within its interval; a layout that fits
///   every measurement exactly (exact distances) cannot be improved.
///
/// ```
/// use afala_core::solve::options::Escalation;
/// assert!(Escalation::ALWAYS.sparse.is_infinite());
/// assert_eq!(Escalation::default().far, 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Escalation {
    /// Links between placed nodes per placed node below which a network is
    /// sparse.
    pub sparse: f64,
    /// Half-widths of slack on each side of a link's interval for the
    /// share test …
    pub slack: f64,
    /// … and the share of the links that may be beyond it.
    pub share: f64,
    /// Half-widths of slack no link may be beyond.
    pub far: f64,
}

impl Default for Escalation {
    fn default() -> Self {
        Self {
            sparse: 9.0,
            slack: 0.5,
            share: 0.005,
            far: 1.0,
        }
    }
}

impl Escalation {
    /// The search on every network.
    pub const ALWAYS: Escalation = Escalation {
        sparse: f64::INFINITY,
        slack: 0.0,
        share: 0.0,
        far: 0.0,
    };
    /// The first solve only.
    pub const NEVER: Escalation = Escalation {
        sparse: 0.0,
        slack: f64::INFINITY,
        share: 1.0,
        far: f64::INFINITY,
    };

    /// Whether the search goes on past the first solve `est`.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::solve::options::Escalation;
    /// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
    /// let fits = [Some([0.0, 0.0]), Some([3.0, 0.0])];
    /// let off = [Some([0.0, 0.0]), Some([3.5, 0.0])];
    /// // Two nodes, one link: sparse, but an exact fit needs no search …
    /// assert!(!Escalation::default().wanted(&net, &fits));
    /// // … and a link 4 half-widths outside its interval does.
    /// assert!(Escalation::default().wanted(&net, &off));
    /// assert!(Escalation::ALWAYS.wanted(&net, &fits));
    /// assert!(!Escalation::NEVER.wanted(&net, &off));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn wanted(self, net: &Network, est: &[Option<Point>]) -> bool {
        use crate::solve::consistency::links_beyond_each;
        if self == Escalation::ALWAYS {
            return true;
        }
        if self == Escalation::NEVER {
            return false;
        }
        let placed = est.iter().filter(|z| z.is_some()).count();
        // Slack −1 shrinks each interval to its estimate (± 10⁻⁹ of it).
        let [exact, near, far] = links_beyond_each(net, est, [-1.0, self.slack, self.far]);
        let sparse = (exact.links as f64) < self.sparse * placed as f64;
        (sparse && exact.beyond > 0) || near.share() > self.share || far.beyond > 0
    }
}

impl Default for GlobalOptions {
    fn default() -> Self {
        Self {
            max_iterations: 30,
            tolerance: 1e-7,
            max_halvings: 12,
            resolve_growth: 1.2,
            resolve_max_nodes: 1000,
            direct_max_nodes: 5_000,
            preconditioner_links: 12,
            pcg_tolerance: 1e-3,
            pcg_max_iterations: 100,
            second_start: true,
            mds_start: true,
            stress_sweeps: 30,
            hop_nodes: 8,
            hop_starts: 3,
            hop_max_nodes: 500,
            escalation: Escalation::default(),
            interval_weight: 1000.0,
        }
    }
}

/// What the global solve did.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GlobalStats {
    /// Nodes that moved jointly (the rigid closure).
    pub nodes: usize,
    /// Measured links among them.
    pub links: usize,
    /// Levenberg–Marquardt iterations (factorizations included).
    pub iterations: usize,
    /// Accepted steps.
    pub accepted: usize,
    /// Candidate steps shortened because they broke a certified side.
    pub side_halvings: usize,
    /// Σ (|ẑ_a − ẑ_b| − d̂)² before.
    pub initial_cost: f64,
    /// … and after (never more than before).
    pub final_cost: f64,
    /// Entries of the upper triangle of the factored matrix: the normal
    /// matrix, or its preconditioner on large networks.
    pub matrix_len: usize,
    /// Placed nodes that are not rigidly determined by the test of
    /// `afala_estimate::solve::rigidity`: they kept their certified placement.
    pub not_rigid: Vec<NodeId>,
    /// Which start the kept result came from.
    pub start: Start,
    /// Basin hops that lowered the cost ([`GlobalOptions::hop_nodes`]).
    #[serde(default)]
    pub hops: usize,
    /// The localizer's last solve within the intervals (`afala_estimate::solve::options::solve_bounded`,
    /// [`GlobalOptions::interval_weight`]): its cost before and after
    /// (after its single-node hops). `initial_cost` and `final_cost` are
    /// the least-squares search's, before it. Absent when it did not run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounded: Option<[f64; 2]>,
    /// Single-node hops that lowered the bounded cost after that solve
    /// (docs/accuracy.md, "Targets").
    #[serde(default)]
    pub bounded_hops: usize,
}

/// The starts of the global solve (each result keeps every certified side;
/// the localizer keeps the one of least cost).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// The localization with its incremental re-solves (the second start,
    /// [`GlobalOptions::second_start`]).
    #[default]
    Incremental,
    /// The decisions refined locally: the first solve of every network.
    Local,
    /// Classical MDS of the shortest paths ([`GlobalOptions::mds_start`],
    /// `afala_estimate::solve::mds`).
    Mds,
}

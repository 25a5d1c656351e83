//! What a run returns: [`Localization`], the per-node [`NodeStatus`], why a
//! node is left out ([`UnlocalizedReason`]) and the run's counters
//! ([`LocalizeStats`]).

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::Outcome;
use crate::network::NodeId;
use crate::point::Point;
use crate::provenance::Provenance;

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

impl fmt::Display for UnlocalizedReason {
    /// The snake_case name ([`UnlocalizedReason::as_str`]).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.pad(self.as_str())
    }
}

/// The state of one node after localization.
// Most nodes are `Localized`, so the provenance (its configuration holds six
// measurements, each a reading or an interval) is stored inline: boxing it
// would add one allocation per localized node and save nothing.
#[allow(clippy::large_enum_variant)]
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

impl fmt::Display for NodeStatus {
    /// `initial triangle`, the certified side (`opposite of q = 2 across
    /// o–p = 0–1, theorem 1`: the node relative to q across line o–p) or
    /// `unlocalized (always_ambiguous)`.
    ///
    /// ```
    /// use afala_core::localizer::{NodeStatus, UnlocalizedReason};
    /// assert_eq!(NodeStatus::Initial.to_string(), "initial triangle");
    /// let why = NodeStatus::Unlocalized(UnlocalizedReason::AlwaysAmbiguous);
    /// assert_eq!(why.to_string(), "unlocalized (always_ambiguous)");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NodeStatus::Initial => f.write_str("initial triangle"),
            NodeStatus::Localized(p) => {
                let [o, pp, q] = p.reference;
                write!(
                    f,
                    "{} of q = {q} across o–p = {o}–{pp}, theorem {}",
                    p.verdict,
                    u8::from(p.theorem)
                )
            }
            NodeStatus::Unlocalized(why) => write!(f, "unlocalized ({why})"),
        }
    }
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
    /// References a node did not try because its budget of criterion calls
    /// ([`LocalizerOptions::max_checks_per_node`](super::LocalizerOptions::max_checks_per_node))
    /// was spent.
    #[serde(default)]
    pub over_budget: u64,
    /// Criterion calls that reused R_q of a recent call with the same
    /// reference instead of rebuilding it ([`RegionCache`](crate::criterion::RegionCache)).
    #[serde(default)]
    pub reused_regions: u64,
    /// With [`LocalizerOptions::audit`](super::LocalizerOptions::audit):
    /// references of nodes left unlocalized, all of whose members are
    /// localized, that the criterion decides. The search never tried them
    /// (any one would have placed the node); 0 means it missed nothing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skipped_decidable: Option<u64>,
    /// Joint criterion calls ([`JointOptions`](super::JointOptions); absent
    /// from the JSON when 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub joint_checks: u64,
    /// Nodes the joint criterion placed (absent from the JSON when 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub joint_decided: u64,
    /// Propagation criterion calls on stalled nodes
    /// ([`JointOptions::patch`](super::JointOptions::patch); absent from
    /// the JSON when 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub patch_checks: u64,
    /// Nodes the propagation criterion placed (absent from the JSON when 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub patch_decided: u64,
    /// Decisions of the single checks that a fault budget
    /// ([`LocalizerOptions::faults`](super::LocalizerOptions::faults))
    /// refused: some set of at most K of their readings, blamed, left the
    /// side undecided (absent from the JSON when 0).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub fault_rejected: u64,
    /// Initial triangles tried after the first
    /// ([`LocalizerOptions::initial_triangles`](super::LocalizerOptions::initial_triangles);
    /// absent from the JSON when 0). The other counts are the kept run's.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub further_triangles: u64,
}

fn is_zero(v: &u64) -> bool {
    *v == 0
}

/// One node of a [`Localization`] ([`Localization::nodes`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeView<'a> {
    /// The node's id.
    pub id: NodeId,
    /// Its estimate in the frame o = origin, p on +x, q above; `None` when
    /// not localized.
    pub estimate: Option<Point>,
    /// Initial, localized (with its provenance) or why not.
    pub status: &'a NodeStatus,
}

impl fmt::Display for NodeView<'_> {
    /// `node 3 at (11.001, -9.002): opposite of q = 2 across o–p = 0–1,
    /// theorem 1`, or `node 5: unlocalized (always_ambiguous)`: the id,
    /// the estimate (3 decimals unless a precision is given) and the
    /// [`NodeStatus`].
    ///
    /// ```
    /// use afala_core::localizer::{NodeStatus, NodeView};
    /// let node = NodeView { id: 0, estimate: Some([0.0, 1.26]), status: &NodeStatus::Initial };
    /// assert_eq!(node.to_string(), "node 0 at (0.000, 1.260): initial triangle");
    /// assert_eq!(format!("{node:.1}"), "node 0 at (0.0, 1.3): initial triangle");
    /// ```
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let digits = f.precision().unwrap_or(3);
        match self.estimate {
            Some([x, y]) => write!(
                f,
                "node {} at ({x:.digits$}, {y:.digits$}): {}",
                self.id, self.status
            ),
            None => write!(f, "node {}: {}", self.id, self.status),
        }
    }
}

/// The result of [`Localizer::localize`](super::Localizer::localize) and
/// [`Localizer::localize_from`](super::Localizer::localize_from).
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
    pub global: Option<crate::solve::options::GlobalStats>,
    /// The readings found inconsistent with the others, by pair
    /// ([`Suspect`](super::Suspect)); no localized node's decision rests on
    /// one (absent from the JSON when empty).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub suspects: Vec<super::Suspect>,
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

    /// Every node with its estimate and status, in id order.
    ///
    /// ```
    /// use afala_core::localizer::{Localizer, NodeStatus};
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::InitialTriangle;
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let net = Network::new(4, 0.1, &[e(0, 1, 10.0), e(0, 2, 8.0), e(1, 2, 6.0), e(2, 3, 1.0)])?;
    /// let result = Localizer::default().localize_from(&net, InitialTriangle::given(0, 1, 2))?;
    /// for node in result.nodes() {
    ///     println!("{node}"); // node 3: unlocalized (too_few_localized_neighbors)
    /// }
    /// let initial = result.nodes().filter(|n| matches!(n.status, NodeStatus::Initial)).count();
    /// assert_eq!(initial, 3);
    /// let last = result.nodes().last().unwrap();
    /// assert_eq!((last.id, last.estimate), (3, None)); // one link only
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn nodes(&self) -> impl ExactSizeIterator<Item = NodeView<'_>> + '_ {
        self.status
            .iter()
            .zip(&self.estimates)
            .enumerate()
            .map(|(id, (status, &estimate))| NodeView {
                id,
                estimate,
                status,
            })
    }

    /// The self-check of the estimates against `net`'s intervals, without
    /// the truth ([`crate::solve::self_check`]): `net` must be the network
    /// this localization came from.
    ///
    /// ```
    /// use afala_core::localizer::Localizer;
    /// use afala_core::network::Network;
    /// use afala_core::InitialTriangle;
    /// let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
    /// let net = Network::from_positions(&pts, 30.0, 0.05)?;
    /// let out = Localizer::default().localize_from(&net, InitialTriangle::given(0, 1, 2))?;
    /// let check = out.self_check(&net);
    /// assert_eq!((check.links, check.bent), (6, false));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn self_check(&self, net: &crate::network::Network) -> crate::solve::self_check::SelfCheck {
        crate::solve::self_check::SelfCheck::of(net, &self.estimates)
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

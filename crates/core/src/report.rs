//! The JSON report of one localization, as `afala localize` writes it and
//! the Python package's `Localization.to_dict()` returns it: one serde
//! shape for both.
//!
//! ```text
//! {"params":{"input":…,"nodes":n,"edges":m,"eps":ε,"triangle":…,"range":r|null,"seed":s,"refine":"global|local|none","initial":[o,p,q],"absent":"unknown" (only when not the default)},
//!  "nodes":[{"id":0,"estimate":[x,y]|null,"reference":[o,p,q]|null,"initial":bool,
//!            "provenance":{…,"config":{afala check input},"step":k}|null,
//!            "unlocalized_reason":"…"|null}],
//!  "metrics":{"localized":k,"fraction":f,"unlocalized":{…},"stats":{…},
//!             "self_check":{"links":m,"outside":k,"share":f,"far":k,"worst":{…}|null,
//!                           "bent":bool,"region":[[x,y],[x,y]]|null}}}
//! ```
//!
//! Each provenance's `config` is an [`afala check`](crate::check) input
//! line ([`ConfigLine`](crate::ConfigLine)), so every decision can be
//! re-checked independently.
//!
//! ```
//! use afala_core::localizer::{Localizer, LocalizerOptions, Refinement};
//! use afala_core::methods::InitialTriangle;
//! use afala_core::network::{Edge, Network};
//! use afala_core::report::{LocalizeReport, ReportSettings, TriangleRule};
//! let s = 2f64.sqrt();
//! let net = Network::new(4, 0.01, &[
//!     Edge { a: 0, b: 1, distance: 10.0 }, Edge { a: 1, b: 2, distance: 10.0 },
//!     Edge { a: 2, b: 3, distance: 10.0 }, Edge { a: 0, b: 3, distance: 10.0 },
//!     Edge { a: 0, b: 2, distance: 10.0 * s }, Edge { a: 1, b: 3, distance: 10.0 * s },
//! ])?;
//! let result = Localizer::new(LocalizerOptions::default())
//!     .localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
//! let settings = ReportSettings { input: "square".into(), triangle: TriangleRule::Given,
//!                                 range: None, seed: 0, refine: Refinement::Global };
//! let json = serde_json::to_string(&LocalizeReport::new(&settings, &net, &result))?;
//! assert!(json.starts_with(r#"{"params":{"input":"square","nodes":4,"edges":6,"#));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use serde::Serialize;

use crate::localizer::{
    Localization, LocalizeStats, NodeStatus, Refinement, Suspect, UnlocalizedReason,
};
use crate::network::{AbsentReading, Network, NodeId};
use crate::provenance::Provenance;
use crate::solve::self_check::SelfCheck;
use crate::{Point, TriangleChoice};

/// How the initial triangle was obtained, as reported in `params.triangle`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum TriangleRule {
    /// The special rule (acute, long edges).
    Special,
    /// Any connected triple, drawn with the seed.
    Random,
    /// Given by the caller.
    Given,
}

impl From<TriangleChoice> for TriangleRule {
    fn from(c: TriangleChoice) -> Self {
        match c {
            TriangleChoice::Special => TriangleRule::Special,
            TriangleChoice::Random => TriangleRule::Random,
        }
    }
}

/// The caller's settings recorded in `params` (they are not all visible in
/// the [`Localization`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ReportSettings {
    /// Where the network came from (the CLI's `--input` path).
    pub input: String,
    /// The triangle rule.
    pub triangle: TriangleRule,
    /// The communication range given for the special rule, if any.
    pub range: Option<f64>,
    /// The seed of the triangle choice.
    pub seed: u64,
    /// The estimation after the decisions.
    pub refine: Refinement,
}

/// One node of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeReport {
    /// Node id.
    pub id: NodeId,
    /// Estimate in the network frame, `null` when unlocalized.
    pub estimate: Option<Point>,
    /// The reference that decided its side.
    pub reference: Option<[NodeId; 3]>,
    /// Whether it is a node of the initial triangle.
    pub initial: bool,
    /// The decision, for nodes localized by one.
    pub provenance: Option<Provenance>,
    /// Why it is unlocalized, for unlocalized nodes.
    pub unlocalized_reason: Option<UnlocalizedReason>,
    /// Whether its side was carried from the previous epoch of a tracked
    /// swarm ([`Theorem::Carried`](crate::provenance::Theorem::Carried));
    /// absent from the JSON when false.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    pub carried: bool,
}

/// `params` of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ParamsReport {
    /// [`ReportSettings::input`].
    pub input: String,
    /// Node count.
    pub nodes: usize,
    /// Edge count.
    pub edges: usize,
    /// ε.
    pub eps: f64,
    /// The triangle rule.
    pub triangle: TriangleRule,
    /// The range for the special rule.
    pub range: Option<f64>,
    /// The seed.
    pub seed: u64,
    /// The estimation after the decisions (`"global"`, `"local"`, `"none"`).
    pub refine: Refinement,
    /// The initial triangle used.
    pub initial: [NodeId; 3],
    /// How the network's absent pairs were read (left out at the default,
    /// `"out_of_range"`).
    #[serde(skip_serializing_if = "AbsentReading::is_default")]
    pub absent: AbsentReading,
}

/// Unlocalized nodes by reason.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct UnlocalizedCounts {
    /// Fewer than two localized neighbours.
    pub too_few_localized_neighbors: usize,
    /// Every candidate reference was ambiguous.
    pub always_ambiguous: usize,
    /// A reference contradicted ε.
    pub inconsistent: usize,
}

/// `metrics` of the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MetricsReport {
    /// Localized nodes (initial triangle included).
    pub localized: usize,
    /// Localized fraction.
    pub fraction: f64,
    /// Unlocalized nodes by reason.
    pub unlocalized: UnlocalizedCounts,
    /// Work counters.
    pub stats: LocalizeStats,
    /// The links outside their intervals and whether the layout is bent
    /// ([`crate::solve::self_check`]).
    pub self_check: SelfCheck,
}

/// The whole report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LocalizeReport {
    /// The inputs and settings.
    pub params: ParamsReport,
    /// Per node, by id.
    pub nodes: Vec<NodeReport>,
    /// Counts.
    pub metrics: MetricsReport,
    /// The readings found inconsistent ([`Localization::suspects`]; absent
    /// when none).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub suspects: Vec<Suspect>,
}

impl LocalizeReport {
    /// The report of `result`, a localization of `net` with `settings`.
    pub fn new(settings: &ReportSettings, net: &Network, result: &Localization) -> Self {
        let nodes = (0..net.len())
            .map(|i| {
                let (provenance, unlocalized_reason) = match &result.status[i] {
                    NodeStatus::Initial => (None, None),
                    NodeStatus::Localized(p) => (Some(p.clone()), None),
                    NodeStatus::Unlocalized(r) => (None, Some(*r)),
                };
                NodeReport {
                    id: i,
                    estimate: result.estimates[i],
                    reference: result.provenance(i).map(|p| p.reference),
                    initial: result.initial.contains(&i),
                    carried: result
                        .provenance(i)
                        .is_some_and(|p| p.theorem == crate::provenance::Theorem::Carried),
                    provenance,
                    unlocalized_reason,
                }
            })
            .collect();
        let count =
            |reason: UnlocalizedReason| result.unlocalized().filter(|&(_, r)| r == reason).count();
        Self {
            params: ParamsReport {
                input: settings.input.clone(),
                nodes: net.len(),
                edges: net.edge_count(),
                eps: net.eps(),
                triangle: settings.triangle,
                range: settings.range,
                seed: settings.seed,
                refine: settings.refine,
                initial: result.initial,
                absent: net.absent_reading(),
            },
            nodes,
            metrics: MetricsReport {
                localized: result.localized(),
                fraction: result.fraction(),
                unlocalized: UnlocalizedCounts {
                    too_few_localized_neighbors: count(UnlocalizedReason::TooFewLocalizedNeighbors),
                    always_ambiguous: count(UnlocalizedReason::AlwaysAmbiguous),
                    inconsistent: count(UnlocalizedReason::Inconsistent),
                },
                stats: result.stats,
                self_check: result.self_check(net),
            },
            suspects: result.suspects.clone(),
        }
    }
}

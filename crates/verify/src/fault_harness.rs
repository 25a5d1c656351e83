//! Faulty inputs: the fuzz harness ([`faulty_network`]), networks whose
//! readings need not be within their bound localized under a fault budget,
//! and the networks with injected outliers of the fault tests and the
//! fault experiments ([`outlier_network`]).

use afala_core::Verdict;
use afala_core::localizer::{Localizer, LocalizerOptions, NodeStatus, Refinement};
use afala_core::methods::InitialTriangle;
use afala_core::provenance::decision_readings;

use afala_core::Point;
use afala_core::network::{Network, NetworkError, NodeId};
use afala_sim::faults::{FaultKind, FaultModel};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::harness::network_input;
use crate::netgen::NetParams;

/// How many readings [`outlier_network`] makes outliers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outliers {
    /// Each reading with this probability ([`FaultModel::inject`]).
    Rate(f64),
    /// Exactly this many distinct readings ([`FaultModel::inject_count`]):
    /// a count within a declared fault budget.
    Count(usize),
}

/// A network with injected outliers and its truth.
#[derive(Debug, Clone)]
pub struct OutlierNetwork {
    /// True positions.
    pub positions: Vec<Point>,
    /// The measured network, outliers included.
    pub network: Network,
    /// The pairs (a < b) whose readings were made outliers.
    pub outliers: Vec<[NodeId; 2]>,
}

/// The network `params` gives with `outliers` of its readings replaced by
/// the true distance moved as `model` says (sign and magnitude; its rates
/// are not read), drawn from `seed`.
///
/// ```
/// use afala_sim::faults::FaultModel;
/// use afala_verify::fault_harness::{Outliers, outlier_network};
/// use afala_verify::netgen::{ErrorModel, NetParams};
/// let params = NetParams::in_square(60, 100.0, 30.0, 1.0, ErrorModel::ClippedNormal, 4);
/// let net = outlier_network(&params, &FaultModel::default(), Outliers::Count(3), 4)?;
/// assert_eq!(net.outliers.len(), 3);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// A bad `model` ([`FaultModel::validate`]) or parameters that give no
/// network.
pub fn outlier_network(
    params: &NetParams,
    model: &FaultModel,
    outliers: Outliers,
    seed: u64,
) -> Result<OutlierNetwork, Box<dyn std::error::Error>> {
    let t = params.generate()?;
    let mut edges: Vec<_> = t.network.edges().collect();
    let truth = |a: NodeId, b: NodeId| afala_core::point::dist(t.positions[a], t.positions[b]);
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xBAD);
    let faults = match outliers {
        Outliers::Rate(rate) => FaultModel {
            link_loss: 0.0,
            outliers: rate,
            ..*model
        }
        .inject(&mut edges, truth, &mut rng)?,
        Outliers::Count(count) => model.inject_count(count, &mut edges, truth, &mut rng)?,
    };
    let network = Network::new(t.network.len(), t.network.eps(), &edges)
        .map_err(|e: NetworkError| Box::new(e) as Box<dyn std::error::Error>)?;
    Ok(OutlierNetwork {
        positions: t.positions,
        network,
        outliers: faults
            .iter()
            .filter(|f| matches!(f.kind, FaultKind::Outlier { .. }))
            .map(|f| [f.a.min(f.b), f.a.max(f.b)])
            .collect(),
    })
}

/// A network read as [`harness::network`](crate::harness::network) reads
/// it (any reading, in bound or not), localized with a fault budget of 1 or
/// 2 (bit 3 of the mode byte). No panic; a localized node has a finite
/// estimate; its provenance carries fault evidence that re-checks, certifies
/// its verdict and matches the network; no decision reads a suspect; every
/// suspect is a measured pair.
pub fn faulty_network(data: &[u8]) {
    let Some((net, mode)) = network_input(data) else {
        return;
    };
    let faults = 1 + u32::from(mode >> 3 & 1);
    let options = LocalizerOptions {
        faults,
        refinement: Refinement::Local,
        ..LocalizerOptions::default()
    };
    let Ok(loc) = Localizer::new(options).localize_from(&net, InitialTriangle::Given([0, 1, 2]))
    else {
        return;
    };
    let bb = afala_core::bi_boundary::BiBoundary::new(&net);
    for s in &loc.suspects {
        assert!(s.a < s.b && net.measurement(s.a, s.b).is_some(), "{s:?}");
    }
    for (i, status) in loc.status.iter().enumerate() {
        let NodeStatus::Localized(p) = status else {
            continue;
        };
        let e = loc.estimates[i].expect("placed nodes have estimates");
        assert!(e[0].is_finite() && e[1].is_finite(), "estimate of {i}");
        let ev = p.faults.as_ref().expect("fault evidence under a budget");
        assert_eq!(ev.budget, faults);
        assert!(ev.certifies(p.verdict), "evidence of {i}");
        assert!(matches!(p.verdict, Verdict::Same | Verdict::Opposite));
        assert_eq!(p.recheck(), Ok(true), "recheck of {i}");
        assert!(p.matches_network(&net, &bb, i), "provenance of {i}");
        let read = decision_readings(&net, p.reference, i).expect("measured reference");
        assert!(
            !loc.suspects.iter().any(|s| read.contains(&[s.a, s.b])),
            "{i} rests on a suspect"
        );
    }
}

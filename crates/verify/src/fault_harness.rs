//! The fuzz harness for faulty inputs ([`faulty_network`]): networks whose
//! readings need not be within their bound, localized under a fault budget.

use afala_core::Verdict;
use afala_core::localizer::{Localizer, LocalizerOptions, NodeStatus, Refinement};
use afala_core::methods::InitialTriangle;
use afala_core::provenance::decision_readings;

use crate::harness::network_input;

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

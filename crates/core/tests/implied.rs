//! The intervals [`JointUse::implied_through_any`] gives the patch for a
//! pair that is not measured hold the true distance whenever every
//! measurement is within its bound and links are the pairs within range.

use afala_core::Measurement;
use afala_core::network::{Edge, Network};
use afala_core::provenance::JointUse;
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn implied_intervals_hold_the_true_distance(
        points in prop::collection::vec((0.0..30.0f64, 0.0..30.0f64), 4..12),
        errors in prop::collection::vec(-1.0..=1.0f64, 66),
        eps in 0.0..2.0f64,
        range in 8.0..20.0f64,
    ) {
        let d = |a: usize, b: usize| {
            let (p, q) = (points[a], points[b]);
            (p.0 - q.0).hypot(p.1 - q.1)
        };
        let n = points.len();
        let mut edges = Vec::new();
        let mut k = 0;
        for a in 0..n {
            for b in a + 1..n {
                if d(a, b) <= range {
                    let distance = (d(a, b) + errors[k % errors.len()] * eps).max(0.0);
                    edges.push(Edge { a, b, distance });
                }
                k += 1;
            }
        }
        let Ok(net) = Network::new(n, eps, &edges) else { return Ok(()) };
        for a in 0..n {
            for w in 0..n {
                let Some(m) = JointUse::implied_through_any(&net, |v| net.max_neighbor_lower(v), a, w)
                else {
                    continue;
                };
                prop_assert!(!net.adjacent(a, w) && a != w);
                let Measurement::Interval([lo, hi]) = m else {
                    return Err(TestCaseError::fail("an implied distance is an interval"));
                };
                let t = d(a, w);
                prop_assert!(lo <= t && t <= hi, "{a}–{w}: {t} outside [{lo}, {hi}]");
            }
        }
    }
}

//! The two r = 20 networks of Fig. 6 (δ ≤ 1) where the global solve used
//! to stop in a local minimum of higher cost than the least-squares
//! optimum near the truth (docs/accuracy.md, "Against the least-squares
//! oracle"): both must now be within the issue 10 target (RMS/CRLB ≤ 2, no
//! node more than r/2 off after the fit), at the oracle's cost. (That
//! every certified side is kept is the property test of
//! `crates/core/tests/global_solve.rs`.)

use afala_core::methods::TriangleChoice;
use afala_sim::instance::{Instance, InstanceConfig};
use afala_sim::methods::MethodKind;

fn check(delta: f64, seed: u64, oracle_cost: f64) {
    let inst = Instance::generate(&InstanceConfig::new(100, 20.0, delta), seed).unwrap();
    let run = inst
        .run(MethodKind::Afala, TriangleChoice::Special, seed)
        .unwrap();
    let acc = &run.metrics.accuracy;
    let ratio = acc.ratio.expect("every localized node is rigid");
    assert!(ratio <= 2.0, "delta {delta}: RMS/CRLB {ratio}");
    assert_eq!(acc.gross_fit, 0, "delta {delta}");
    // The cost of the optimum near the truth (oracle_ratio), to 0.1 %.
    let est = &run.outcome.estimates;
    let cost: f64 = inst
        .network
        .edges()
        .filter_map(|e| {
            let (a, b) = (est[e.a]?, est[e.b]?);
            Some(((a[0] - b[0]).hypot(a[1] - b[1]) - e.distance).powi(2))
        })
        .sum();
    assert!(cost <= oracle_cost * 1.001, "delta {delta}: cost {cost}");
}

#[test]
fn the_arm_on_a_thin_hinge_is_placed_right() {
    check(0.2, 15636868577212208786, 6.089);
}

#[test]
fn the_ill_conditioned_late_placement_is_undone() {
    check(1.0, 18253865198628676220, 73.363);
}

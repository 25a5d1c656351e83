//! The two r = 20 networks of Fig. 6 (δ ≤ 1) where the global solve used
//! to stop in a local minimum of higher cost than the least-squares
//! optimum near the truth (docs/accuracy.md, "Against the least-squares
//! oracle"): both must now be within the issue 10 target (RMS/CRLB ≤ 2, no
//! node more than r/2 off after the fit), the search at the oracle's cost. (That
//! every certified side is kept is the property test of
//! `crates/core/tests/global_solve.rs`.)

use afala_core::localizer::Localizer;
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
    // The least-squares search ends at the cost of the optimum near the
    // truth (oracle_ratio), to 0.1 % (the last, bounded solve then trades
    // a little of that cost for links within their intervals).
    let res = Localizer::default()
        .localize(&inst.network, inst.initial(TriangleChoice::Special, seed))
        .unwrap();
    let stats = res.global.expect("the global solve ran");
    assert_eq!(res.estimates, run.outcome.estimates);
    assert!(
        stats.final_cost <= oracle_cost * 1.001,
        "delta {delta}: cost {}",
        stats.final_cost
    );
}

#[test]
fn the_arm_on_a_thin_hinge_is_placed_right() {
    check(0.2, 15636868577212208786, 6.089);
}

#[test]
fn the_ill_conditioned_late_placement_is_undone() {
    check(1.0, 18253865198628676220, 73.363);
}

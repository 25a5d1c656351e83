//! The two r = 20 networks of Fig. 6 (δ ≤ 1) where the global solve used
//! to stop in a local minimum of higher cost than the least-squares
//! optimum near the truth (docs/accuracy.md, "Against the least-squares
//! oracle"): both must now be within the accuracy target (RMS/CRLB ≤ 2, no
//! node more than r/2 off after the fit), the search at the oracle's cost;
//! the r = 30 network where one node sat in a second minimum that least
//! squares cannot tell from the right one, which the bounded solve's
//! single-node hops must leave; and the r = 20, δ = 2.5 network whose
//! swung cluster the majorized MDS start must bring back. (That every
//! certified side is kept is the property test of
//! `crates/core/tests/global_solve.rs`.)

use afala_core::localizer::{JointMode, JointOptions, LocalizerOptions};
use afala_core::methods::TriangleChoice;
use afala_estimate::solve::global::{GlobalStats, Start};
use afala_sim::accuracy::Accuracy;
use afala_sim::instance::{Instance, InstanceConfig};
use afala_sim::methods::MethodKind;

/// `afala` on the Fig. 6 network (n = 100, `radius`, `delta`, `seed`) as
/// the sweep runs it: its accuracy, its RMS/CRLB, and the global solve's
/// statistics from the library (the same estimates, checked).
fn afala_on(radius: f64, delta: f64, seed: u64) -> (Accuracy, f64, GlobalStats) {
    afala_with(radius, delta, seed, JointOptions::default().mode, true)
}

/// [`afala_on`] with the joint criterion on the runs `joint` names, and
/// the patch on stalled nodes when `patch`.
fn afala_with(
    radius: f64,
    delta: f64,
    seed: u64,
    joint: JointMode,
    patch: bool,
) -> (Accuracy, f64, GlobalStats) {
    let mut inst = Instance::generate(&InstanceConfig::new(100, radius, delta), seed).unwrap();
    inst.afala.joint = joint;
    inst.afala.patch = patch;
    let run = inst
        .run(MethodKind::Afala, TriangleChoice::Special, seed)
        .unwrap();
    let acc = run.metrics.accuracy;
    let ratio = acc.ratio.expect("every localized node is rigid");
    let options = LocalizerOptions {
        joint: JointOptions {
            mode: joint,
            patch,
            ..JointOptions::default()
        },
        ..LocalizerOptions::default()
    };
    let res = afala_estimate::localizer(options)
        .localize_from(&inst.network, inst.initial(TriangleChoice::Special, seed))
        .unwrap();
    assert_eq!(res.estimates, run.outcome.estimates);
    (acc, ratio, res.global.expect("the global solve ran"))
}

fn check(delta: f64, seed: u64, oracle_cost: f64) {
    let (acc, ratio, _) = afala_on(20.0, delta, seed);
    assert!(ratio <= 2.0, "delta {delta}: RMS/CRLB {ratio}");
    assert_eq!(acc.gross_fit, 0, "delta {delta}");
    // The oracle's cost is that of the nodes localized without the patch
    // on stalled nodes (which adds nodes, and links, to the solve).
    let (_, _, stats) = afala_with(20.0, delta, seed, JointOptions::default().mode, false);
    // The least-squares search ends at the cost of the optimum near the
    // truth (oracle_ratio), to 0.1 % (the last, bounded solve then trades
    // a little of that cost for links within their intervals).
    assert!(
        stats.final_cost <= oracle_cost * 1.001,
        "delta {delta}: cost {}",
        stats.final_cost
    );
}

/// r = 30, δ = 2.5 (docs/accuracy.md, "Targets"): a corner node of degree
/// 7 ended 13.4 units off at RMS/CRLB 1.396, in a basin of least-squares
/// cost 2799.4 against 2800.3 near the truth but of higher bounded cost
/// (3078.87 against 3074.68 for the bounded oracle from the truth).
#[test]
fn the_corner_node_in_a_second_minimum_is_moved() {
    let (acc, ratio, stats) = afala_on(30.0, 2.5, 7226660658529640151);
    assert!(ratio <= 1.0, "RMS/CRLB {ratio}");
    assert!(acc.max_fit < 3.0, "max error after the fit {}", acc.max_fit);
    let [_, bounded] = stats.bounded.expect("links were outside their intervals");
    assert!(bounded <= 3074.68, "bounded cost {bounded}");
    assert!(stats.bounded_hops >= 1);
}

/// r = 20, δ = 2.5: with 8 initial triangles the kept run (73 nodes,
/// without the joint criterion) has a cluster of eight nodes behind a thin
/// bridge swung 40–56 units away (least-squares cost 1114.3 against 873.1
/// at the optimum near the truth, RMS/CRLB 7.55); the MDS start reaches
/// the optimum once its layout is majorized
/// (`GlobalOptions::stress_sweeps`, docs/accuracy.md). (With the default
/// joint run of the kept run, 77 nodes are localized, RMS/CRLB 0.70.)
#[test]
fn the_swung_cluster_is_brought_back_by_the_majorized_mds_start() {
    let (acc, ratio, stats) = afala_with(20.0, 2.5, 3610671957911843430, JointMode::Off, true);
    assert!(ratio <= 1.3, "RMS/CRLB {ratio}");
    assert_eq!(acc.gross_fit, 0);
    assert!(
        stats.final_cost <= 873.1 * 1.001,
        "cost {}",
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

/// Folds the MDS start reached in the mirror image: r = 30, δ = 3 (the
/// worst network of sweep seed 10, a region of ~20 nodes folded, RMS/CRLB
/// 15.56 at least-squares cost 5575.9 against 3287.7 for the optimum near
/// the truth) and r = 20, δ = 1.5 (sweep seed 1, RMS/CRLB 19.92). The
/// MDS layout, fitted to the folded estimates with reflection allowed,
/// solved to the right optimum reflected, breaking every side at once; its
/// mirror image is now tried too (docs/accuracy.md, "The MDS start's
/// mirror image").
#[test]
fn the_mirrored_mds_start_unfolds_the_network() {
    for (radius, delta, seed) in [
        (30.0, 3.0, 5058464027414406279),
        (20.0, 1.5, 14853269390258915411),
    ] {
        let (acc, ratio, stats) = afala_on(radius, delta, seed);
        assert!(ratio <= 1.0, "r {radius} δ {delta}: RMS/CRLB {ratio}");
        assert_eq!(acc.gross_fit, 0, "r {radius} δ {delta}");
        assert_eq!(stats.start, Start::Mds, "r {radius} δ {delta}");
    }
}

//! The joint criterion on whole networks: with every measurement within
//! its bound (readings ± ε, the affine model with NLOS links, UAVs at
//! different heights, and the per-edge intervals of
//! [`TrueNetwork::with_edge_bounds`]), `afala` with
//! [`JointOptions::mode`] flips no node, every recorded verdict is the
//! truth, no decision is `Inconsistent`, and every joint decision
//! (theorem 3) and every patch decision (theorem 4) re-checks and reads
//! only the network's measurements.
//! Sparse networks (mean degree 5–9), where the single tests leave nodes
//! ambiguous, so the joint test runs; the totals show it decided nodes.

use afala_core::localizer::{JointMode, JointOptions, LocalizerOptions};
use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::Network;
use afala_verify::cases::cases;
use afala_verify::judge::judge;
use afala_verify::netgen::{ErrorModel, Heights, NetParams, TrueNetwork};
use proptest::prelude::*;

fn params() -> impl Strategy<Value = NetParams> {
    (
        20usize..45,
        15.0f64..30.0,
        prop::bool::weighted(0.3),
        5.0f64..9.0,
        (-1.5f64..0.4).prop_map(|l| 10f64.powf(l)),
        prop_oneof![
            Just(ErrorModel::Uniform),
            Just(ErrorModel::Pinned),
            Just(ErrorModel::ClippedNormal),
            Just(ErrorModel::Mixed),
            (0.0f64..=1.0, 0.0f64..0.05, 0.0f64..=0.5, any::<bool>()).prop_map(
                |(a_share, b, nlos, pinned)| ErrorModel::Affine {
                    a_share,
                    b,
                    nlos,
                    pinned
                }
            ),
        ],
        0usize..3,
        prop_oneof![
            3 => Just(Heights::Planar),
            1 => (0.0f64..20.0, 0.0f64..0.5).prop_map(|(spread, eps)| Heights::Spread { spread, eps }),
        ],
        any::<u64>(),
    )
        .prop_map(
            |(nodes, radius, per_node_ranges, degree, eps, errors, collinear, heights, seed)| {
                NetParams {
                    nodes,
                    radius,
                    per_node_ranges,
                    degree,
                    eps,
                    errors,
                    collinear,
                    edge_of_range: 0,
                    heights,
                    seed,
                }
            },
        )
}

/// Localizes `net` with joint on every run and a large budget (the
/// default, the kept run only, is the soundness suite's), the patch on
/// stalled nodes with it; the numbers of theorem-3 and theorem-4 decisions.
fn check(tn: &TrueNetwork, net: &Network) -> Result<[usize; 2], TestCaseError> {
    let options = LocalizerOptions {
        joint: JointOptions {
            mode: JointMode::Every,
            max_checks_per_node: 128,
            ..JointOptions::default()
        },
        ..LocalizerOptions::default()
    };
    let initial = InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed: tn.params.seed,
        range: Some(tn.params.radius),
    };
    let Ok(loc) = afala_estimate::localizer(options).localize_from(net, initial) else {
        return Ok([0, 0]);
    };
    let by = judge(&tn.positions, net, &loc, true)
        .map_err(|e| TestCaseError::fail(format!("{e} in {:?}", tn.params)))?;
    Ok([by.three, by.four])
}

#[test]
fn joint_never_flips() {
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
        cases: cases(60),
        failure_persistence: None,
        ..ProptestConfig::default()
    });
    let joint = std::sync::atomic::AtomicUsize::new(0);
    let patch = std::sync::atomic::AtomicUsize::new(0);
    let result = runner.run(&params(), |p| {
        let tn = p
            .generate()
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let plain = check(&tn, &tn.network)?;
        let bounded = tn
            .with_edge_bounds(p.seed ^ 0x9e37, 0.25, 2.0 * p.eps)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let per_edge = check(&tn, &bounded)?;
        joint.fetch_add(plain[0] + per_edge[0], std::sync::atomic::Ordering::Relaxed);
        patch.fetch_add(plain[1] + per_edge[1], std::sync::atomic::Ordering::Relaxed);
        Ok(())
    });
    let (joint, patch) = (joint.into_inner(), patch.into_inner());
    eprintln!(
        "joint_never_flips: {joint} nodes decided by theorem 3, {patch} by theorem 4 (the patch)"
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(joint > 0, "vacuous: the joint test decided nothing");
}

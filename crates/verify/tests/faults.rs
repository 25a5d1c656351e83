//! The fault budget and the suspects on networks with injected outliers:
//! with at most K readings beyond their bound, no node accepted under
//! `faults = K` is flipped and every provenance re-checks and matches the
//! network; an outlier that makes a decision inconsistent is a suspect,
//! and no accepted decision reads a suspect.

use std::collections::HashSet;

use afala_core::bi_boundary::BiBoundary;
use afala_core::localizer::{Localization, Localizer, LocalizerOptions, Refinement};
use afala_core::network::Network;
use afala_core::provenance::{Theorem, decision_readings};
use afala_core::{InitialTriangle, Point, TriangleChoice};
use afala_sim::faults::{FaultModel, OutlierSign};
use afala_verify::fault_harness::{Outliers, outlier_network};
use afala_verify::netgen::{ErrorModel, NetParams};

/// A network of `n` nodes in 100 × 100 (range `r`, errors within ε = 1)
/// with `count` readings beyond their bound: long or short by 3 to r/2
/// (a short one clamped at 0). The truth, the network, the faulty pairs.
fn with_outliers(
    n: usize,
    r: f64,
    count: usize,
    seed: u64,
) -> (Vec<Point>, Network, Vec<[usize; 2]>) {
    let params = NetParams::in_square(n, 100.0, r, 1.0, ErrorModel::ClippedNormal, seed);
    let model = FaultModel {
        outlier_sign: OutlierSign::Both,
        outlier_magnitude: [3.0, r / 2.0],
        ..FaultModel::default()
    };
    let net = outlier_network(&params, &model, Outliers::Count(count), seed).unwrap();
    (net.positions, net.network, net.outliers)
}

fn localize(net: &Network, faults: u32, seed: u64, r: f64) -> Localization {
    let options = LocalizerOptions {
        faults,
        refinement: Refinement::Local,
        ..LocalizerOptions::default()
    };
    let initial = InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed,
        range: Some(r),
    };
    Localizer::new(options).localize_from(net, initial).unwrap()
}

fn flips(truth: &[Point], out: &Localization) -> usize {
    afala_verify::flip::flips(truth, &out.to_outcome()).len()
}

/// The number of networks per budget (`AFALA_VERIFY_CASES` raises it).
fn networks() -> u64 {
    afala_verify::cases::cases(6) as u64
}

#[test]
fn no_flip_within_the_budget() {
    let mut localized = 0;
    for faults in [1u32, 2] {
        for seed in 1..=networks() {
            let r = if seed % 2 == 0 { 30.0 } else { 25.0 };
            let (truth, net, _) = with_outliers(70, r, faults as usize, seed);
            let out = localize(&net, faults, seed, r);
            assert_eq!(flips(&truth, &out), 0, "faults {faults}, seed {seed}");
            let bb = BiBoundary::new(&net);
            for i in 0..net.len() {
                let Some(p) = out.provenance(i) else { continue };
                localized += 1;
                let ev = p.faults.as_ref().expect("evidence under a budget");
                assert!(ev.budget == faults && ev.certifies(p.verdict));
                assert_eq!(p.recheck(), Ok(true), "seed {seed}, node {i}");
                assert!(p.matches_network(&net, &bb, i), "seed {seed}, node {i}");
            }
        }
    }
    // The budget still decides: not a test that cannot fail.
    assert!(localized > 0);
}

#[test]
fn a_budget_of_zero_is_the_default() {
    let (_, net, _) = with_outliers(60, 30.0, 0, 3);
    let a = localize(&net, 0, 3, 30.0);
    let b = Localizer::new(LocalizerOptions {
        refinement: Refinement::Local,
        ..LocalizerOptions::default()
    })
    .localize_from(
        &net,
        InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed: 3,
            range: Some(30.0),
        },
    )
    .unwrap();
    assert_eq!(a, b);
    assert!(a.suspects.is_empty());
    assert!((0..net.len()).all(|i| a.provenance(i).is_none_or(|p| p.faults.is_none())));
}

#[test]
fn an_outlier_that_makes_a_decision_inconsistent_is_a_suspect() {
    let mut inconsistent = 0;
    // Most single outliers are never met by a decision that comes out
    // inconsistent: look on until some are (or give up), so the test
    // cannot pass without checking the property.
    for seed in 1..=50 * networks() {
        if seed > 2 * networks() && inconsistent >= 2 {
            break;
        }
        let (_, net, bad) = with_outliers(80, 30.0, 1, seed);
        let out = localize(&net, 0, seed, 30.0);
        let suspects: HashSet<[usize; 2]> = out.suspects.iter().map(|s| [s.a, s.b]).collect();
        if out.stats.inconsistent > 0 {
            inconsistent += 1;
            assert!(
                suspects.contains(&bad[0]),
                "seed {seed}: {:?} not in {suspects:?}",
                bad[0]
            );
        }
        // With one outlier the suspects name it alone.
        assert!(
            suspects.len() <= 1 || suspects.contains(&bad[0]),
            "seed {seed}"
        );
        for i in 0..net.len() {
            if let Some(p) = out.provenance(i) {
                // A reference with an unmeasured side is a joint or patch
                // decision (implied intervals), decided again with every
                // suspect banned whenever there is one.
                match decision_readings(&net, p.reference, i) {
                    Some(read) => assert!(
                        read.iter().all(|r| !suspects.contains(r)),
                        "seed {seed}, {i}"
                    ),
                    None => assert!(
                        matches!(p.theorem, Theorem::Three | Theorem::Four),
                        "seed {seed}, {i}: {:?} without its readings",
                        p.theorem
                    ),
                }
            }
        }
    }
    assert!(inconsistent > 0, "no outlier made a decision inconsistent");
}

//! (b) Soundness: with every measurement within its stated bound, no node localized
//! by `afala` is flipped (docs/design.md §1), no recorded verdict contradicts the
//! truth, and no decision comes out `Inconsistent` (both sides excluded
//! while the truth sits on one of them would mean an unsound bound).
//!
//! Networks of 15–40 nodes (or given by `AFALA_VERIFY_NODES=lo-hi`) with
//! uniform, pinned (exactly ±ε), clipped-normal, mixed and motion errors
//! (ε = δ + d_max), per-edge asymmetric bounds with NLOS links, the affine
//! error model with NLOS links (told as the network's `"error_model"`),
//! UAVs at different heights (3-D readings and barometer altitudes),
//! per-node ranges, nodes moved (nearly) onto lines through
//! two others and nodes at the edge of another's range. Local soundness is
//! also checked directly on single configurations from a truth, readings
//! and intervals mixed (`common::truth_case`).
//!
//! `AFALA_VERIFY_CASES=N` runs N network cases (the long run of
//! docs/verification.md used 100 000 in release).

mod common;

use afala_core::Verdict;
use afala_core::criterion::{Criterion, Exact};
use afala_core::localizer::LocalizerOptions;
use afala_core::methods::{InitialTriangle, Method, TriangleChoice};
use afala_estimate::Afala;
use afala_sim::instance::{Instance, InstanceConfig};
use afala_verify::cases::{cases, cases_div};
use afala_verify::flip::{flips, true_relation};
use afala_verify::judge::{ByTheorem, judge};
use afala_verify::netgen::{ErrorModel, Heights, NetParams, TrueNetwork};
use common::truth_case;
use proptest::prelude::*;

fn error_model() -> impl Strategy<Value = ErrorModel> {
    prop_oneof![
        Just(ErrorModel::Uniform),
        Just(ErrorModel::Pinned),
        Just(ErrorModel::ClippedNormal),
        Just(ErrorModel::Mixed),
        (0.0f64..=1.0, any::<bool>()).prop_map(|(delta_share, pinned)| ErrorModel::Motion {
            delta_share,
            pinned
        }),
        (0.0f64..=0.5).prop_map(|nlos| ErrorModel::EdgeBounds { nlos }),
        (0.0f64..=1.0, 0.0f64..0.05, 0.0f64..=0.5, any::<bool>()).prop_map(
            |(a_share, b, nlos, pinned)| ErrorModel::Affine {
                a_share,
                b,
                nlos,
                pinned
            }
        ),
    ]
}

/// Planar three times in four, else UAVs at heights spread over up to 30
/// (about the range) with barometer bounds up to 1.
fn heights() -> impl Strategy<Value = Heights> {
    prop_oneof![
        3 => Just(Heights::Planar),
        1 => (0.0f64..30.0, prop_oneof![Just(0.0), 0.0f64..1.0])
            .prop_map(|(spread, eps)| Heights::Spread { spread, eps }),
    ]
}

fn node_range() -> (usize, usize) {
    std::env::var("AFALA_VERIFY_NODES")
        .ok()
        .and_then(|v| {
            let (a, b) = v.split_once('-')?;
            Some((a.trim().parse().ok()?, b.trim().parse().ok()?))
        })
        .filter(|&(a, b): &(usize, usize)| a >= 3 && a <= b)
        .unwrap_or((15, 40))
}

fn net_params() -> impl Strategy<Value = NetParams> {
    let (lo, hi) = node_range();
    (
        lo..=hi,
        15.0f64..45.0,
        prop::bool::weighted(0.3),
        5.0f64..14.0,
        prop_oneof![
            1 => Just(0.0),
            10 => (-3.0f64..0.5).prop_map(|l| 10f64.powf(l)),
        ],
        error_model(),
        0usize..5,
        0usize..5,
        heights(),
        any::<u64>(),
    )
        .prop_map(
            |(
                nodes,
                radius,
                per_node_ranges,
                degree,
                eps,
                errors,
                collinear,
                edge_of_range,
                heights,
                seed,
            )| {
                NetParams {
                    nodes,
                    radius,
                    per_node_ranges,
                    degree,
                    eps,
                    errors,
                    collinear,
                    edge_of_range,
                    heights,
                    seed,
                }
            },
        )
}

/// Checks one localization; `None` when the network has no usable
/// triangle, else (localized nodes, the non-initial ones by the theorem
/// that decided them, further initial triangles tried).
fn check_network(
    tn: &TrueNetwork,
    choice: TriangleChoice,
) -> Result<Option<(usize, ByTheorem, u64)>, TestCaseError> {
    let net = &tn.network;
    // Every truth inside its stated interval, up to the rounding of d ± ε
    // (a few ulps of the scale, far inside the geometry's 1e-12·scale
    // margins).
    let slack = 1e-14 * tn.params.side().max(tn.params.radius);
    let outside = tn.outside_bounds(slack);
    prop_assert!(outside.is_empty(), "generator: {outside:?}");
    let initial = InitialTriangle::Choose {
        choice,
        seed: tn.params.seed,
        range: Some(tn.params.radius),
    };
    // The special rule runs the default (up to 8 initial triangles, a
    // further run kept within the dilution limit, the kept run run again
    // with the joint criterion); the random rule up to 4 with no limit, so
    // that every run that localizes more can be kept.
    let options = match choice {
        TriangleChoice::Special => LocalizerOptions::default(),
        TriangleChoice::Random => LocalizerOptions {
            initial_triangles: 4,
            dilution_limit: f64::INFINITY,
            ..LocalizerOptions::default()
        },
    };
    let Ok(loc) = afala_estimate::localizer(options).localize_from(net, initial) else {
        return Ok(None);
    };
    let by = judge(&tn.positions, net, &loc, false)
        .map_err(|e| TestCaseError::fail(format!("{e} in {:?}", tn.params)))?;
    let outcome = loc.to_outcome();
    // The method wrapper gives the same outcome.
    let via_method = Afala {
        options,
        estimator: afala_estimate::Global,
    }
    .localize(net, initial)
    .map_err(|e| TestCaseError::fail(e.to_string()))?;
    prop_assert_eq!(&via_method, &outcome);
    Ok(Some((outcome.localized(), by, loc.stats.further_triangles)))
}

/// Totals over one run of [`afala_never_flips`], printed at its end (run
/// with `--nocapture` to see them).
#[derive(Debug, Default)]
struct Totals {
    cases: u64,
    runs: u64,
    no_triangle: u64,
    nodes: u64,
    localized: u64,
    theorem1: u64,
    theorem2: u64,
    theorem3: u64,
    chained: u64,
    theorem4: u64,
    further_triangles: u64,
    pinned_cases: u64,
    motion_cases: u64,
    interval_cases: u64,
    height_cases: u64,
}

/// The main property: random bounded-error networks, from the special
/// triangle (the default: up to 8 initial triangles within the dilution
/// limit, and the kept run's joint run) and from random ones (up to 4, no limit;
/// `LocalizerOptions::initial_triangles`). Written with an explicit runner so the
/// totals (how many localized nodes were actually checked) are reported.
#[test]
fn afala_never_flips() {
    use std::sync::Mutex;
    let totals = Mutex::new(Totals::default());
    let start = std::time::Instant::now();
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
        cases: cases(600),
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::Direct(
                "tests/soundness.proptest-regressions",
            ),
        )),
        ..ProptestConfig::default()
    });
    let result = runner.run(&net_params(), |params| {
        let tn = params
            .generate()
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let mut t = totals.lock().unwrap();
        t.cases += 1;
        match params.errors {
            ErrorModel::Pinned => t.pinned_cases += 1,
            ErrorModel::Motion { .. } => t.motion_cases += 1,
            ErrorModel::EdgeBounds { .. } | ErrorModel::Affine { .. } => t.interval_cases += 1,
            _ => {}
        }
        if matches!(params.heights, Heights::Spread { .. }) {
            t.height_cases += 1;
        }
        drop(t);
        for choice in [TriangleChoice::Special, TriangleChoice::Random] {
            let stats = check_network(&tn, choice)?;
            let mut t = totals.lock().unwrap();
            t.runs += 1;
            match stats {
                None => t.no_triangle += 1,
                Some((localized, by, further)) => {
                    t.further_triangles += further;
                    t.nodes += tn.positions.len() as u64;
                    t.localized += localized as u64;
                    t.theorem1 += by.one as u64;
                    t.theorem2 += by.two as u64;
                    t.theorem3 += by.three as u64;
                    t.chained += by.chained as u64;
                    t.theorem4 += by.four as u64;
                }
            }
        }
        Ok(())
    });
    let t = totals.into_inner().unwrap();
    eprintln!(
        "afala_never_flips: {} network cases ({} pinned, {} motion, {} per-edge intervals, {} at different heights), {} localizations \
         ({} without a triangle), {} of {} nodes localized; {} non-initial nodes checked \
         ({} by Theorem 1, {} by Theorem 2, {} by the joint criterion, {} of them through its chain, {} by the patch); {} further initial triangles tried; {:.1} s",
        t.cases,
        t.pinned_cases,
        t.motion_cases,
        t.interval_cases,
        t.height_cases,
        t.runs,
        t.no_triangle,
        t.localized,
        t.nodes,
        t.theorem1 + t.theorem2 + t.theorem3 + t.theorem4,
        t.theorem1,
        t.theorem2,
        t.theorem3,
        t.chained,
        t.theorem4,
        t.further_triangles,
        start.elapsed().as_secs_f64()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        t.theorem1 + t.theorem2 + t.theorem3 + t.theorem4 > 0,
        "vacuous: no node was localized"
    );
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(600), ..ProptestConfig::default() })]

    /// Single configurations from a truth: a decided verdict is the true
    /// relation, and a truth-derived configuration is never Inconsistent.
    #[test]
    fn local_verdicts_match_the_truth(c in truth_case()) {
        let cfg = c.config().unwrap();
        let d = Exact::default().decide(&cfg).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_ne!(d.verdict, Verdict::Inconsistent, "{:?}", cfg);
        if d.verdict.is_decided() {
            let pos = c.positions();
            if let Some(t) = true_relation(&pos, [0, 1, 2], 3) {
                prop_assert_eq!(d.verdict, t, "cfg {:?} truth {:?}", cfg, pos);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases_div(40, 20), ..ProptestConfig::default() })]

    /// Through the simulator (afala-sim's measurement and motion models):
    /// its flip count and ours are both zero.
    #[test]
    fn simulated_instances_have_no_flips(
        nodes in 40usize..120,
        radius in 20.0f64..40.0,
        delta in prop_oneof![Just(0.0), 0.01f64..3.0],
        d_max in prop_oneof![Just(0.0), 0.0f64..2.0],
        seed in any::<u64>(),
    ) {
        let mut cfg = InstanceConfig::new(nodes, radius, delta);
        cfg.d_max = d_max;
        let inst = Instance::generate(&cfg, seed).map_err(|e| TestCaseError::fail(e.to_string()))?;
        let Ok(run) = inst.run_method(&Afala { options: Default::default(), estimator: afala_estimate::Global }, inst.initial(TriangleChoice::Special, seed)) else {
            return Ok(());
        };
        prop_assert_eq!(run.metrics.flips, 0);
        let ours = flips(&inst.scenario.positions, &run.outcome);
        prop_assert!(ours.is_empty(), "{ours:?}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(400), ..ProptestConfig::default() })]

    /// Slicing S (docs/geometry.md §5a) on single configurations from a
    /// truth, fine tolerance alone and coarse first: a decided verdict is the
    /// true relation, never `Inconsistent`, and every configuration the
    /// unsliced check decides is decided the same way sliced.
    #[test]
    fn sliced_verdicts_match_the_truth_and_extend_the_unsliced(
        c in truth_case(),
        depth in 1u32..6,
        coarse in any::<bool>(),
    ) {
        let cfg = c.config().unwrap();
        let base = Exact {
            coarse: if coarse { Exact::default().coarse } else { None },
            ..Exact::default()
        };
        let run = |e: Exact| e.decide(&cfg).map_err(|e| TestCaseError::fail(e.to_string()));
        let whole = run(base.sliced(0))?;
        let sliced = run(base.sliced(depth))?;
        prop_assert_ne!(sliced.verdict, Verdict::Inconsistent, "{:?}", cfg);
        if whole.verdict.is_decided() {
            prop_assert_eq!(sliced.verdict, whole.verdict, "{:?}", cfg);
        }
        if sliced.verdict.is_decided() {
            let pos = c.positions();
            if let Some(t) = true_relation(&pos, [0, 1, 2], 3) {
                prop_assert_eq!(sliced.verdict, t, "cfg {:?} truth {:?}", cfg, pos);
            }
        }
    }
}

/// Finding 7 of docs/verification.md: with the affine model, short links
/// get intervals reaching 0, and bases on them used to be counted as
/// localizer errors. The network that showed it: no errors, no flips.
#[test]
fn zero_lower_ends_are_not_errors() {
    let params = NetParams {
        nodes: 25,
        radius: 29.23823391365217,
        per_node_ranges: false,
        degree: 9.122427660776122,
        eps: 1.0,
        errors: ErrorModel::Affine {
            a_share: 0.8558545451953409,
            b: 0.0,
            nlos: 0.0,
            pinned: true,
        },
        collinear: 2,
        edge_of_range: 2,
        heights: Heights::Planar,
        seed: 10461628750985086954,
    };
    let tn = params.generate().unwrap();
    for choice in [TriangleChoice::Special, TriangleChoice::Random] {
        let initial = InitialTriangle::Choose {
            choice,
            seed: params.seed,
            range: Some(params.radius),
        };
        let loc = afala_estimate::localizer(Default::default())
            .localize_from(&tn.network, initial)
            .unwrap();
        assert_eq!(loc.stats.errors, 0, "{:?}", loc.stats);
        assert!(flips(&tn.positions, &loc.to_outcome()).is_empty());
    }
}

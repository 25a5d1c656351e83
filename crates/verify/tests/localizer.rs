//! The localizer's guarantees on whole networks: no localized node is
//! flipped on bounded-error networks, every provenance re-checks and matches
//! the measured data, the region cache changes nothing but the work, the
//! reasons for unlocalized nodes are right, and adversarial input gives typed
//! errors without panicking.
//!
//! Networks and the flip test come from `afala-verify` (one set of oracles).

use afala_core::bi_boundary::BiBoundary;
use afala_core::criterion::{Criterion, Exact};
use afala_core::localizer::{
    JointMode, JointOptions, Localization, LocalizeStats, LocalizerOptions, Refinement,
    UnlocalizedReason,
};
use afala_core::methods::Method;
use afala_core::network::{Edge, Network, NetworkError, NetworkSpec};
use afala_core::provenance::{Provenance, Theorem};
use afala_core::{
    ConfigError, Decision, InitialTriangle, LocalConfig, MethodError, Point, TriangleChoice,
};
use afala_estimate::Afala;
use afala_verify::netgen::{ErrorModel, NetParams};

/// `n` nodes uniform in 100 × 100, range `r`, errors within ±ε.
fn random_network(
    n: usize,
    r: f64,
    eps: f64,
    errors: ErrorModel,
    seed: u64,
) -> (Vec<Point>, Network) {
    let t = NetParams::in_square(n, 100.0, r, eps, errors, seed)
        .generate()
        .unwrap();
    (t.positions, t.network)
}

/// The flipped nodes (exact orientation signs).
fn flips(truth: &[Point], result: &Localization) -> Vec<usize> {
    afala_verify::flip::flips(truth, &result.to_outcome())
        .into_iter()
        .map(|f| f.node)
        .collect()
}

fn special(seed: u64, r: f64) -> InitialTriangle {
    InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed,
        range: Some(r),
    }
}

#[test]
fn localizes_a_dense_network_without_flips() {
    let (truth, net) = random_network(100, 30.0, 0.2, ErrorModel::Uniform, 1);
    let result = afala_estimate::localizer(Default::default())
        .localize_from(&net, special(1, 30.0))
        .unwrap();
    assert!(flips(&truth, &result).is_empty());
    assert!(result.fraction() > 0.5, "{:?}", result.stats);
    let bb = BiBoundary::new(&net);
    for i in 0..net.len() {
        if let Some(p) = result.provenance(i) {
            assert!(p.matches_network(&net, &bb, i), "node {i}");
            assert!(p.recheck().unwrap(), "node {i}");
            assert!(p.verdict.is_decided());
        }
    }
}

#[test]
fn deterministic_given_a_seed() {
    let (_, net) = random_network(80, 25.0, 0.5, ErrorModel::Uniform, 9);
    let tri = InitialTriangle::Choose {
        choice: TriangleChoice::Random,
        seed: 4,
        range: None,
    };
    let a = afala_estimate::localizer(Default::default())
        .localize_from(&net, tri)
        .unwrap();
    let b = afala_estimate::localizer(Default::default())
        .localize_from(&net, tri)
        .unwrap();
    assert_eq!(a, b);
}

/// The exact criterion without the region cache (only `decide`).
struct Uncached(Exact);

impl Criterion for Uncached {
    type Cache = ();

    fn name(&self) -> &'static str {
        "exact, uncached"
    }

    fn decide(&self, cfg: &LocalConfig) -> Result<Decision, ConfigError> {
        self.0.decide(cfg)
    }
}

#[test]
fn region_cache_changes_nothing_but_the_work() {
    for (seed, eps) in [(3, 0.2), (5, 1.0), (8, 0.02)] {
        let (_, net) = random_network(150, 30.0, eps, ErrorModel::ClippedNormal, seed);
        let tri = InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed,
            range: Some(30.0),
        };
        let cached = afala_estimate::localizer(Default::default())
            .localize_from(&net, tri)
            .unwrap();
        let plain = afala_estimate::with_criterion(Uncached(Exact::default()), Default::default())
            .localize_from(&net, tri)
            .unwrap();
        assert_eq!(plain.stats.reused_regions, 0);
        assert!(cached.stats.reused_regions > 0, "{:?}", cached.stats);
        assert_eq!(cached.estimates, plain.estimates);
        assert_eq!(cached.status, plain.status);
        assert_eq!(
            LocalizeStats {
                reused_regions: 0,
                ..cached.stats
            },
            plain.stats
        );
    }
}

#[test]
fn unlocalized_reasons() {
    // Triangle 0-1-2 plus node 3 adjacent to 0 only, and node 4 isolated.
    let pts: [Point; 5] = [
        [0.0, 0.0],
        [20.0, 0.0],
        [9.0, 16.0],
        [-8.0, 3.0],
        [80.0, 80.0],
    ];
    let mut edges = Vec::new();
    for (a, b) in [(0, 1), (0, 2), (1, 2), (0, 3)] {
        let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
        edges.push(Edge { a, b, distance: d });
    }
    let net = Network::new(5, 0.1, &edges).unwrap();
    let r = afala_estimate::localizer(Default::default())
        .localize_from(&net, InitialTriangle::Given([0, 1, 2]))
        .unwrap();
    assert_eq!(r.localized(), 3);
    assert_eq!(
        r.reason(3),
        Some(UnlocalizedReason::TooFewLocalizedNeighbors)
    );
    assert_eq!(
        r.reason(4),
        Some(UnlocalizedReason::TooFewLocalizedNeighbors)
    );
    assert_eq!(r.unlocalized().count(), 2);
    assert_eq!(r.reason(0), None);
    assert_eq!(r.to_outcome().references, vec![None; 5]);
}

#[test]
fn inconsistent_measurements_are_reported() {
    // Node 3 claims to be 1 from o and 1 from p, 20 apart: no point fits.
    let d = |a: Point, b: Point| (a[0] - b[0]).hypot(a[1] - b[1]);
    let (o, p, q) = ([0.0, 0.0], [20.0, 0.0], [10.0, 15.0]);
    let edges = [
        Edge {
            a: 0,
            b: 1,
            distance: d(o, p),
        },
        Edge {
            a: 0,
            b: 2,
            distance: d(o, q),
        },
        Edge {
            a: 1,
            b: 2,
            distance: d(p, q),
        },
        Edge {
            a: 0,
            b: 3,
            distance: 1.0,
        },
        Edge {
            a: 1,
            b: 3,
            distance: 1.0,
        },
        Edge {
            a: 2,
            b: 3,
            distance: 5.0,
        },
    ];
    let net = Network::new(4, 0.1, &edges).unwrap();
    let r = afala_estimate::localizer(Default::default())
        .localize_from(&net, InitialTriangle::Given([0, 1, 2]))
        .unwrap();
    assert_eq!(
        r.reason(3),
        Some(UnlocalizedReason::Inconsistent),
        "{:?}",
        r.stats
    );
    assert!(r.stats.inconsistent >= 1);
}

/// The guarantee: over random bounded-error networks (several n, r, ε,
/// error laws including errors pinned at ±ε, both triangle rules) no
/// localized node is flipped, and every provenance re-checks with Exact
/// and matches the measured data.
#[test]
fn no_flips_and_every_provenance_rechecks() {
    let mut runs = 0;
    let mut localized = 0;
    let mut total = 0;
    for (k, &(n, r)) in [(50, 30.0), (120, 20.0), (120, 40.0), (200, 30.0)]
        .iter()
        .enumerate()
    {
        for (e, &eps) in [0.0, 0.02, 0.2, 1.0, 3.0].iter().enumerate() {
            for (m, errors) in [
                ErrorModel::Uniform,
                ErrorModel::Pinned,
                ErrorModel::ClippedNormal,
            ]
            .into_iter()
            .enumerate()
            {
                let seed = (100 * k + 10 * e + m) as u64;
                let (truth, net) = random_network(n, r, eps, errors, seed);
                let bb = BiBoundary::new(&net);
                for choice in [TriangleChoice::Special, TriangleChoice::Random] {
                    let initial = InitialTriangle::Choose {
                        choice,
                        seed,
                        range: Some(r),
                    };
                    let refinement = if (k + e + m) % 2 == 0 {
                        Refinement::Global
                    } else {
                        Refinement::None
                    };
                    let loc = afala_estimate::localizer(LocalizerOptions {
                        refinement,
                        ..LocalizerOptions::default()
                    });
                    let Ok(result) = loc.localize_from(&net, initial) else {
                        continue;
                    };
                    runs += 1;
                    localized += result.localized();
                    total += n;
                    let flipped = flips(&truth, &result);
                    assert!(
                        flipped.is_empty(),
                        "n={n} r={r} eps={eps} {errors:?} {choice:?}: flipped {flipped:?}"
                    );
                    for i in 0..n {
                        if let Some(p) = result.provenance(i) {
                            assert!(p.matches_network(&net, &bb, i), "node {i}");
                            assert!(p.recheck().unwrap(), "node {i}: {p:?}");
                        }
                    }
                    assert_eq!(result.stats.inconsistent, 0, "errors are within ±ε");
                }
            }
        }
    }
    assert!(runs >= 100, "{runs} runs");
    eprintln!("{runs} runs, localized {localized} of {total}");
}

#[test]
fn huge_and_tiny_scales_stay_finite() {
    for scale in [1e-150, 1e-3, 1e150, 1e160, 1e300] {
        let (truth, net0) = random_network(40, 40.0, 0.0, ErrorModel::Uniform, 3);
        let edges: Vec<Edge> = net0
            .edges()
            .map(|e| Edge {
                distance: e.distance * scale,
                ..e
            })
            .collect();
        // Distances beyond the input limit (afala_geom::MAX_VALUE) are
        // rejected when the network is built, naming the edge.
        let net = match Network::new(40, 0.01 * scale, &edges) {
            Ok(net) => net,
            Err(e) => {
                assert!(scale >= 1e150, "scale {scale}: {e}");
                continue;
            }
        };
        let tri = InitialTriangle::Choose {
            choice: TriangleChoice::Random,
            seed: 0,
            range: None,
        };
        match afala_estimate::localizer(Default::default()).localize_from(&net, tri) {
            Ok(r) => {
                for z in r.estimates.iter().flatten() {
                    assert!(z[0].is_finite() && z[1].is_finite(), "scale {scale}: {z:?}");
                }
                let scaled: Vec<Point> =
                    truth.iter().map(|z| [z[0] * scale, z[1] * scale]).collect();
                // Tiny scales may leave everything ambiguous (the
                // criterion's rounding margins dominate): safe.
                assert!(flips(&scaled, &r).is_empty(), "scale {scale}");
                eprintln!("scale {scale:e}: localized {}", r.localized());
                // Above LocalConfig::MAX_VALUE every reference is rejected.
                if (1e-3..=1e140).contains(&scale) {
                    assert!(r.localized() > 3, "scale {scale}: {:?}", r.stats);
                }
            }
            Err(e) => assert!(scale > 1e150, "scale {scale}: {e}"),
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(256))]
    /// Arbitrary (valid) networks with arbitrary distances and ε never
    /// make the localizer panic.
    #[test]
    fn never_panics_on_arbitrary_networks(
        n in 3usize..12,
        eps in proptest::prop_oneof![proptest::strategy::Just(0.0), 0.0f64..5.0, 1e6f64..1e9],
        raw in proptest::collection::vec((0usize..12, 0usize..12, proptest::prop_oneof![
            // Up to the input limit, afala_geom::MAX_VALUE: a network
            // with a longer distance is rejected when built.
            proptest::strategy::Just(0.0), 0.0f64..50.0, 1e-300f64..1e-200, 1e100f64..1e150]), 0..40),
        seed in 0u64..4,
    ) {
        let edges: Vec<Edge> = raw
            .into_iter()
            .filter(|&(a, b, _)| a < n && b < n && a != b)
            .filter({
                let mut seen = std::collections::HashSet::new();
                move |&(a, b, _)| seen.insert((a.min(b), a.max(b)))
            })
            .map(|(a, b, distance)| Edge { a: a.min(b), b: a.max(b), distance })
            .collect();
        let net = Network::new(n, eps, &edges).unwrap();
        let mut results = Vec::new();
        for choice in [TriangleChoice::Special, TriangleChoice::Random] {
            results.push(afala_estimate::localizer(Default::default())
                .localize_from(&net, InitialTriangle::Choose { choice, seed, range: None }));
        }
        results.push(afala_estimate::localizer(Default::default()).localize_from(&net, InitialTriangle::Given([0, 1, 2])));
        for r in results.into_iter().flatten() {
            for z in r.estimates.iter().flatten() {
                proptest::prop_assert!(z[0].is_finite() && z[1].is_finite(), "{z:?}");
            }
            for i in 0..n {
                if let Some(p) = r.provenance(i) {
                    proptest::prop_assert!(p.verdict.is_decided());
                }
            }
        }
    }
}

#[test]
fn afala_method_matches_the_localizer() {
    let (_, net) = random_network(120, 25.0, 0.3, ErrorModel::Uniform, 5);
    let initial = InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed: 2,
        range: Some(25.0),
    };
    let afala = Afala {
        options: Default::default(),
        estimator: afala_estimate::Global,
    };
    let outcome = afala.localize(&net, initial).unwrap();
    let result = afala_estimate::localizer(Default::default())
        .localize_from(&net, initial)
        .unwrap();
    assert_eq!(outcome, result.to_outcome());
    assert_eq!(afala.name(), "afala");
}

#[test]
fn adversarial_json_gives_typed_errors() {
    type Case = (&'static str, fn(&NetworkError) -> bool);
    let cases: [Case; 7] = [
        (r#"{"nodes":3,"eps":-0.1,"edges":[]}"#, |e| {
            matches!(e, NetworkError::BadBound { name: "eps", .. })
        }),
        (r#"{"nodes":3,"e_max":0.1,"d_max":-2,"edges":[]}"#, |e| {
            matches!(e, NetworkError::BadBound { name: "d_max", .. })
        }),
        (r#"{"nodes":0,"eps":0.1,"edges":[]}"#, |e| {
            matches!(e, NetworkError::Empty)
        }),
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":3,"distance":1}]}"#,
            |e| {
                matches!(
                    e,
                    NetworkError::UnknownNode {
                        index: 0,
                        unknown: 3,
                        ..
                    }
                )
            },
        ),
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":1,"b":2,"distance":1},{"a":2,"b":2,"distance":1}]}"#,
            |e| matches!(e, NetworkError::SelfEdge { index: 1, node: 2 }),
        ),
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":-4}]}"#,
            |e| matches!(e, NetworkError::BadDistance { index: 0, .. }),
        ),
        (
            r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":4},{"a":1,"b":0,"distance":5}]}"#,
            |e| {
                matches!(
                    e,
                    NetworkError::ConflictingEdge {
                        index: 1,
                        first: 0,
                        ..
                    }
                )
            },
        ),
    ];
    for (text, expected) in cases {
        let spec: NetworkSpec = serde_json::from_str(text).unwrap();
        let err = Network::from_spec(&spec).unwrap_err();
        assert!(expected(&err), "{text}: got {err:?}");
        assert!(!err.to_string().is_empty());
    }
    // NaN, infinities and negative ids cannot even be written in JSON.
    for text in [
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":NaN}]}"#,
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":1e999}]}"#,
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":-1,"b":1,"distance":1}]}"#,
        r#"{"nodes":1e30,"eps":0.1,"edges":[]}"#,
    ] {
        assert!(serde_json::from_str::<NetworkSpec>(text).is_err(), "{text}");
    }
    // A hostile node count is refused before allocating.
    let spec: NetworkSpec =
        serde_json::from_str(r#"{"nodes":18446744073709551615,"eps":0.1,"edges":[]}"#).unwrap();
    assert!(matches!(
        Network::from_spec(&spec),
        Err(NetworkError::TooManyNodes { .. })
    ));
}

#[test]
fn adversarial_triangles_give_typed_errors() {
    let (_, net) = random_network(30, 30.0, 0.2, ErrorModel::Uniform, 3);
    let far = (0..net.len())
        .find(|&v| !net.adjacent(0, v) && v != 0)
        .unwrap();
    let loc = afala_estimate::localizer(Default::default());
    assert_eq!(
        loc.localize_from(&net, InitialTriangle::Given([0, 1, 30]))
            .unwrap_err(),
        MethodError::UnknownNode {
            node: 30,
            nodes: 30
        }
    );
    assert_eq!(
        loc.localize_from(&net, InitialTriangle::Given([0, 0, 1]))
            .unwrap_err(),
        MethodError::BadTriangle([0, 0, 1])
    );
    assert!(matches!(
        loc.localize_from(&net, InitialTriangle::Given([0, far, 1])),
        Err(MethodError::BadTriangle(_))
    ));
    // No edges at all: no triangle for either rule.
    let empty = Network::new(5, 0.1, &[]).unwrap();
    for choice in [TriangleChoice::Special, TriangleChoice::Random] {
        let r = loc.localize_from(
            &empty,
            InitialTriangle::Choose {
                choice,
                seed: 0,
                range: None,
            },
        );
        assert!(matches!(r, Err(MethodError::NoTriangle(_))), "{r:?}");
    }
}

#[test]
fn measurements_outside_eps_are_survivable() {
    // Errors up to 10ε: no guarantee, but no panic, and contradictions are
    // reported as inconsistent rather than placed.
    let (_, net) = random_network(120, 25.0, 2.0, ErrorModel::Uniform, 77);
    let spec = net.to_spec();
    let mut spec = spec.clone();
    spec.bound = afala_core::network::ErrorBound::Eps { eps: 0.2 };
    let net = Network::from_spec(&spec).unwrap();
    let initial = InitialTriangle::Choose {
        choice: TriangleChoice::Random,
        seed: 1,
        range: None,
    };
    let result = afala_estimate::localizer(Default::default())
        .localize_from(&net, initial)
        .unwrap();
    assert_eq!(result.estimates.len(), 120);
}

/// Known per-node ranges (neighbours iff d ≤ min(r_i, r_j)): Theorem 1 uses
/// min(r_q, r_i). No flips, every provenance matches the data, and the known
/// ranges decide at least as many nodes as the bi-boundary estimate alone
/// over the whole set of networks.
#[test]
fn known_per_node_ranges_keep_the_promise() {
    let (mut with, mut without) = (0, 0);
    for seed in 0..24u64 {
        let errors = [
            ErrorModel::Uniform,
            ErrorModel::Pinned,
            ErrorModel::ClippedNormal,
        ][seed as usize % 3];
        let params = NetParams {
            per_node_ranges: true,
            ..NetParams::in_square(120, 100.0, 30.0, 0.5, errors, seed)
        };
        let t = params.generate().unwrap();
        let known = t.network.clone().with_ranges(t.ranges.clone()).unwrap();
        let initial = InitialTriangle::random(seed);
        let (Ok(a), Ok(b)) = (
            afala_estimate::localizer(Default::default()).localize_from(&known, initial),
            afala_estimate::localizer(Default::default()).localize_from(&t.network, initial),
        ) else {
            continue;
        };
        assert!(flips(&t.positions, &a).is_empty(), "seed {seed}");
        let bb = BiBoundary::new(&known);
        for i in 0..known.len() {
            if let Some(p) = a.provenance(i) {
                assert!(p.matches_network(&known, &bb, i), "seed {seed} node {i}");
                assert!(p.recheck().unwrap());
            }
        }
        with += a.localized();
        without += b.localized();
    }
    eprintln!("known ranges: {with} nodes localized, bi-boundary only: {without}");
    assert!(with >= without, "{with} < {without}");
    assert!(with > 0);
}

#[test]
fn ranges_are_validated_by_name() {
    let net = Network::new(
        3,
        0.1,
        &[Edge {
            a: 0,
            b: 1,
            distance: 6.0,
        }],
    )
    .unwrap();
    for (ranges, needle) in [
        (vec![10.0, 10.0], "2 entries"),
        (vec![10.0, f64::NAN, 9.0], "node 1"),
        (vec![10.0, -1.0, 9.0], "node 1"),
        (vec![10.0, 5.0, 9.0], "edge 0-1"),
    ] {
        let e = net.clone().with_ranges(ranges).unwrap_err();
        assert!(e.to_string().contains(needle), "{e}");
    }
    let spec: NetworkSpec = serde_json::from_str(
        r#"{"nodes":3,"eps":0.1,"edges":[{"a":0,"b":1,"distance":6.0}],"ranges":[10,7,9]}"#,
    )
    .unwrap();
    let net = Network::from_spec(&spec).unwrap();
    assert_eq!(net.range(1), Some(7.0));
    assert_eq!(net.to_spec(), spec);
}

/// Further initial triangles (`LocalizerOptions::initial_triangles`): the
/// kept run localizes at least as many nodes as the rule's first triangle,
/// is the first run itself when no further one was tried, keeps the
/// promise (no flip, every provenance re-checks against the network), and
/// on sparse, noisy networks where the first triangle stalls some network
/// gains. A given triangle is never replaced.
#[test]
fn further_initial_triangles_localize_more_and_never_flip() {
    let (mut gained, mut tried) = (0, 0);
    for seed in 0..24u64 {
        let (truth, net) = random_network(100, 20.0, 3.0, ErrorModel::ClippedNormal, seed);
        let bb = BiBoundary::new(&net);
        // The triangles alone: the joint run of the kept run (tested
        // below) may gain more from one triangle than from another.
        let with = |k: usize| {
            afala_estimate::localizer(LocalizerOptions {
                initial_triangles: k,
                joint: JointOptions {
                    mode: JointMode::Off,
                    ..JointOptions::default()
                },
                ..LocalizerOptions::default()
            })
        };
        let Ok(one) = with(1).localize_from(&net, special(seed, 20.0)) else {
            continue;
        };
        let many = with(8).localize_from(&net, special(seed, 20.0)).unwrap();
        assert_eq!(one.stats.further_triangles, 0);
        assert!(many.localized() >= one.localized(), "seed {seed}");
        if many.stats.further_triangles == 0 {
            assert_eq!(many.estimates, one.estimates, "seed {seed}");
            assert_eq!(
                one.localized(),
                net.len(),
                "only a complete run stops the tries"
            );
        } else {
            tried += 1;
        }
        if many.localized() > one.localized() {
            gained += 1;
            assert_ne!(many.initial, one.initial, "seed {seed}");
        }
        let flipped = flips(&truth, &many);
        assert!(flipped.is_empty(), "seed {seed}: flipped {flipped:?}");
        for i in 0..net.len() {
            if let Some(p) = many.provenance(i) {
                assert!(p.matches_network(&net, &bb, i), "seed {seed} node {i}");
                assert!(p.recheck().unwrap(), "seed {seed} node {i}: {p:?}");
            }
        }
        let given = InitialTriangle::Given(one.initial);
        let fixed = with(8).localize_from(&net, given).unwrap();
        assert_eq!(fixed.stats.further_triangles, 0);
        assert_eq!(fixed.initial, one.initial);
    }
    assert!(tried >= 10, "{tried} networks tried further triangles");
    assert!(gained >= 3, "{gained} networks gained");
}

/// The dilution limit (`LocalizerOptions::dilution_limit`) only chooses
/// among whole runs: with no limit the kept run localizes the most, with
/// the default at most as many, with a limit no run meets it is the first
/// run (the paper's triangle) whatever the further runs reached, unless the
/// runs are above `dilution_max_nodes`, where it is not read; every kept
/// further run is within the limit, and every kept run keeps the promise.
#[test]
fn the_dilution_limit_chooses_among_whole_runs() {
    use afala_estimate::crlb::dilution;
    let (mut limited, mut tried) = (0, 0);
    for seed in 0..24u64 {
        let (truth, net) = random_network(100, 20.0, 2.0, ErrorModel::ClippedNormal, seed);
        let with_cap = |initial_triangles: usize, dilution_limit: f64, dilution_max_nodes| {
            let options = LocalizerOptions {
                initial_triangles,
                dilution_limit,
                dilution_max_nodes,
                // The limit reads the runs before any global solve.
                refinement: Refinement::Local,
                // The runs from the triangles alone (the joint run of the
                // kept one has its own test below).
                joint: JointOptions {
                    mode: JointMode::Off,
                    ..JointOptions::default()
                },
                ..LocalizerOptions::default()
            };
            afala_estimate::localizer(options).localize_from(&net, special(seed, 20.0))
        };
        let with = |k, limit| with_cap(k, limit, 500);
        let Ok(one) = with(1, 3.0) else { continue };
        let free = with(8, f64::INFINITY).unwrap();
        let default = with(8, 3.0).unwrap();
        let none = with(8, 0.0).unwrap();
        assert_eq!(none.estimates, one.estimates, "seed {seed}");
        // Above `dilution_max_nodes` the limit is not read.
        let unread = with_cap(8, 0.0, 0).unwrap();
        assert_eq!(unread.estimates, free.estimates, "seed {seed}");
        assert!(free.localized() >= default.localized(), "seed {seed}");
        assert!(default.localized() >= one.localized(), "seed {seed}");
        if default.initial != one.initial {
            let d = dilution(&net, &default.estimates).unwrap();
            assert!(d <= 3.0, "seed {seed}: kept a run of dilution {d}");
        }
        tried += usize::from(free.stats.further_triangles > 0);
        limited += usize::from(free.localized() > default.localized());
        for run in [&free, &default] {
            let flipped = flips(&truth, run);
            assert!(flipped.is_empty(), "seed {seed}: flipped {flipped:?}");
        }
    }
    assert!(tried >= 10, "{tried} networks tried further triangles");
    // Informational: how often the limit chose fewer nodes here.
    eprintln!("the limit kept fewer nodes on {limited} of {tried} networks");
}

/// [`JointMode::Kept`] (the default) runs the kept run again with the joint
/// criterion: it localizes at least as many nodes as [`JointMode::Off`],
/// more on some sparse noisy networks, only through joint decisions that
/// re-check, with no flip; with a dilution limit no run meets, it is `Off`.
#[test]
fn the_joint_run_of_the_kept_run_adds_nodes_and_keeps_the_promise() {
    let (mut gained, mut joint_nodes) = (0, 0);
    for seed in 0..16u64 {
        let (truth, net) = random_network(100, 20.0, 3.0, ErrorModel::ClippedNormal, seed);
        let with = |mode, dilution_limit| {
            let options = LocalizerOptions {
                joint: JointOptions {
                    mode,
                    ..JointOptions::default()
                },
                dilution_limit,
                refinement: Refinement::Local,
                ..LocalizerOptions::default()
            };
            afala_estimate::localizer(options).localize_from(&net, special(seed, 20.0))
        };
        let Ok(off) = with(JointMode::Off, 3.0) else {
            continue;
        };
        let kept = with(JointMode::Kept, 3.0).unwrap();
        assert!(kept.localized() >= off.localized(), "seed {seed}");
        assert_eq!(
            with(JointMode::Kept, 0.0).unwrap().estimates,
            with(JointMode::Off, 0.0).unwrap().estimates,
            "seed {seed}"
        );
        let flipped = flips(&truth, &kept);
        assert!(flipped.is_empty(), "seed {seed}: flipped {flipped:?}");
        for i in 0..net.len() {
            if let Some(p) = kept.provenance(i) {
                joint_nodes += usize::from(p.joint.is_some());
                assert!(p.recheck().unwrap(), "seed {seed}, node {i}: {p:?}");
            }
        }
        gained += usize::from(kept.localized() > off.localized());
    }
    assert!(
        gained >= 3,
        "the joint run added nodes on {gained} networks"
    );
    assert!(joint_nodes > 0);
}

/// A localization of one test network with `joint` and local refinement.
fn localize_with_joint(
    net: &Network,
    seed: u64,
    joint: JointOptions,
) -> Result<Localization, MethodError> {
    let options = LocalizerOptions {
        joint,
        refinement: Refinement::Local,
        ..LocalizerOptions::default()
    };
    afala_estimate::localizer(options).localize_from(net, special(seed, 20.0))
}

/// No node of `loc` is flipped, and every provenance re-checks and reads
/// only what `net` measured; the theorem-3 decisions, to be counted.
fn joint_decisions_keep_the_promise<'a>(
    truth: &[Point],
    net: &Network,
    loc: &'a Localization,
    seed: u64,
) -> Vec<&'a Provenance> {
    let flipped = flips(truth, loc);
    assert!(flipped.is_empty(), "seed {seed}: flipped {flipped:?}");
    let bb = BiBoundary::new(net);
    let mut joint = Vec::new();
    for i in 0..net.len() {
        let Some(p) = loc.provenance(i) else { continue };
        assert!(p.recheck().unwrap(), "seed {seed}, node {i}: {p:?}");
        assert!(
            p.matches_network(net, &bb, i),
            "seed {seed}, node {i}: {p:?}"
        );
        if p.joint.is_some() {
            joint.push(p);
        }
    }
    joint
}

/// For 16 test networks (n = 100, r = 20, errors up to `delta`): the
/// localization with one joint option on (`set(&mut options, true)`) and
/// off, the promise checked on the first; `each` gets the network, both
/// localizations and the first's theorem-3 decisions. Returns the
/// localized nodes in all, on and off.
fn joint_option_on_and_off(
    delta: f64,
    set: impl Fn(&mut JointOptions, bool),
    mut each: impl FnMut(&Network, &Localization, &Localization, Vec<&Provenance>),
) -> (usize, usize) {
    let (mut on_total, mut off_total) = (0, 0);
    for seed in 0..16u64 {
        let (truth, net) = random_network(100, 20.0, delta, ErrorModel::ClippedNormal, seed);
        let with = |flag| {
            let mut joint = JointOptions::default();
            set(&mut joint, flag);
            localize_with_joint(&net, seed, joint)
        };
        let (Ok(on), Ok(off)) = (with(true), with(false)) else {
            continue;
        };
        on_total += on.localized();
        off_total += off.localized();
        let decisions = joint_decisions_keep_the_promise(&truth, &net, &on, seed);
        each(&net, &on, &off, decisions);
    }
    (on_total, off_total)
}

/// The joint criterion reads only w's measurements, so a w still waiting
/// constrains i as well as a localized one: with waiting neighbours allowed
/// (the default) some decisions use a w placed after the node or never,
/// the networks gain nodes in all, and every decision re-checks.
#[test]
fn waiting_joint_neighbors_decide_nodes_and_keep_the_promise() {
    let mut waiting_used = 0;
    let (with_waiting, localized_only) = joint_option_on_and_off(
        2.0,
        // Without the patch, which decides much of what the option adds.
        |o, flag| {
            o.unlocalized_neighbors = flag;
            o.patch = false;
        },
        |_, all, _, decisions| {
            for p in decisions {
                let used = p.joint.expect("a theorem-3 decision");
                let w_step = all.provenance(used.node).map(|w| w.step);
                let initial = all.initial.contains(&used.node);
                waiting_used += usize::from(!initial && w_step.is_none_or(|s| s > p.step));
            }
        },
    );
    assert!(waiting_used > 0, "no decision used a waiting w");
    assert!(
        with_waiting > localized_only,
        "{with_waiting} nodes with waiting neighbours, {localized_only} without"
    );
}

/// A w linked to only one of o and p constrains i through the interval
/// the triangle inequality implies for the other: with
/// `half_linked_neighbors` some decisions use such a w, each records the
/// implied interval the network gives (`matches_network`), re-checks, and
/// no node is flipped.
#[test]
fn half_linked_joint_neighbors_decide_nodes_and_keep_the_promise() {
    let mut half_used = 0;
    let (with_half, without) = joint_option_on_and_off(
        2.5,
        |o, flag| {
            o.half_linked_neighbors = flag;
            o.patch = false;
        },
        |net, _, _, decisions| {
            for p in decisions {
                let used = p.joint.expect("a theorem-3 decision");
                let [o, b, _] = p.reference;
                let linked = |a| net.distance(a, used.node).is_some();
                half_used += usize::from(!linked(o) || !linked(b));
            }
        },
    );
    assert!(half_used > 0, "no decision used a half-linked w");
    assert!(
        with_half > without,
        "{with_half} nodes with half-linked neighbours, {without} without"
    );
}

/// The chain of joint neighbours cuts i's region by one w after another:
/// with `chain` (the default) some decisions name the neighbours cut by
/// before the one that excluded the side, each re-checks from those alone
/// (`recheck`) and reads what the network measured (`matches_network`),
/// the networks gain nodes in all, and no node is flipped.
#[test]
fn chained_joint_decisions_decide_nodes_and_keep_the_promise() {
    let mut chained = 0;
    let (with_chain, without) = joint_option_on_and_off(
        3.0,
        |o, flag| o.chain = flag,
        |net, _, single, decisions| {
            chained += decisions.iter().filter(|p| !p.chain.is_empty()).count();
            for i in 0..net.len() {
                assert!(single.provenance(i).is_none_or(|p| p.chain.is_empty()));
            }
        },
    );
    assert!(chained > 0, "no decision used the chain");
    assert!(
        with_chain > without,
        "{with_chain} nodes with the chain, {without} without"
    );
}

/// When the worklist runs dry, the propagation criterion decides stalled
/// nodes through the patch around them: some decisions carry theorem 4
/// and their patch, each re-checks from that patch and matches the
/// network (`joint_decisions_keep_the_promise`), no node is flipped, and
/// the networks gain nodes in all.
#[test]
fn patch_decisions_decide_stalled_nodes_and_keep_the_promise() {
    let mut by_patch = 0;
    let (with_patch, without) = joint_option_on_and_off(
        2.0,
        |o, flag| o.patch = flag,
        |net, all, off, _| {
            for i in 0..net.len() {
                let four =
                    |l: &Localization| l.provenance(i).is_some_and(|p| p.theorem == Theorem::Four);
                by_patch += usize::from(four(all));
                assert!(!four(off), "node {i} by theorem 4 with the patch off");
                if let Some(p) = all.provenance(i).filter(|p| p.theorem == Theorem::Four) {
                    assert!(
                        p.patch
                            .as_ref()
                            .is_some_and(|u| u.members.len() == u.patch.nodes.len())
                    );
                }
            }
        },
    );
    assert!(by_patch > 0, "no decision by the patch");
    assert!(
        with_patch > without,
        "{with_patch} nodes with the patch, {without} without"
    );
}

/// The patch's members measured to neither base end and its references
/// with a q measured to one base end only: with them (the default) some
/// theorem-4 decisions use each, the networks gain nodes, and every
/// decision re-checks and matches the network (its implied intervals are
/// derived again from the measurements).
#[test]
fn patch_members_beyond_the_base_decide_nodes_and_keep_the_promise() {
    let (mut half_linked_q, mut beyond) = (0, 0);
    let (with, without) = joint_option_on_and_off(
        2.0,
        |o, flag| {
            o.patch_hops = if flag { 2 } else { 0 };
            o.patch_half_linked_q = flag;
        },
        |net, all, off, _| {
            for i in 0..net.len() {
                let Some(p) = all.provenance(i).filter(|p| p.theorem == Theorem::Four) else {
                    continue;
                };
                let [o, pp, q] = p.reference;
                half_linked_q += usize::from(!(net.adjacent(o, q) && net.adjacent(pp, q)));
                let used = p
                    .patch
                    .as_ref()
                    .expect("a theorem-4 decision has its patch");
                beyond += used
                    .members
                    .iter()
                    .filter(|&&w| !net.adjacent(o, w) && !net.adjacent(pp, w))
                    .count();
            }
            for i in 0..net.len() {
                let Some(p) = off.provenance(i).filter(|p| p.theorem == Theorem::Four) else {
                    continue;
                };
                let [o, pp, q] = p.reference;
                assert!(net.adjacent(o, q) && net.adjacent(pp, q), "node {i}: {p:?}");
            }
        },
    );
    assert!(
        half_linked_q > 0,
        "no decision with a half-linked q ({beyond} members beyond, {with} vs {without} nodes)"
    );
    assert!(beyond > 0, "no member measured to neither base end");
    assert!(
        with > without,
        "{with} nodes with the tiers, {without} without"
    );
}

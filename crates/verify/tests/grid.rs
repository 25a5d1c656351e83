//! The paper's sampled criterion ([`Grid`]) and loop ([`AfalaGrid`]) on
//! networks: it localizes an easy network, and never panics on degenerate
//! input.

use afala_core::criterion::{Criterion, Grid};
use afala_core::methods::afala_grid::AfalaGrid;
use afala_core::methods::{InitialTriangle, Method, MethodError, Outcome, TriangleChoice};
use afala_core::network::{Edge, Network};
use afala_core::{LocalConfig, ThirdConstraint, Verdict};
use afala_verify::netgen::{ErrorModel, NetParams};

/// n nodes uniform in the 100×100 square, edges up to `r`, errors uniform in
/// ±`delta` (afala-verify's generator); returns the truth and the network
/// told ε = `eps` (which may be smaller than `delta` on purpose).
fn scenario(n: usize, r: f64, delta: f64, eps: f64, seed: u64) -> (Vec<[f64; 2]>, Network) {
    let t = NetParams::in_square(n, 100.0, r, delta, ErrorModel::Uniform, seed)
        .generate()
        .unwrap();
    let edges: Vec<Edge> = t.network.edges().collect();
    (t.positions, Network::new(n, eps, &edges).unwrap())
}

/// The truth mapped into the outcome's frame: o at the origin, p on +x, q
/// above (a rigid motion, reflection allowed).
fn truth_in_frame(truth: &[[f64; 2]], out: &Outcome) -> Vec<[f64; 2]> {
    let [o, p, q] = out.initial.map(|v| truth[v]);
    let len = (p[0] - o[0]).hypot(p[1] - o[1]);
    let u = [(p[0] - o[0]) / len, (p[1] - o[1]) / len];
    let cross = |z: [f64; 2]| u[0] * (z[1] - o[1]) - u[1] * (z[0] - o[0]);
    let flip = if cross(q) < 0.0 { -1.0 } else { 1.0 };
    truth
        .iter()
        .map(|&z| {
            let x = u[0] * (z[0] - o[0]) + u[1] * (z[1] - o[1]);
            [x, flip * cross(z)]
        })
        .collect()
}

#[test]
fn afala_grid_localizes_most_of_an_easy_network() {
    let mut total = 0;
    let mut localized = 0;
    for seed in 0..3 {
        let (truth, net) = scenario(60, 40.0, 0.005, 0.01, seed);
        let rule = InitialTriangle::Choose {
            choice: TriangleChoice::Special,
            seed,
            range: Some(40.0),
        };
        let out = AfalaGrid.localize(&net, rule).unwrap();
        let mapped = truth_in_frame(&truth, &out);
        total += net.len();
        localized += out.localized();
        let mut errors: Vec<f64> = Vec::new();
        for (v, est) in out.estimates.iter().enumerate() {
            let Some(e) = est else { continue };
            errors.push((e[0] - mapped[v][0]).hypot(e[1] - mapped[v][1]));
            if out.initial.contains(&v) {
                assert!(out.references[v].is_none());
            } else {
                let [o, p, q] = out.references[v].expect("a localized node has a reference");
                assert!(net.adjacent(v, o) && net.adjacent(v, p));
                assert!(out.estimates[o].is_some() && out.estimates[p].is_some());
                assert!(out.estimates[q].is_some());
            }
        }
        errors.sort_by(f64::total_cmp);
        let median = errors[errors.len() / 2];
        assert!(median < 0.5, "seed {seed}: median error {median}");
        // Deterministic.
        assert_eq!(AfalaGrid.localize(&net, rule).unwrap(), out);
    }
    let fraction = localized as f64 / total as f64;
    assert!(fraction > 0.8, "localized {localized} of {total}");
}

#[test]
fn afala_grid_with_exact_measurements() {
    let (truth, net) = scenario(40, 40.0, 0.0, 0.0, 11);
    let rule = InitialTriangle::Choose {
        choice: TriangleChoice::Random,
        seed: 3,
        range: None,
    };
    let out = AfalaGrid.localize(&net, rule).unwrap();
    assert!(out.localized() > 3, "{}", out.localized());
    let mapped = truth_in_frame(&truth, &out);
    for (v, est) in out.estimates.iter().enumerate() {
        if let Some(e) = est {
            let err = (e[0] - mapped[v][0]).hypot(e[1] - mapped[v][1]);
            assert!(err < 1e-6, "node {v}: error {err}");
        }
    }
}

#[test]
fn afala_grid_never_panics_on_degenerate_networks() {
    let e = |a, b, distance| Edge { a, b, distance };
    let given = |t| InitialTriangle::Given(t);
    let special = InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed: 1,
        range: None,
    };
    let random = InitialTriangle::Choose {
        choice: TriangleChoice::Random,
        seed: 1,
        range: None,
    };
    // One node, no edges.
    let net = Network::new(1, 0.1, &[]).unwrap();
    assert!(AfalaGrid.localize(&net, random).is_err());
    assert!(AfalaGrid.localize(&net, given([0, 0, 0])).is_err());
    // Collinear triangle and a node on the line.
    let net = Network::new(
        4,
        0.0,
        &[
            e(0, 1, 10.0),
            e(1, 2, 10.0),
            e(0, 2, 20.0),
            e(3, 0, 5.0),
            e(3, 1, 5.0),
        ],
    )
    .unwrap();
    assert!(matches!(
        AfalaGrid.localize(&net, given([0, 2, 1])),
        Err(MethodError::DegenerateTriangle(_))
    ));
    assert!(AfalaGrid.localize(&net, given([0, 1, 3])).is_err());
    let _ = AfalaGrid.localize(&net, random);
    // Unknown node and missing edge.
    assert!(AfalaGrid.localize(&net, given([0, 1, 9])).is_err());
    assert!(matches!(
        AfalaGrid.localize(&net, given([2, 3, 0])),
        Err(MethodError::BadTriangle(_))
    ));
    // Every node at the same point: all distances 0.
    let edges: Vec<Edge> = (0..5)
        .flat_map(|a| (a + 1..5).map(move |b| e(a, b, 0.0)))
        .collect();
    for eps in [0.0, 0.5] {
        let net = Network::new(5, eps, &edges).unwrap();
        for rule in [special, random, given([0, 1, 2])] {
            assert!(AfalaGrid.localize(&net, rule).is_err());
        }
    }
    // A triangle with a huge ε (d̂_op barely above it) and nodes that
    // contradict every bound, at several ε.
    for eps in [0.0, 1e-9, 0.3, 9.9] {
        let net = Network::new(
            6,
            eps,
            &[
                e(0, 1, 10.0),
                e(1, 2, 10.0),
                e(0, 2, 10.0),
                e(3, 0, 100.0),
                e(3, 1, 0.0),
                e(3, 2, 50.0),
                e(4, 0, 1e-12),
                e(4, 1, 1e9),
                e(5, 0, 10.0),
                e(5, 1, 10.0),
                e(5, 4, 0.0),
            ],
        )
        .unwrap();
        let out = AfalaGrid.localize(&net, given([0, 1, 2])).unwrap();
        assert_eq!(out.initial, [0, 1, 2]);
        for est in out.estimates.iter().flatten() {
            assert!(est[0].is_finite() && est[1].is_finite());
        }
    }
    // Random small networks with wild errors and every ε.
    for seed in 0..20 {
        let eps = [0.0, 0.02, 0.2, 3.0][seed as usize % 4];
        let (_, net) = scenario(25, 35.0, 5.0, eps, 100 + seed);
        if let Ok(out) = AfalaGrid.localize(&net, random) {
            for est in out.estimates.iter().flatten() {
                assert!(est[0].is_finite() && est[1].is_finite());
            }
        }
    }
}

#[test]
fn grid_criterion_on_a_clear_configuration() {
    // o = (0,0), p = (20,0), q = (10,10), i = (10,-10): opposite sides, 20
    // apart. As neighbours (Theorem 2) and, with D = 25, as non-neighbours
    // whose same-side placement would be within range (Theorem 1).
    let s = 200f64.sqrt();
    for eps in [0.0, 0.02, 0.2, 1.0] {
        let t2 = LocalConfig::new(eps, 20.0, s, s, s, s, ThirdConstraint::qi(20.0)).unwrap();
        assert_eq!(Grid.decide(&t2).unwrap().verdict, Verdict::Opposite);
        let t1 =
            LocalConfig::new(eps, 20.0, s, s, s, s, ThirdConstraint::RangeLower(15.0)).unwrap();
        assert_eq!(Grid.decide(&t1).unwrap().verdict, Verdict::Opposite);
    }
    let bad = LocalConfig {
        eps: Some(0.2),
        op: 0.2.into(),
        oq: 1.0.into(),
        pq: 1.0.into(),
        oi: 1.0.into(),
        pi: 1.0.into(),
        third: ThirdConstraint::qi(1.0),
    };
    assert!(Grid.decide(&bad).is_err());
}

/// The sampled test is not certified: here it excludes q's side (the
/// greatest *sampled* same-side distance is 12.93 < D = 13.1), yet a
/// same-side configuration within ±ε of every measurement has
/// |q − i| = 13.15 > D, i.e. is consistent with q and i not being
/// neighbours. Found by hill-climbing the true positions.
#[test]
fn grid_is_not_certified() {
    let eps = 1.0;
    let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    let (op, oq, pq, oi, pi) = (
        23.44030739910593,
        29.562281714345797,
        26.857721248936706,
        32.1452381052251,
        23.1981813753661,
    );
    let big_d = 13.1;
    let cfg =
        LocalConfig::new(eps, op, oq, pq, oi, pi, ThirdConstraint::RangeLower(big_d)).unwrap();
    let decision = Grid.decide(&cfg).unwrap();
    assert_eq!(decision.verdict, Verdict::Opposite);
    assert!(decision.same.unwrap().max < big_d);
    // The witness: o at the origin, p on the x-axis, q and i both above.
    let o = [0.0, 0.0];
    let p = [22.44352053147107, 0.0];
    let q = [12.114380808009066, 25.865987196190403];
    let i = [24.71331767425489, 22.08624223191997];
    for (truth, measured) in [
        (d(o, p), op),
        (d(o, q), oq),
        (d(p, q), pq),
        (d(o, i), oi),
        (d(p, i), pi),
    ] {
        assert!((truth - measured).abs() <= eps, "{truth} vs {measured}");
    }
    assert!(q[1] > 0.0 && i[1] > 0.0, "same side");
    assert!(d(q, i) > big_d, "{}", d(q, i));
}

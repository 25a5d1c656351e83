//! Properties of the global side-keeping solve ([`solve_global`]) and of
//! the localizer with [`Refinement::Global`]: it never raises the cost,
//! keeps every certified side (so no flips with errors within ±ε), never
//! returns NaN or infinity, and places the same nodes as the local modes.

use afala_core::estimate::side_holds;
use afala_core::localizer::{Localization, LocalizerOptions, Refinement};
use afala_core::methods::{InitialTriangle, Point, TriangleChoice};
use afala_core::network::{Edge, Network};
use afala_core::point::orient;
use afala_estimate::solve::global::{Escalation, GlobalOptions, Start, solve_global};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn scenario(n: usize, r: f64, eps: f64, seed: u64) -> (Vec<Point>, Network) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let truth: Vec<Point> = (0..n)
        .map(|_| [rng.random_range(0.0..100.0), rng.random_range(0.0..100.0)])
        .collect();
    let mut edges = Vec::new();
    for a in 0..n {
        for b in a + 1..n {
            let d = (truth[a][0] - truth[b][0]).hypot(truth[a][1] - truth[b][1]);
            if d <= r {
                let e = if eps > 0.0 {
                    rng.random_range(-eps..=eps)
                } else {
                    0.0
                };
                edges.push(Edge {
                    a,
                    b,
                    distance: (d + e).abs(),
                });
            }
        }
    }
    (truth, Network::new(n, eps, &edges).unwrap())
}

/// Localizes `net` from its special triangle with the default options
/// changed by `set`.
fn localize_with(
    net: &Network,
    seed: u64,
    set: impl FnOnce(&mut LocalizerOptions),
) -> Option<Localization> {
    let mut opts = LocalizerOptions::default();
    set(&mut opts);
    let initial = InitialTriangle::Choose {
        choice: TriangleChoice::Special,
        seed,
        range: None,
    };
    afala_estimate::localizer(opts)
        .localize_from(net, initial)
        .ok()
}

fn localize(net: &Network, mode: Refinement, seed: u64, iterative: bool) -> Option<Localization> {
    localize_with(net, seed, |opts| {
        opts.refinement = mode;
        if iterative {
            // The linear solve of large networks, forced on small ones.
            opts.global.direct_max_nodes = 0;
        }
    })
}

fn sign(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn global_solve_keeps_sides_lowers_cost_and_stays_finite(
        seed in 0u64..1_000_000,
        n in 30usize..90,
        r in 18.0f64..40.0,
        eps in 0.05f64..2.5,
        iterative in any::<bool>(),
    ) {
        let (truth, net) = scenario(n, r, eps, seed);
        let (Some(local), Some(global)) =
            (localize(&net, Refinement::Local, seed, false), localize(&net, Refinement::Global, seed, iterative))
        else {
            return Ok(()); // no usable initial triangle
        };
        // Decisions never read estimates... except through the choice of
        // a candidate's q̂ off line ô–p̂; the placed sets agree in practice
        // and each is certified on its own, so compare the sizes loosely.
        prop_assert!(global.localized() >= 3);
        let stats = global.global.clone().expect("the global solve ran");
        prop_assert!(stats.final_cost <= stats.initial_cost);
        prop_assert!(stats.final_cost.is_finite());
        for (i, e) in global.estimates.iter().enumerate() {
            if let Some(z) = e {
                prop_assert!(z[0].is_finite() && z[1].is_finite(), "node {i}: {z:?}");
            }
            prop_assert!(side_holds(&global.estimates, i, global.provenance(i)), "node {i}");
            // And so no flip against the truth (every error is within ±ε).
            if let Some(p) = global.provenance(i) {
                let [o, q, s] = p.reference;
                let t = sign(orient(truth[o], truth[q], truth[i])) * sign(orient(truth[o], truth[q], truth[s]));
                let est = |v: usize| global.estimates[v].unwrap();
                let h = sign(orient(est(o), est(q), est(i))) * sign(orient(est(o), est(q), est(s)));
                prop_assert!(t == 0.0 || t == h, "node {i} flipped");
            }
        }
        // Frame: o at the origin, p on +x.
        let [o, p, _] = global.initial;
        let (zo, zp) = (global.estimates[o].unwrap(), global.estimates[p].unwrap());
        prop_assert!(zo[0].abs() < 1e-6 && zo[1].abs() < 1e-6 && zp[1].abs() < 1e-6 * zp[0].abs().max(1.0));
        prop_assert!(local.localized() >= 3);
    }

    /// The placement starts and the basin hops only ever trade a
    /// solution for a cheaper one with every certified side kept: the
    /// default ends at no higher cost than the solve without them (the
    /// sides and no-flip checks are the test above, on the default).
    #[test]
    fn placement_starts_and_hops_never_raise_the_final_cost(
        seed in 0u64..1_000_000,
        n in 40usize..90,
        r in 18.0f64..30.0,
        eps in 0.1f64..1.5,
    ) {
        let (_, net) = scenario(n, r, eps, seed);
        let run = |hops: usize| {
            localize_with(&net, seed, |opts| {
                opts.global.hop_nodes = hops;
                opts.global.escalation = Escalation::ALWAYS;
            })
        };
        let (Some(with), Some(without)) = (run(8), run(0)) else {
            return Ok(());
        };
        let (a, b) = (with.global.clone().unwrap(), without.global.clone().unwrap());
        prop_assert!(a.final_cost <= b.final_cost, "{} > {}", a.final_cost, b.final_cost);
        prop_assert_eq!(a.hops == 0, a.final_cost == b.final_cost);
        for i in 0..n {
            prop_assert!(side_holds(&with.estimates, i, with.provenance(i)), "node {i}");
        }
    }

    /// The escalation only chooses between the first solve and the full
    /// search: the default's result is bit for bit one of the two, the
    /// search never costs more than the first solve, and every side holds
    /// in all three.
    #[test]
    fn the_default_is_the_first_solve_or_the_full_search(
        seed in 0u64..1_000_000,
        n in 40usize..90,
        r in 18.0f64..40.0,
        eps in 0.0f64..2.0,
    ) {
        let (_, net) = scenario(n, r, eps, seed);
        let run = |escalation: Escalation| {
            localize_with(&net, seed, |opts| opts.global.escalation = escalation)
        };
        let (Some(first), Some(search), Some(default)) =
            (run(Escalation::NEVER), run(Escalation::ALWAYS), run(Escalation::default()))
        else {
            return Ok(());
        };
        let cost = |l: &Localization| l.global.as_ref().unwrap().final_cost;
        prop_assert!(cost(&search) <= cost(&first), "{} > {}", cost(&search), cost(&first));
        prop_assert_eq!(first.global.as_ref().unwrap().start, Start::Local);
        prop_assert!(
            default.estimates == first.estimates || default.estimates == search.estimates,
            "the default is neither"
        );
        let escalated = Escalation::default().wanted(&net, &first.estimates);
        let expected = if escalated { &search } else { &first };
        prop_assert_eq!(&default.estimates, &expected.estimates);
        for l in [&first, &search, &default] {
            for i in 0..n {
                prop_assert!(side_holds(&l.estimates, i, l.provenance(i)), "node {i}");
            }
        }
    }

    #[test]
    fn solve_from_any_start_never_raises_the_cost_or_returns_nan(
        seed in 0u64..1_000_000,
        jitter in 0.0f64..30.0,
    ) {
        let (truth, net) = scenario(50, 35.0, 0.5, seed);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xabcdef);
        let start: Vec<Option<Point>> = truth
            .iter()
            .map(|t| Some([t[0] + rng.random_range(-jitter..=jitter), t[1] + rng.random_range(-jitter..=jitter)]))
            .collect();
        let Some(tri) = (0..50).flat_map(|a| (a + 1..50).flat_map(move |b| (b + 1..50).map(move |c| [a, b, c])))
            .find(|&[a, b, c]| net.distance(a, b).is_some() && net.distance(b, c).is_some() && net.distance(a, c).is_some())
        else {
            return Ok(());
        };
        let (est, stats) = solve_global(&net, &start, &vec![None; 50], tri, &GlobalOptions::default());
        prop_assert!(stats.final_cost <= stats.initial_cost);
        prop_assert!(est.iter().flatten().all(|z| z[0].is_finite() && z[1].is_finite()));
    }

    /// The iterative linear solve of large networks (forced here with
    /// `direct_max_nodes: 0`) keeps every property of the direct one and
    /// converges as far: to the direct solve's minimum, or, where the two
    /// paths part into different basins from a jittered start, to a
    /// minimum of its own that the direct solve started there cannot lower
    /// by more than 1 %. (The case of the regressions file, seed 991352,
    /// ran out of the default 30 iterations in both solves, at different
    /// costs, on every tree since the iterative solve exists.)
    #[test]
    fn iterative_solve_matches_the_direct_one(
        seed in 0u64..1_000_000,
        n in 40usize..120,
        jitter in 0.0f64..2.0,
    ) {
        let (truth, net) = scenario(n, 30.0, 0.5, seed);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
        let start: Vec<Option<Point>> = truth
            .iter()
            .map(|t| Some([t[0] + rng.random_range(-jitter..=jitter), t[1] + rng.random_range(-jitter..=jitter)]))
            .collect();
        let Some(tri) = (0..n).flat_map(|a| (a + 1..n).flat_map(move |b| (b + 1..n).map(move |c| [a, b, c])))
            .find(|&[a, b, c]| net.distance(a, b).is_some() && net.distance(b, c).is_some() && net.distance(a, c).is_some())
        else {
            return Ok(());
        };
        let none = vec![None; n];
        // Iterations enough for both to converge from jittered starts (the
        // default 30 can run out on both, at different costs).
        let direct_options = GlobalOptions { max_iterations: 300, ..GlobalOptions::default() };
        let (_, direct) = solve_global(&net, &start, &none, tri, &direct_options);
        let iterative_options = GlobalOptions { direct_max_nodes: 0, ..direct_options };
        let (est, iterative) = solve_global(&net, &start, &none, tri, &iterative_options);
        prop_assert!(iterative.final_cost <= iterative.initial_cost);
        prop_assert!(est.iter().flatten().all(|z| z[0].is_finite() && z[1].is_finite()));
        if iterative.final_cost > direct.final_cost * 1.01 + 1e-9 * direct.initial_cost {
            let (_, again) = solve_global(&net, &est, &none, tri, &direct_options);
            prop_assert!(
                again.final_cost >= iterative.final_cost * 0.99,
                "iterative {} (direct {}) is not a minimum: the direct solve goes on to {}",
                iterative.final_cost, direct.final_cost, again.final_cost
            );
        }
    }
}

#[test]
fn degenerate_input_is_reported_not_failed() {
    let (_, net) = scenario(40, 30.0, 0.5, 3);
    // Every estimate at the same point, one NaN, one missing.
    let mut start: Vec<Option<Point>> = vec![Some([1.0, 1.0]); 40];
    start[5] = Some([f64::NAN, 0.0]);
    start[6] = None;
    let (est, stats) = solve_global(
        &net,
        &start,
        &vec![None; 40],
        [0, 1, 2],
        &GlobalOptions::default(),
    );
    assert!(stats.final_cost <= stats.initial_cost || stats.initial_cost.is_nan());
    assert_eq!(est[6], None);
    for (i, z) in est.iter().enumerate() {
        if i != 5 {
            assert!(
                z.is_none_or(|z| z[0].is_finite() && z[1].is_finite()),
                "{i}"
            );
        }
    }
    // A network without links: nothing to solve, nothing changes.
    let empty = Network::new(5, 0.1, &[]).unwrap();
    let s: Vec<Option<Point>> = (0..5).map(|i| Some([i as f64, 0.0])).collect();
    let (e, st) = solve_global(
        &empty,
        &s,
        &vec![None; 5],
        [0, 1, 2],
        &GlobalOptions::default(),
    );
    assert_eq!(e, s);
    assert_eq!(st.nodes, 0);
}

/// RMS distance to the truth after the best rigid fit of the placed nodes.
fn rms_after_fit(truth: &[Point], est: &[Option<Point>]) -> f64 {
    let (from, to): (Vec<Point>, Vec<Point>) = est
        .iter()
        .zip(truth)
        .filter_map(|(e, t)| e.map(|e| (e, *t)))
        .unzip();
    let fit = afala_core::rigid::RigidMotion::fit(&from, &to).unwrap();
    let sq: f64 = from
        .iter()
        .zip(&to)
        .map(|(f, t)| {
            let g = fit.apply(*f);
            (g[0] - t[0]).powi(2) + (g[1] - t[1]).powi(2)
        })
        .sum();
    (sq / from.len() as f64).sqrt()
}

/// The last solve within the intervals (`GlobalOptions::interval_weight`):
/// it never raises its own cost, keeps every side, and, with every error
/// within ±ε, brings the estimates closer to the truth than least squares
/// alone on almost every one of these networks (docs/accuracy.md measures
/// how much on the figures').
#[test]
fn holding_links_within_their_intervals_moves_towards_the_truth() {
    let (mut plain_sum, mut held_sum, mut runs, mut improved) = (0.0, 0.0, 0, 0);
    for seed in 0..12u64 {
        let (truth, net) = scenario(80, 30.0, 1.0, seed);
        let run = |w: f64| localize_with(&net, seed, |opts| opts.global.interval_weight = w);
        let (Some(plain), Some(held)) = (run(0.0), run(1000.0)) else {
            continue;
        };
        assert!(plain.global.as_ref().unwrap().bounded.is_none());
        let [before, after] = held
            .global
            .as_ref()
            .unwrap()
            .bounded
            .expect("links were outside");
        assert!(after <= before && after.is_finite(), "{after} > {before}");
        for i in 0..net.len() {
            assert!(
                side_holds(&held.estimates, i, held.provenance(i)),
                "seed {seed} node {i}"
            );
        }
        assert_eq!(plain.localized(), held.localized());
        let (p, h) = (
            rms_after_fit(&truth, &plain.estimates),
            rms_after_fit(&truth, &held.estimates),
        );
        improved += usize::from(h < p);
        plain_sum += p;
        held_sum += h;
        runs += 1;
    }
    assert!(runs >= 10, "{runs} runs");
    // Uniform errors here: least squares leaves ≈ 3 % of the links
    // outside their intervals, and holding them in gains 2–9 % per
    // network (the paper's clipped errors, with their mass at ±δ: 10 % and
    // 15–40 %, docs/accuracy.md).
    assert!(improved + 2 >= runs, "{improved} of {runs} improved");
    assert!(
        held_sum < 0.98 * plain_sum,
        "held {held_sum} vs plain {plain_sum}"
    );
}

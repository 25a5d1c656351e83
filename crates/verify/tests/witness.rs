//! (c) Witness search: wherever `Exact` decides a side, no real
//! configuration (one p on S, every distance within ±ε, the q–i
//! constraint) puts i on the side it excluded. Finding one is a failure.
//!
//! The search is checked to have teeth: it finds the truth's side for
//! truth-derived configurations, and it refutes the paper's sampled test on
//! a known case.

mod common;

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::{LocalConfig, ThirdConstraint, Verdict};
use afala_geom::Side;
use afala_verify::cases::cases_div;
use afala_verify::witness::{SearchOptions, max_qi, min_qi, search};
use common::{free_config, tangent_config, truth_case};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn excluded_side(v: Verdict) -> Option<Side> {
    match v {
        Verdict::Opposite => Some(Side::Upper),
        Verdict::Same => Some(Side::Lower),
        _ => None,
    }
}

fn no_witness(cfg: &LocalConfig, seed: u64) -> Result<(), TestCaseError> {
    let d = Exact::default()
        .decide(cfg)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    if let Some(side) = excluded_side(d.verdict) {
        let opts = SearchOptions {
            seed,
            ..SearchOptions::default()
        };
        if let Some(w) = search(cfg, side, &opts) {
            return Err(TestCaseError::fail(format!(
                "Exact said {:?} but a witness exists on the excluded side: {w:?}, distances {:?}, cfg {cfg:?}, bounds {:?}",
                d.verdict,
                w.distances(),
                d
            )));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases_div(400, 2), ..ProptestConfig::default() })]

    #[test]
    fn no_witness_against_exact_from_truth(c in truth_case(), seed in any::<u64>()) {
        no_witness(&c.config().unwrap(), seed)?;
    }

    #[test]
    fn no_witness_against_exact_free(cfg in free_config(), seed in any::<u64>()) {
        no_witness(&cfg, seed)?;
    }
}

/// The sharpest form of the witness test: optimise |q − i| itself over
/// real configurations on each side and compare the extremes with the
/// certified bounds. A real maximum above `max` (or minimum below `min`)
/// would let a constraint placed just past the bound exclude a side that
/// holds a truth.
fn extremes_within_bounds(cfg: &LocalConfig, seed: u64) -> Result<(), TestCaseError> {
    let d = Exact::default()
        .decide(cfg)
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
    let opts = SearchOptions {
        seed,
        ..SearchOptions::default()
    };
    for (side, bounds) in [(Side::Upper, d.same), (Side::Lower, d.opposite)] {
        let hi = max_qi(cfg, side, &opts);
        let lo = min_qi(cfg, side, &opts);
        match bounds {
            None => {
                // Reported empty (or R_q empty): no real configuration may exist.
                prop_assert!(
                    hi.is_none(),
                    "{side:?} reported empty but {:?} exists; cfg {cfg:?}",
                    hi
                );
            }
            Some(b) => {
                if let Some((m, w)) = hi {
                    prop_assert!(
                        m <= b.max,
                        "{side:?}: real |q−i| = {m} > certified max {}: {w:?}; cfg {cfg:?}",
                        b.max
                    );
                }
                if let Some((m, w)) = lo {
                    prop_assert!(
                        m >= b.min,
                        "{side:?}: real |q−i| = {m} < certified min {}: {w:?}; cfg {cfg:?}",
                        b.min
                    );
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases_div(300, 3), ..ProptestConfig::default() })]

    #[test]
    fn real_extremes_within_bounds_from_truth(c in truth_case(), seed in any::<u64>()) {
        extremes_within_bounds(&c.config().unwrap(), seed)?;
    }

    #[test]
    fn real_extremes_within_bounds_free(cfg in free_config(), seed in any::<u64>()) {
        extremes_within_bounds(&cfg, seed)?;
    }
}

/// The search has teeth: on truth-derived configurations it finds a
/// witness on the truth's own side (the truth is one) nearly always.
#[test]
fn search_finds_the_true_side() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let (mut tried, mut found) = (0, 0);
    while tried < 300 {
        let eps = 10f64.powf(rng.random_range(-2.0..0.3));
        let op = rng.random_range(8.0..30.0);
        let q = [
            rng.random_range(-5.0..op + 5.0),
            rng.random_range(2.0..25.0),
        ];
        let mut i = [
            rng.random_range(-5.0..op + 5.0),
            rng.random_range(2.0..25.0),
        ];
        let below = rng.random_bool(0.5);
        if below {
            i[1] = -i[1];
        }
        let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let mut m = |v: f64| (v + rng.random_range(-1.0..=1.0) * eps).abs();
        let (o, p) = ([0.0, 0.0], [op, 0.0]);
        let Ok(cfg) = LocalConfig::new(
            eps,
            m(op),
            m(d(o, q)),
            m(d(p, q)),
            m(d(o, i)),
            m(d(p, i)),
            ThirdConstraint::qi(m(d(q, i))),
        ) else {
            continue;
        };
        tried += 1;
        let side = if below { Side::Lower } else { Side::Upper };
        if search(&cfg, side, &SearchOptions::default()).is_some() {
            found += 1;
        }
    }
    assert!(
        found * 100 >= tried * 97,
        "found the true side in {found} of {tried}"
    );
}

/// The search refutes the paper's sampled test on the case of
/// crates/verify/tests/grid.rs (`grid_is_not_certified`).
#[test]
fn search_refutes_grid_on_the_known_case() {
    let cfg = LocalConfig::new(
        1.0,
        23.44030739910593,
        29.562281714345797,
        26.857721248936706,
        32.1452381052251,
        23.1981813753661,
        ThirdConstraint::RangeLower(13.1),
    )
    .unwrap();
    assert_eq!(Grid.decide(&cfg).unwrap().verdict, Verdict::Opposite);
    let w = search(&cfg, Side::Upper, &SearchOptions::default()).expect("a same-side witness");
    assert!(w.verify(&cfg, Side::Upper, 0.0));
    assert!(w.i[1] > 0.0 && w.q[1] > 0.0);
    // Exact does not claim that side.
    assert_ne!(
        Exact::default().decide(&cfg).unwrap().verdict,
        Verdict::Opposite
    );
}

proptest! {
    // Thin regions: the search often fails to find any real configuration
    // and then spends its whole budget, so fewer cases.
    #![proptest_config(ProptestConfig { cases: cases_div(40, 8), ..ProptestConfig::default() })]

    #[test]
    fn real_extremes_within_bounds_near_tangency(cfg in tangent_config(), seed in any::<u64>()) {
        extremes_within_bounds(&cfg, seed)?;
        no_witness(&cfg, seed)?;
    }
}

//! Enclosure: every distance between points sampled inside the *exact*
//! regions (checked with the exact membership predicates) lies inside the
//! reported bounds, and every exact point lies inside the outer polygons.
//!
//! The property test runs [`DEFAULT_CASES`] cases; for long runs set
//! `AFALA_VERIFY_CASES` to a positive count (one setting drives every
//! suite). The seeded loops below always run their fixed counts.

use afala_geom::{Band, DistanceBounds, Region, Ring, Side, SweptRing, Tolerance};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

// The exact region in the frame, for sampling and membership: the test
// kit's one oracle.
use afala_testkit::exact::ExactRegion as Exact;

/// Cases of `bounds_enclose_exact_distances` when no variable is set.
const DEFAULT_CASES: u32 = 400;

/// The case count: `AFALA_VERIFY_CASES`, else [`DEFAULT_CASES`].
fn cases() -> u32 {
    afala_testkit::cases::cases(DEFAULT_CASES)
}

#[derive(Debug, Clone)]
struct Case {
    eps: f64,
    op: f64,
    q: (f64, f64),
    i: (f64, f64),
}

fn case() -> impl Strategy<Value = Case> {
    // ε log-uniform in [0.001, 5]; base 5–40; q, i at distance 0.5–45 from
    // o, sometimes nearly on line o–p, with measurement noise within ±ε.
    (
        -3.0f64..0.7,
        5.0f64..40.0,
        (0.0f64..std::f64::consts::PI, 0.5f64..45.0),
        (0.0f64..std::f64::consts::PI, 0.5f64..45.0),
        prop::bool::weighted(0.25),
        prop::bool::weighted(0.25),
        (
            -1.0f64..1.0,
            -1.0f64..1.0,
            -1.0f64..1.0,
            -1.0f64..1.0,
            -1.0f64..1.0,
        ),
    )
        .prop_filter_map(
            "op must exceed eps",
            |(le, op, q, i, q_flat, i_flat, noise)| {
                let eps = 10f64.powf(le);
                if op <= 2.0 * eps {
                    return None;
                }
                let angle = |(a, r): (f64, f64), flat: bool| {
                    let a = if flat { a * 1e-3 } else { a };
                    (r * a.cos(), r * a.sin())
                };
                let (qp, ip) = (angle(q, q_flat), angle(i, i_flat));
                let d = |p: (f64, f64), c: f64| (p.0 - c).hypot(p.1);
                let measured = |v: f64, n: f64| (v + n * eps).max(0.0);
                Some(Case {
                    eps,
                    op: measured(op, noise.0),
                    q: (measured(d(qp, 0.0), noise.1), measured(d(qp, op), noise.2)),
                    i: (measured(d(ip, 0.0), noise.3), measured(d(ip, op), noise.4)),
                })
            },
        )
        .prop_filter("frame needs op > eps", |c| c.op > c.eps)
}

fn exact(c: &Case, d: (f64, f64), side: Side) -> Exact {
    Exact {
        ring: Ring::new([0.0, 0.0], d.0, c.eps).unwrap(),
        swept: SweptRing::new(c.op - c.eps, c.op + c.eps, d.1, c.eps).unwrap(),
        side,
    }
}

/// Five asymmetric intervals (S and the distances of q and i to o and p),
/// each of its own width: the measurement intervals of a general input.
#[derive(Debug, Clone)]
struct IntervalCase {
    op: Band,
    q: (Band, Band),
    i: (Band, Band),
}

fn interval_case() -> impl Strategy<Value = IntervalCase> {
    // Per-measurement widths log-uniform in [0.001, 5]; the truth lies
    // anywhere inside each interval (ends included: reading long only,
    // short only, exact), and a width may be zero.
    let band = || {
        (
            -3.0f64..0.7,
            prop_oneof![Just(0.0), Just(1.0), 0.0f64..1.0],
            prop::bool::weighted(0.1),
        )
    };
    (
        5.0f64..40.0,
        (0.0f64..std::f64::consts::PI, 0.5f64..45.0),
        (0.0f64..std::f64::consts::PI, 0.5f64..45.0),
        prop::bool::weighted(0.25),
        (band(), band(), band(), band(), band()),
    )
        .prop_filter_map("S must stay off o", |(op, q, i, i_flat, widths)| {
            let angle = |(a, r): (f64, f64), flat: bool| {
                let a = if flat { a * 1e-3 } else { a };
                (r * a.cos(), r * a.sin())
            };
            let (qp, ip) = (angle(q, false), angle(i, i_flat));
            let d = |p: (f64, f64), c: f64| (p.0 - c).hypot(p.1);
            let around = |truth: f64, (lw, skew, exact): (f64, f64, bool)| {
                let w = if exact { 0.0 } else { 10f64.powf(lw) };
                Band::between((truth - skew * w).max(0.0), truth + (1.0 - skew) * w).unwrap()
            };
            let s = around(op, widths.0);
            (s.inner() > 0.0).then(|| IntervalCase {
                op: s,
                q: (around(d(qp, 0.0), widths.1), around(d(qp, op), widths.2)),
                i: (around(d(ip, 0.0), widths.3), around(d(ip, op), widths.4)),
            })
        })
}

fn exact_of_bands(s: Band, d: (Band, Band), side: Side) -> Exact {
    Exact {
        ring: Ring::with_band([0.0, 0.0], d.0).unwrap(),
        swept: SweptRing::over(s, d.1),
        side,
    }
}

fn region(e: &Exact) -> Region {
    Region::new(&e.ring, &e.swept, e.side, Tolerance::default()).unwrap()
}

fn samples(e: &Exact, n: usize, seed: u64) -> Vec<[f64; 2]> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n).filter_map(|_| e.sample(&mut rng)).collect()
}

fn check_pair(a: &Exact, b: &Exact, seed: u64) -> Result<(), TestCaseError> {
    let (ra, rb) = (region(a), region(b));
    let (sa, sb) = (samples(a, 150, seed), samples(b, 150, seed ^ 0x9e37));
    for (r, s) in [(&ra, &sa), (&rb, &sb)] {
        if r.is_empty() {
            prop_assert!(
                s.is_empty(),
                "region claimed empty but {:?} is inside",
                s[0]
            );
        }
        for &z in s {
            prop_assert!(
                r.contains(z),
                "exact point {z:?} outside the outer polygons"
            );
        }
    }
    match DistanceBounds::between(&ra, &rb) {
        None => prop_assert!(ra.is_empty() || rb.is_empty()),
        Some(bounds) => {
            prop_assert!(bounds.min <= bounds.max && bounds.min >= 0.0 && bounds.max.is_finite());
            for u in &sa {
                for v in &sb {
                    let d = (u[0] - v[0]).hypot(u[1] - v[1]);
                    prop_assert!(
                        bounds.contains(d),
                        "distance {d} between {u:?} and {v:?} outside {bounds:?}"
                    );
                }
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn bounds_enclose_exact_distances(c in case(), seed in any::<u64>()) {
        let q = exact(&c, c.q, Side::Upper);
        let i_same = exact(&c, c.i, Side::Upper);
        let i_opp = exact(&c, c.i, Side::Lower);
        check_pair(&q, &i_same, seed)?;
        check_pair(&q, &i_opp, seed.wrapping_add(1))?;
    }

    #[test]
    fn bounds_enclose_exact_distances_of_intervals(c in interval_case(), seed in any::<u64>()) {
        let q = exact_of_bands(c.op, c.q, Side::Upper);
        let i_same = exact_of_bands(c.op, c.i, Side::Upper);
        let i_opp = exact_of_bands(c.op, c.i, Side::Lower);
        check_pair(&q, &i_same, seed)?;
        check_pair(&q, &i_opp, seed.wrapping_add(1))?;
    }
}

/// A ring of a reading built directly (`Ring::new`) and from its band
/// (`Ring::with_band(Band::around)`, as core builds it) give the same
/// region bit for bit: uniform input is unchanged by the interval types.
#[test]
fn ring_constructors_agree_bit_for_bit() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..200 {
        let eps = 10f64.powf(rng.random_range(-3.0..0.5));
        let op = rng.random_range(5.0..40.0);
        let (d_o, d_p) = (rng.random_range(1.0..40.0), rng.random_range(1.0..40.0));
        let read = |d: f64| Band::around(d, eps).unwrap();
        let a = exact_of_bands(read(op), (read(d_o), read(d_p)), Side::Upper);
        let b = Exact {
            ring: Ring::new([0.0, 0.0], d_o, eps).unwrap(),
            swept: SweptRing::over(read(op), Band::around(d_p, eps).unwrap()),
            side: Side::Upper,
        };
        let (ra, rb) = (region(&a), region(&b));
        assert_eq!(ra.segments(), rb.segments());
        assert_eq!(ra.hull(), rb.hull());
    }
}

/// Near-empty: rings that barely meet (|d_o − d_p| ≈ op or d_o + d_p ≈ op),
/// where snapping could erase a thin sliver if the margins were wrong.
#[test]
fn near_tangent_regions_are_enclosed() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for k in 0..300 {
        let eps = 10f64.powf(rng.random_range(-3.0..0.5));
        let op = rng.random_range(5.0..40.0);
        let d_o = rng.random_range(1.0..op);
        // d_o + d_p = op + slack, slack within a few ε of tangency.
        let slack = rng.random_range(-2.5..0.5) * eps;
        let d_p = (op - d_o + slack).max(0.0);
        let c = Case {
            eps,
            op,
            q: (d_o, d_p),
            i: (d_o, d_p),
        };
        let a = exact(&c, c.q, Side::Upper);
        let b = exact(&c, c.i, Side::Lower);
        check_pair(&a, &b, k).unwrap();
    }
}

/// ε = 0: the regions are points; bounds still enclose them.
#[test]
fn zero_eps_encloses_points() {
    let c = Case {
        eps: 0.0,
        op: 20.0,
        q: (13.0, 11.0),
        i: (15.0, 9.0),
    };
    let a = exact(&c, c.q, Side::Upper);
    let b = exact(&c, c.i, Side::Lower);
    let (ra, rb) = (region(&a), region(&b));
    let bilaterate = |d: (f64, f64)| {
        let x = (d.0 * d.0 - d.1 * d.1 + 400.0) / 40.0;
        [x, (d.0 * d.0 - x * x).sqrt()]
    };
    let (pq, pi) = (bilaterate(c.q), bilaterate(c.i));
    let truth = (pq[0] - pi[0]).hypot(pq[1] + pi[1]);
    let bounds = DistanceBounds::between(&ra, &rb).unwrap();
    assert!(bounds.contains(truth), "{truth} outside {bounds:?}");
    assert!(bounds.max - bounds.min < 1e-6);
}

/// The window fallback (used when the overlay returns nothing for a region
/// that is not certainly empty) is a safety belt, not a code path that
/// feasible configurations should reach.
#[test]
fn feasible_regions_do_not_fall_back_to_the_window() {
    use afala_geom::Construction;
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut fallbacks = 0;
    let total = 2000;
    for _ in 0..total {
        let eps = 10f64.powf(rng.random_range(-3.0..0.7));
        let op: f64 = rng.random_range(5.0..40.0);
        let a: f64 = rng.random_range(0.0..std::f64::consts::PI);
        let r: f64 = rng.random_range(0.5..45.0);
        let z = (r * a.cos(), r * a.sin());
        let c = Case {
            eps,
            op,
            q: (z.0.hypot(z.1), (z.0 - op).hypot(z.1)),
            i: (1.0, 1.0),
        };
        if c.op <= c.eps {
            continue;
        }
        let reg = region(&exact(&c, c.q, Side::Upper));
        assert!(!reg.is_empty(), "a feasible region is never empty");
        if reg.construction() == Construction::WindowFallback {
            fallbacks += 1;
        }
    }
    assert_eq!(
        fallbacks, 0,
        "{fallbacks} of {total} feasible regions fell back to the window"
    );
}

//! Intervals as input: a reading `d` with bound ε and the interval
//! `[d − ε, d + ε]` are the same measurement, so every criterion answers
//! them alike, whichever fields are spelt which way; and an asymmetric
//! interval that holds the truth never lets `Exact` exclude the true side.

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::{LocalConfig, Measurement, ThirdConstraint, Verdict};
use proptest::prelude::*;

/// A configuration from a true layout: o at the origin, p on +x, q above,
/// i on either side; readings within ±ε of the truth.
#[derive(Debug, Clone)]
struct Case {
    eps: f64,
    truth: [f64; 6],
    noise: [f64; 6],
    theorem_2: bool,
    /// i lies on q's side of line o–p (y ≥ 0).
    i_upper: bool,
    /// Which of the six distances are spelt as intervals.
    as_interval: [bool; 6],
}

fn case() -> impl Strategy<Value = Case> {
    (
        -2.0f64..0.5,
        8.0f64..40.0,
        (0.2f64..3.0, 5.0f64..40.0),
        (-3.0f64..3.0, 5.0f64..40.0),
        prop::array::uniform6(-1.0f64..1.0),
        any::<bool>(),
        prop::array::uniform6(any::<bool>()),
    )
        .prop_map(
            |(le, op, (aq, rq), (ai, ri), noise, theorem_2, as_interval)| {
                let q = [rq * aq.cos(), rq * aq.sin()];
                let i = [ri * ai.cos(), ri * ai.sin()];
                let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
                let (o, p) = ([0.0, 0.0], [op, 0.0]);
                Case {
                    eps: 10f64.powf(le),
                    truth: [op, d(o, q), d(p, q), d(o, i), d(p, i), d(q, i)],
                    noise,
                    theorem_2,
                    i_upper: i[1] >= 0.0,
                    as_interval,
                }
            },
        )
}

impl Case {
    fn readings(&self) -> [f64; 6] {
        std::array::from_fn(|k| (self.truth[k] + self.noise[k] * self.eps).max(0.0))
    }

    /// The configuration with every distance a reading ± ε, and the same
    /// with the chosen distances as `[max(0, d − ε), d + ε]` (and no eps at
    /// all when every one is an interval).
    fn pair(&self) -> Option<(LocalConfig, LocalConfig)> {
        let r = self.readings();
        let third = |m: Measurement| {
            if self.theorem_2 {
                ThirdConstraint::Measured(m)
            } else {
                // A valid D_qi lies below the truth.
                ThirdConstraint::RangeLower(self.truth[5] - 2.0 * self.eps)
            }
        };
        let read =
            LocalConfig::new(self.eps, r[0], r[1], r[2], r[3], r[4], third(r[5].into())).ok()?;
        let m: [Measurement; 6] = std::array::from_fn(|k| {
            if self.as_interval[k] {
                Measurement::Interval([(r[k] - self.eps).max(0.0), r[k] + self.eps])
            } else {
                Measurement::Reading(r[k])
            }
        });
        let all = if self.theorem_2 { 6 } else { 5 };
        let eps = (!self.as_interval[..all].iter().all(|&b| b)).then_some(self.eps);
        let spelt =
            LocalConfig::from_measurements(eps, [m[0], m[1], m[2], m[3], m[4]], third(m[5]))
                .ok()?;
        Some((read, spelt))
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// `[d − ε, d + ε]` answers exactly as `d` with eps ε, for `Exact` and
    /// for `Grid`.
    #[test]
    fn a_reading_and_its_interval_get_one_verdict(c in case()) {
        let Some((read, spelt)) = c.pair() else { return Ok(()) };
        for criterion in [&Exact::default() as &dyn Criterion, &Grid] {
            let (a, b) = (criterion.decide(&read).unwrap(), criterion.decide(&spelt).unwrap());
            prop_assert_eq!(a.verdict, b.verdict, "{}: {:?} vs {:?}", criterion.name(), read, spelt);
        }
    }

    /// With every distance an asymmetric interval around the truth (each
    /// end up to its own width away), `Exact` never excludes the true side
    /// of i.
    #[test]
    fn asymmetric_intervals_never_exclude_the_truth(
        c in case(),
        below in prop::array::uniform6(0.0f64..1.0),
        above in prop::array::uniform6(0.0f64..1.0),
        widths in prop::array::uniform6(-2.5f64..0.7),
    ) {
        let m: [Measurement; 6] = std::array::from_fn(|k| {
            let w = 10f64.powf(widths[k]);
            Measurement::Interval([(c.truth[k] - below[k] * w).max(0.0), c.truth[k] + above[k] * w])
        });
        let third = if c.theorem_2 {
            ThirdConstraint::Measured(m[5])
        } else {
            ThirdConstraint::RangeLower(c.truth[5] * 0.9)
        };
        let Ok(cfg) = LocalConfig::from_measurements(None, [m[0], m[1], m[2], m[3], m[4]], third)
        else { return Ok(()) };
        let d = Exact::default().decide(&cfg).unwrap();
        // q is above line o–p (aq ∈ (0, π)); i's true side is recorded.
        let wrong = if c.i_upper { Verdict::Opposite } else { Verdict::Same };
        prop_assert!(d.verdict != wrong && d.verdict != Verdict::Inconsistent, "{cfg:?}: {d:?}");
    }
}

/// Networks whose edges carry their own asymmetric bounds (and some NLOS
/// links told their allowance): no localized node is flipped, no check is
/// inconsistent (every truth is inside its interval), and every provenance
/// re-checks and matches the network (the intervals it was decided from).
#[test]
fn per_edge_bounds_never_flip() {
    use afala_core::bi_boundary::BiBoundary;

    use afala_core::{InitialTriangle, TriangleChoice};
    use afala_verify::netgen::{ErrorModel, NetParams};
    let mut localized = 0;
    for (k, &(n, r, eps)) in [(80, 30.0, 0.2), (150, 25.0, 0.5), (150, 40.0, 1.0)]
        .iter()
        .enumerate()
    {
        for seed in 0..3u64 {
            let t = NetParams::in_square(n, 100.0, r, eps, ErrorModel::Uniform, seed)
                .generate()
                .unwrap();
            let net = t
                .with_edge_bounds(seed + 10 * k as u64, 0.15, 3.0 * eps)
                .unwrap();
            assert!(net.has_edge_bounds());
            let initial = InitialTriangle::Choose {
                choice: TriangleChoice::Special,
                seed,
                range: Some(r),
            };
            let Ok(result) =
                afala_estimate::localizer(Default::default()).localize_from(&net, initial)
            else {
                continue;
            };
            localized += result.localized();
            let flipped = afala_verify::flip::flips(&t.positions, &result.to_outcome());
            assert!(
                flipped.is_empty(),
                "n={n} eps={eps} seed={seed}: {flipped:?}"
            );
            assert_eq!(
                result.stats.inconsistent, 0,
                "every truth is in its interval"
            );
            let bb = BiBoundary::new(&net);
            for i in 0..n {
                if let Some(p) = result.provenance(i) {
                    assert!(p.matches_network(&net, &bb, i), "node {i}");
                    assert!(p.recheck().unwrap(), "node {i}");
                }
            }
        }
    }
    assert!(
        localized > 300,
        "the interval networks localize: {localized}"
    );
}

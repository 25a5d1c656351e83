//! The joint criterion never excludes the true side: random true
//! configurations (o, p, q, i and several w), every measurement within
//! its own band (readings ± ε and asymmetric intervals), pairs beyond the
//! range r given only the lower bound D ≤ their true distance.

use afala_core::criterion::{Joint, JointCache, JointNeighbor};
use afala_core::{LocalConfig, Measurement, ThirdConstraint, Verdict};
use afala_verify::joint_harness::TrueJoint;
use proptest::prelude::*;

/// One true configuration and its measurements.
#[derive(Debug, Clone)]
struct Case {
    cfg: LocalConfig,
    ws: Vec<JointNeighbor>,
    /// i truly on q's side.
    same: bool,
}

/// A measurement of the true distance `d`: a reading within ±ε (`u` in
/// [−1, 1] places it), or an interval holding d with ends up to 2ε away.
fn measure(d: f64, eps: f64, u: f64, v: f64, interval: bool) -> Measurement {
    if interval {
        Measurement::Interval([(d - eps * (1.0 + u)).max(0.0), d + eps * (1.0 + v)])
    } else {
        Measurement::Reading((d + eps * u).max(0.0))
    }
}

fn case() -> impl Strategy<Value = Case> {
    (
        10.0f64..25.0,
        0.01f64..2.5,
        15.0f64..30.0,
        prop::collection::vec((-10.0f64..30.0, -25.0f64..25.0), 3..8),
        prop::collection::vec((-1.0f64..=1.0, -1.0f64..=1.0, any::<bool>()), 40),
        0.0f64..0.9,
    )
        .prop_filter_map(
            "a usable configuration",
            |(op, eps, r, pts, errs, shrink)| {
                let pts: Vec<[f64; 2]> = pts.iter().map(|&(x, y)| [x, y]).collect();
                let (q, i) = (pts[0], pts[1]);
                if q[1] < 1.0 || i[1].abs() < 0.5 {
                    return None;
                }
                let mut k = 0;
                let mut m = |d: f64| {
                    let (u, v, iv) = errs[k % errs.len()];
                    k += 1;
                    measure(d, eps, u, v, iv)
                };
                // Linked within r, else the lower bound D = shrink · distance.
                let truth = TrueJoint {
                    op,
                    q,
                    i,
                    ws: &pts[2..],
                    r,
                };
                let (cfg, ws) = truth.measure(Some(eps), &mut m, &|d| d * (1.0 - shrink * 0.1));
                let cfg = cfg.ok()?;
                Some(Case {
                    cfg,
                    ws,
                    same: i[1] > 0.0,
                })
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn the_true_side_is_never_excluded(c in case()) {
        let d = Joint::default().decide(&c.cfg, &c.ws).unwrap();
        let wrong = if c.same { Verdict::Opposite } else { Verdict::Same };
        prop_assert_ne!(d.verdict, wrong, "{:?}", c);
        prop_assert_ne!(d.verdict, Verdict::Inconsistent, "{:?}", c);
    }
}

/// The cache changes nothing: decisions through one [`JointCache`] shared
/// by many checks (each set reused by another node, a later visit, the
/// neighbours in another order) equal the uncached ones, field for field.
#[test]
fn the_cache_gives_the_uncached_decisions() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = case();
    let joint = Joint::default();
    // Small, so that it also starts over while in use.
    let mut cache = JointCache::new(64);
    let (mut checks, mut decided) = (0, 0);
    for _ in 0..150 {
        let c = strategy.new_tree(&mut runner).unwrap().current();
        // Another node i against the same reference and neighbours (its
        // measurements to o and p exchanged), and the neighbours reversed.
        let other = LocalConfig {
            oi: c.cfg.pi,
            pi: c.cfg.oi,
            ..c.cfg
        };
        let reversed: Vec<JointNeighbor> = c.ws.iter().rev().copied().collect();
        for (cfg, ws) in [
            (c.cfg, &c.ws),
            (other, &c.ws),
            (c.cfg, &reversed),
            (c.cfg, &c.ws),
        ] {
            let Ok(plain) = joint.decide(&cfg, ws) else {
                continue;
            };
            let cached = joint.decide_cached(&cfg, ws, &mut cache).unwrap();
            assert_eq!(plain, cached, "{cfg:?} {ws:?}");
            checks += 1;
            decided += usize::from(plain.verdict.is_decided());
        }
    }
    assert!(cache.hits() > 300, "only {} hits", cache.hits());
    assert!(
        checks > 400 && decided > 40,
        "{checks} checks, {decided} decided"
    );
}

/// The property above is not vacuous: on such configurations the joint
/// test does decide sides.
#[test]
fn the_joint_test_decides_some() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let strategy = case();
    let mut decided = 0;
    for _ in 0..200 {
        let c = strategy.new_tree(&mut runner).unwrap().current();
        let d = Joint::default().decide(&c.cfg, &c.ws).unwrap();
        if d.verdict.is_decided() {
            decided += 1;
        }
    }
    assert!(decided > 20, "only {decided} of 200 decided");
}

/// A neighbour's invalid value is an error naming it, never a verdict: a
/// NaN D once emptied its cut and excluded a side (fuzz finding 9).
#[test]
fn a_neighbours_bad_value_is_an_error_naming_it() {
    let cfg = LocalConfig::new(
        0.1,
        20.0,
        15.6,
        15.6,
        15.2,
        8.5,
        ThirdConstraint::RangeLower(4.0),
    )
    .unwrap();
    let good = JointNeighbor {
        ow: 9.8.into(),
        pw: 18.4.into(),
        qw: ThirdConstraint::qi(6.7),
        wi: ThirdConstraint::qi(10.4),
    };
    assert!(Joint::default().decide(&cfg, &[good]).is_ok());
    let bad = [
        (
            JointNeighbor {
                wi: ThirdConstraint::RangeLower(f64::NAN),
                ..good
            },
            "wi",
        ),
        (
            JointNeighbor {
                qw: ThirdConstraint::qi(f64::INFINITY),
                ..good
            },
            "qw",
        ),
        (
            JointNeighbor {
                ow: Measurement::Interval([3.0, 2.0]),
                ..good
            },
            "ow",
        ),
        (
            JointNeighbor {
                pw: (-1.0).into(),
                ..good
            },
            "pw",
        ),
    ];
    for (w, name) in bad {
        match Joint::default().decide(&cfg, &[good, w]) {
            Err(afala_core::ConfigError::Neighbor {
                index: 1, field, ..
            }) => {
                assert_eq!(field, name)
            }
            other => panic!("{name}: {other:?}"),
        }
    }
    let no_eps = LocalConfig::from_measurements(
        None,
        [
            [19.9, 20.1],
            [15.5, 15.7],
            [15.5, 15.7],
            [15.1, 15.3],
            [8.4, 8.6],
        ]
        .map(Measurement::Interval),
        ThirdConstraint::RangeLower(4.0),
    )
    .unwrap();
    let msg = Joint::default()
        .decide(&no_eps, &[good])
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("joint neighbour 0") && msg.contains("eps"),
        "{msg}"
    );
}

/// Fuzz finding 10: q and i measured alike (q = i) with ε = 6·10⁻⁵, so
/// R_i is cut by R_q within 10⁻⁴. The dilation polygon built from the meets
/// of nearly parallel support lines had an edge a few ulps long pointing
/// anywhere, which cut R_i away: Inconsistent on valid measurements.
#[test]
fn a_region_within_a_tiny_reach_of_itself_is_kept() {
    use Measurement::Reading;
    let cfg = LocalConfig::from_measurements(
        Some(6.103515625e-5),
        [
            Reading(17.99993896484375),
            Reading(45.253391892850786),
            Reading(34.92715125207545),
            Reading(45.253391892850786),
            Reading(34.92715125207545),
        ],
        ThirdConstraint::qi(3.997050225734711e-5),
    )
    .unwrap();
    let d = Joint::default().decide(&cfg, &[]).unwrap();
    assert_eq!(d.verdict, Verdict::Same);
}

//! The propagation criterion never excludes the true side: random true
//! configurations (o, p, q, i and a patch of further nodes, each linked
//! to o or p), every measurement within its band (readings ± ε and
//! asymmetric intervals), pairs beyond the range r given only a lower
//! bound D ≤ their true distance. And it decides configurations the
//! single test cannot.

use afala_core::criterion::{Criterion, Exact, Patch, PatchLink, PatchNode, Propagation};
use afala_core::point::dist;
use afala_core::{LocalConfig, Measurement, ThirdConstraint, Verdict};

/// SplitMix64: a seeded stream of uniforms in [0, 1).
struct Stream(u64);

impl Stream {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn within(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

/// A measurement of the true distance `d`: a reading within ±ε, or an
/// interval holding d with ends up to 2ε away.
fn measure(d: f64, eps: f64, s: &mut Stream) -> Measurement {
    let (u, v) = (s.within(-1.0, 1.0), s.within(-1.0, 1.0));
    if s.next() < 0.3 {
        Measurement::Interval([(d - eps * (1.0 + u)).max(0.0), d + eps * (1.0 + v)])
    } else {
        Measurement::Reading((d + eps * u).max(0.0))
    }
}

/// One random configuration: the configuration, the patch, and whether
/// i is truly on q's side; `None` when unusable.
fn case(s: &mut Stream) -> Option<(LocalConfig, Patch, bool)> {
    let (op, eps, r) = (
        s.within(8.0, 22.0),
        s.within(0.05, 2.5),
        s.within(15.0, 30.0),
    );
    let (o, p) = ([0.0, 0.0], [op, 0.0]);
    let point = |s: &mut Stream| [s.within(-12.0, op + 12.0), s.within(-25.0, 25.0)];
    let (q, i) = (point(s), point(s));
    if q[1] < 1.0 || i[1].abs() < 0.5 {
        return None;
    }
    let others: Vec<[f64; 2]> = (0..s.within(2.0, 9.0) as usize)
        .map(|_| point(s))
        .filter(|w| dist(*w, o) < r || dist(*w, p) < r)
        .collect();
    // Absent links: a bound below the true distance (it is at least r).
    let shrink = s.within(0.0, 0.15);
    let pair = |a: [f64; 2], b: [f64; 2], s: &mut Stream| {
        let d = dist(a, b);
        if d < r {
            ThirdConstraint::Measured(measure(d, eps, s))
        } else {
            ThirdConstraint::RangeLower(d * (1.0 - shrink))
        }
    };
    let third = pair(q, i, s);
    let m = |a, b, s: &mut Stream| measure(dist(a, b), eps, s);
    let five = [m(o, p, s), m(o, q, s), m(p, q, s), m(o, i, s), m(p, i, s)];
    let cfg = LocalConfig::from_measurements(Some(eps), five, third).ok()?;
    let mut patch = Patch::default();
    for w in &others {
        let near = |x: [f64; 2], s: &mut Stream| (dist(*w, x) < r).then(|| m(*w, x, s));
        patch.nodes.push(PatchNode {
            o: near(o, s),
            p: near(p, s),
        });
    }
    let all: Vec<[f64; 2]> = [q, i].into_iter().chain(others.iter().copied()).collect();
    for a in 0..all.len() {
        for b in (a + 1).max(2)..all.len() {
            patch.links.push(PatchLink {
                a,
                b,
                reach: pair(all[a], all[b], s),
            });
        }
    }
    Some((cfg, patch, i[1] > 0.0))
}

#[test]
fn the_true_side_is_never_excluded_and_the_patch_decides_more() {
    let mut s = Stream(2026);
    let criterion = Propagation::default();
    let (mut cases, mut decided, mut beyond_single) = (0, 0, 0);
    while cases < 400 {
        let Some((cfg, patch, same)) = case(&mut s) else {
            continue;
        };
        cases += 1;
        let verdict = criterion.decide(&cfg, &patch).unwrap();
        let wrong = if same {
            Verdict::Opposite
        } else {
            Verdict::Same
        };
        assert_ne!(verdict, wrong, "{cfg:?} {patch:?}");
        assert_ne!(verdict, Verdict::Inconsistent, "{cfg:?} {patch:?}");
        if verdict != Verdict::Ambiguous {
            decided += 1;
            if Exact::default().decide(&cfg).unwrap().verdict == Verdict::Ambiguous {
                beyond_single += 1;
            }
        }
    }
    assert!(decided > 150, "decided {decided} of {cases}");
    assert!(
        beyond_single > 25,
        "beyond the single test: {beyond_single} of {decided}"
    );
}

#[test]
fn bad_patches_are_refused_with_typed_errors() {
    use afala_core::ConfigError;
    let cfg = LocalConfig::new(
        0.1,
        20.0,
        15.0,
        15.0,
        14.0,
        10.0,
        ThirdConstraint::RangeLower(4.0),
    )
    .unwrap();
    let decide = |patch: &Patch| Propagation::default().decide(&cfg, patch);
    let w = PatchNode {
        o: Some(12.0.into()),
        p: None,
    };
    let link = |a, b| PatchLink {
        a,
        b,
        reach: ThirdConstraint::qi(5.0),
    };
    let one = |links| Patch {
        nodes: vec![w],
        links,
    };
    assert!(matches!(
        decide(&one(vec![link(2, 2)])),
        Err(ConfigError::PatchLink { index: 0, .. })
    ));
    assert!(matches!(
        decide(&one(vec![link(1, 3)])),
        Err(ConfigError::PatchLink { .. })
    ));
    assert!(matches!(
        decide(&one(vec![link(0, 1)])),
        Err(ConfigError::PatchLink { .. })
    ));
    let unplaced = Patch {
        nodes: vec![PatchNode { o: None, p: None }],
        links: vec![],
    };
    assert!(matches!(
        decide(&unplaced),
        Err(ConfigError::PatchMemberUnplaced { index: 0 })
    ));
    let nan = Patch {
        nodes: vec![PatchNode {
            o: Some(f64::NAN.into()),
            p: None,
        }],
        links: vec![],
    };
    assert!(matches!(
        decide(&nan),
        Err(ConfigError::PatchMeasurement {
            index: 0,
            field: "o",
            ..
        })
    ));
    let negative = one(vec![PatchLink {
        a: 1,
        b: 2,
        reach: ThirdConstraint::RangeLower(-1.0),
    }]);
    assert!(matches!(
        decide(&negative),
        Err(ConfigError::PatchMeasurement { field: "reach", .. })
    ));
    // An empty patch is q and i alone: never more decided than the single test.
    let lone = decide(&Patch::default()).unwrap();
    assert!(lone == Verdict::Ambiguous || lone == Exact::default().decide(&cfg).unwrap().verdict);
}

//! Realistic ranging end to end: readings drawn from affine, NLOS and
//! 2.5-D models lie in the intervals the method is told, and afala never
//! flips a node on such networks.

use afala_core::Measurement;
use afala_core::altitude::horizontal_interval;
use afala_core::methods::TriangleChoice;
use afala_sim::instance::{Instance, InstanceConfig};
use afala_sim::methods::MethodKind;
use afala_sim::ranging::{AltitudeSpread, LosLaw, Ranging};
use afala_sim::scenario::Ranges;

fn uwb(spread: Option<f64>) -> Ranging {
    Ranging {
        law: LosLaw::Affine { a: 0.1, b: 0.01 },
        nlos_fraction: 0.1,
        nlos_bias: 1.0,
        altitude: spread.map(|spread| AltitudeSpread { spread, eps: 0.3 }),
    }
}

/// Every true horizontal distance lies in the interval its edge was told,
/// and every linked pair is within its 3-D range.
#[test]
fn told_intervals_hold_the_truth() {
    for (k, ranging) in [uwb(None), uwb(Some(10.0)), uwb(Some(25.0))]
        .into_iter()
        .enumerate()
    {
        let mut cfg = InstanceConfig::new(150, 25.0, 0.1);
        cfg.ranging = ranging;
        cfg.d_max = [0.0, 0.2, 0.0][k];
        let inst = Instance::generate(&cfg, 40 + k as u64).unwrap();
        assert!(inst.network.edge_count() > 300);
        for e in inst.network.edges() {
            let Some(Measurement::Interval([lo, hi])) = inst.network.measurement(e.a, e.b) else {
                panic!("an interval")
            };
            let g = inst.scenario.distance(e.a, e.b);
            assert!(lo <= g && g <= hi, "{k}: {e:?} g {g} [{lo}, {hi}]");
            if let Some(z) = &inst.heights {
                assert!(g.hypot(z[e.a] - z[e.b]) <= 25.0);
            }
        }
    }
}

/// The horizontal interval of a reading drawn within its bounds holds the
/// true horizontal distance (random truths, altitudes within bounds).
#[test]
fn horizontal_intervals_of_random_truths_hold() {
    use afala_core::altitude::Altitude;
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..50_000 {
        let g = 50.0 * next();
        let (za, zb) = (20.0 * next(), 20.0 * next());
        let (ea, eb) = (next(), next());
        let d = g.hypot(za - zb);
        let err = 0.3 * (2.0 * next() - 1.0);
        let read = (d + err).max(0.0);
        let a = Altitude {
            h: za + ea * (2.0 * next() - 1.0),
            eps: ea,
        };
        let b = Altitude {
            h: zb + eb * (2.0 * next() - 1.0),
            eps: eb,
        };
        let [lo, hi] = horizontal_interval([(read - 0.3).max(0.0), read + 0.3], a, b).unwrap();
        assert!(lo <= g && g <= hi);
    }
}

/// No flips on simulated affine/NLOS and 2.5-D networks, with common and
/// per-node ranges (Theorem 1 then uses the ranges, made horizontal).
#[test]
fn no_flips_on_realistic_networks() {
    let mut localized = 0;
    for seed in 0..12u64 {
        let mut cfg = InstanceConfig::new(120, 30.0, 0.1);
        cfg.ranging = uwb((seed % 3 != 0).then_some(10.0 + seed as f64));
        if seed % 2 == 1 {
            cfg.ranges = Ranges::Uniform {
                min: 20.0,
                max: 30.0,
            };
            cfg.tell_ranges = true;
        }
        let inst = Instance::generate(&cfg, seed).unwrap();
        let run = inst
            .run(MethodKind::Afala, TriangleChoice::Special, seed)
            .unwrap();
        assert_eq!(run.metrics.flips, 0, "seed {seed}");
        localized += run.metrics.localized;
        // The bound is absent with a reason, never a number, under NLOS.
        assert!(run.metrics.accuracy.crlb.is_none());
        assert!(run.metrics.accuracy.crlb_absent.is_some());
    }
    assert!(localized > 12 * 30, "{localized}");
}

/// Without NLOS and altitudes the affine model has a per-link variance and
/// a bound; the run is reproducible from its seed.
#[test]
fn affine_has_a_bound_and_runs_are_seeded() {
    let mut cfg = InstanceConfig::new(100, 30.0, 0.1);
    cfg.ranging = Ranging {
        law: LosLaw::Affine { a: 0.1, b: 0.01 },
        ..Ranging::default()
    };
    let inst = Instance::generate(&cfg, 3).unwrap();
    let again = Instance::generate(&cfg, 3).unwrap();
    assert_eq!(inst.network, again.network);
    let run = inst
        .run(MethodKind::Afala, TriangleChoice::Special, 3)
        .unwrap();
    assert_eq!(run.metrics.flips, 0);
    let acc = run.metrics.accuracy;
    assert!(acc.crlb.is_some(), "{:?}", acc.crlb_absent);
    // 0.1 + 0.01·d with d ≤ 30: the bound lies between the constant ones.
    let bound = acc.crlb.unwrap();
    let c = |eps: f64| {
        let mut cfg = InstanceConfig::new(100, 30.0, eps);
        cfg.e_max = Some(eps);
        let i = Instance::generate(&cfg, 3).unwrap();
        i.run(MethodKind::Afala, TriangleChoice::Special, 3)
            .unwrap()
            .metrics
            .accuracy
    };
    let (low, high) = (c(0.1), c(0.4));
    if let (Some(l), Some(h)) = (low.crlb, high.crlb) {
        assert!(l < bound * 1.5 && bound < h * 1.5, "{l} {bound} {h}");
    }
}

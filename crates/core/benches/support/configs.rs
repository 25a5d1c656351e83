//! The check benchmark's inputs, shared by `benches/check.rs` and
//! `profile_check` of afala-experiments (included by path), so the profile runs
//! exactly the configurations the benchmark times.

use afala_core::{LocalConfig, Measurement, ThirdConstraint};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Feasible configurations: true positions with distances 5–40, errors
/// uniform within ±ε, Theorem 2 for half, Theorem 1 for the other half.
pub fn configs(eps: f64, n: usize, seed: u64) -> Vec<LocalConfig> {
    spelt(eps, n, seed, false)
}

/// The same layouts with every distance an asymmetric interval of width 2ε
/// holding the truth (the truth anywhere in it), and no eps: the interval
/// form's cost against [`configs`] at equal widths.
#[allow(dead_code)] // used by the bench, not by the profile binary
pub fn interval_configs(eps: f64, n: usize, seed: u64) -> Vec<LocalConfig> {
    spelt(eps, n, seed, true)
}

fn spelt(eps: f64, n: usize, seed: u64, intervals: bool) -> Vec<LocalConfig> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let p = [rng.random_range(5.0..40.0), 0.0];
        let pt = |rng: &mut ChaCha8Rng| {
            let a: f64 = rng.random_range(0.1..3.0);
            let r: f64 = rng.random_range(5.0..40.0);
            [
                r * a.cos(),
                r * a.sin() * if rng.random_bool(0.5) { 1.0 } else { -1.0 },
            ]
        };
        let (mut q, i) = (pt(&mut rng), pt(&mut rng));
        q[1] = q[1].abs();
        let d = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let mut m = |v: f64| {
            if intervals {
                let lo = (v - rng.random_range(0.0..=2.0 * eps)).max(0.0);
                Measurement::Interval([lo, lo + 2.0 * eps])
            } else {
                Measurement::Reading((v + rng.random_range(-eps..=eps)).max(0.0))
            }
        };
        let (op, oq, pq, oi, pi, qi) = (
            m(p[0]),
            m(d(q, [0.0; 2])),
            m(d(q, p)),
            m(d(i, [0.0; 2])),
            m(d(i, p)),
            m(d(q, i)),
        );
        let third = if out.len() % 2 == 0 {
            ThirdConstraint::Measured(qi)
        } else {
            ThirdConstraint::RangeLower((d(q, i) - 2.0 * eps).max(0.0))
        };
        let eps = (!intervals).then_some(eps);
        if let Ok(c) = LocalConfig::from_measurements(eps, [op, oq, pq, oi, pi], third) {
            out.push(c);
        }
    }
    out
}

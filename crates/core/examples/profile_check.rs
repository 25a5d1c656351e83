//! Profiling driver for one side check: decides random feasible
//! configurations at the paper's scales (distances 5–40), drawn exactly as
//! in `benches/check.rs`, in a loop, for use under
//! `valgrind --tool=callgrind` or `perf`.
//!
//! `cargo run --release -p afala-core --example profile_check -- EPS [ROUNDS] [exact|grid]`

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::{LocalConfig, ThirdConstraint};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() {
    let mut args = std::env::args().skip(1);
    let eps: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0.2);
    let rounds: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(20);
    let criterion: Box<dyn Criterion> = match args.next().as_deref() {
        Some("grid") => Box::new(Grid),
        _ => Box::new(Exact::default()),
    };
    let inputs = configs(eps, 64, 42);
    let start = std::time::Instant::now();
    let mut decided = 0;
    for _ in 0..rounds {
        for c in &inputs {
            if criterion
                .decide(c)
                .map(|d| d.verdict.is_decided())
                .unwrap_or(false)
            {
                decided += 1;
            }
        }
    }
    let per = start.elapsed().as_secs_f64() / (rounds * inputs.len()) as f64;
    println!(
        "eps {eps}: {:.1} µs per check, {decided} decided",
        per * 1e6
    );
}

/// Feasible configurations, as in `benches/check.rs`: true positions with
/// distances 5–40, errors uniform within ±ε, Theorem 2 for half, Theorem 1
/// for the other half.
fn configs(eps: f64, n: usize, seed: u64) -> Vec<LocalConfig> {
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
        let mut m = |v: f64| (v + rng.random_range(-eps..=eps)).max(0.0);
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
        if let Ok(c) = LocalConfig::new(eps, op, oq, pq, oi, pi, third) {
            out.push(c);
        }
    }
    out
}

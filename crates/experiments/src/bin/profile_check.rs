//! Profiling driver for one side check: decides random feasible
//! configurations at the paper's scales (distances 5–40), drawn exactly as
//! in `benches/check.rs`, in a loop, for use under
//! `valgrind --tool=callgrind` or `perf`.
//!
//! `cargo run --release -p afala-experiments --bin profile_check -- EPS [ROUNDS] [exact|fine|coarse=F|grid]`
//!
//! `exact` is `Exact::default()`; `fine` the same without the coarse first
//! pass ([`Exact::coarse`] = `None`); `coarse=F` with the coarse tolerance
//! F·ε.

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_geom::Tolerance;

#[path = "../../../core/benches/support/configs.rs"]
mod support;
use support::configs;

fn main() {
    let mut args = std::env::args().skip(1);
    let eps: f64 = args.next().and_then(|a| a.parse().ok()).unwrap_or(0.2);
    let rounds: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(20);
    let criterion: Box<dyn Criterion> = match args.next().as_deref() {
        Some("grid") => Box::new(Grid),
        Some("fine") => Box::new(Exact {
            coarse: None,
            ..Exact::default()
        }),
        Some(c) if c.starts_with("coarse=") => {
            let f: f64 = c["coarse=".len()..].parse().expect("coarse=F");
            Box::new(Exact {
                coarse: Some(Tolerance::RelativeToEps(f)),
                ..Exact::default()
            })
        }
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

//! The search caps of the localizer against (practically) uncapped search:
//! localized fraction, checks and time per network, 20 networks per row.
//!
//! ```text
//! cargo run --release -p afala-core --example caps_effect
//! ```
//!
//! Uncapped search shows what the caps
//! ([`LocalizerOptions::max_checks_per_visit`] and friends) cost in coverage.

use std::time::Instant;

use afala_core::InitialTriangle;
use afala_core::localizer::{Localizer, LocalizerOptions};
use afala_verify::netgen::{ErrorModel, NetParams};

fn main() {
    let d = LocalizerOptions::default();
    let variants = [
        ("default", d),
        (
            "checks 6",
            LocalizerOptions {
                max_checks_per_visit: 6,
                ..d
            },
        ),
        (
            "checks 24",
            LocalizerOptions {
                max_checks_per_visit: 24,
                ..d
            },
        ),
        (
            "uncapped",
            LocalizerOptions {
                max_checks_per_visit: 1000,
                max_base_neighbors: 1000,
                max_sweeps: 1000,
                early_score: f64::INFINITY,
                ..d
            },
        ),
    ];
    let runs = 20u64;
    for (n, r, eps) in [
        (100, 20.0, 0.2),
        (100, 20.0, 1.0),
        (150, 20.0, 0.5),
        (100, 30.0, 2.0),
        (60, 25.0, 3.0),
        (100, 20.0, 2.0),
    ] {
        let mut line = format!("n={n} r={r} eps={eps}:");
        for (name, opts) in variants {
            let (mut frac, mut secs, mut checks) = (0.0, 0.0, 0u64);
            for seed in 0..runs {
                let t = NetParams::in_square(n, 100.0, r, eps, ErrorModel::ClippedNormal, seed)
                    .generate()
                    .expect("valid parameters");
                let t0 = Instant::now();
                let initial = InitialTriangle::special(Some(r)).with_seed(seed);
                let Ok(res) = Localizer::new(opts).localize(&t.network, initial) else {
                    continue;
                };
                secs += t0.elapsed().as_secs_f64();
                let flips = afala_verify::flip::flips(&t.positions, &res.to_outcome());
                assert!(flips.is_empty(), "{flips:?}");
                frac += res.fraction() / runs as f64;
                checks += res.stats.checks;
            }
            line += &format!(
                "  {name}: {frac:.4} ({checks} checks, {:.1} ms)",
                1e3 * secs / runs as f64
            );
        }
        println!("{line}");
    }
}

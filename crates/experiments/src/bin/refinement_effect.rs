//! Mean error with and without the localizer's refinement and polish:
//! 20 networks per row, errors N(0, ε²) clipped to ±ε, special triangle.
//! The error is the paper's: after the best rigid fit of the initial
//! triangle, over localized non-initial nodes.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin refinement_effect
//! ```

use afala_core::localizer::{LocalizerOptions, Refinement};
use afala_core::point::dist;
use afala_core::{InitialTriangle, Point};
use afala_sim::align::RigidMotion;
use afala_verify::netgen::{ErrorModel, NetParams};

fn main() {
    let d = LocalizerOptions::default();
    let variants = [
        (
            "plain",
            LocalizerOptions {
                refinement: Refinement::None,
                polish_passes: 0,
                ..d
            },
        ),
        (
            "refined",
            LocalizerOptions {
                polish_passes: 0,
                ..d
            },
        ),
        ("polish 2", d),
        (
            "polish 3",
            LocalizerOptions {
                polish_passes: 3,
                ..d
            },
        ),
    ];
    for (n, r, eps) in [
        (100, 30.0, 0.2),
        (100, 20.0, 0.2),
        (100, 30.0, 1.0),
        (150, 20.0, 0.5),
        (200, 30.0, 0.2),
        (100, 40.0, 2.0),
    ] {
        let mut sums = [(0.0, 0.0, 0usize); 4];
        for seed in 0..20 {
            let t = NetParams::in_square(n, 100.0, r, eps, ErrorModel::ClippedNormal, seed)
                .generate()
                .expect("valid parameters");
            for (k, (_, opts)) in variants.iter().enumerate() {
                let initial = InitialTriangle::special(Some(r)).with_seed(seed);
                let Ok(res) = afala_estimate::localizer(*opts).localize_from(&t.network, initial)
                else {
                    continue;
                };
                let tri = res.initial;
                let from: Vec<Point> = tri.iter().filter_map(|&v| res.estimates[v]).collect();
                let to: Vec<Point> = tri.iter().map(|&v| t.positions[v]).collect();
                let Some(fit) = RigidMotion::fit(&from, &to) else {
                    continue;
                };
                let errs: Vec<f64> = (0..n)
                    .filter(|v| !tri.contains(v))
                    .filter_map(|v| res.estimates[v].map(|z| dist(fit.apply(z), t.positions[v])))
                    .collect();
                if !errs.is_empty() {
                    sums[k].0 += errs.iter().sum::<f64>() / errs.len() as f64;
                    sums[k].1 += res.fraction();
                    sums[k].2 += 1;
                }
            }
        }
        let mut line = format!("n={n} r={r} eps={eps}:");
        for (k, (name, _)) in variants.iter().enumerate() {
            let (e, f, c) = sums[k];
            line += &format!("  {name} {:.3} (frac {:.3})", e / c as f64, f / c as f64);
        }
        println!("{line}  [{} runs]", sums[0].2);
    }
}

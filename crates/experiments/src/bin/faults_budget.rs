//! The fault budget and the suspects on networks with long outliers
//! (docs/faults.md, "Fault budget: measured"): 100 nodes uniform in
//! 100 × 100, clipped-normal errors δ = ε = 1, a fraction of the readings
//! made long by U[3, r/2], localized by `afala` at the default, with
//! `--faults 1` and with `--faults 2`. Prints per (r, rate, budget): flips,
//! localized fraction, time per network, and the suspects' precision and
//! recall against the injected outliers (both over all of them), and the
//! false suspects by the inconsistency that named them.
//!
//! `cargo run --release -p afala-experiments --bin faults_budget -- [SEEDS] [RATES] [BUDGETS]`
//! (default 20 seeds per cell, rates 0,0.01,0.05, budgets 0,1,2).

use std::collections::HashSet;
use std::time::Instant;

use afala_core::localizer::{LocalizerOptions, SuspectWhy};
use afala_core::network::Network;
use afala_core::{InitialTriangle, Point, TriangleChoice};
use afala_sim::faults::FaultModel;
use afala_verify::fault_harness::{Outliers, outlier_network};
use afala_verify::netgen::{ErrorModel, NetParams};

/// A network of `n` nodes in 100 × 100 with range `r`, and `rate` of its
/// readings made long by U[3, r/2]: the truth, the network, the outliers.
fn network(n: usize, r: f64, rate: f64, seed: u64) -> (Vec<Point>, Network, HashSet<[usize; 2]>) {
    let params = NetParams::in_square(n, 100.0, r, 1.0, ErrorModel::ClippedNormal, seed);
    let model = FaultModel {
        outlier_magnitude: [3.0, r / 2.0],
        ..FaultModel::default()
    };
    let net = outlier_network(&params, &model, Outliers::Rate(rate), seed).expect("valid network");
    (
        net.positions,
        net.network,
        net.outliers.into_iter().collect(),
    )
}

#[derive(Default)]
struct Cell {
    networks: usize,
    flips: usize,
    flipped_networks: usize,
    fraction: f64,
    seconds: f64,
    suspects: usize,
    true_suspects: usize,
    /// False suspects by why: beyond range, triangle, reference.
    false_by_why: [usize; 3],
    used_outliers: usize,
    found_used: usize,
}

fn main() {
    let arg = |k: usize| std::env::args().nth(k);
    let seeds: u64 = arg(1).and_then(|s| s.parse().ok()).unwrap_or(20);
    let list = |k: usize, default: &str| -> Vec<String> {
        arg(k)
            .unwrap_or_else(|| default.into())
            .split(',')
            .map(str::to_string)
            .collect()
    };
    let rates: Vec<f64> = list(2, "0,0.01,0.05")
        .iter()
        .map(|s| s.parse().expect("RATES: comma-separated fractions"))
        .collect();
    let budgets: Vec<u32> = list(3, "0,1,2")
        .iter()
        .map(|s| s.parse().expect("BUDGETS: comma-separated counts"))
        .collect();
    println!(
        "r\trate\tfaults\tnetworks\tflips\tflipped_nets\tfraction\tms_per_net\tsuspects\tprecision\trecall\tfalse_range\tfalse_triangle\tfalse_reference"
    );
    for r in [20.0, 30.0] {
        for &rate in &rates {
            for &faults in &budgets {
                let mut cell = Cell::default();
                for seed in 1..=seeds {
                    let (truth, net, bad) = network(100, r, rate, seed);
                    let options = LocalizerOptions {
                        faults,
                        ..LocalizerOptions::default()
                    };
                    let initial = InitialTriangle::Choose {
                        choice: TriangleChoice::Special,
                        seed,
                        range: Some(r),
                    };
                    let start = Instant::now();
                    let Ok(out) = afala_estimate::localizer(options).localize_from(&net, initial)
                    else {
                        continue;
                    };
                    cell.seconds += start.elapsed().as_secs_f64();
                    cell.networks += 1;
                    let flips = afala_verify::flip::flips(&truth, &out.to_outcome()).len();
                    cell.flips += flips;
                    cell.flipped_networks += usize::from(flips > 0);
                    cell.fraction += out.fraction();
                    let suspects: HashSet<[usize; 2]> =
                        out.suspects.iter().map(|s| [s.a, s.b]).collect();
                    cell.suspects += suspects.len();
                    cell.true_suspects += suspects.intersection(&bad).count();
                    for s in out.suspects.iter().filter(|s| !bad.contains(&[s.a, s.b])) {
                        cell.false_by_why[match s.why {
                            SuspectWhy::BeyondRange => 0,
                            SuspectWhy::TriangleInequality => 1,
                            SuspectWhy::InconsistentReference => 2,
                        }] += 1;
                    }
                    // Recall over every injected outlier: a run never
                    // reads a suspect once re-decided, so the readings its
                    // decisions used cannot measure it.
                    cell.used_outliers += bad.len();
                    cell.found_used += bad.intersection(&suspects).count();
                }
                let k = cell.networks.max(1) as f64;
                let ratio = |a: usize, b: usize| {
                    if b == 0 {
                        f64::NAN
                    } else {
                        a as f64 / b as f64
                    }
                };
                println!(
                    "{r}\t{rate}\t{faults}\t{}\t{}\t{}\t{:.3}\t{:.1}\t{}\t{:.2}\t{:.2}\t{}\t{}\t{}",
                    cell.networks,
                    cell.flips,
                    cell.flipped_networks,
                    cell.fraction / k,
                    1e3 * cell.seconds / k,
                    cell.suspects,
                    ratio(cell.true_suspects, cell.suspects),
                    ratio(cell.found_used, cell.used_outliers),
                    cell.false_by_why[0],
                    cell.false_by_why[1],
                    cell.false_by_why[2],
                );
            }
        }
    }
}

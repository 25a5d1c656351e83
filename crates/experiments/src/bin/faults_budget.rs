//! The fault budget and the suspects on networks with long outliers
//! (docs/faults.md, "Fault budget: measured"): 100 nodes uniform in
//! 100 × 100, clipped-normal errors δ = ε = 1, a fraction of the readings
//! made long by U[3, r/2], localized by `afala` at the default, with
//! `--faults 1` and with `--faults 2`. Prints per (r, rate, budget): flips,
//! localized fraction, time per network, and the suspects' precision and
//! recall against the injected outliers (recall over the outliers some
//! decision read, precision over all suspects).
//!
//! `cargo run --release -p afala-experiments --bin faults_budget -- [SEEDS]`
//! (default 20 seeds per cell).

use std::collections::HashSet;
use std::time::Instant;

use afala_core::localizer::LocalizerOptions;
use afala_core::network::{Edge, Network};
use afala_core::{InitialTriangle, Point, TriangleChoice};
use afala_verify::netgen::{ErrorModel, NetParams};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A network of `n` nodes in 100 × 100 with range `r`, and `rate` of its
/// readings made long by U[3, r/2]: the truth, the network, the outliers.
fn outlier_network(
    n: usize,
    r: f64,
    rate: f64,
    seed: u64,
) -> (Vec<Point>, Network, HashSet<[usize; 2]>) {
    let t = NetParams::in_square(n, 100.0, r, 1.0, ErrorModel::ClippedNormal, seed)
        .generate()
        .expect("valid parameters");
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xFA17);
    let mut bad = HashSet::new();
    let edges: Vec<Edge> = t
        .network
        .edges()
        .map(|mut e| {
            if rng.random_bool(rate) {
                e.distance += rng.random_range(3.0..=r / 2.0);
                bad.insert([e.a.min(e.b), e.a.max(e.b)]);
            }
            e
        })
        .collect();
    let net = Network::new(n, 1.0, &edges).expect("valid network");
    (t.positions, net, bad)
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
    used_outliers: usize,
    found_used: usize,
}

fn main() {
    let seeds: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    println!(
        "r\trate\tfaults\tnetworks\tflips\tflipped_nets\tfraction\tms_per_net\tsuspects\tprecision\trecall"
    );
    for r in [20.0, 30.0] {
        for rate in [0.0, 0.01, 0.05] {
            for faults in [0u32, 1, 2] {
                let mut cell = Cell::default();
                for seed in 1..=seeds {
                    let (truth, net, bad) = outlier_network(100, r, rate, seed);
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
                    "{r}\t{rate}\t{faults}\t{}\t{}\t{}\t{:.3}\t{:.1}\t{}\t{:.2}\t{:.2}",
                    cell.networks,
                    cell.flips,
                    cell.flipped_networks,
                    cell.fraction / k,
                    1e3 * cell.seconds / k,
                    cell.suspects,
                    ratio(cell.true_suspects, cell.suspects),
                    ratio(cell.found_used, cell.used_outliers),
                );
            }
        }
    }
}

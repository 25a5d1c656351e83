//! Per-check cost on the checks the localizer actually makes: runs `afala`
//! on one simulated network while recording every local configuration it
//! hands to the certified criterion, then times the exact criterion and
//! the paper's grid test on exactly those configurations, side by side
//! (alternating rounds, so both see the same machine load).
//!
//! ```text
//! cargo run --release -p afala-experiments --bin check_workload -- [NODES] [DELTA] [SEED] [ROUNDS]
//! ```
//! Defaults: 2,000 nodes at the density of n = 200, r = 30 in the 100 × 100
//! square (side 316.228), δ = 0.2, seed 1, 5 rounds. Prints how often a
//! reference (o, p, q) repeats (what a region cache of each size would
//! reuse), the median and mean time per check for each criterion, and
//! their ratio.

use std::cell::RefCell;
use std::time::Instant;

use afala_core::criterion::{Criterion, Exact, Grid};
use afala_core::localizer::LocalizerOptions;
use afala_core::methods::TriangleChoice;
use afala_core::{ConfigError, Decision, LocalConfig};
use afala_sim::instance::{Instance, InstanceConfig};

/// The exact criterion, remembering what it was asked.
struct Recording {
    inner: Exact,
    seen: RefCell<Vec<LocalConfig>>,
}

impl Criterion for Recording {
    type Cache = ();

    fn name(&self) -> &'static str {
        "exact"
    }

    fn decide(&self, cfg: &LocalConfig) -> Result<Decision, ConfigError> {
        self.seen.borrow_mut().push(*cfg);
        self.inner.decide(cfg)
    }
}

/// Time per call of `criterion` on each configuration (best of `rounds`
/// repetitions of a block of calls, to damp scheduler noise).
fn per_check(criterion: &dyn Criterion, cfgs: &[LocalConfig], rounds: usize) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; cfgs.len()];
    for _ in 0..rounds {
        for (k, cfg) in cfgs.iter().enumerate() {
            let start = Instant::now();
            let reps = 4;
            for _ in 0..reps {
                std::hint::black_box(criterion.decide(std::hint::black_box(cfg)).ok());
            }
            best[k] = best[k].min(start.elapsed().as_secs_f64() / reps as f64);
        }
    }
    best
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[s.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let nodes: usize = args.first().and_then(|a| a.parse().ok()).unwrap_or(2000);
    let delta: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(0.2);
    let seed: u64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1);
    let rounds: usize = args.get(3).and_then(|a| a.parse().ok()).unwrap_or(5);
    let mut config = InstanceConfig::new(nodes, 30.0, delta);
    // Hold the density of n = 200 in the 100 × 100 square.
    config.side = 100.0 * (nodes as f64 / 200.0).sqrt();
    let inst = Instance::generate(&config, seed).expect("instance");
    let recorder = Recording {
        inner: Exact::default(),
        seen: RefCell::new(Vec::new()),
    };
    let localizer = afala_estimate::with_criterion(recorder, LocalizerOptions::default());
    let result = localizer
        .localize_from(&inst.network, inst.initial(TriangleChoice::Special, seed))
        .expect("localization");
    let cfgs = localizer.criterion().seen.borrow().clone();
    println!(
        "n = {nodes}, δ = {delta}, seed {seed}: {} localized, {} criterion calls",
        result.localized(),
        cfgs.len()
    );
    let mut triples: Vec<[u64; 3]> = cfgs
        .iter()
        .map(|c| {
            [
                c.op.estimate().to_bits(),
                c.oq.estimate().to_bits(),
                c.pq.estimate().to_bits(),
            ]
        })
        .collect();
    triples.sort_unstable();
    triples.dedup();
    println!("distinct (o, p, q) references: {}", triples.len());
    for cap in [8usize, 32, 128, 1024] {
        let mut lru: Vec<[u64; 3]> = Vec::new();
        let mut hits = 0;
        for c in &cfgs {
            let k = [
                c.op.estimate().to_bits(),
                c.oq.estimate().to_bits(),
                c.pq.estimate().to_bits(),
            ];
            if let Some(pos) = lru.iter().position(|e| *e == k) {
                hits += 1;
                lru.remove(pos);
            } else if lru.len() == cap {
                lru.remove(0);
            }
            lru.push(k);
        }
        println!("LRU {cap}: {hits} hits");
    }
    let cached = afala_estimate::localizer(Default::default())
        .localize_from(&inst.network, inst.initial(TriangleChoice::Special, seed))
        .expect("localization");
    println!(
        "the localizer's own RegionCache (16 entries): {} reuses",
        cached.stats.reused_regions
    );
    let (exact, grid) = (Exact::default(), Grid);
    let mut te = Vec::new();
    let mut tg = Vec::new();
    // Alternate the two in blocks so that load changes hit both.
    for chunk in cfgs.chunks(64) {
        te.extend(per_check(&exact, chunk, rounds));
        tg.extend(per_check(&grid, chunk, rounds));
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    println!("| criterion | median per check | mean per check |");
    println!("|---|---|---|");
    println!(
        "| exact | {:.1} µs | {:.1} µs |",
        median(&te) * 1e6,
        mean(&te) * 1e6
    );
    println!(
        "| grid | {:.1} µs | {:.1} µs |",
        median(&tg) * 1e6,
        mean(&tg) * 1e6
    );
    println!(
        "grid / exact: {:.2} (medians), {:.2} (means)",
        median(&tg) / median(&te),
        mean(&tg) / mean(&te)
    );
}

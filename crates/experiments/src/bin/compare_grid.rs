//! Node-by-node comparison of `afala` (exact certified criterion) and
//! `afala-grid` (the paper's sampled criterion) on the instances of one of
//! the paper's sweeps: which nodes each localizes that the other does not,
//! and the grid's flips.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin compare_grid -- 6 100 1
//! ```
//! (figure, instances per point, base seed; the instances are those of
//! `afala sweep` with the same figure and seed).

use afala_core::methods::TriangleChoice;
use afala_sim::instance::Instance;
use afala_sim::methods::MethodKind;
use afala_sim::metrics::flipped_nodes;
use afala_sim::seed::instance_seed;
use afala_sim::sweep::{Figure, SweepSpec};
use rayon::prelude::*;

#[derive(Default, Clone, Copy)]
struct Tally {
    both: usize,
    only_exact: usize,
    only_grid: usize,
    grid_flips: usize,
    grid_flips_exact_localized: usize,
    exact_flips: usize,
    instances: usize,
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let fig: u32 = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(6);
    let instances: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(20);
    let base: u64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let spec = SweepSpec::paper(Figure::from_number(fig).expect("figure 5..8"));
    let triangles = spec.triangles.clone();
    println!(
        "| panel | x | triangle | both | only afala | only afala-grid | afala-grid flips | of which afala localized | afala flips |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut total = Tally::default();
    for point in &spec.points {
        for &t in &triangles {
            let tallies: Vec<Tally> = (0..instances)
                .into_par_iter()
                .map(|k| {
                    let seed = instance_seed(base, point.index as u64, k as u64);
                    let inst = Instance::generate(&point.config, seed).expect("instance");
                    let mut tally = Tally {
                        instances: 1,
                        ..Tally::default()
                    };
                    let (Ok(a), Ok(g)) = (
                        inst.run(MethodKind::Afala, t, seed),
                        inst.run(MethodKind::AfalaGrid, t, seed),
                    ) else {
                        return tally;
                    };
                    let truth = &inst.scenario.positions;
                    for i in 0..truth.len() {
                        if a.outcome.initial.contains(&i) {
                            continue;
                        }
                        match (
                            a.outcome.estimates[i].is_some(),
                            g.outcome.estimates[i].is_some(),
                        ) {
                            (true, true) => tally.both += 1,
                            (true, false) => tally.only_exact += 1,
                            (false, true) => tally.only_grid += 1,
                            _ => {}
                        }
                    }
                    let gf = flipped_nodes(truth, &inst.network, &g.outcome);
                    tally.grid_flips = gf.len();
                    tally.grid_flips_exact_localized = gf
                        .iter()
                        .filter(|&&i| a.outcome.estimates[i].is_some())
                        .count();
                    tally.exact_flips = flipped_nodes(truth, &inst.network, &a.outcome).len();
                    tally
                })
                .collect();
            let mut s = Tally::default();
            for x in tallies {
                s.both += x.both;
                s.only_exact += x.only_exact;
                s.only_grid += x.only_grid;
                s.grid_flips += x.grid_flips;
                s.grid_flips_exact_localized += x.grid_flips_exact_localized;
                s.exact_flips += x.exact_flips;
                s.instances += x.instances;
            }
            println!(
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                point.panel,
                point.x,
                if t == TriangleChoice::Special {
                    "special"
                } else {
                    "random"
                },
                s.both,
                s.only_exact,
                s.only_grid,
                s.grid_flips,
                s.grid_flips_exact_localized,
                s.exact_flips
            );
            total.both += s.both;
            total.only_exact += s.only_exact;
            total.only_grid += s.only_grid;
            total.grid_flips += s.grid_flips;
            total.grid_flips_exact_localized += s.grid_flips_exact_localized;
            total.exact_flips += s.exact_flips;
            total.instances += s.instances;
        }
    }
    println!(
        "| **all** | | | {} | {} | {} | {} | {} | {} |",
        total.both,
        total.only_exact,
        total.only_grid,
        total.grid_flips,
        total.grid_flips_exact_localized,
        total.exact_flips
    );
    eprintln!("{} instance runs", total.instances);
}

//! The global solve's two linear solvers side by side on one network: the
//! direct one (the whole normal matrix factored at every step) and the
//! iterative one (conjugate gradients preconditioned by a sparse
//! subgraph's factor, the default above `GlobalOptions::direct_max_nodes`).
//! Both start from the same `local` localization; the binary prints each
//! one's time, iterations, cost and RMS error after the rigid fit.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin global_linear_solve -- NODES RADIUS DELTA SIDE SEED [SOLVERS]
//! ```
//! SOLVERS (default `direct,iterative`) is a comma-separated list of
//! `direct`, `iterative` and `iterative-LINKS-TOLERANCE` (the iterative
//! solve with [`GlobalOptions::preconditioner_links`] = LINKS and
//! [`GlobalOptions::pcg_tolerance`] = TOLERANCE).
//! (docs/accuracy.md: the scaling network of 10⁵ nodes is
//! `100000 30 0.2 2236.068 1`.)

use std::time::Instant;

use afala_core::localizer::{LocalizerOptions, Refinement};
use afala_core::methods::{Outcome, TriangleChoice};
use afala_estimate::solve::global::{GlobalOptions, solve_global};
use afala_sim::accuracy::accuracy;
use afala_sim::instance::{Instance, InstanceConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let get = |k: usize, d: &str| a.get(k).cloned().unwrap_or_else(|| d.to_string());
    let (n, r, delta, side, seed): (usize, f64, f64, f64, u64) = (
        get(0, "10000").parse()?,
        get(1, "30").parse()?,
        get(2, "0.2").parse()?,
        get(3, "707.107").parse()?,
        get(4, "1").parse()?,
    );
    let config = InstanceConfig {
        side,
        ..InstanceConfig::new(n, r, delta)
    };
    let inst = Instance::generate(&config, seed)?;
    let truth = &inst.scenario.positions;
    let opts = LocalizerOptions {
        refinement: Refinement::Local,
        ..LocalizerOptions::default()
    };
    let started = Instant::now();
    let res = afala_estimate::localizer(opts)
        .localize_from(&inst.network, inst.initial(TriangleChoice::Special, seed))?;
    println!(
        "local localization: {} of {n} nodes in {:.2} s",
        res.localized(),
        started.elapsed().as_secs_f64()
    );
    let provenance: Vec<_> = (0..n).map(|i| res.provenance(i).cloned()).collect();
    let rms = |estimates: Vec<Option<[f64; 2]>>| {
        let out = Outcome {
            estimates,
            ..res.to_outcome()
        };
        accuracy(truth, &inst.network, &out, inst.variance(), r / 2.0, 0).rms_fit
    };
    println!(
        "  RMS after the fit: {:.4}",
        rms(res.estimates.clone()).unwrap_or(f64::NAN)
    );
    let solvers = get(5, "direct,iterative");
    for name in solvers.split(',') {
        let mut options = GlobalOptions::default();
        let parts: Vec<&str> = name.split('-').collect();
        match parts.as_slice() {
            ["direct"] => options.direct_max_nodes = usize::MAX,
            ["iterative"] => options.direct_max_nodes = 0,
            ["iterative", links, tolerance] => {
                options.direct_max_nodes = 0;
                options.preconditioner_links = links.parse()?;
                options.pcg_tolerance = tolerance.parse()?;
            }
            _ => return Err(format!("unknown solver {name}").into()),
        }
        let started = Instant::now();
        let (est, stats) = solve_global(
            &inst.network,
            &res.estimates,
            &provenance,
            res.initial,
            &options,
        );
        let secs = started.elapsed().as_secs_f64();
        println!(
            "{name}: {secs:.2} s, {} iterations ({} accepted), cost {:.3} -> {:.3}, factored entries {}, RMS after the fit {:.4}",
            stats.iterations,
            stats.accepted,
            stats.initial_cost,
            stats.final_cost,
            stats.matrix_len,
            rms(est).unwrap_or(f64::NAN)
        );
    }
    Ok(())
}

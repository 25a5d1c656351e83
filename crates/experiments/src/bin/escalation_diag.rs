//! What tells a first solve that needs the costlier search from one that
//! does not: for every Fig. 6 network (n = 100, the sweep's instances),
//! the links beyond their interval after the first solve (at slack 0, 0.5
//! and 1 half-widths, [`links_beyond_each`](afala_core::solve::consistency::links_beyond_each)), the cost over the links, and the
//! RMS/CRLB of the first solve and of the full search
//! ([`Escalation::Always`]). One line per network where the search moved
//! the ratio by more than 2 %, then a summary per point.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin escalation_diag -- INSTANCES [RADIUS]
//! ```
//!
//! Results: docs/accuracy.md ("When to search further").

use afala_core::localizer::LocalizerOptions;
use afala_core::methods::TriangleChoice;
use afala_core::solve::consistency::{link_cost, links_beyond_each};
use afala_estimate::solve::global::Escalation;
use afala_sim::accuracy::accuracy_with;
use afala_sim::instance::Instance;
use afala_sim::seed::instance_seed;
use afala_sim::sweep::{Figure, SweepSpec};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let instances: usize = a.first().map_or(Ok(20), |s| s.parse())?;
    let radius: Option<f64> = a.get(1).map(|s| s.parse()).transpose()?;
    let spec = SweepSpec::paper(Figure::Fig6);
    let never = LocalizerOptions {
        global: afala_estimate::solve::global::GlobalOptions {
            escalation: Escalation::NEVER,
            ..Default::default()
        },
        ..Default::default()
    };
    let always = LocalizerOptions {
        global: afala_estimate::solve::global::GlobalOptions {
            escalation: Escalation::ALWAYS,
            ..Default::default()
        },
        ..Default::default()
    };
    println!(
        "panel delta seed: beyond@0 beyond@0.5 beyond@1 links cost/links/eps2 ratio_first ratio_search"
    );
    for point in &spec.points {
        if radius.is_some_and(|r| r != point.config.radius()) {
            continue;
        }
        let (mut helped, mut nets) = (0, 0);
        for k in 0..instances {
            let seed = instance_seed(1, point.index as u64, k as u64);
            let inst = Instance::generate(&point.config, seed)?;
            let initial = inst.initial(TriangleChoice::Special, seed);
            let net = &inst.network;
            let ratio = |opts: LocalizerOptions| -> Option<(f64, Vec<Option<[f64; 2]>>)> {
                let res = afala_estimate::localizer(opts)
                    .localize_from(net, initial)
                    .ok()?;
                let out = res.to_outcome();
                let acc = accuracy_with(
                    &inst.scenario.positions,
                    net,
                    &out,
                    &inst.noise(),
                    point.config.radius() / 2.0,
                    usize::MAX,
                );
                Some((acc.ratio?, res.estimates))
            };
            let (Some((first, est)), Some((search, _))) = (ratio(never), ratio(always)) else {
                continue;
            };
            nets += 1;
            let [bare, near, far] = links_beyond_each(net, &est, [0.0, 0.5, 1.0]);
            let eps2 = net.eps().powi(2).max(f64::MIN_POSITIVE);
            let moved = (first - search).abs() > 0.02 * search;
            helped += usize::from(moved);
            if moved || near.beyond > 0 {
                println!(
                    "{}{} {} {seed}: {} {} {} {} {:.4} {first:.3} {search:.3}",
                    if moved { "" } else { "  (same) " },
                    point.panel,
                    point.config.delta,
                    bare.beyond,
                    near.beyond,
                    far.beyond,
                    bare.links,
                    link_cost(net, &est) / bare.links.max(1) as f64 / eps2,
                );
            }
        }
        println!(
            "# {} δ = {}: the search moved {helped} of {nets}",
            point.panel, point.config.delta
        );
    }
    Ok(())
}

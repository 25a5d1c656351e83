//! How far each network's accuracy is from what least squares can reach at
//! all: for every instance of one Fig. 6 panel, the RMS/CRLB of `afala`
//! (default: global solve) beside the RMS/CRLB of an *oracle*, the same
//! Levenberg–Marquardt solve over the same localized nodes and links started
//! from the truth (rigidly fitted to the estimates) with no side kept. The
//! oracle is the least-squares optimum nearest the truth; no start, order or
//! side rule can make a least-squares estimate better than it, so where the
//! oracle itself is above a target, the target is out of reach of the
//! estimator, not of the search (docs/accuracy.md).
//!
//! ```text
//! cargo run --release -p afala-experiments --bin oracle_ratio -- RADIUS [INSTANCES] [SEED]
//! ```
//!
//! Prints one line per δ of the panel: median and worst of both ratios,
//! the nodes more than r/2 off after the fit (summed over the networks),
//! and the networks where `afala` is more than 5 % above its oracle, with
//! both least-squares costs and the number of links whose residual exceeds
//! the error bound at each solution.

use afala_core::methods::{Outcome, Point, TriangleChoice};
use afala_core::solve::consistency::{link_cost, links_beyond};
use afala_estimate::solve::global::{GlobalOptions, solve_global};
use afala_sim::accuracy::accuracy;
use afala_sim::align::RigidMotion;
use afala_sim::instance::Instance;
use afala_sim::methods::MethodKind;
use afala_sim::seed::instance_seed;
use afala_sim::sweep::{Figure, SweepSpec};

/// The least-squares cost of `est` over the links between placed nodes,
/// and how many of those links are outside their measured interval
/// (positions no bounded-error truth can have, [`links_beyond`]).
fn cost_and_violations(inst: &Instance, est: &[Option<Point>]) -> (f64, usize) {
    let net = &inst.network;
    (link_cost(net, est), links_beyond(net, est, 0.0).beyond)
}

fn quantiles(mut v: Vec<f64>) -> (f64, f64) {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    (v[v.len() / 2], v[v.len() - 1])
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let radius: f64 = a.first().map_or(Ok(30.0), |s| s.parse())?;
    let instances: usize = a.get(1).map_or(Ok(100), |s| s.parse())?;
    let base: u64 = a.get(2).map_or(Ok(1), |s| s.parse())?;
    let spec = SweepSpec::paper(Figure::from_number(6).ok_or("figure 6")?);
    println!("r = {radius}: delta, afala median/worst, oracle median/worst, afala > 1.05 x oracle");
    for point in spec.points.iter().filter(|p| p.config.radius() == radius) {
        let (mut ours, mut oracle, mut behind) = (Vec::new(), Vec::new(), Vec::new());
        // Nodes more than r/2 off after the rigid fit, summed over networks.
        let (mut gross, mut gross_oracle) = (0, 0);
        for k in 0..instances {
            let seed = instance_seed(base, point.index as u64, k as u64);
            let inst = Instance::generate(&point.config, seed)?;
            let Ok(run) = inst.run(MethodKind::Afala, TriangleChoice::Special, seed) else {
                continue;
            };
            let Some(ratio) = run.metrics.accuracy.ratio else {
                continue;
            };
            let truth = &inst.scenario.positions;
            let est = &run.outcome.estimates;
            let ids: Vec<usize> = (0..truth.len()).filter(|&i| est[i].is_some()).collect();
            let from: Vec<Point> = ids.iter().map(|&i| truth[i]).collect();
            let to: Vec<Point> = ids.iter().filter_map(|&i| est[i]).collect();
            let fit = RigidMotion::fit(&from, &to).ok_or("fit")?;
            let start: Vec<Option<Point>> = est
                .iter()
                .zip(truth)
                .map(|(e, &t)| e.map(|_| fit.apply(t)))
                .collect();
            let no_sides = vec![None; truth.len()];
            let options = GlobalOptions {
                max_iterations: 200,
                ..GlobalOptions::default()
            };
            let (solved, _) = solve_global(
                &inst.network,
                &start,
                &no_sides,
                run.outcome.initial,
                &options,
            );
            let best = Outcome {
                estimates: solved,
                ..run.outcome.clone()
            };
            let acc = accuracy(
                truth,
                &inst.network,
                &best,
                inst.variance(),
                radius / 2.0,
                usize::MAX,
            );
            let Some(o) = acc.ratio else { continue };
            gross += run.metrics.accuracy.gross_fit;
            gross_oracle += acc.gross_fit;
            ours.push(ratio);
            oracle.push(o);
            if ratio > 1.05 * o {
                let (c_ours, v_ours) = cost_and_violations(&inst, est);
                let (c_oracle, v_oracle) = cost_and_violations(&inst, &best.estimates);
                behind.push(format!(
                    "{seed} ({ratio:.2} vs {o:.2}; cost {c_ours:.1} vs {c_oracle:.1}; \
                     links beyond the bound {v_ours} vs {v_oracle})"
                ));
            }
        }
        let ((om, ow), (bm, bw)) = (quantiles(ours.clone()), quantiles(oracle.clone()));
        println!(
            "delta {:<4} afala {om:.3} / {ow:.3}   oracle {bm:.3} / {bw:.3}   > r/2 {gross} vs {gross_oracle}   {} of {} behind{}{}",
            point.config.delta,
            behind.len(),
            ours.len(),
            if behind.is_empty() { "" } else { ": " },
            behind.join(", ")
        );
    }
    Ok(())
}

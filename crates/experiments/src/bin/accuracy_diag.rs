//! Why a network's estimates are far off: runs `afala` on one simulated
//! instance with each refinement and prints, for the global solve, its
//! statistics, the cost it reached against the cost of the same solve
//! started from the truth, and the nodes more than r/2 off after the rigid
//! fit with the conditioning of the bilateration that placed them.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin accuracy_diag -- NODES RADIUS DELTA SEED
//! ```

use afala_core::bilateration::local_coordinates;
use afala_core::localizer::{LocalizerOptions, Refinement};
use afala_core::methods::{Outcome, Point, TriangleChoice};
use afala_core::provenance::Theorem;
use afala_estimate::solve::global::{GlobalOptions, solve_global};
use afala_sim::accuracy::accuracy;
use afala_sim::align::RigidMotion;
use afala_sim::instance::{Instance, InstanceConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let get = |k: usize, d: &str| a.get(k).cloned().unwrap_or_else(|| d.to_string());
    let (n, r, delta, seed): (usize, f64, f64, u64) = (
        get(0, "100").parse()?,
        get(1, "20").parse()?,
        get(2, "1").parse()?,
        get(3, "5").parse()?,
    );
    let inst = Instance::generate(&InstanceConfig::new(n, r, delta), seed)?;
    let truth = &inst.scenario.positions;
    let initial = inst.initial(TriangleChoice::Special, seed);
    for mode in [Refinement::None, Refinement::Local, Refinement::Global] {
        let opts = LocalizerOptions {
            refinement: mode,
            ..LocalizerOptions::default()
        };
        let res = afala_estimate::localizer(opts).localize_from(&inst.network, initial)?;
        let out = res.to_outcome();
        let acc = accuracy(
            truth,
            &inst.network,
            &out,
            inst.variance(),
            r / 2.0,
            usize::MAX,
        );
        println!(
            "{mode:?}: localized {}, RMS fit {:.4}, CRLB {:.4}, ratio {:.3}, gross_fit {}",
            res.localized(),
            acc.rms_fit.unwrap_or(f64::NAN),
            acc.crlb.unwrap_or(f64::NAN),
            acc.ratio.unwrap_or(f64::NAN),
            acc.gross_fit
        );
        if mode != Refinement::Global {
            continue;
        }
        let g = res.global.clone().unwrap_or_default();
        println!(
            "  global: nodes {}, links {}, iterations {}, accepted {}, side halvings {}, cost {:.3} -> {:.3}, matrix {}",
            g.nodes,
            g.links,
            g.iterations,
            g.accepted,
            g.side_halvings,
            g.initial_cost,
            g.final_cost,
            g.matrix_len
        );
        // The same solve from the truth (in the estimates' frame): the
        // cost of the optimum near the truth.
        let ids: Vec<usize> = (0..n).filter(|&i| res.estimates[i].is_some()).collect();
        let from: Vec<Point> = ids.iter().map(|&i| truth[i]).collect();
        let to: Vec<Point> = ids.iter().filter_map(|&i| res.estimates[i]).collect();
        let fit = RigidMotion::fit(&from, &to).ok_or("fit")?;
        let start: Vec<Option<Point>> = (0..n)
            .map(|i| res.estimates[i].map(|_| fit.apply(truth[i])))
            .collect();
        let no_sides: Vec<_> = vec![None; n];
        let (_, gt) = solve_global(
            &inst.network,
            &start,
            &no_sides,
            res.initial,
            &GlobalOptions::default(),
        );
        println!(
            "  from the truth (sides not enforced): cost {:.3} -> {:.3}",
            gt.initial_cost, gt.final_cost
        );
        let (_, gn) = solve_global(
            &inst.network,
            &res.estimates,
            &no_sides,
            res.initial,
            &GlobalOptions {
                max_iterations: 200,
                ..GlobalOptions::default()
            },
        );
        println!(
            "  from the estimates, sides not enforced: cost {:.3} -> {:.3} ({} iterations)",
            gn.initial_cost, gn.final_cost, gn.iterations
        );
        let back = RigidMotion::fit(&to, &from).ok_or("fit")?;
        let mut far: Vec<(f64, usize)> = ids
            .iter()
            .map(|&i| {
                let z = back.apply(res.estimates[i].unwrap_or_default());
                ((z[0] - truth[i][0]).hypot(z[1] - truth[i][1]), i)
            })
            .filter(|&(e, _)| e > r / 2.0)
            .collect();
        far.sort_by(|a, b| b.0.total_cmp(&a.0));
        // The decisions of the patch (theorem 4): each unlocks the nodes
        // placed after it.
        for &i in &ids {
            if let Some(p) = res.provenance(i).filter(|p| p.theorem == Theorem::Four) {
                let z = back.apply(res.estimates[i].unwrap_or_default());
                let e = (z[0] - truth[i][0]).hypot(z[1] - truth[i][1]);
                println!(
                    "  patch: node {i} at step {}, ref {:?}, error {e:.2}",
                    p.step, p.reference
                );
            }
        }
        for &(e, i) in far.iter().take(12) {
            let Some(p) = res.provenance(i) else {
                println!("  node {i}: error {e:.2} (initial)");
                continue;
            };
            let c = &p.config;
            let (op, oi, pi) = (c.op.estimate(), c.oi.estimate(), c.pi.estimate());
            let (_, y) = local_coordinates(op, oi, pi);
            let sin = op * y / (oi * pi);
            // Links of i whose residual at the estimate exceeds the error
            // bound: a position no bounded-error truth can have.
            let eps = inst.network.eps();
            let zi = res.estimates[i].unwrap_or_default();
            let over: Vec<String> = inst
                .network
                .neighbors(i)
                .iter()
                .filter_map(|&(j, d)| {
                    let zj = res.estimates[j]?;
                    let r = (zi[0] - zj[0]).hypot(zi[1] - zj[1]) - d;
                    (r.abs() > eps).then(|| format!("{j}:{r:+.1}"))
                })
                .collect();
            println!(
                "  node {i}: error {e:.2}, step {}, theorem {:?}, ref {:?}, base {:.1}, sin at i {:.3}, degree {}, links beyond eps {eps}: [{}]",
                p.step,
                p.theorem,
                p.reference,
                op,
                sin,
                inst.network.neighbors(i).len(),
                over.join(" ")
            );
        }
        let _ = Outcome::clone(&out);
    }
    entry_points(&inst, seed)?;
    Ok(())
}

/// For bilateration only: the nodes whose own placement (in the frame of
/// their reference o, p) is worst, i.e. where the error enters.
#[allow(dead_code)]
pub fn entry_points(inst: &Instance, seed: u64) -> Result<(), Box<dyn std::error::Error>> {
    let truth = &inst.scenario.positions;
    let opts = LocalizerOptions {
        refinement: Refinement::None,
        ..LocalizerOptions::default()
    };
    let res = afala_estimate::localizer(opts)
        .localize_from(&inst.network, inst.initial(TriangleChoice::Special, seed))?;
    let mut rows = Vec::new();
    for i in 0..truth.len() {
        let Some(p) = res.provenance(i) else { continue };
        let [o, q, _] = p.reference;
        let (eo, ep, ei) = (
            res.estimates[o].unwrap(),
            res.estimates[q].unwrap(),
            res.estimates[i].unwrap(),
        );
        // Local frame: coordinates of i along and across o->p.
        let local = |a: Point, b: Point, c: Point| {
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let l = dx.hypot(dy);
            let (x, y) = (c[0] - a[0], c[1] - a[1]);
            ((x * dx + y * dy) / l, (-x * dy + y * dx) / l)
        };
        let (xe, ye) = local(eo, ep, ei);
        let (xt, yt) = local(truth[o], truth[q], truth[i]);
        let err = (xe - xt).hypot(ye.abs() - yt.abs());
        let c = &p.config;
        let (op, oi, pi) = (c.op.estimate(), c.oi.estimate(), c.pi.estimate());
        let (_, y) = local_coordinates(op, oi, pi);
        rows.push((
            err,
            i,
            p.step,
            op,
            oi,
            pi,
            y,
            (op - (truth[o][0] - truth[q][0]).hypot(truth[o][1] - truth[q][1])),
        ));
    }
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    for r in rows.iter().take(8) {
        println!(
            "  local error {:.2} node {} step {} op {:.2} oi {:.2} pi {:.2} y {:.2}",
            r.0, r.1, r.2, r.3, r.4, r.5, r.6
        );
    }
    Ok(())
}

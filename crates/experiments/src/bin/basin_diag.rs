//! Which nodes of one Fig. 6 network sit in another basin than the
//! least-squares optimum nearest the truth (the oracle of
//! `oracle_ratio.rs`): prints both costs, the certified sides the oracle
//! would break (none means the search, not the sides, is at fault), and
//! the nodes farthest from the oracle's positions after a rigid fit, with
//! their step, reference and placed neighbours (`+`: placed after it).
//!
//! ```text
//! cargo run --release -p afala-experiments --bin basin_diag -- RADIUS DELTA SEED
//! ```

use afala_core::estimate::side_holds;
use afala_core::methods::{Point, TriangleChoice};
use afala_estimate::solve::global::{GlobalOptions, solve_global};
use afala_sim::align::RigidMotion;
use afala_sim::instance::{Instance, InstanceConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: usize| a.get(k).ok_or("usage: basin_diag RADIUS DELTA SEED");
    let (r, delta, seed): (f64, f64, u64) = (arg(0)?.parse()?, arg(1)?.parse()?, arg(2)?.parse()?);
    let inst = Instance::generate(&InstanceConfig::new(100, r, delta), seed)?;
    let truth = &inst.scenario.positions;
    let n = truth.len();
    let initial = inst.initial(TriangleChoice::Special, seed);
    let res =
        afala_estimate::localizer(Default::default()).localize_from(&inst.network, initial)?;
    let est = &res.estimates;
    let ids: Vec<usize> = (0..n).filter(|&i| est[i].is_some()).collect();
    let placed: Vec<Point> = ids.iter().filter_map(|&i| est[i]).collect();
    let from: Vec<Point> = ids.iter().map(|&i| truth[i]).collect();
    let fit = RigidMotion::fit(&from, &placed).ok_or("fit")?;
    let start: Vec<Option<Point>> = (0..n)
        .map(|i| est[i].map(|_| fit.apply(truth[i])))
        .collect();
    let options = GlobalOptions {
        max_iterations: 200,
        ..GlobalOptions::default()
    };
    let free = vec![None; n];
    let (oracle, os) = solve_global(&inst.network, &start, &free, res.initial, &options);
    let broken: Vec<usize> = (0..n)
        .filter(|&i| !side_holds(&oracle, i, res.provenance(i)))
        .collect();
    let g = res.global.clone().unwrap_or_default();
    println!(
        "afala cost {:.3} (start {:?}, hops {}); oracle cost {:.3}; the oracle breaks the certified side of {broken:?}",
        g.final_cost, g.start, g.hops, os.final_cost
    );
    let target: Vec<Point> = ids.iter().filter_map(|&i| oracle[i]).collect();
    let onto = RigidMotion::fit(&placed, &target).ok_or("fit")?;
    let mut rows: Vec<(f64, usize)> = ids
        .iter()
        .filter_map(|&i| {
            let (z, w) = (onto.apply(est[i]?), oracle[i]?);
            Some(((z[0] - w[0]).hypot(z[1] - w[1]), i))
        })
        .collect();
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    for &(e, i) in rows.iter().take(12) {
        let p = res.provenance(i);
        let step = p.map_or(1, |p| p.step);
        let nb: Vec<String> = inst
            .network
            .neighbors(i)
            .iter()
            .filter(|(j, _)| est[*j].is_some())
            .map(|&(j, _)| {
                let later = res.provenance(j).map_or(1, |p| p.step) > step;
                format!("{j}{}", if later { "+" } else { "" })
            })
            .collect();
        println!(
            "node {i}: {e:.2} from the oracle, step {step}, reference {:?}, placed neighbours [{}]",
            p.map(|p| p.reference),
            nb.join(" ")
        );
    }
    Ok(())
}

//! Scratch: afala vs the oracle node by node on one Fig. 6 instance.
use afala_core::localizer::Localizer;
use afala_core::methods::{Point, TriangleChoice};
use afala_core::solve::global::{GlobalOptions, solve_global};
use afala_sim::align::RigidMotion;
use afala_sim::instance::{Instance, InstanceConfig};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let r: f64 = a[0].parse()?;
    let delta: f64 = a[1].parse()?;
    let seed: u64 = a[2].parse()?;
    let inst = Instance::generate(&InstanceConfig::new(100, r, delta), seed)?;
    let truth = &inst.scenario.positions;
    let n = truth.len();
    let res = Localizer::default().localize(&inst.network, inst.initial(TriangleChoice::Special, seed))?;
    let est = &res.estimates;
    let ids: Vec<usize> = (0..n).filter(|&i| est[i].is_some()).collect();
    let from: Vec<Point> = ids.iter().map(|&i| truth[i]).collect();
    let to: Vec<Point> = ids.iter().filter_map(|&i| est[i]).collect();
    let fit = RigidMotion::fit(&from, &to).ok_or("fit")?;
    let start: Vec<Option<Point>> = (0..n).map(|i| est[i].map(|_| fit.apply(truth[i]))).collect();
    let no = vec![None; n];
    let (orc, os) = solve_global(&inst.network, &start, &no, res.initial, &GlobalOptions { max_iterations: 200, ..Default::default() });
    let bad: Vec<usize> = (0..n).filter(|&i| !afala_core::estimate::side_holds(&orc, i, res.provenance(i))).collect();
    println!("oracle breaks the certified side of {:?}", bad);
    let g = res.global.clone().unwrap_or_default();
    println!("afala cost {:.3} start {:?}; oracle cost {:.3}", g.final_cost, g.start, os.final_cost);
    // Per node: distance afala vs oracle (after fitting afala onto oracle).
    let o_pts: Vec<Point> = ids.iter().map(|&i| orc[i].unwrap()).collect();
    let f2 = RigidMotion::fit(&to, &o_pts).ok_or("fit")?;
    let mut rows: Vec<(f64, usize)> = ids.iter().map(|&i| {
        let z = f2.apply(est[i].unwrap()); let w = orc[i].unwrap();
        ((z[0]-w[0]).hypot(z[1]-w[1]), i)
    }).collect();
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    for &(e, i) in rows.iter().take(12) {
        let p = res.provenance(i);
        let nb: Vec<String> = inst.network.neighbors(i).iter().filter(|(j,_)| est[*j].is_some()).map(|(j,_)| {
            let s = p.map_or(0, |p| p.step); let sj = res.provenance(*j).map_or(1, |p| p.step);
            format!("{j}{}", if sj > s {"+"} else {""})
        }).collect();
        println!("node {i}: diff {e:.2} step {:?} ref {:?} deg {} nb [{}]", p.map(|p| p.step), p.map(|p| p.reference), nb.len(), nb.join(" "));
    }
    Ok(())
}

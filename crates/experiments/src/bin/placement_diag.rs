//! Where a large layout goes wrong: every placement in placement order,
//! read against the truth in the frame of the node's own earlier-placed
//! neighbours, so that a wrong placement shows where it happens and not
//! where the drift it starts is largest.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin placement_diag -- NODES SIDE SEED REFINE [PNG [all-bases]]
//! ```
//! (`all-bases`: the placement's further starts from well-conditioned
//! pairs at every size, not only up to `GlobalOptions::resolve_max_nodes`.)
//! REFINE is `local` or `none` (the placement estimates themselves: the
//! polish is switched off, so every estimate is the one its placement
//! made). For each placed node i the earlier-placed neighbours' estimates
//! are fitted to their truth by the best rigid motion (reflection
//! allowed); i's *local error* is the distance of its fitted estimate from
//! its truth, and the fit's residual says whether that neighbourhood was
//! still right. The first placement with a local error above r/2 from a
//! right neighbourhood (fit residual below 1) is printed with its
//! reference: base length, the heights of q and i above the base in truth
//! and in the estimates, and whether q̂ is on the side of ô–p̂ where the
//! truth has q. PNG (optional) draws the 600 nodes nearest to it, truth
//! against estimates in the truth frame fitted on that neighbourhood.
//! (docs/accuracy.md, "Where a large layout scrambles": the scaling
//! network of 10⁵ nodes is `100000 2236.07 4 local`.)

use afala_core::localizer::{LocalizerOptions, Refinement};
use afala_core::methods::TriangleChoice;
use afala_core::point::{Point, dist, orient};
use afala_core::rigid::RigidMotion;
use afala_sim::instance::{Instance, InstanceConfig};
use afala_sim::plot::{NetworkPicture, network_figure};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let get = |k: usize, d: &str| a.get(k).cloned().unwrap_or_else(|| d.to_string());
    let n: usize = get(0, "100000").parse()?;
    let side: f64 = get(1, "2236.07").parse()?;
    let seed: u64 = get(2, "4").parse()?;
    let refinement = match get(3, "local").as_str() {
        "local" => Refinement::Local,
        "none" => Refinement::None,
        other => return Err(format!("REFINE is local or none, not {other}").into()),
    };
    let (r, delta) = (30.0, 0.2);
    let config = InstanceConfig {
        side,
        ..InstanceConfig::new(n, r, delta)
    };
    let inst = Instance::generate(&config, seed)?;
    let truth = &inst.scenario.positions;
    let net = &inst.network;
    let mut opts = LocalizerOptions {
        refinement,
        polish_passes: 0,
        ..LocalizerOptions::default()
    };
    // `all-bases`: the placement's further starts at every size (the
    // default tries them only up to `resolve_max_nodes`).
    if get(5, "") == "all-bases" {
        opts.global.resolve_max_nodes = usize::MAX;
    }
    let started = std::time::Instant::now();
    let res = afala_estimate::localizer(opts)
        .localize_from(net, inst.initial(TriangleChoice::Special, seed))?;
    println!(
        "{} of {n} placed in {:.2} s, initial {:?}",
        res.localized(),
        started.elapsed().as_secs_f64(),
        res.initial
    );
    let est = &res.estimates;
    let step = |i: usize| -> u32 {
        if res.initial.contains(&i) {
            1
        } else {
            res.provenance(i).map_or(u32::MAX, |p| p.step)
        }
    };
    let mut order: Vec<usize> = (0..n).filter(|&i| est[i].is_some()).collect();
    order.sort_by_key(|&i| step(i));
    // The global frame: the initial triangle, as simulate aligns.
    let from: Vec<Point> = res.initial.iter().filter_map(|&v| est[v]).collect();
    let to: Vec<Point> = res.initial.iter().map(|&v| truth[v]).collect();
    let global = RigidMotion::fit(&from, &to).ok_or("no frame")?;
    let mut local_err = vec![f64::NAN; n];
    let mut fit_res = vec![f64::NAN; n];
    let mut mirrored = vec![false; n];
    for &i in &order {
        let si = step(i);
        let nb: Vec<usize> = net
            .neighbors(i)
            .iter()
            .map(|&(j, _)| j)
            .filter(|&j| est[j].is_some() && step(j) < si)
            .collect();
        if nb.len() < 3 {
            continue;
        }
        let f: Vec<Point> = nb.iter().map(|&j| est[j].unwrap_or_default()).collect();
        let t: Vec<Point> = nb.iter().map(|&j| truth[j]).collect();
        let Some(m) = RigidMotion::fit(&f, &t) else {
            continue;
        };
        let res2: f64 = f
            .iter()
            .zip(&t)
            .map(|(&a, &b)| dist(m.apply(a), b).powi(2))
            .sum::<f64>()
            / f.len() as f64;
        fit_res[i] = res2.sqrt();
        local_err[i] = dist(m.apply(est[i].unwrap_or_default()), truth[i]);
        mirrored[i] = m.reflects() != global.reflects();
    }
    let gross = |i: usize| local_err[i] > r / 2.0;
    let bad: Vec<usize> = order.iter().copied().filter(|&i| gross(i)).collect();
    let global_gross = order
        .iter()
        .filter(|&&i| dist(global.apply(est[i].unwrap_or_default()), truth[i]) > r / 2.0)
        .count();
    println!(
        "placements with local error > r/2: {} (from a right neighbourhood: {}); \
         locally mirrored neighbourhoods: {}; gross in the initial triangle's frame: {global_gross}",
        bad.len(),
        bad.iter().filter(|&&i| fit_res[i] < 1.0).count(),
        order.iter().filter(|&&i| mirrored[i]).count()
    );
    let mut hist = [0usize; 8];
    for &i in &order {
        let e = local_err[i];
        let b = if e.is_nan() {
            7
        } else {
            ((e.max(1e-3).log10() + 3.0).floor() as usize).min(6)
        };
        hist[b] += 1;
    }
    println!(
        "local error histogram (<1e-2, <1e-1, <1, <10, <100, <1e3, more, unread): {:?}",
        &hist[..]
    );
    // The first placements off by more than one unit (the start of the
    // damage), then the first off by more than r/2.
    let off: Vec<usize> = order
        .iter()
        .copied()
        .filter(|&i| local_err[i] > 1.0)
        .collect();
    if let Some(&i) = off.first() {
        println!(
            "first placement off by > 1: #{} of {}; by > r/2: #{}",
            order.iter().position(|&v| v == i).unwrap_or(0),
            order.len(),
            bad.first()
                .and_then(|&b| order.iter().position(|&v| v == b))
                .unwrap_or(0)
        );
    }
    let first: Vec<usize> = off
        .iter()
        .copied()
        .take(6)
        .chain(bad.first().copied())
        .collect();
    for &i in &first {
        describe(
            i,
            &res,
            net,
            truth,
            est,
            step(i),
            local_err[i],
            fit_res[i],
            &order,
        );
    }
    if let (Some(&i), Some(path)) = (first.first(), a.get(4).filter(|p| *p != "-")) {
        picture(path, i, truth, est, net, step, &order)?;
        println!("picture: {path}");
    }
    Ok(())
}

/// Prints what placed `i`.
#[allow(clippy::too_many_arguments)]
fn describe(
    i: usize,
    res: &afala_core::localizer::Localization,
    net: &afala_core::network::Network,
    truth: &[Point],
    est: &[Option<Point>],
    step: u32,
    err: f64,
    fit: f64,
    order: &[usize],
) {
    let rank = order.iter().position(|&v| v == i).unwrap_or(usize::MAX);
    let Some(p) = res.provenance(i) else {
        return;
    };
    let [o, pp, q] = p.reference;
    let e = |v: usize| est[v].unwrap_or_default();
    let height = |a: Point, b: Point, z: Point| orient(a, b, z) / dist(a, b);
    println!(
        "node {i}: step {step} (placement #{rank}), local error {err:.2}, neighbourhood fit {fit:.3}, \
         theorem {:?}, verdict {:?}, reference o={o} p={pp} q={q}",
        p.theorem, p.verdict
    );
    println!(
        "  base |op| truth {:.2}; heights over o→p truth: q {:+.3}, i {:+.3}; estimate: q {:+.3}, i {:+.3}",
        dist(truth[o], truth[pp]),
        height(truth[o], truth[pp], truth[q]),
        height(truth[o], truth[pp], truth[i]),
        height(e(o), e(pp), e(q)),
        height(e(o), e(pp), e(i)),
    );
    println!(
        "  truth at ({:.1}, {:.1}); measured |oi| {:.2} |pi| {:.2}; true |oi| {:.2} |pi| {:.2}",
        truth[i][0],
        truth[i][1],
        net.distance(o, i).unwrap_or(f64::NAN),
        net.distance(pp, i).unwrap_or(f64::NAN),
        dist(truth[o], truth[i]),
        dist(truth[pp], truth[i]),
    );
}

/// Draws the 600 nodes nearest (in truth) to `i`, estimates fitted on the
/// nodes placed before it.
fn picture(
    path: &str,
    i: usize,
    truth: &[Point],
    est: &[Option<Point>],
    net: &afala_core::network::Network,
    step: impl Fn(usize) -> u32,
    order: &[usize],
) -> Result<(), Box<dyn std::error::Error>> {
    let mut near: Vec<usize> = order.to_vec();
    near.sort_by(|&a, &b| dist(truth[a], truth[i]).total_cmp(&dist(truth[b], truth[i])));
    near.truncate(600);
    let before: Vec<usize> = near
        .iter()
        .copied()
        .filter(|&v| step(v) < step(i))
        .collect();
    let f: Vec<Point> = before.iter().map(|&v| est[v].unwrap_or_default()).collect();
    let t: Vec<Point> = before.iter().map(|&v| truth[v]).collect();
    let m = RigidMotion::fit(&f, &t).ok_or("no local fit")?;
    let lo = near.iter().fold([f64::MAX; 2], |l, &v| {
        [l[0].min(truth[v][0]), l[1].min(truth[v][1])]
    });
    let w = near.iter().fold(0.0f64, |s, &v| {
        s.max(truth[v][0] - lo[0]).max(truth[v][1] - lo[1])
    });
    let shift = |z: Point| [z[0] - lo[0], z[1] - lo[1]];
    let index: std::collections::HashMap<usize, usize> =
        near.iter().enumerate().map(|(k, &v)| (v, k)).collect();
    let tr: Vec<Point> = near.iter().map(|&v| shift(truth[v])).collect();
    let es: Vec<Option<Point>> = near
        .iter()
        .map(|&v| {
            (step(v) <= step(i))
                .then(|| est[v].map(|z| shift(m.apply(z))))
                .flatten()
        })
        .collect();
    let links: Vec<(usize, usize)> = near
        .iter()
        .flat_map(|&v| {
            let index = &index;
            net.neighbors(v)
                .iter()
                .filter_map(move |&(j, _)| Some((index[&v], *index.get(&j)?)))
        })
        .filter(|(a, b)| a < b)
        .collect();
    let k = index[&i];
    let pic = NetworkPicture {
        title: format!(
            "node {i}, step {}: nodes placed up to it (window {w:.0} wide)",
            step(i)
        ),
        side: w,
        truth: &tr,
        estimates: &es,
        initial: [k, k, k],
        links: &links,
        flipped: &[k],
    };
    network_figure(std::path::Path::new(path), &pic)?;
    Ok(())
}

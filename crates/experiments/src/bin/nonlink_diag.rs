//! Whether the worst-fitting networks of one Fig. 6 point break what their
//! *absent* links say: for each of the point's instances, RMS/CRLB after
//! the rigid fit and the pairs of localized nodes that are not linked but
//! whose estimates are closer than the bi-boundary bound D (the lower bound
//! of an absent link that Theorem 1 uses, `bi_boundary::range_lower`),
//! with the deepest such violation. The true positions break none while
//! the link assumption holds. The worst networks come first.
//!
//! ```text
//! cargo run --release -p afala-experiments --bin nonlink_diag -- RADIUS DELTA [SWEEP_SEED] [ROWS]
//! ```

use afala_core::bi_boundary::range_lower;
use afala_core::methods::{Point, TriangleChoice};
use afala_core::network::Network;
use afala_core::point::dist;
use afala_sim::accuracy::accuracy_with;
use afala_sim::instance::Instance;
use afala_sim::seed::instance_seed;
use afala_sim::sweep::{Figure, SweepSpec};
use rayon::prelude::*;

/// Pairs of placed, unlinked nodes closer than D, and the largest D − d.
fn violations(net: &Network, est: &[Option<Point>]) -> (usize, f64) {
    let lower: Vec<Option<f64>> = (0..net.len()).map(|v| net.max_neighbor_lower(v)).collect();
    let (mut count, mut deepest) = (0, 0.0f64);
    for a in 0..net.len() {
        for b in a + 1..net.len() {
            let (Some(za), Some(zb)) = (est[a], est[b]) else {
                continue;
            };
            if net.distance(a, b).is_some() {
                continue;
            }
            let ranges = (net.range(a), net.range(b));
            if let Some(d) = range_lower(ranges, (lower[a], lower[b]))
                && dist(za, zb) < d
            {
                count += 1;
                deepest = deepest.max(d - dist(za, zb));
            }
        }
    }
    (count, deepest)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let arg = |k: usize| {
        a.get(k)
            .ok_or("usage: nonlink_diag RADIUS DELTA [SWEEP_SEED] [ROWS]")
    };
    let (r, delta): (f64, f64) = (arg(0)?.parse()?, arg(1)?.parse()?);
    let base: u64 = a.get(2).map_or(Ok(1), |s| s.parse())?;
    let rows: usize = a.get(3).map_or(Ok(10), |s| s.parse())?;
    let spec = SweepSpec::paper(Figure::Fig6);
    let point = spec
        .point(&format!("r = {r}"), delta)
        .ok_or("no such Fig. 6 point")?;
    let mut found: Vec<(f64, u64, usize, f64, usize, f64)> = (0..100u64)
        .into_par_iter()
        .filter_map(|k| {
            let seed = instance_seed(base, point.index as u64, k);
            let inst = Instance::generate(&point.config, seed).ok()?;
            let initial = inst.initial(TriangleChoice::Special, seed);
            let res = afala_estimate::localizer(Default::default())
                .localize_from(&inst.network, initial)
                .ok()?;
            let truth = &inst.scenario.positions;
            let acc = accuracy_with(
                truth,
                &inst.network,
                &res.to_outcome(),
                &inst.noise(),
                r / 2.0,
                usize::MAX,
            );
            let (count, deepest) = violations(&inst.network, &res.estimates);
            let placed_truth: Vec<Option<Point>> = (0..truth.len())
                .map(|i| res.estimates[i].map(|_| truth[i]))
                .collect();
            let (at_truth, deepest_truth) = violations(&inst.network, &placed_truth);
            Some((acc.ratio?, seed, count, deepest, at_truth, deepest_truth))
        })
        .collect();
    found.sort_by(|x, y| y.0.total_cmp(&x.0));
    let with = found.iter().filter(|f| f.2 > 0).count();
    println!(
        "r = {r}, δ = {delta}: {} networks, {with} with a violated absent link at the estimate",
        found.len()
    );
    for (ratio, seed, count, deepest, at_truth, deepest_truth) in found.iter().take(rows) {
        println!(
            "seed {seed}: RMS/CRLB {ratio:.3}, {count} violated absent links (deepest {deepest:.2}); at the truth {at_truth} ({deepest_truth:.2})"
        );
    }
    Ok(())
}

//! How much of one network's RMS/CRLB is its geometry and how much its
//! draw of errors: keeps the nodes and links of one Fig. 6-style instance
//! and draws the clipped Gaussian errors again `DRAWS` times, running
//! `afala` (the sweep's defaults) on each; prints the instance's own
//! ratio and the quantiles of the redrawn ones (docs/accuracy.md, "The
//! r = 30, δ = 0.2 outlier").
//!
//! ```text
//! cargo run --release -p afala-experiments --bin noise_redraw -- NODES RADIUS DELTA SEED DRAWS
//! ```

use afala_core::methods::TriangleChoice;
use afala_core::network::{Edge, ErrorBound, Network};
use afala_sim::instance::{Instance, InstanceConfig};
use afala_sim::measurement::MeasurementModel;
use afala_sim::methods::MethodKind;
use afala_sim::seed::mix;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let get = |k: usize, d: &str| a.get(k).cloned().unwrap_or_else(|| d.to_string());
    let (n, r, delta, seed, draws): (usize, f64, f64, u64, u64) = (
        get(0, "100").parse()?,
        get(1, "30").parse()?,
        get(2, "0.2").parse()?,
        get(3, "13770063756622075560").parse()?,
        get(4, "100").parse()?,
    );
    let config = InstanceConfig::new(n, r, delta);
    if config.d_max != 0.0 {
        return Err("the redraw keeps no motion term: use an instance with d_max = 0".into());
    }
    let inst = Instance::generate(&config, seed)?;
    let ratio = |inst: &Instance| -> Result<f64, Box<dyn std::error::Error>> {
        let run = inst.run(MethodKind::Afala, TriangleChoice::Special, seed)?;
        Ok(run.metrics.accuracy.ratio.unwrap_or(f64::NAN))
    };
    let own = ratio(&inst)?;
    let model = MeasurementModel::with_clip(config.delta, config.e_max())?;
    let bound = ErrorBound::Motion {
        e_max: config.e_max(),
        d_max: config.d_max,
    };
    let links = inst.scenario.links();
    let mut ratios = Vec::new();
    for k in 0..draws {
        let mut rng = ChaCha8Rng::seed_from_u64(mix(seed ^ mix(k + 1)));
        let edges: Vec<Edge> = links
            .iter()
            .map(|&(a, b, d)| Edge {
                a,
                b,
                distance: model.measure(d, 0.0, &mut rng),
            })
            .collect();
        let mut redrawn = inst.clone();
        redrawn.network = Network::with_bound(n, bound, &edges)?;
        let x = ratio(&redrawn)?;
        if x.is_finite() {
            ratios.push(x);
        }
    }
    ratios.sort_by(f64::total_cmp);
    let q = |p: f64| ratios[((ratios.len() - 1) as f64 * p).round() as usize];
    let above = ratios.iter().filter(|&&x| x > own).count();
    let over = ratios.iter().filter(|&&x| x > 1.3).count();
    println!(
        "n={n} r={r} δ={delta} seed={seed}: own RMS/CRLB {own:.3}; {} redraws: \
         min {:.3}, 10% {:.3}, median {:.3}, 90% {:.3}, max {:.3}; \
         {above} above the own draw, {over} above 1.3",
        ratios.len(),
        q(0.0),
        q(0.1),
        q(0.5),
        q(0.9),
        q(1.0)
    );
    Ok(())
}

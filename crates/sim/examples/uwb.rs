//! A realistic UWB-like swarm: ranging error 0.1 m + 1 % of the distance,
//! about 10 % of the links non-line-of-sight (reading long by up to 1 m),
//! UAVs spread over 10 m of height read by barometers within ±0.3 m, and
//! per-node ranges of 30–40 m, 150 UAVs over 200 m × 200 m. Prints the localized fraction, the RMS error
//! after the rigid fit, the Cramér–Rao bound when it is defined (here it
//! is not: the horizontal errors share each node's altitude error, and the
//! NLOS errors are biased; the altitudes are the reason reported) and the flips (always 0), and draws
//! the network.
//!
//! ```text
//! cargo run --release -p afala-sim --example uwb -- [SEED] [OUT.png]
//! ```
//! The same run from the CLI:
//! ```text
//! afala simulate --nodes 150 --radius 40 --radius-min 30 --delta 0.1 \
//!   --error-model affine:0.1,0.01 --nlos-fraction 0.1 --nlos-bias 1 \
//!   --altitude-spread 10 --altitude-eps 0.3 --side 200 --seed 1 --plot docs/figures/uwb.png
//! ```

use afala_core::network::NodeId;
use afala_sim::metrics::flipped_nodes;
use afala_sim::plot::{NetworkPicture, network_figure};
use afala_sim::ranging::{AltitudeSpread, LosLaw, Ranging};
use afala_sim::simulate::SimulateParams;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let seed: u64 = args.first().map_or(Ok(1), |s| s.parse())?;
    let out = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| "docs/figures/uwb.png".to_string());
    let params = SimulateParams {
        seed,
        side: 200.0,
        radius_min: Some(30.0),
        ranging: Ranging {
            law: LosLaw::Affine { a: 0.1, b: 0.01 },
            nlos_fraction: 0.1,
            nlos_bias: 1.0,
            altitude: Some(AltitudeSpread {
                spread: 10.0,
                eps: 0.3,
            }),
        },
        ..SimulateParams::new(150, 40.0, 0.1)
    };
    let sim = params.run()?;
    let m = &sim.run.metrics;
    println!(
        "UWB-like swarm, n = {}, seed {seed}: {} links",
        params.nodes,
        sim.instance.network.edge_count()
    );
    println!(
        "localized {}/{} ({:.1} %), flips {}",
        m.localized,
        m.nodes,
        100.0 * m.fraction,
        m.flips
    );
    println!(
        "RMS error after the rigid fit: {}",
        m.accuracy
            .rms_fit
            .map_or("n/a".into(), |e| format!("{e:.3} m"))
    );
    match (m.accuracy.crlb, m.accuracy.crlb_absent) {
        (Some(b), _) => println!("Cramér–Rao bound: {b:.3} m"),
        (None, why) => println!("Cramér–Rao bound: not defined ({why:?})"),
    }
    let inst = &sim.instance;
    let links: Vec<(NodeId, NodeId)> = inst.network.edges().map(|e| (e.a, e.b)).collect();
    let flipped = flipped_nodes(&inst.scenario.positions, &inst.network, &sim.run.outcome);
    let pic = NetworkPicture {
        title: format!(
            "UWB-like ranging, heights 0–10 m: {} of {} localized, {} flips",
            m.localized, m.nodes, m.flips
        ),
        side: params.side,
        truth: &inst.scenario.positions,
        estimates: &sim.run.aligned,
        initial: sim.run.outcome.initial,
        links: &links,
        flipped: &flipped,
    };
    network_figure(std::path::Path::new(&out), &pic)?;
    println!("picture: {out}");
    assert_eq!(m.flips, 0, "a flip would break the promise");
    Ok(())
}

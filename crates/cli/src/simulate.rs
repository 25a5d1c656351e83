//! `afala simulate`: one random network of the paper's §V, localized by one
//! method, written as JSON (docs/design.md §6) and optionally drawn like the
//! paper's Fig. 4.
//!
//! ```text
//! afala simulate --nodes 100 --radius 30 --delta 0.2 --seed 7 --plot net.svg
//! ```
//! JSON: `{"params":{…},"nodes":[{"id":0,"truth":[x,y],"estimate":[x,y]|null,
//! "reference":[o,p,q]|null},…],"metrics":{"localized":k,"fraction":f,
//! "mean_error":e|null,"flips":k,"gross":k,"rms_fit":e|null,"mean_fit":e|null,
//! "max_fit":e,"gross_fit":k,"rigid":k,"crlb":b|null,"crlb_absent":why|null,
//! "rms_over_crlb":x|null}}`, estimates in the truth frame (rigid motion,
//! reflection allowed, fitted on the initial triangle, as the paper's mean
//! error); the `*_fit` metrics refit all localized nodes and compare with
//! the Cramér–Rao bound (`afala_sim::accuracy`).
//! `reference` is `null` for the initial triangle, unlocalized nodes and
//! nodes a method placed without a side decision.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use afala_core::methods::TriangleChoice;
use afala_core::network::NodeId;
use afala_sim::methods::MethodKind;
use afala_sim::metrics::flipped_nodes;
use afala_sim::plot::{NetworkPicture, network_figure};
use afala_sim::scenario::DEFAULT_SIDE;
use afala_sim::simulate::SimulateParams;

use crate::refine::RefineArg;

/// Arguments of `afala simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Number of nodes, uniform in the side × side square.
    #[arg(long, value_name = "N")]
    pub nodes: usize,
    /// Common communication range r: nodes are linked iff their distance is ≤ r.
    #[arg(long, value_name = "R")]
    pub radius: f64,
    /// Standard deviation δ of the measurement error e ~ N(0, δ²).
    #[arg(long, value_name = "D")]
    pub delta: f64,
    /// Clip bound e_max of the measurement error (default: δ). The methods
    /// are told ε = e_max + d_max.
    #[arg(long, value_name = "E")]
    pub epsilon: Option<f64>,
    /// Largest motion per time unit: each distance is also perturbed
    /// uniformly in [−d_max, d_max].
    #[arg(long, value_name = "M", default_value_t = 0.0)]
    pub dmax: f64,
    /// Initial triangle rule.
    #[arg(long, value_enum, default_value = "special")]
    pub triangle: TriangleChoice,
    /// Localization method.
    #[arg(long, value_enum, default_value = "afala")]
    pub method: MethodKind,
    /// Seed of the scenario, the errors and the triangle choice.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Side of the square area.
    #[arg(long, value_name = "L", default_value_t = DEFAULT_SIDE)]
    pub side: f64,
    /// Where to write the JSON (`-` for stdout). Default: stdout when no
    /// `--plot` is given.
    #[arg(long, value_name = "PATH|-")]
    pub json: Option<String>,
    /// Draw the network (true vs estimated positions) as .svg or .png.
    #[arg(long, value_name = "PATH.svg|PATH.png")]
    pub plot: Option<PathBuf>,
    /// `afala`'s estimation after the certified decisions.
    #[arg(long, value_enum, default_value = "global")]
    pub refine: RefineArg,
    /// Compute the Cramér–Rao bound only up to this many rigid nodes (it
    /// costs far more than the localization at large n).
    #[arg(long, value_name = "N", default_value_t = afala_sim::instance::DEFAULT_CRLB_MAX_NODES)]
    pub crlb_max_nodes: usize,
}

/// Runs `afala simulate`.
pub fn run(args: Args) -> Result<ExitCode, String> {
    let params = SimulateParams {
        nodes: args.nodes,
        radius: args.radius,
        delta: args.delta,
        epsilon: args.epsilon,
        dmax: args.dmax,
        triangle: args.triangle,
        method: args.method,
        seed: args.seed,
        side: args.side,
        refine: args.refine.mode(),
        crlb_max_nodes: args.crlb_max_nodes,
    };
    let sim = params.run().map_err(|e| e.to_string())?;
    let json = serde_json::to_string(&sim.report()).map_err(|e| e.to_string())?;
    let target = match (&args.json, &args.plot) {
        (Some(p), _) => Some(p.as_str()),
        (None, None) => Some("-"),
        (None, Some(_)) => None,
    };
    match target {
        Some("-") => {
            let mut stdout = std::io::stdout().lock();
            writeln!(stdout, "{json}").map_err(|e| format!("stdout: {e}"))?;
        }
        Some(path) => {
            std::fs::write(path, format!("{json}\n")).map_err(|e| format!("{path}: {e}"))?
        }
        None => {}
    }
    if let Some(path) = &args.plot {
        let (inst, run) = (&sim.instance, &sim.run);
        let truth = &inst.scenario.positions;
        let links: Vec<(NodeId, NodeId)> = inst.network.edges().map(|e| (e.a, e.b)).collect();
        let flipped = flipped_nodes(truth, &inst.network, &run.outcome);
        let pic = NetworkPicture {
            title: sim.title(),
            side: args.side,
            truth,
            estimates: &run.aligned,
            initial: run.outcome.initial,
            links: &links,
            flipped: &flipped,
        };
        network_figure(path, &pic).map_err(|e| e.to_string())?;
    }
    eprintln!("{}", sim.summary());
    Ok(ExitCode::SUCCESS)
}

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
use std::time::Instant;

use afala_core::methods::{Point, TriangleChoice};
use afala_core::network::NodeId;
use afala_sim::accuracy::CrlbAbsent;
use afala_sim::instance::{Instance, InstanceConfig};
use afala_sim::methods::MethodKind;
use afala_sim::metrics::flipped_nodes;
use afala_sim::plot::{NetworkPicture, network_figure};
use afala_sim::scenario::{DEFAULT_SIDE, Ranges};
use serde::Serialize;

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

fn fmt4(v: Option<f64>) -> String {
    v.map_or("n/a".to_string(), |e| format!("{e:.4}"))
}

#[derive(Serialize)]
struct Params {
    nodes: usize,
    radius: f64,
    delta: f64,
    epsilon: f64,
    dmax: f64,
    eps: f64,
    triangle: &'static str,
    method: &'static str,
    refine: &'static str,
    seed: u64,
    side: f64,
    initial: [NodeId; 3],
    links: usize,
}

#[derive(Serialize)]
struct NodeOut {
    id: NodeId,
    truth: Point,
    estimate: Option<Point>,
    reference: Option<[NodeId; 3]>,
}

#[derive(Serialize)]
struct MetricsOut {
    localized: usize,
    fraction: f64,
    mean_error: Option<f64>,
    flips: usize,
    gross: usize,
    /// After the rigid fit of all localized nodes, against the CRLB.
    rms_fit: Option<f64>,
    mean_fit: Option<f64>,
    max_fit: f64,
    gross_fit: usize,
    rigid: usize,
    crlb: Option<f64>,
    crlb_absent: Option<CrlbAbsent>,
    rms_over_crlb: Option<f64>,
}

#[derive(Serialize)]
struct Output {
    params: Params,
    nodes: Vec<NodeOut>,
    metrics: MetricsOut,
}

/// Runs `afala simulate`.
pub fn run(args: Args) -> Result<ExitCode, String> {
    let config = InstanceConfig {
        nodes: args.nodes,
        side: args.side,
        ranges: Ranges::Common(args.radius),
        delta: args.delta,
        e_max: args.epsilon,
        d_max: args.dmax,
    };
    let mut inst = Instance::generate(&config, args.seed).map_err(|e| e.to_string())?;
    inst.refinement = args.refine.mode();
    inst.crlb_max_nodes = args.crlb_max_nodes;
    let start = Instant::now();
    let run = inst
        .run(args.method, args.triangle, args.seed)
        .map_err(|e| e.to_string())?;
    let elapsed = std::time::Duration::from_secs_f64(run.seconds);
    let metrics_time = start.elapsed().saturating_sub(elapsed);
    let truth = &inst.scenario.positions;
    let m = &run.metrics;
    let out = Output {
        params: Params {
            nodes: args.nodes,
            radius: args.radius,
            delta: args.delta,
            epsilon: config.e_max(),
            dmax: args.dmax,
            eps: config.eps(),
            triangle: args.triangle.as_str(),
            method: args.method.name(),
            refine: args.refine.name(),
            seed: args.seed,
            side: args.side,
            initial: run.outcome.initial,
            links: inst.network.edge_count(),
        },
        nodes: (0..truth.len())
            .map(|i| NodeOut {
                id: i,
                truth: truth[i],
                estimate: run.aligned[i],
                reference: run.outcome.references[i],
            })
            .collect(),
        metrics: MetricsOut {
            localized: m.localized,
            fraction: m.fraction,
            mean_error: m.mean_error,
            flips: m.flips,
            gross: m.gross,
            rms_fit: m.accuracy.rms_fit,
            mean_fit: m.accuracy.mean_fit,
            max_fit: m.accuracy.max_fit,
            gross_fit: m.accuracy.gross_fit,
            rigid: m.accuracy.rigid,
            crlb: m.accuracy.crlb,
            crlb_absent: m.accuracy.crlb_absent,
            rms_over_crlb: m.accuracy.ratio,
        },
    };
    let json = serde_json::to_string(&out).map_err(|e| e.to_string())?;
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
        let links: Vec<(NodeId, NodeId)> = inst.network.edges().map(|e| (e.a, e.b)).collect();
        let flipped = flipped_nodes(truth, &inst.network, &run.outcome);
        let title = format!(
            "{}: n = {}, r = {}, δ = {}, ε = {}{} — {} localized ({:.0}%), {} flips",
            args.method,
            args.nodes,
            args.radius,
            args.delta,
            config.eps(),
            if args.dmax > 0.0 {
                format!(", d_max = {}", args.dmax)
            } else {
                String::new()
            },
            m.localized,
            100.0 * m.fraction,
            m.flips
        );
        let pic = NetworkPicture {
            title,
            side: args.side,
            truth,
            estimates: &run.aligned,
            initial: run.outcome.initial,
            links: &links,
            flipped: &flipped,
        };
        network_figure(path, &pic).map_err(|e| e.to_string())?;
    }
    eprintln!(
        "{} on n={} r={} δ={} ε={} ({} triangle {:?}, seed {}): localized {}/{} ({:.1}%), mean error {}, flips {}, gross {}; after rigid fit: RMS {}, gross {}, CRLB {}, RMS/CRLB {}; {:.1} ms (metrics {:.1} ms)",
        args.method,
        args.nodes,
        args.radius,
        args.delta,
        config.eps(),
        args.triangle.as_str(),
        run.outcome.initial,
        args.seed,
        m.localized,
        m.nodes,
        100.0 * m.fraction,
        m.mean_error
            .map_or("n/a".to_string(), |e| format!("{e:.4}")),
        m.flips,
        m.gross,
        fmt4(m.accuracy.rms_fit),
        m.accuracy.gross_fit,
        m.accuracy.crlb.map_or_else(
            || format!("n/a ({:?})", m.accuracy.crlb_absent),
            |b| format!("{b:.4}")
        ),
        fmt4(m.accuracy.ratio),
        elapsed.as_secs_f64() * 1e3,
        metrics_time.as_secs_f64() * 1e3
    );
    Ok(ExitCode::SUCCESS)
}

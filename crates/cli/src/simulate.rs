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
//! "rms_over_crlb":x|null,"self_check":{"links":m,"outside":k,"share":f,
//! "far":k,"worst":{"a":i,"b":j,"length":l,"interval":[lo,hi],"by":x}|null,
//! "bent":bool,"region":[[x,y],[x,y]]|null}}}`, estimates in the truth frame (rigid motion,
//! reflection allowed, fitted on the initial triangle, as the paper's mean
//! error); the `*_fit` metrics refit all localized nodes and compare with
//! the Cramér–Rao bound (`afala_sim::accuracy`).
//! `reference` is `null` for the initial triangle, unlocalized nodes and
//! nodes a method placed without a side decision.
//!
//! Realistic ranging (docs/design.md §2a): `--radius-min RMIN` (per-node
//! ranges in [RMIN, R], told to the method), `--error-model
//! constant|affine:A,B`, `--nlos-fraction F --nlos-bias B`,
//! `--altitude-spread H --altitude-eps E` (2.5-D). With any of them the
//! report adds `params.radius_min`, `params.ranging` and per-node
//! `height`; without them it is unchanged.
//!
//! Faults (docs/faults.md): `--link-loss F`, `--outliers F --outlier-sign
//! long|short|both --outlier-magnitude LO,HI`, and `--absent
//! out_of_range|unknown`, how the method reads pairs not measured. With a
//! fault model the report adds `params.faults` and `metrics.faults`
//! (`dropped`, `outliers`, `wrongly_certified`), with `--absent unknown`
//! `params.absent`.

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use afala_core::methods::TriangleChoice;
use afala_core::network::NodeId;
use afala_core::settings::AfalaSettings;
use afala_sim::methods::MethodKind;
use afala_sim::metrics::flipped_nodes;
use afala_sim::plot::{NetworkPicture, network_figure};
use afala_sim::ranging::{AltitudeSpread, LosLaw, LosLawParseError, Ranging};
use afala_sim::scenario::DEFAULT_SIDE;
use afala_sim::simulate::SimulateParams;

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
    /// `--refine`, `--initial-triangles`, `--joint`, `--no-patch`.
    #[command(flatten)]
    pub afala: AfalaSettings,
    /// Compute the Cramér–Rao bound only up to this many rigid nodes (it
    /// costs far more than the localization at large n).
    #[arg(long, value_name = "N", default_value_t = afala_sim::instance::DEFAULT_CRLB_MAX_NODES)]
    pub crlb_max_nodes: usize,
    /// Per-node ranges: each node's range is drawn uniformly from
    /// [RMIN, radius] and told to the method (neighbours iff
    /// d ≤ min(r_a, r_b); Theorem 1 uses min(r_q, r_i)).
    #[arg(long, value_name = "RMIN")]
    pub radius_min: Option<f64>,
    /// Line-of-sight error law: `constant` (|e| ≤ e_max, the paper's) or
    /// `affine:A,B` (|e| ≤ A + B·d, 0 ≤ B < 1). The error is a Gaussian of
    /// σ(d) = bound(d)·δ/e_max clipped to ±bound(d); the method is told
    /// the model (docs/design.md §2a).
    #[arg(long, value_name = "constant|affine:A,B", default_value = "constant", value_parser = parse_law)]
    pub error_model: LosLaw,
    /// Fraction of the links that are non-line-of-sight (read long).
    #[arg(long, value_name = "F", default_value_t = 0.0)]
    pub nlos_fraction: f64,
    /// Largest NLOS bias b_nlos: an NLOS link reads long by a bias uniform
    /// in [0, b_nlos]; every link is told this allowance (never short).
    #[arg(long, value_name = "B", default_value_t = 0.0)]
    pub nlos_bias: f64,
    /// UAVs at different heights: true heights uniform in [0, H]; links and
    /// readings are 3-D, localization is horizontal (2.5-D).
    #[arg(long, value_name = "H")]
    pub altitude_spread: Option<f64>,
    /// Barometer error bound E: each altitude is read within ±E (uniform),
    /// and the method is told E. Needs --altitude-spread.
    #[arg(long, value_name = "E", requires = "altitude_spread")]
    pub altitude_eps: Option<f64>,
    /// Simulate a moving swarm over N epochs after the first (random
    /// waypoints at `--speed` per epoch): JSON Lines, one per epoch, of
    /// `afala track` against a fresh localize and SELA on the epoch;
    /// `--plot` draws coverage, RMS and time per epoch.
    #[arg(long, value_name = "N")]
    pub epochs: Option<usize>,
    /// With `--epochs`: the largest displacement per epoch.
    #[arg(long, value_name = "V", default_value_t = 0.2, requires = "epochs")]
    pub speed: f64,
    /// `--link-loss`, `--outliers`, `--outlier-sign`, `--outlier-magnitude`, `--absent`.
    #[command(flatten)]
    pub faults: crate::faults::FaultArgs,
}

/// `constant` or `affine:A,B` ([`LosLaw`]'s `FromStr`, shared with Python).
fn parse_law(s: &str) -> Result<LosLaw, String> {
    s.parse().map_err(|e: LosLawParseError| e.to_string())
}

/// Runs `afala simulate`.
pub fn run(args: Args) -> Result<ExitCode, String> {
    if let Some(epochs) = args.epochs {
        return run_epochs(&args, epochs);
    }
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
        afala: args.afala,
        crlb_max_nodes: args.crlb_max_nodes,
        radius_min: args.radius_min,
        ranging: Ranging {
            law: args.error_model,
            nlos_fraction: args.nlos_fraction,
            nlos_bias: args.nlos_bias,
            altitude: AltitudeSpread::from_options(args.altitude_spread, args.altitude_eps)
                .map_err(|e| e.to_string())?,
        },
        faults: args.faults.model(),
        absent: args.faults.absent,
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

/// `afala simulate --epochs N`: the moving swarm of
/// [`afala_sim::trajectory`], one JSON line per epoch.
fn run_epochs(args: &Args, epochs: usize) -> Result<ExitCode, String> {
    // The moving swarm draws its own per-epoch link loss and ranges with
    // the constant error law; a snapshot-only flag would be silently
    // ignored, so it is an error instead.
    let ignored = [
        ("--outliers", args.faults.outliers != 0.0),
        ("--dmax", args.dmax != 0.0),
        ("--method", args.method != MethodKind::Afala),
        ("--radius-min", args.radius_min.is_some()),
        ("--error-model", args.error_model != LosLaw::Constant),
        ("--nlos-fraction", args.nlos_fraction != 0.0),
        ("--nlos-bias", args.nlos_bias != 0.0),
        ("--altitude-spread", args.altitude_spread.is_some()),
    ];
    if let Some((flag, _)) = ignored.iter().find(|(_, given)| *given) {
        return Err(format!(
            "--epochs takes --speed, --link-loss (per epoch), --absent and the afala \
             settings, not {flag}"
        ));
    }
    let cfg = afala_sim::trajectory::TrackingConfig {
        nodes: args.nodes,
        side: args.side,
        radius: args.radius,
        delta: args.delta,
        eps: args.epsilon.unwrap_or(args.delta),
        epochs,
        speed: args.speed,
        link_loss: args.faults.link_loss,
        absent: args.faults.absent,
        afala: args.afala,
    };
    let metrics = cfg.run(args.seed).map_err(|e| e.to_string())?;
    let mut text = String::new();
    for m in &metrics {
        text += &(serde_json::to_string(m).map_err(|e| e.to_string())? + "\n");
    }
    match (args.json.as_deref(), &args.plot) {
        (None, Some(_)) => {}
        (None | Some("-"), _) => std::io::stdout()
            .write_all(text.as_bytes())
            .map_err(|e| format!("stdout: {e}"))?,
        (Some(path), _) => std::fs::write(path, &text).map_err(|e| format!("{path}: {e}"))?,
    }
    if let Some(path) = &args.plot {
        let title = format!(
            "n = {}, r = {}, speed {}, link loss {}, seed {}",
            cfg.nodes, cfg.radius, cfg.speed, cfg.link_loss, args.seed
        );
        afala_sim::trajectory_chart::tracking_figure(path, &title, &metrics)
            .map_err(|e| e.to_string())?;
    }
    let flips: usize = metrics
        .iter()
        .map(|m| m.track.flips + m.snapshot.flips)
        .sum();
    eprintln!("{} epochs, {flips} flips", metrics.len());
    Ok(ExitCode::SUCCESS)
}

//! `afala sweep`: one of the paper's parameter sweeps (Figs. 5–8) for every
//! method, in parallel, with a progress bar; writes `fig{N}.csv` and one
//! chart per quantity (`fig{N}_fraction`, `_mean_error`, `_flips`, `_gross`)
//! into `--out`. Deterministic for a given `--seed` and `--instances`,
//! whatever the number of threads.
//!
//! ```text
//! afala sweep --figure 6 --instances 100 --out results
//! ```

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use afala_sim::methods::MethodKind;
use afala_sim::sweep::{self, Figure, SweepSpec};

use crate::refine::RefineArg;

/// Arguments of `afala sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which figure of the paper: 5 (initial triangle), 6 (measurement
    /// error), 7 (density), 8 (motion).
    #[arg(long, value_parser = clap::value_parser!(u32).range(5..=8))]
    pub figure: u32,
    /// Random instances per point.
    #[arg(long, default_value_t = 100)]
    pub instances: usize,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "sweep-out")]
    pub out: PathBuf,
    /// Base seed; instance k of point j uses a seed derived from
    /// (seed, j, k).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Methods to run, comma separated (default: all).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub methods: Vec<MethodKind>,
    /// Chart format.
    #[arg(long, value_enum, default_value = "svg")]
    pub format: Format,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// `afala`'s estimation after the certified decisions.
    #[arg(long, value_enum, default_value = "global")]
    pub refine: RefineArg,
}

/// Chart formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Scalable vector graphics.
    Svg,
    /// Bitmap.
    Png,
}

/// Runs `afala sweep`.
pub fn run(args: Args) -> Result<ExitCode, String> {
    let figure = Figure::from_number(args.figure).ok_or("--figure must be 5, 6, 7 or 8")?;
    let mut spec = SweepSpec::paper(figure);
    spec.refinement = args.refine.mode();
    let methods = if args.methods.is_empty() {
        MethodKind::ALL.to_vec()
    } else {
        args.methods.clone()
    };
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let total = (spec.points.len() * args.instances) as u64;
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(
            "{msg} [{elapsed_precise}] {wide_bar} {pos}/{len} instances (eta {eta})",
        )
        .map_err(|e| e.to_string())?,
    );
    bar.set_message(format!("fig {}", args.figure));
    let start = Instant::now();
    let go = || sweep::run(&spec, &methods, args.instances, args.seed, &|| bar.inc(1));
    let rows = match args.threads {
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map_err(|e| e.to_string())?
            .install(go),
        None => go(),
    }
    .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let csv = args.out.join(format!("fig{}.csv", args.figure));
    sweep::write_csv(&rows, &csv).map_err(|e| e.to_string())?;
    let ext = match args.format {
        Format::Svg => "svg",
        Format::Png => "png",
    };
    let charts = sweep::plot(&spec, &rows, &args.out, ext).map_err(|e| e.to_string())?;
    eprintln!(
        "fig {}: {} points x {} instances, {} methods, {:.1} s wall on {} threads; wrote {} and {} charts",
        args.figure,
        spec.points.len(),
        args.instances,
        methods.len(),
        wall,
        args.threads.unwrap_or_else(rayon::current_num_threads),
        csv.display(),
        charts.len()
    );
    for m in &methods {
        let mine: Vec<_> = rows.iter().filter(|r| r.method == *m).collect();
        let flips: usize = mine.iter().map(|r| r.flips).sum();
        let gross: usize = mine.iter().map(|r| r.gross).sum();
        let cpu: f64 = mine.iter().map(|r| r.method_seconds).sum();
        let frac = mine.iter().map(|r| r.fraction).sum::<f64>() / mine.len().max(1) as f64;
        eprintln!(
            "  {:<12} flips {:>6}  gross {:>6}  mean fraction {:>5.1}%  method time {:>7.1} s",
            m.name(),
            flips,
            gross,
            100.0 * frac,
            cpu
        );
    }
    Ok(ExitCode::SUCCESS)
}

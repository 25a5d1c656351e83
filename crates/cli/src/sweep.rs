//! `afala sweep`: one of the paper's parameter sweeps (Figs. 5–8) for every
//! method, in parallel, with a progress bar; writes `fig{N}.csv` and one
//! chart per quantity (`fig{N}_fraction`, `_mean_error`, `_flips`, `_gross`)
//! into `--out`. Deterministic for a given `--seed` and `--instances`,
//! whatever the number of threads.
//!
//! ```text
//! afala sweep --figure 6 --instances 100 --out results
//! ```
//!
//! On a cluster, `--shard K/N` runs only shard K (from 0) of N and writes
//! `fig{N}.shard-K-of-N.json`; `afala sweep merge PARTS… --out DIR` turns
//! the partials of all N shards into the same CSV and charts (see
//! docs/cluster.md).
//!
//! The fault flags of `afala simulate` (`--link-loss`, `--outliers`, …,
//! `--absent`; docs/faults.md) apply to every point of the grid.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use afala_core::settings::AfalaSettings;
use afala_sim::methods::MethodKind;
use afala_sim::sweep::{self, Figure, Partial, Row, Shard, SweepSpec};

/// Arguments of `afala sweep`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct Args {
    /// `merge`: combine the partial files of a sharded sweep.
    #[command(subcommand)]
    pub command: Option<SweepCommand>,
    /// Which figure: 5 (initial triangle), 6 (measurement error), 7
    /// (density), 8 (motion) of the paper, or `faults` (flips and
    /// localized fraction against the fault rate, docs/faults.md).
    #[arg(long, required = true, value_name = "5|6|7|8|faults", value_parser = parse_figure)]
    pub figure: Option<Figure>,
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
    /// Methods to run, comma separated (default: all; for `--figure
    /// faults`: afala, sela, tla).
    #[arg(long, value_enum, value_delimiter = ',')]
    pub methods: Vec<MethodKind>,
    /// Chart format.
    #[arg(long, value_enum, default_value = "svg")]
    pub format: Format,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Run only shard K of N (K from 0; task t goes to shard t mod N) and
    /// write its partial file `fig{N}.shard-K-of-N.json` into --out instead
    /// of the CSV and charts; combine all N with `afala sweep merge`.
    #[arg(long, value_name = "K/N", value_parser = parse_shard)]
    pub shard: Option<Shard>,
    /// `--refine`, `--initial-triangles`, `--joint`, `--no-patch`.
    #[command(flatten)]
    pub afala: AfalaSettings,
    /// `--link-loss`, `--outliers`, `--outlier-sign`, `--outlier-magnitude`,
    /// `--absent` on every point (named in the charts' title).
    #[command(flatten)]
    pub faults: crate::faults::FaultArgs,
}

/// Subcommands of `afala sweep`.
#[derive(Debug, clap::Subcommand)]
pub enum SweepCommand {
    /// Merge the partial files of every shard of one sweep into the CSV and
    /// charts a single run writes.
    Merge(MergeArgs),
}

/// Arguments of `afala sweep merge`.
#[derive(Debug, clap::Args)]
pub struct MergeArgs {
    /// The partial files (`fig{N}.shard-K-of-N.json`), one per shard, any
    /// order.
    #[arg(required = true, value_name = "PARTIAL")]
    pub parts: Vec<PathBuf>,
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "sweep-out")]
    pub out: PathBuf,
    /// Chart format.
    #[arg(long, value_enum, default_value = "svg")]
    pub format: Format,
}

/// Chart formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Scalable vector graphics.
    Svg,
    /// Bitmap.
    Png,
}

impl Format {
    fn ext(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }
}

/// The figure as stderr names it: `fig 6`, `faults`.
fn label(figure: Figure) -> String {
    match figure {
        Figure::Faults => "faults".into(),
        f => format!("fig {}", f.number()),
    }
}

fn parse_figure(s: &str) -> Result<Figure, String> {
    Figure::from_name(s).ok_or_else(|| format!("{s:?}: must be 5, 6, 7, 8 or faults"))
}

fn parse_shard(s: &str) -> Result<Shard, String> {
    s.parse().map_err(|e: sweep::ShardError| e.to_string())
}

/// Runs `afala sweep` (or `afala sweep merge`).
pub fn run(args: Args) -> Result<ExitCode, String> {
    if let Some(SweepCommand::Merge(m)) = args.command {
        return merge(m);
    }
    let figure = args.figure.ok_or("--figure is required")?;
    let number = label(figure);
    let faults = args.faults.model();
    faults.validate().map_err(|e| e.to_string())?;
    let own_faults = figure == Figure::Faults;
    if own_faults
        && (!faults.is_none() || !args.faults.absent.is_default() || args.afala.faults > 0)
    {
        return Err(
            "--figure faults sets its own fault models, absent readings and budgets: \
             drop --link-loss, --outliers, --absent and --faults"
                .into(),
        );
    }
    let mut spec = SweepSpec::paper(figure);
    if !own_faults {
        // The fault figure's points carry their own models: these flags
        // (refused above) would overwrite them with the defaults.
        spec = spec.with_faults(faults, args.faults.absent);
    }
    spec.afala = args.afala;
    let methods = if !args.methods.is_empty() {
        args.methods.clone()
    } else if own_faults {
        vec![MethodKind::Afala, MethodKind::Sela, MethodKind::Tla]
    } else {
        MethodKind::ALL.to_vec()
    };
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let all = spec.points.len() * args.instances;
    let total = args.shard.map_or(all, |s| s.tasks(all).len()) as u64;
    let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template(
            "{msg} [{elapsed_precise}] {wide_bar} {pos}/{len} instances (eta {eta})",
        )
        .map_err(|e| e.to_string())?,
    );
    bar.set_message(match args.shard {
        Some(s) => format!("{number} shard {s}"),
        None => number.clone(),
    });
    let start = Instant::now();
    let tick = || bar.inc(1);
    let go = || match args.shard {
        Some(s) => sweep::run_shard(&spec, &methods, args.instances, args.seed, s, &tick)
            .map(|p| Outcome::Partial(Box::new(p))),
        None => sweep::run(&spec, &methods, args.instances, args.seed, &tick).map(Outcome::Rows),
    };
    let outcome = sweep::on_threads(args.threads, go)
        .and_then(|r| r)
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let wall = start.elapsed().as_secs_f64();
    let threads = args.threads.unwrap_or_else(rayon::current_num_threads);
    match outcome {
        Outcome::Partial(part) => {
            let path = args.out.join(part.file_name());
            part.write(&path).map_err(|e| e.to_string())?;
            eprintln!(
                "{number} shard {}: {} of {} instances, {} methods, {wall:.1} s wall on {threads} threads; wrote {}",
                part.shard,
                part.tasks.len(),
                all,
                methods.len(),
                path.display()
            );
        }
        Outcome::Rows(rows) => {
            let (csv, charts) = sweep::write_outputs(&spec, &rows, &args.out, args.format.ext())
                .map_err(|e| e.to_string())?;
            eprintln!(
                "{}: {} points x {} instances, {} methods, {:.1} s wall on {} threads; wrote {} and {} charts",
                number,
                spec.points.len(),
                args.instances,
                methods.len(),
                wall,
                threads,
                csv.display(),
                charts.len()
            );
            summary(&methods, &rows);
        }
    }
    Ok(ExitCode::SUCCESS)
}

enum Outcome {
    Rows(Vec<Row>),
    Partial(Box<Partial>),
}

/// Runs `afala sweep merge`.
fn merge(args: MergeArgs) -> Result<ExitCode, String> {
    let parts: Vec<Partial> = args
        .parts
        .iter()
        .map(|p| Partial::read(p))
        .collect::<Result<_, _>>()
        .map_err(|e| e.to_string())?;
    let merged = sweep::merge(&parts).map_err(|e| e.to_string())?;
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let (csv, charts) =
        sweep::write_outputs(&merged.spec, &merged.rows, &args.out, args.format.ext())
            .map_err(|e| e.to_string())?;
    eprintln!(
        "{}: merged {} shards ({} points x {} instances, {} methods); wrote {} and {} charts",
        label(merged.spec.figure),
        parts.len(),
        merged.spec.points.len(),
        merged.instances,
        merged.methods.len(),
        csv.display(),
        charts.len()
    );
    summary(&merged.methods, &merged.rows);
    Ok(ExitCode::SUCCESS)
}

/// Per-method totals on stderr.
fn summary(methods: &[MethodKind], rows: &[Row]) {
    for m in methods {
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
}

//! `afala localize`: localize a measured network read from a JSON file (no
//! ground truth needed).
//!
//! Input: the `NetworkSpec` serde form,
//! `{"nodes": N, "eps": E, "edges": [{"a": 0, "b": 1, "distance": 20.1}, …]}`
//! (or `"e_max"` and `"d_max"` instead of `"eps"`), optionally with
//! `"ranges"` (one per node), `"error_model"` and `"altitudes"`
//! (`[{"h": 12.0, "eps": 0.3}, …]`: the distances are then 3-D and the
//! network is localized in the horizontal plane; docs/design.md §2a),
//! `"absent": "unknown"` (a pair not measured may be within range: lost
//! links) and `"out_of_range": [[a, b], …]` (pairs known to be out of
//! range; docs/faults.md). `--absent` overrides the file's reading.
//! Output: JSON with
//! `params`, per-node `estimate`, `reference`, `provenance` and
//! `unlocalized_reason`, and `metrics`. Each provenance's `config` is in the
//! input format of `afala check`, so decisions can be re-checked with
//! `jq -c '.nodes[].provenance.config | select(.)' out.json | afala check`.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use afala_core::localizer::{Localization, Refinement};
use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::{Network, NetworkSpec};
use afala_core::report::{LocalizeReport, ReportSettings, TriangleRule};
use afala_core::settings::AfalaSettings;
use afala_geom::ShortFloat;
use afala_sim::plot::{EstimatePicture, estimate_figure};

/// Arguments of `afala localize`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The network: JSON `{"nodes":N,"eps":E,"edges":[{"a":0,"b":1,"distance":D},…]}`
    /// (`-` reads stdin).
    #[arg(long, value_name = "PATH")]
    pub input: PathBuf,
    /// Where to write the result JSON (`-` for stdout). Default: stdout when
    /// no `--plot` is given.
    #[arg(long, value_name = "PATH|-")]
    pub json: Option<String>,
    /// Draw the estimates as SVG (the simulator's network picture without
    /// ground truth: measured links between localized nodes, initial
    /// triangle in blue).
    #[arg(long, value_name = "PATH.svg")]
    pub plot: Option<PathBuf>,
    /// Initial triangle rule.
    #[arg(long, value_enum, default_value = "special")]
    pub triangle: TriangleChoice,
    /// `--given`, `--range`, `--seed`.
    #[command(flatten)]
    pub pick: TriangleArgs,
    /// `--refine`, `--initial-triangles`, `--joint`, `--no-patch`, `--faults`.
    #[command(flatten)]
    pub afala: AfalaSettings,
    /// Same as `--refine none` (kept for old scripts).
    #[arg(long)]
    pub no_refine: bool,
    /// How pairs not measured are read, overriding the input's `"absent"`:
    /// `out_of_range` (the paper's link model, the default) or `unknown`
    /// (they may be within range; only the input's `"out_of_range"` pairs
    /// are read as far apart).
    #[arg(long, value_name = "out_of_range|unknown", value_parser = crate::faults::parse_absent)]
    pub absent: Option<afala_core::network::AbsentReading>,
}

/// How the initial triangle is picked besides its rule, the flags `afala
/// localize` and `afala track` share.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct TriangleArgs {
    /// Use this initial triangle o,p,q instead of a rule.
    #[arg(long, value_name = "O,P,Q", value_parser = parse_triple)]
    pub given: Option<[usize; 3]>,
    /// Communication range for the special rule (default: the largest
    /// measured distance).
    #[arg(long)]
    pub range: Option<f64>,
    /// Seed for the triangle choice.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

impl TriangleArgs {
    /// The initial triangle: the given one, else `choice` with the seed and
    /// range.
    pub fn initial(&self, choice: TriangleChoice) -> InitialTriangle {
        match self.given {
            Some(t) => InitialTriangle::Given(t),
            None => InitialTriangle::Choose {
                choice,
                seed: self.seed,
                range: self.range,
            },
        }
    }

    /// The report's settings for `input` (the rule `choice` unless a
    /// triangle is given) and the refinement `refine`.
    pub fn report(
        &self,
        input: String,
        choice: TriangleChoice,
        refine: Refinement,
    ) -> ReportSettings {
        ReportSettings {
            input,
            triangle: match self.given {
                Some(_) => TriangleRule::Given,
                None => choice.into(),
            },
            range: self.range,
            seed: self.seed,
            refine,
        }
    }
}

impl Args {
    /// The settings, with `--no-refine` read as `--refine none`.
    fn settings(&self) -> AfalaSettings {
        let mut settings = self.afala;
        if self.no_refine {
            settings.refine = Refinement::None;
        }
        settings
    }
}

/// Runs `afala localize`.
pub fn run(args: Args) -> Result<ExitCode, String> {
    if let Some(path) = &args.plot
        && !path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        return Err(format!(
            "{}: --plot writes SVG; the name must end in .svg",
            path.display()
        ));
    }
    let text = read_input(&args.input)?;
    let mut spec: NetworkSpec = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a network JSON: {e}", args.input.display()))?;
    if let Some(absent) = args.absent {
        spec.absent = absent;
    }
    let net = Network::from_spec(&spec).map_err(|e| format!("{}: {e}", args.input.display()))?;
    let initial = args.pick.initial(args.triangle);
    let result = afala_estimate::localizer(args.settings().into())
        .localize_from(&net, initial)
        .map_err(|e| e.to_string())?;
    let settings = args.pick.report(
        args.input.display().to_string(),
        args.triangle,
        args.settings().refine,
    );
    let out = LocalizeReport::new(&settings, &net, &result);
    if result.stats.inconsistent > 0 || !result.suspects.is_empty() {
        eprintln!(
            "afala: warning: {} reference(s) were inconsistent and {} reading(s) are suspect \
             (listed in \"suspects\"): some measurement is outside its bound, so the no-flip \
             guarantee does not hold for this network; no localized node's decision rests on \
             a suspect{}",
            result.stats.inconsistent,
            result.suspects.len(),
            if args.afala.faults == 0 {
                " (--faults K accepts only decisions that survive K wrong readings)"
            } else {
                ""
            }
        );
    }
    if let Some(warning) = afala_sim::simulate::bent_warning(&out.metrics.self_check) {
        eprintln!("afala: {warning}");
    }
    let text = serde_json::to_string(&out).map_err(|e| e.to_string())? + "\n";
    match (args.json.as_deref(), &args.plot) {
        (Some("-"), _) | (None, None) => std::io::stdout()
            .write_all(text.as_bytes())
            .map_err(|e| format!("stdout: {e}"))?,
        (Some(path), _) => std::fs::write(path, &text).map_err(|e| format!("{path}: {e}"))?,
        (None, Some(_)) => {}
    }
    if let Some(path) = &args.plot {
        plot(path, &net, &result)?;
    }
    Ok(ExitCode::SUCCESS)
}

pub(crate) fn parse_triple(s: &str) -> Result<[usize; 3], String> {
    let ids: Vec<usize> = s
        .split(',')
        .map(|t| t.trim().parse::<usize>().map_err(|e| format!("{t:?}: {e}")))
        .collect::<Result<_, _>>()?;
    <[usize; 3]>::try_from(ids).map_err(|v| format!("expected three ids o,p,q, got {}", v.len()))
}

fn read_input(path: &PathBuf) -> Result<String, String> {
    if path.as_os_str() == "-" {
        let mut s = String::new();
        std::io::stdin()
            .read_to_string(&mut s)
            .map_err(|e| format!("stdin: {e}"))?;
        Ok(s)
    } else {
        std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))
    }
}

/// The estimates drawn with the simulator's network picture (no ground
/// truth: [`EstimatePicture`]), the title saying how many were localized.
fn plot(path: &Path, net: &Network, result: &Localization) -> Result<(), String> {
    let links: Vec<(usize, usize)> = net.edges().map(|e| (e.a, e.b)).collect();
    let pic = EstimatePicture {
        title: format!(
            "afala localize: {} of {} nodes localized (ε = {})",
            result.localized(),
            net.len(),
            ShortFloat(net.eps())
        ),
        estimates: &result.estimates,
        initial: result.initial,
        links: &links,
    };
    estimate_figure(path, &pic).map_err(|e| e.to_string())
}

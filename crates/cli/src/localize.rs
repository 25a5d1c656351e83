//! `afala localize`: localize a measured network read from a JSON file (no
//! ground truth needed).
//!
//! Input: the `NetworkSpec` serde form,
//! `{"nodes": N, "eps": E, "edges": [{"a": 0, "b": 1, "distance": 20.1}, …]}`
//! (or `"e_max"` and `"d_max"` instead of `"eps"`), optionally with
//! `"ranges"` (one per node), `"error_model"` and `"altitudes"`
//! (`[{"h": 12.0, "eps": 0.3}, …]`: the distances are then 3-D and the
//! network is localized in the horizontal plane; docs/design.md §2a).
//! Output: JSON with
//! `params`, per-node `estimate`, `reference`, `provenance` and
//! `unlocalized_reason`, and `metrics`. Each provenance's `config` is in the
//! input format of `afala check`, so decisions can be re-checked with
//! `jq -c '.nodes[].provenance.config | select(.)' out.json | afala check`.

use std::fmt::Write as _;
use std::io::{Read, Write};
use std::path::PathBuf;
use std::process::ExitCode;

use afala_core::localizer::{Localization, Localizer, Refinement};
use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::{Network, NetworkSpec};
use afala_core::report::{LocalizeReport, ReportSettings, TriangleRule};
use afala_core::settings::AfalaSettings;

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
    /// Draw the estimates as SVG (measured links between localized nodes,
    /// initial triangle in blue).
    #[arg(long, value_name = "PATH.svg")]
    pub plot: Option<PathBuf>,
    /// Initial triangle rule.
    #[arg(long, value_enum, default_value = "special")]
    pub triangle: TriangleChoice,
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
    /// `--refine`, `--initial-triangles`, `--joint`, `--no-patch`.
    #[command(flatten)]
    pub afala: AfalaSettings,
    /// Same as `--refine none` (kept for old scripts).
    #[arg(long)]
    pub no_refine: bool,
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
    let spec: NetworkSpec = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a network JSON: {e}", args.input.display()))?;
    let net = Network::from_spec(&spec).map_err(|e| format!("{}: {e}", args.input.display()))?;
    let initial = match &args.given {
        Some(t) => InitialTriangle::Given(*t),
        None => InitialTriangle::Choose {
            choice: args.triangle,
            seed: args.seed,
            range: args.range,
        },
    };
    let result = Localizer::new(args.settings().into())
        .localize(&net, initial)
        .map_err(|e| e.to_string())?;
    let settings = ReportSettings {
        input: args.input.display().to_string(),
        triangle: match args.given {
            Some(_) => TriangleRule::Given,
            None => args.triangle.into(),
        },
        range: args.range,
        seed: args.seed,
        refine: args.settings().refine,
    };
    let out = LocalizeReport::new(&settings, &net, &result);
    if result.stats.inconsistent > 0 {
        eprintln!(
            "afala: warning: {} reference(s) were inconsistent: some measurement is outside ±ε, \
             so the no-flip guarantee does not hold for this network",
            result.stats.inconsistent
        );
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
        std::fs::write(path, svg(&net, &result)).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(ExitCode::SUCCESS)
}

fn parse_triple(s: &str) -> Result<[usize; 3], String> {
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

/// A plain SVG of the estimates: measured links between localized nodes in
/// grey, localized nodes as red dots with their ids, the initial triangle in
/// blue. Unlocalized nodes have no position and are listed in the title.
fn svg(net: &Network, result: &Localization) -> String {
    let pts: Vec<(usize, [f64; 2])> = result
        .estimates
        .iter()
        .enumerate()
        .filter_map(|(i, e)| e.map(|z| (i, z)))
        .collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for (_, z) in &pts {
        for k in 0..2 {
            lo[k] = lo[k].min(z[k]);
            hi[k] = hi[k].max(z[k]);
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9);
    let (size, pad) = (800.0, 40.0);
    let k = (size - 2.0 * pad) / span;
    // y grows upwards in the network frame, downwards in SVG.
    let map = |z: [f64; 2]| (pad + (z[0] - lo[0]) * k, size - pad - (z[1] - lo[1]) * k);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{h}" viewBox="0 0 {size} {h}">"#,
        h = size + 30.0
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="10" y="{y}" font-family="sans-serif" font-size="14">afala localize: {} of {} nodes localized (ε = {}), network frame</text>"#,
        result.localized(),
        net.len(),
        net.eps(),
        y = size + 20.0
    );
    for e in net.edges() {
        if let (Some(a), Some(b)) = (result.estimates[e.a], result.estimates[e.b]) {
            let (a, b) = (map(a), map(b));
            let _ = writeln!(
                s,
                r##"<line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}" stroke="#ccc" stroke-width="0.5"/>"##,
                a.0, a.1, b.0, b.1
            );
        }
    }
    let t = result.initial;
    let tri: Vec<String> = t
        .iter()
        .filter_map(|&v| result.estimates[v])
        .map(|z| {
            let m = map(z);
            format!("{:.2},{:.2}", m.0, m.1)
        })
        .collect();
    let _ = writeln!(
        s,
        r##"<polygon points="{}" fill="none" stroke="#1f4fd1" stroke-width="2"/>"##,
        tri.join(" ")
    );
    for (i, z) in &pts {
        let m = map(*z);
        let color = if t.contains(i) { "#1f4fd1" } else { "#d62728" };
        let _ = writeln!(
            s,
            r#"<circle cx="{:.2}" cy="{:.2}" r="3" fill="{color}"/><text x="{:.2}" y="{:.2}" font-family="sans-serif" font-size="9">{i}</text>"#,
            m.0,
            m.1,
            m.0 + 4.0,
            m.1 - 4.0
        );
    }
    s.push_str("</svg>\n");
    s
}

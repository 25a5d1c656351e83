//! `afala track`: localize a moving swarm epoch after epoch, each epoch on
//! the certified intervals carried from the earlier ones
//! (`afala_core::tracker`, docs/tracking.md).
//!
//! Input: JSON Lines, one epoch a line,
//! `{"epoch": k, "motion": m | "motions": [m_0, …], "edges": [{"a":0,"b":1,"distance":20.1}, …]}`
//! (edges as in `afala localize`, own bounds allowed), epochs strictly
//! increasing; the first line also carries `"nodes"`, the bound (`"eps"`,
//! or `"e_max"` and `"d_max"`) and optionally `"ranges"` and `"absent"`
//! (`"unknown"`: a pair missing from an epoch may be in range), and its motion
//! may be left out. Output: JSON Lines, one line per epoch, `afala
//! localize`'s report (`params`, `nodes`, `metrics`) with `"epoch"` first
//! and `"carried": true` on a node whose side was carried from the
//! previous epoch;
//! the estimates stay in one frame across epochs. Each epoch's line is
//! written as soon as it is localized, so a stream cut mid-line keeps every
//! complete epoch's output before the error.

use std::io::{BufRead, BufReader, Write};
use std::path::PathBuf;
use std::process::ExitCode;

use afala_core::methods::{InitialTriangle, TriangleChoice};
use afala_core::network::{AbsentReading, EdgeSpec, ErrorBound};
use afala_core::report::LocalizeReport;
use afala_core::settings::AfalaSettings;
use afala_core::tracker::Motion;
use serde::{Deserialize, Serialize};

use crate::localize::TriangleArgs;

/// Arguments of `afala track`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The epochs, JSON Lines (default, or `-`: stdin).
    #[arg(long, value_name = "PATH")]
    pub input: Option<PathBuf>,
    /// Initial triangle rule (default: the special rule, then any triangle
    /// where it finds none, in every epoch).
    #[arg(long, value_enum)]
    pub triangle: Option<TriangleChoice>,
    /// `--given` (in every epoch), `--range`, `--seed`.
    #[command(flatten)]
    pub pick: TriangleArgs,
    /// `--refine`, `--initial-triangles`, `--joint`, `--no-patch`.
    #[command(flatten)]
    pub afala: AfalaSettings,
}

/// One input line.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct EpochLine {
    epoch: u64,
    motion: Option<f64>,
    motions: Option<Vec<f64>>,
    edges: Vec<EdgeSpec>,
    nodes: Option<usize>,
    eps: Option<f64>,
    e_max: Option<f64>,
    d_max: Option<f64>,
    ranges: Option<Vec<f64>>,
    absent: Option<AbsentReading>,
}

/// One output line: the epoch, then `afala localize`'s report.
#[derive(Serialize)]
struct EpochReport<'a> {
    epoch: u64,
    #[serde(flatten)]
    report: &'a LocalizeReport,
}

/// Runs `afala track`.
pub fn run(args: Args) -> Result<ExitCode, String> {
    let name = match &args.input {
        Some(p) if p.as_os_str() != "-" => p.display().to_string(),
        _ => "-".to_string(),
    };
    let reader: Box<dyn BufRead> = match &args.input {
        Some(p) if p.as_os_str() != "-" => Box::new(BufReader::new(
            std::fs::File::open(p).map_err(|e| format!("{name}: {e}"))?,
        )),
        _ => Box::new(std::io::stdin().lock()),
    };
    // No rule and no triangle: the rules of `Localizer::localize`.
    let initial = (args.pick.given.is_some() || args.triangle.is_some()).then(|| {
        args.pick
            .initial(args.triangle.unwrap_or(TriangleChoice::Special))
    });
    let settings = args.pick.report(
        name.clone(),
        args.triangle.unwrap_or(TriangleChoice::Special),
        args.afala.refine,
    );
    let mut tracker: Option<afala_estimate::Tracker> = None;
    let mut last_epoch: Option<u64> = None;
    let mut out = std::io::stdout().lock();
    for (index, line) in reader.lines().enumerate() {
        let at = |e: String| format!("{name}: line {}: {e}", index + 1);
        let line = line.map_err(|e| at(e.to_string()))?;
        if line.trim().is_empty() {
            continue;
        }
        let epoch: EpochLine = serde_json::from_str(&line).map_err(|e| {
            at(if e.is_eof() {
                format!("a cut line, not a complete epoch JSON: {e}")
            } else {
                format!("not an epoch line: {e}")
            })
        })?;
        let t = match tracker.as_mut() {
            Some(t) => {
                if epoch.nodes.is_some()
                    || epoch.eps.is_some()
                    || epoch.e_max.is_some()
                    || epoch.d_max.is_some()
                    || epoch.ranges.is_some()
                    || epoch.absent.is_some()
                {
                    return Err(at(
                        "\"nodes\", the bound, \"ranges\" and \"absent\" belong on the first line only".into(),
                    ));
                }
                t
            }
            None => tracker.insert(first_tracker(&epoch, &args, initial).map_err(at)?),
        };
        let motion = match (epoch.motion, epoch.motions) {
            (Some(_), Some(_)) => {
                return Err(at("give \"motion\" or \"motions\", not both".into()));
            }
            (Some(m), None) => Motion::Global(m),
            (None, Some(ms)) => Motion::PerNode(ms),
            (None, None) if last_epoch.is_none() => Motion::Global(0.0),
            (None, None) => {
                return Err(at(
                    "no \"motion\" (or \"motions\"): every epoch after the first needs the \
                     displacement bound since the previous one"
                        .into(),
                ));
            }
        };
        let result = t
            .update_epoch(epoch.epoch, &epoch.edges, &motion)
            .map_err(|e| at(e.to_string()))?;
        last_epoch = Some(epoch.epoch);
        let net = t.network().ok_or_else(|| at("no network".into()))?;
        if result.stats.inconsistent > 0 {
            eprintln!(
                "afala: warning: epoch {}: {} reference(s) were inconsistent: some measurement \
                 is outside its bound, so the no-flip guarantee does not hold for this epoch",
                epoch.epoch, result.stats.inconsistent
            );
        }
        let report = LocalizeReport::new(&settings, net, &result);
        let text = serde_json::to_string(&EpochReport {
            epoch: epoch.epoch,
            report: &report,
        })
        .map_err(|e| e.to_string())?;
        writeln!(out, "{text}")
            .and_then(|()| out.flush())
            .map_err(|e| format!("stdout: {e}"))?;
    }
    Ok(ExitCode::SUCCESS)
}

/// The tracker the first line sets up: its node count, bound and ranges.
fn first_tracker(
    epoch: &EpochLine,
    args: &Args,
    initial: Option<InitialTriangle>,
) -> Result<afala_estimate::Tracker, String> {
    let nodes = epoch
        .nodes
        .ok_or("the first line needs \"nodes\" (and the bound \"eps\")")?;
    let bound = match (epoch.eps, epoch.e_max, epoch.d_max) {
        (Some(eps), None, None) => ErrorBound::Eps { eps },
        (None, Some(e_max), Some(d_max)) => ErrorBound::Motion { e_max, d_max },
        (None, None, None) => return Err("the first line needs the bound \"eps\"".into()),
        _ => return Err("give \"eps\", or \"e_max\" and \"d_max\", once".into()),
    };
    afala_core::network::Network::with_bound(nodes, bound, &[]).map_err(|e| e.to_string())?;
    let mut tracker = afala_estimate::tracker(nodes, bound.eps(), args.afala.into())
        .map_err(|e| e.to_string())?;
    if let Some(initial) = initial {
        tracker = tracker.with_initial(initial);
    }
    if let Some(r) = &epoch.ranges {
        tracker = tracker.with_ranges(r.clone()).map_err(|e| e.to_string())?;
    }
    if let Some(absent) = epoch.absent {
        tracker = tracker.with_absent(absent);
    }
    Ok(tracker)
}

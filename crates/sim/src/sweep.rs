//! The paper's parameter sweeps (§V, Figs. 5–8), run for every method in
//! parallel and deterministically.
//!
//! | figure | varies | fixed | series |
//! |---|---|---|---|
//! | 5 | δ ∈ {0, 0.02, 0.2, 0.5, 1, 1.5, 2, 2.5, 3}, panels n ∈ {50, 100, 150} | r = 30, d_max = 0 | method × {random, special} triangle |
//! | 6 | δ (same grid), panels r ∈ {20, 30, 40} | n = 100, special, d_max = 0 | method |
//! | 7 | n ∈ {50, 75, …, 200} | r = 30, δ = 0.5, special, d_max = 0 | method |
//! | 8 | d_max ∈ {0, 0.2, …, 2} | n = 150, r = 20, δ = 0.2, special | method |
//!
//! The paper does not state n for Fig. 5 (its text discusses n = 100 and
//! "every network density"), nor δ for Figs. 7 and 8: the choices above are
//! ours. Everywhere ε = e_max + d_max with e_max = δ.
//!
//! Determinism: instance k of point j uses the seed
//! [`instance_seed`]`(base, j, k)`, for the network and (the same value) for
//! the initial-triangle draw; every method and both triangle rules run on the
//! same instance. Results are gathered in index order, so they do not depend
//! on the number of threads. `afala simulate` builds its instance and draws
//! its triangle from `--seed` the same way, so the CSV's `worst_seed` of a
//! row can be re-run (and drawn) alone with the row's parameters.

use std::io::Write;
use std::path::Path;
#[cfg(feature = "plot")]
use std::path::PathBuf;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use afala_core::localizer::Refinement;
use afala_core::methods::TriangleChoice;

use crate::SimError;
use crate::instance::{Instance, InstanceConfig};
use crate::methods::MethodKind;
use crate::metrics::Metrics;
#[cfg(feature = "plot")]
use crate::plot::{LineChart, Panel, Series, line_chart};
use crate::seed::instance_seed;

/// The δ grid of Figs. 5 and 6.
pub const DELTAS: [f64; 9] = [0.0, 0.02, 0.2, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0];

/// One of the paper's figures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Figure {
    /// Fig. 5: initial triangle.
    Fig5,
    /// Fig. 6: measurement error.
    Fig6,
    /// Fig. 7: network density.
    Fig7,
    /// Fig. 8: node motion.
    Fig8,
}

impl Figure {
    /// From the paper's number.
    pub fn from_number(n: u32) -> Option<Self> {
        match n {
            5 => Some(Figure::Fig5),
            6 => Some(Figure::Fig6),
            7 => Some(Figure::Fig7),
            8 => Some(Figure::Fig8),
            _ => None,
        }
    }

    /// The paper's number.
    pub fn number(self) -> u32 {
        match self {
            Figure::Fig5 => 5,
            Figure::Fig6 => 6,
            Figure::Fig7 => 7,
            Figure::Fig8 => 8,
        }
    }
}

/// One point of a sweep: an instance configuration, its panel and x value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// Index within the sweep (drives the seeds).
    pub index: usize,
    /// Panel label ("r = 20", "n = 100", or "").
    pub panel: String,
    /// X value.
    pub x: f64,
    /// The instances' configuration.
    pub config: InstanceConfig,
}

/// A whole sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepSpec {
    /// Which figure.
    pub figure: Figure,
    /// Title for the charts.
    pub title: String,
    /// Name of the x variable (CSV column).
    pub x_name: String,
    /// X axis label with unit.
    pub x_label: String,
    /// The points, panel by panel.
    pub points: Vec<SweepPoint>,
    /// Triangle rules run on every instance.
    pub triangles: Vec<TriangleChoice>,
    /// `afala`'s estimation after the decisions.
    pub refinement: Refinement,
}

impl SweepSpec {
    /// The parameter grid of `figure`.
    pub fn paper(figure: Figure) -> Self {
        let mut points = Vec::new();
        let mut push = |panel: String, x: f64, config: InstanceConfig| {
            let index = points.len();
            points.push(SweepPoint {
                index,
                panel,
                x,
                config,
            });
        };
        let special = vec![TriangleChoice::Special];
        match figure {
            Figure::Fig5 => {
                for n in [50, 100, 150] {
                    for d in DELTAS {
                        push(format!("n = {n}"), d, InstanceConfig::new(n, 30.0, d));
                    }
                }
                Self {
                    figure,
                    title: "Fig. 5: initial triangle (r = 30, d_max = 0)".into(),
                    x_name: "delta".into(),
                    x_label: "measurement error δ (units)".into(),
                    points,
                    triangles: vec![TriangleChoice::Random, TriangleChoice::Special],
                    refinement: Refinement::default(),
                }
            }
            Figure::Fig6 => {
                for r in [20.0, 30.0, 40.0] {
                    for d in DELTAS {
                        push(format!("r = {r}"), d, InstanceConfig::new(100, r, d));
                    }
                }
                Self {
                    figure,
                    title: "Fig. 6: measurement error (n = 100, special triangle, d_max = 0)"
                        .into(),
                    x_name: "delta".into(),
                    x_label: "measurement error δ (units)".into(),
                    points,
                    triangles: special,
                    refinement: Refinement::default(),
                }
            }
            Figure::Fig7 => {
                for n in (50..=200).step_by(25) {
                    push(String::new(), n as f64, InstanceConfig::new(n, 30.0, 0.5));
                }
                Self {
                    figure,
                    title: "Fig. 7: network density (r = 30, δ = 0.5, special triangle, d_max = 0)"
                        .into(),
                    x_name: "nodes".into(),
                    x_label: "number of nodes n (in 100 × 100 units²)".into(),
                    points,
                    triangles: special,
                    refinement: Refinement::default(),
                }
            }
            Figure::Fig8 => {
                for k in 0..=10 {
                    let d_max = k as f64 / 5.0; // exact decimals: 0.6, not 0.6000000000000001
                    let mut c = InstanceConfig::new(150, 20.0, 0.2);
                    c.d_max = d_max;
                    push(String::new(), d_max, c);
                }
                Self {
                    figure,
                    title: "Fig. 8: node motion (n = 150, r = 20, δ = 0.2, special triangle, ε = δ + d_max)".into(),
                    x_name: "d_max".into(),
                    x_label: "maximum motion d_max (units per time unit)".into(),
                    points,
                    triangles: special,
                    refinement: Refinement::default(),
                }
            }
        }
    }

    /// Panel labels in order of first appearance.
    pub fn panels(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for p in &self.points {
            if !out.contains(&p.panel) {
                out.push(p.panel.clone());
            }
        }
        out
    }
}

/// The aggregate of one point × triangle rule × method over its instances.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    /// Figure number.
    pub figure: u32,
    /// Panel label.
    pub panel: String,
    /// Point index.
    pub point: usize,
    /// X value.
    pub x: f64,
    /// Nodes.
    pub nodes: usize,
    /// Range.
    pub radius: f64,
    /// δ.
    pub delta: f64,
    /// ε told to the methods (e_max + d_max).
    pub epsilon: f64,
    /// d_max.
    pub d_max: f64,
    /// Triangle rule.
    pub triangle: TriangleChoice,
    /// Method.
    pub method: MethodKind,
    /// Instances run.
    pub instances: usize,
    /// Instances where the method could not start (no such triangle); they
    /// count as fraction 0 and contribute no errors.
    pub failed: usize,
    /// Mean localized fraction over all instances (initial triangle
    /// included).
    pub fraction: f64,
    /// Mean error pooled over all localized non-initial nodes of all
    /// instances (`None` when there are none).
    pub mean_error: Option<f64>,
    /// Total flips.
    pub flips: usize,
    /// Flips per instance.
    pub flips_per_instance: f64,
    /// Total gross errors (error > r/2).
    pub gross: usize,
    /// Localized non-initial nodes, total.
    pub evaluated: usize,
    /// Largest error seen.
    pub max_error: f64,
    /// Seed of the instance with the largest error (re-run it alone with
    /// `afala simulate --seed`), `None` when nothing was localized.
    pub worst_seed: Option<u64>,
    /// Wall time spent in the method, summed over instances (seconds; with
    /// more threads than free cores this includes time descheduled).
    pub method_seconds: f64,
    /// RMS error after the rigid fit of all localized nodes, pooled over
    /// instances ([`crate::accuracy`]).
    pub rms_fit: Option<f64>,
    /// The Cramér–Rao bound on that RMS, pooled the same way over the
    /// instances that have one.
    pub crlb: Option<f64>,
    /// Median over instances of RMS / CRLB (instances with a ratio).
    pub ratio_median: Option<f64>,
    /// Largest RMS / CRLB of an instance.
    pub ratio_worst: Option<f64>,
    /// Instances with a ratio.
    pub ratio_instances: usize,
    /// Nodes with error above r/2 after the rigid fit, total.
    pub gross_fit: usize,
}

/// Runs `spec` for `methods` with `instances` per point. `progress` is called
/// once per finished instance (from worker threads).
///
/// # Errors
/// [`SimError::BadParameter`] for a configuration out of range.
pub fn run(
    spec: &SweepSpec,
    methods: &[MethodKind],
    instances: usize,
    base_seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Row>, SimError> {
    let combos: Vec<(TriangleChoice, MethodKind)> = spec
        .triangles
        .iter()
        .flat_map(|&t| methods.iter().map(move |&m| (t, m)))
        .collect();
    let tasks: Vec<(usize, usize)> = (0..spec.points.len())
        .flat_map(|p| (0..instances).map(move |k| (p, k)))
        .collect();
    type Cell = (Option<Metrics>, f64, u64);
    let results: Vec<Result<Vec<Cell>, SimError>> = tasks
        .par_iter()
        .map(|&(p, k)| {
            let point = &spec.points[p];
            let seed = instance_seed(base_seed, point.index as u64, k as u64);
            let mut inst = Instance::generate(&point.config, seed)?;
            inst.refinement = spec.refinement;
            let cells = combos
                .iter()
                .map(|&(t, m)| {
                    // The method's own time, without the metrics (the
                    // Cramér–Rao bound is not part of the method).
                    match inst.run(m, t, seed) {
                        Ok(r) => (Some(r.metrics), r.seconds, seed),
                        Err(_) => (None, 0.0, seed),
                    }
                })
                .collect();
            progress();
            Ok(cells)
        })
        .collect();
    let mut per_task = Vec::with_capacity(results.len());
    for r in results {
        per_task.push(r?);
    }
    let mut rows = Vec::new();
    for (p, point) in spec.points.iter().enumerate() {
        for (c, &(triangle, method)) in combos.iter().enumerate() {
            let cells: Vec<&Cell> = (0..instances)
                .map(|k| &per_task[p * instances + k][c])
                .collect();
            let ok: Vec<&Metrics> = cells.iter().filter_map(|c| c.0.as_ref()).collect();
            let evaluated: usize = ok.iter().map(|m| m.evaluated).sum();
            let error_sum: f64 = ok.iter().map(|m| m.error_sum).sum();
            let flips: usize = ok.iter().map(|m| m.flips).sum();
            let cfg = &point.config;
            rows.push(Row {
                figure: spec.figure.number(),
                panel: point.panel.clone(),
                point: point.index,
                x: point.x,
                nodes: cfg.nodes,
                radius: cfg.radius(),
                delta: cfg.delta,
                epsilon: cfg.eps(),
                d_max: cfg.d_max,
                triangle,
                method,
                instances,
                failed: instances - ok.len(),
                fraction: if instances == 0 {
                    0.0
                } else {
                    ok.iter().map(|m| m.fraction).sum::<f64>() / instances as f64
                },
                mean_error: (evaluated > 0).then(|| error_sum / evaluated as f64),
                flips,
                flips_per_instance: if instances == 0 {
                    0.0
                } else {
                    flips as f64 / instances as f64
                },
                gross: ok.iter().map(|m| m.gross).sum(),
                evaluated,
                max_error: ok.iter().map(|m| m.max_error).fold(0.0, f64::max),
                worst_seed: cells
                    .iter()
                    .filter_map(|c| {
                        c.0.as_ref()
                            .filter(|m| m.evaluated > 0)
                            .map(|m| (m.max_error, c.2))
                    })
                    .max_by(|a, b| a.0.total_cmp(&b.0))
                    .map(|(_, s)| s),
                method_seconds: cells.iter().map(|c| c.1).sum(),
                ..pooled_accuracy(&ok)
            });
        }
    }
    Ok(rows)
}

/// The accuracy columns of a row (the other fields are placeholders that
/// the caller overwrites).
fn pooled_accuracy(ok: &[&Metrics]) -> Row {
    let acc: Vec<_> = ok.iter().map(|m| m.accuracy).collect();
    let fitted: usize = acc.iter().map(|a| a.fitted).sum();
    let sq: f64 = acc.iter().map(|a| a.sq_sum).sum();
    let (mut bound_sq, mut bound_n) = (0.0, 0usize);
    for a in &acc {
        if let Some(b) = a.crlb {
            bound_sq += b * b * a.rigid as f64;
            bound_n += a.rigid;
        }
    }
    let mut ratios: Vec<f64> = acc.iter().filter_map(|a| a.ratio).collect();
    ratios.sort_by(f64::total_cmp);
    let median = (!ratios.is_empty()).then(|| {
        let k = ratios.len();
        if k % 2 == 1 {
            ratios[k / 2]
        } else {
            0.5 * (ratios[k / 2 - 1] + ratios[k / 2])
        }
    });
    Row {
        figure: 0,
        panel: String::new(),
        point: 0,
        x: 0.0,
        nodes: 0,
        radius: 0.0,
        delta: 0.0,
        epsilon: 0.0,
        d_max: 0.0,
        triangle: TriangleChoice::Special,
        method: MethodKind::Afala,
        instances: 0,
        failed: 0,
        fraction: 0.0,
        mean_error: None,
        flips: 0,
        flips_per_instance: 0.0,
        gross: 0,
        evaluated: 0,
        max_error: 0.0,
        worst_seed: None,
        method_seconds: 0.0,
        rms_fit: (fitted > 0).then(|| (sq / fitted as f64).sqrt()),
        crlb: (bound_n > 0).then(|| (bound_sq / bound_n as f64).sqrt()),
        ratio_median: median,
        ratio_worst: ratios.last().copied(),
        ratio_instances: ratios.len(),
        gross_fit: acc.iter().map(|a| a.gross_fit).sum(),
    }
}

fn triangle_name(t: TriangleChoice) -> &'static str {
    match t {
        TriangleChoice::Special => "special",
        TriangleChoice::Random => "random",
    }
}

/// The CSV header written by [`write_csv`].
pub const CSV_HEADER: &str = "figure,panel,point,x,nodes,radius,delta,epsilon,d_max,triangle,method,instances,failed,fraction,mean_error,flips,flips_per_instance,gross,evaluated,max_error,worst_seed,method_seconds,rms_fit,crlb,ratio_median,ratio_worst,ratio_instances,gross_fit";

fn opt(v: Option<f64>) -> String {
    v.map(|e| format!("{e:.6}")).unwrap_or_default()
}

/// Writes rows as CSV (header [`CSV_HEADER`]; empty `mean_error` when none).
///
/// # Errors
/// [`SimError::Io`].
pub fn write_csv(rows: &[Row], path: &Path) -> Result<(), SimError> {
    let io = |source| SimError::Io {
        path: path.display().to_string(),
        source,
    };
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).map_err(io)?);
    writeln!(f, "{CSV_HEADER}").map_err(io)?;
    for r in rows {
        writeln!(
            f,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{:.6},{},{},{:.4},{},{},{:.6},{},{:.4},{},{},{},{},{},{}",
            r.figure,
            r.panel.replace(' ', ""),
            r.point,
            r.x,
            r.nodes,
            r.radius,
            r.delta,
            r.epsilon,
            r.d_max,
            triangle_name(r.triangle),
            r.method,
            r.instances,
            r.failed,
            r.fraction,
            r.mean_error.map(|e| format!("{e:.6}")).unwrap_or_default(),
            r.flips,
            r.flips_per_instance,
            r.gross,
            r.evaluated,
            r.max_error,
            r.worst_seed.map(|s| s.to_string()).unwrap_or_default(),
            r.method_seconds,
            opt(r.rms_fit),
            opt(r.crlb),
            opt(r.ratio_median),
            opt(r.ratio_worst),
            r.ratio_instances,
            r.gross_fit
        )
        .map_err(io)?;
    }
    f.flush().map_err(io)
}

/// Which quantity a chart shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Localized fraction (%).
    Fraction,
    /// Mean error (units).
    MeanError,
    /// Flips per instance.
    Flips,
    /// Gross errors per instance.
    Gross,
    /// RMS error after the rigid fit over the Cramér–Rao bound (median
    /// over instances).
    RmsOverCrlb,
}

impl Quantity {
    /// All charted quantities.
    pub const ALL: [Quantity; 5] = [
        Quantity::Fraction,
        Quantity::MeanError,
        Quantity::Flips,
        Quantity::Gross,
        Quantity::RmsOverCrlb,
    ];

    #[cfg(feature = "plot")]
    fn file(self) -> &'static str {
        match self {
            Quantity::Fraction => "fraction",
            Quantity::MeanError => "mean_error",
            Quantity::Flips => "flips",
            Quantity::Gross => "gross",
            Quantity::RmsOverCrlb => "rms_over_crlb",
        }
    }

    #[cfg(feature = "plot")]
    fn label(self) -> &'static str {
        match self {
            Quantity::Fraction => "localized nodes (%)",
            Quantity::MeanError => "mean estimation error (units, log scale)",
            Quantity::Flips => "flipped nodes per instance",
            Quantity::Gross => "gross errors (> r/2) per instance",
            Quantity::RmsOverCrlb => "RMS error after rigid fit / CRLB (median)",
        }
    }

    #[cfg(feature = "plot")]
    fn value(self, r: &Row) -> f64 {
        match self {
            Quantity::Fraction => 100.0 * r.fraction,
            Quantity::MeanError => r.mean_error.unwrap_or(f64::NAN),
            Quantity::Flips => r.flips_per_instance,
            Quantity::Gross => r.gross as f64 / r.instances.max(1) as f64,
            Quantity::RmsOverCrlb => r.ratio_median.unwrap_or(f64::NAN),
        }
    }
}

/// Draws one chart per quantity (panels side by side, one line per method
/// and triangle rule) into `dir` as `fig{N}_{quantity}.{ext}`; returns the
/// files written.
///
/// # Errors
/// [`SimError::Plot`].
#[cfg(feature = "plot")]
pub fn plot(
    spec: &SweepSpec,
    rows: &[Row],
    dir: &Path,
    ext: &str,
) -> Result<Vec<PathBuf>, SimError> {
    let mut files = Vec::new();
    let two = spec.triangles.len() > 1;
    let mut methods: Vec<MethodKind> = rows.iter().map(|r| r.method).collect();
    methods.sort();
    methods.dedup();
    for q in Quantity::ALL {
        let panels = spec
            .panels()
            .into_iter()
            .map(|panel| {
                let mut series = Vec::new();
                for &t in &spec.triangles {
                    // Reverse order: afala is drawn last, on top.
                    for &m in methods.iter().rev() {
                        let points: Vec<(f64, f64)> = rows
                            .iter()
                            .filter(|r| r.panel == panel && r.method == m && r.triangle == t)
                            .map(|r| (r.x, q.value(r)))
                            .collect();
                        let label = if two {
                            format!(
                                "{m} ({}△)",
                                if t == TriangleChoice::Random {
                                    "r"
                                } else {
                                    "s"
                                }
                            )
                        } else {
                            m.to_string()
                        };
                        series.push(Series {
                            label,
                            points,
                            color: MethodKind::ALL.iter().position(|&k| k == m).unwrap_or(0),
                            dashed: t == TriangleChoice::Random,
                        });
                    }
                }
                Panel {
                    title: panel,
                    series,
                }
            })
            .collect();
        let chart = LineChart {
            title: spec.title.clone(),
            x_label: spec.x_label.clone(),
            y_label: q.label().into(),
            log_y: q == Quantity::MeanError,
            y_range: (q == Quantity::Fraction).then_some((0.0, 105.0)),
            panels,
        };
        let path = dir.join(format!("fig{}_{}.{ext}", spec.figure.number(), q.file()));
        line_chart(&path, &chart)?;
        files.push(path);
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grids_match_the_paper() {
        let f6 = SweepSpec::paper(Figure::Fig6);
        assert_eq!(f6.points.len(), 27);
        assert_eq!(f6.panels(), vec!["r = 20", "r = 30", "r = 40"]);
        let f8 = SweepSpec::paper(Figure::Fig8);
        assert_eq!(f8.points.len(), 11);
        assert!((f8.points[10].config.eps() - 2.2).abs() < 1e-12);
        assert_eq!(SweepSpec::paper(Figure::Fig7).points.len(), 7);
        assert_eq!(SweepSpec::paper(Figure::Fig5).triangles.len(), 2);
    }

    #[test]
    fn small_sweep_is_deterministic() {
        let mut spec = SweepSpec::paper(Figure::Fig5);
        spec.points.retain(|p| p.config.nodes == 50 && p.x <= 0.2);
        let methods = [MethodKind::Tla, MethodKind::Sela, MethodKind::RobustQuad];
        let a = run(&spec, &methods, 3, 1, &|| {}).unwrap();
        let b = run(&spec, &methods, 3, 1, &|| {}).unwrap();
        assert_eq!(a.len(), 3 * 2 * 3);
        let strip = |v: &[Row]| {
            v.iter()
                .map(|r| Row {
                    method_seconds: 0.0,
                    ..r.clone()
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(strip(&a), strip(&b));
        assert!(
            a.iter()
                .all(|r| r.fraction > 0.0 || r.failed == r.instances)
        );
    }
}

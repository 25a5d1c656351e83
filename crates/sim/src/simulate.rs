//! One random network of the paper's §V, generated, localized by one method
//! and reported: what `afala simulate` and the Python package's
//! `afala.simulate` both run, so the same seed gives the same network, the
//! same triangle and the same JSON.
//!
//! ```
//! use afala_core::methods::TriangleChoice;
//! use afala_sim::methods::MethodKind;
//! use afala_sim::simulate::SimulateParams;
//! let params = SimulateParams { seed: 3, ..SimulateParams::new(60, 30.0, 0.2) };
//! let sim = params.run()?;
//! let json = serde_json::to_string(&sim.report())?;
//! assert!(json.starts_with(r#"{"params":{"nodes":60,"radius":30.0,"#));
//! assert_eq!(sim.report().metrics.flips, 0);
//! // A right layout passes its own check, which needs no truth.
//! assert!(!sim.report().metrics.self_check.bent);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};

use afala_core::methods::{Point, TriangleChoice};
use afala_core::network::{AbsentReading, NodeId};
use afala_core::settings::AfalaSettings;
use afala_core::solve::self_check::SelfCheck;

use crate::SimError;
use crate::accuracy::CrlbAbsent;
use crate::faults::{FaultKind, FaultModel};
use crate::instance::{Instance, InstanceConfig, Run};
use crate::methods::MethodKind;
use crate::ranging::Ranging;
use crate::scenario::{DEFAULT_SIDE, Ranges};

/// The parameters of `afala simulate` (same names, same defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulateParams {
    /// Number of nodes, uniform in the side × side square.
    pub nodes: usize,
    /// Common communication range.
    pub radius: f64,
    /// Standard deviation δ of the measurement error.
    pub delta: f64,
    /// Clip bound e_max (`None`: δ).
    pub epsilon: Option<f64>,
    /// Largest motion per time unit.
    pub dmax: f64,
    /// Initial triangle rule.
    pub triangle: TriangleChoice,
    /// Localization method.
    pub method: MethodKind,
    /// Seed of the scenario, the errors and the triangle choice.
    pub seed: u64,
    /// Side of the square.
    pub side: f64,
    /// The `afala` method's settings (the other methods ignore them).
    #[serde(flatten)]
    pub afala: AfalaSettings,
    /// Largest rigid subgraph whose Cramér–Rao bound is computed.
    pub crlb_max_nodes: usize,
    /// Per-node ranges uniform in `[radius_min, radius]`, told to the
    /// method (`None`: every node has range `radius`).
    #[serde(default)]
    pub radius_min: Option<f64>,
    /// Error law, NLOS links and altitudes ([`crate::ranging`]; the
    /// default is the paper's model).
    #[serde(default)]
    pub ranging: Ranging,
    /// Faults injected into the links ([`crate::faults`]; none by default).
    #[serde(default, skip_serializing_if = "FaultModel::is_none")]
    pub faults: FaultModel,
    /// How the method reads absent pairs (default: out of range, the
    /// paper's link model).
    #[serde(default, skip_serializing_if = "AbsentReading::is_default")]
    pub absent: AbsentReading,
}

impl SimulateParams {
    /// `nodes` nodes, range `radius`, error `delta`; every other parameter
    /// at the CLI's default (special triangle, afala, seed 0, side 100, no
    /// motion, e_max = δ).
    pub fn new(nodes: usize, radius: f64, delta: f64) -> Self {
        Self {
            nodes,
            radius,
            delta,
            epsilon: None,
            dmax: 0.0,
            triangle: TriangleChoice::Special,
            method: MethodKind::Afala,
            seed: 0,
            side: DEFAULT_SIDE,
            afala: AfalaSettings::default(),
            crlb_max_nodes: crate::instance::DEFAULT_CRLB_MAX_NODES,
            radius_min: None,
            ranging: Ranging::default(),
            faults: FaultModel::default(),
            absent: AbsentReading::default(),
        }
    }

    /// The instance configuration.
    pub fn config(&self) -> InstanceConfig {
        InstanceConfig {
            nodes: self.nodes,
            side: self.side,
            ranges: match self.radius_min {
                Some(min) => Ranges::Uniform {
                    min,
                    max: self.radius,
                },
                None => Ranges::Common(self.radius),
            },
            delta: self.delta,
            e_max: self.epsilon,
            d_max: self.dmax,
            ranging: self.ranging,
            tell_ranges: self.radius_min.is_some(),
            faults: self.faults,
            absent: self.absent,
        }
    }

    /// Generates the instance and runs the method on it.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] naming a parameter out of range, or
    /// [`SimError::Method`] when the method cannot start.
    pub fn run(&self) -> Result<Simulation, SimError> {
        if let Some(min) = self.radius_min
            && !(min.is_finite() && min > 0.0 && min <= self.radius)
        {
            return Err(crate::bad(
                "radius-min",
                min,
                "must be a finite number in (0, radius]",
            ));
        }
        let mut instance = Instance::generate(&self.config(), self.seed)?;
        instance.afala = self.afala;
        instance.crlb_max_nodes = self.crlb_max_nodes;
        let start = Instant::now();
        let run = instance.run(self.method, self.triangle, self.seed)?;
        let total = start.elapsed();
        let elapsed = Duration::from_secs_f64(run.seconds);
        Ok(Simulation {
            params: self.clone(),
            metrics_time: total.saturating_sub(elapsed),
            elapsed,
            instance,
            run,
        })
    }
}

/// A generated instance and one method's run on it.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The parameters.
    pub params: SimulateParams,
    /// The instance (truth and measured network).
    pub instance: Instance,
    /// The method's run (estimates aligned to the truth, metrics).
    pub run: Run,
    /// Wall time of the method.
    pub elapsed: Duration,
    /// Wall time of the metrics (the Cramér–Rao bound dominates).
    pub metrics_time: Duration,
}

/// `params` of the simulate report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimParamsReport {
    /// Nodes.
    pub nodes: usize,
    /// Range.
    pub radius: f64,
    /// δ.
    pub delta: f64,
    /// e_max actually used.
    pub epsilon: f64,
    /// d_max.
    pub dmax: f64,
    /// ε told to the methods.
    pub eps: f64,
    /// Triangle rule.
    pub triangle: TriangleChoice,
    /// Method name.
    pub method: &'static str,
    /// The `afala` method's settings (`refine`, `initial_triangles`, and
    /// `joint` and `patch` when not the defaults).
    #[serde(flatten)]
    pub afala: AfalaSettings,
    /// Seed.
    pub seed: u64,
    /// Side.
    pub side: f64,
    /// The initial triangle used.
    pub initial: [NodeId; 3],
    /// Measured links.
    pub links: usize,
    /// Smallest per-node range, when ranges were drawn.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radius_min: Option<f64>,
    /// The ranging model, when not the paper's.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ranging: Option<Ranging>,
    /// The fault model, when one was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faults: Option<FaultModel>,
    /// How absent pairs were read, when not the default.
    #[serde(skip_serializing_if = "AbsentReading::is_default")]
    pub absent: AbsentReading,
}

/// One node of the simulate report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimNodeReport {
    /// Node id.
    pub id: NodeId,
    /// True position.
    pub truth: Point,
    /// True height, for a simulation with altitudes.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height: Option<f64>,
    /// Estimate in the truth frame, `null` when unlocalized.
    pub estimate: Option<Point>,
    /// The reference that decided its side.
    pub reference: Option<[NodeId; 3]>,
}

/// `metrics` of the simulate report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimMetricsReport {
    /// Localized nodes.
    pub localized: usize,
    /// Localized fraction.
    pub fraction: f64,
    /// Mean error of localized non-initial nodes.
    pub mean_error: Option<f64>,
    /// Flipped nodes.
    pub flips: usize,
    /// Gross errors (> r/2).
    pub gross: usize,
    /// RMS error after the rigid fit of all localized nodes.
    pub rms_fit: Option<f64>,
    /// Mean error after that fit.
    pub mean_fit: Option<f64>,
    /// Largest error after that fit.
    pub max_fit: f64,
    /// Nodes more than r/2 off after that fit.
    pub gross_fit: usize,
    /// Nodes in the rigid subgraph the bound is computed on.
    pub rigid: usize,
    /// The Cramér–Rao bound on the RMS error (`null` with a reason).
    pub crlb: Option<f64>,
    /// Why the bound is absent.
    pub crlb_absent: Option<CrlbAbsent>,
    /// RMS error after the fit over the bound.
    pub rms_over_crlb: Option<f64>,
    /// The links outside their intervals and whether the layout is bent
    /// ([`afala_core::solve::self_check`]), region in the truth frame.
    pub self_check: SelfCheck,
    /// What the fault model injected and what it did, when one was given.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faults: Option<FaultMetrics>,
}

/// `metrics.faults` of the simulate report: the faults injected and the
/// nodes the method certified on the wrong side.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct FaultMetrics {
    /// In-range links never measured.
    pub dropped: usize,
    /// Readings replaced by outliers.
    pub outliers: usize,
    /// Flipped nodes whose side the method certified (`afala`'s every
    /// decided node; the other methods certify none).
    pub wrongly_certified: usize,
}

/// The JSON report of `afala simulate`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimulateReport {
    /// Parameters and what they resolved to.
    pub params: SimParamsReport,
    /// Per node, by id.
    pub nodes: Vec<SimNodeReport>,
    /// Metrics.
    pub metrics: SimMetricsReport,
}

impl Simulation {
    /// The report `afala simulate` writes.
    pub fn report(&self) -> SimulateReport {
        let (p, config) = (&self.params, self.params.config());
        let truth = &self.instance.scenario.positions;
        let m = &self.run.metrics;
        SimulateReport {
            params: SimParamsReport {
                nodes: p.nodes,
                radius: p.radius,
                delta: p.delta,
                epsilon: config.e_max(),
                dmax: p.dmax,
                eps: config.eps(),
                triangle: p.triangle,
                method: p.method.name(),
                afala: p.afala,
                seed: p.seed,
                side: p.side,
                initial: self.run.outcome.initial,
                links: self.instance.network.edge_count(),
                radius_min: p.radius_min,
                ranging: (!p.ranging.is_paper()).then_some(p.ranging),
                faults: (!p.faults.is_none()).then_some(p.faults),
                absent: p.absent,
            },
            nodes: (0..truth.len())
                .map(|i| SimNodeReport {
                    id: i,
                    truth: truth[i],
                    height: self.instance.heights.as_ref().map(|z| z[i]),
                    estimate: self.run.aligned[i],
                    reference: self.run.outcome.references[i],
                })
                .collect(),
            metrics: SimMetricsReport {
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
                self_check: m.self_check,
                faults: (!p.faults.is_none()).then(|| self.fault_metrics()),
            },
        }
    }

    /// The faults injected into the instance and the flips the method
    /// certified.
    pub fn fault_metrics(&self) -> FaultMetrics {
        let faults = &self.instance.faults;
        let dropped = faults
            .iter()
            .filter(|f| f.kind == FaultKind::Dropped)
            .count();
        FaultMetrics {
            dropped,
            outliers: faults.len() - dropped,
            wrongly_certified: if self.params.method == crate::methods::MethodKind::Afala {
                self.run.metrics.flips
            } else {
                0
            },
        }
    }

    /// The title of the network picture.
    pub fn title(&self) -> String {
        let (p, m) = (&self.params, &self.run.metrics);
        format!(
            "{}: n = {}, r = {}, δ = {}, ε = {}{} — {} localized ({:.0}%), {} flips",
            p.method,
            p.nodes,
            p.radius,
            p.delta,
            p.config().eps(),
            if p.dmax > 0.0 {
                format!(", d_max = {}", p.dmax)
            } else {
                String::new()
            },
            m.localized,
            100.0 * m.fraction,
            m.flips
        )
    }

    /// The one-line summary `afala simulate` prints on stderr, ending in
    /// the self-check ([`self_check_line`]); a bent layout's line starts
    /// with a warning.
    pub fn summary(&self) -> String {
        let (p, m) = (&self.params, &self.run.metrics);
        let line = format!(
            "{} on n={} r={} δ={} ε={} ({} triangle {:?}, seed {}): localized {}/{} ({:.1}%), mean error {}, flips {}, gross {}; after rigid fit: RMS {}, gross {}, CRLB {}, RMS/CRLB {}; {:.1} ms (metrics {:.1} ms); {}",
            p.method,
            p.nodes,
            p.radius,
            p.delta,
            p.config().eps(),
            p.triangle.as_str(),
            self.run.outcome.initial,
            p.seed,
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
            self.elapsed.as_secs_f64() * 1e3,
            self.metrics_time.as_secs_f64() * 1e3,
            self_check_line(&m.self_check)
        );
        match bent_warning(&m.self_check) {
            Some(warning) => format!("{warning}\n{line}"),
            None => line,
        }
    }
}

/// The self-check's part of a summary line: `self-check: 12/4,000 links
/// outside their interval (0.30 %), worst 3–17 by 0.41 half-widths`.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// use afala_core::solve::self_check::SelfCheck;
/// use afala_sim::simulate::self_check_line;
/// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
/// let check = SelfCheck::of(&net, &[Some([0.0, 0.0]), Some([3.12, 0.0])]);
/// assert_eq!(
///     self_check_line(&check),
///     "self-check: 1/1 links outside their interval (100.00%), worst 0–1 by 0.20 half-widths"
/// );
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn self_check_line(check: &SelfCheck) -> String {
    let worst = check.worst.map_or_else(String::new, |w| {
        format!(
            ", worst {}–{} by {:.2} half-widths",
            w.a,
            w.b,
            w.half_widths()
        )
    });
    format!(
        "self-check: {}/{} links outside their interval ({:.2}%){worst}",
        check.outside,
        check.links,
        100.0 * check.share
    )
}

/// The warning for a bent layout (`None` when it is not): how many links
/// are far outside and the region they are in. The certified sides hold
/// whatever it says; the positions there are wrong.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// use afala_core::solve::self_check::SelfCheck;
/// use afala_sim::simulate::bent_warning;
/// let net = Network::new(2, 0.1, &[Edge { a: 0, b: 1, distance: 3.0 }])?;
/// let fine = SelfCheck::of(&net, &[Some([0.0, 0.0]), Some([3.05, 0.0])]);
/// assert_eq!(bent_warning(&fine), None);
/// let bent = SelfCheck::of(&net, &[Some([0.0, 0.0]), Some([4.0, 0.0])]);
/// assert!(bent_warning(&bent).unwrap().contains("[0.0, 4.0] × [0.0, 0.0]"));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn bent_warning(check: &SelfCheck) -> Option<String> {
    if !check.bent {
        return None;
    }
    let region = check.region.map_or_else(
        || "no finite position".to_string(),
        |[lo, hi]| {
            format!(
                "[{:.1}, {:.1}] × [{:.1}, {:.1}]",
                lo[0], hi[0], lo[1], hi[1]
            )
        },
    );
    Some(format!(
        "warning: the layout is bent ({} links more than a half-width beyond their interval, {} outside it) \
         in {region}: the positions there are not to be trusted (a certified side holds regardless)",
        check.far, check.outside
    ))
}

fn fmt4(v: Option<f64>) -> String {
    v.map_or("n/a".to_string(), |e| format!("{e:.4}"))
}

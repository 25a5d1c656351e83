//! One seeded instance (scenario plus measured network) and one run of a
//! method on it: the unit every sweep repeats.
//!
//! Randomness: the instance seed drives three independent ChaCha8 streams:
//! 0 for the positions (and drawn ranges), 1 for the measurement errors,
//! 2 for the motion perturbations, one draw per link in link order, and 5
//! for the injected faults ([`crate::faults`], four draws per link). The
//! initial triangle is drawn by the shared selection
//! ([`afala_core::triangle`]) with its own seed, so every method run on the
//! same instance with the same triangle seed starts from the same triangle.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use afala_core::methods::{InitialTriangle, Method, Outcome, Point, TriangleChoice};
use afala_core::network::{
    AbsentReading, Edge, EdgeSpec, ErrorBound, Network, NetworkSpec, NodeId,
};

use crate::SimError;
use afala_core::settings::AfalaSettings;
use afala_estimate::crlb::ErrorVariance;

use crate::accuracy::{BoundMemo, CrlbAbsent, Noise, accuracy_memo};
use crate::align::RigidMotion;
use crate::faults::{Fault, FaultModel};
use crate::measurement::MeasurementModel;
use crate::methods::MethodKind;
use crate::metrics::{Metrics, evaluate};
use crate::motion::MotionModel;
use crate::ranging::{NoVariance, Ranging};
use crate::scenario::{DEFAULT_SIDE, Ranges, Scenario};

/// Above this many rigid nodes the bound is skipped (reported as
/// `too_large`) unless the caller raises [`Instance::crlb_max_nodes`].
pub const DEFAULT_CRLB_MAX_NODES: usize = 3000;

/// Parameters of an instance.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InstanceConfig {
    /// Number of nodes.
    pub nodes: usize,
    /// Side of the square.
    pub side: f64,
    /// Communication ranges.
    pub ranges: Ranges,
    /// Standard deviation δ of the measurement error.
    pub delta: f64,
    /// Clip bound e_max of the measurement error (`None`: δ).
    pub e_max: Option<f64>,
    /// Largest motion per time unit.
    pub d_max: f64,
    /// Ranging beyond the paper's model: distance-dependent error, NLOS
    /// links, altitudes ([`crate::ranging`]); the default is the paper's.
    #[serde(default, skip_serializing_if = "Ranging::is_paper")]
    pub ranging: Ranging,
    /// Tell the method each node's range (`"ranges"`, used by Theorem 1).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub tell_ranges: bool,
    /// Faults injected into the links ([`crate::faults`]); none by default
    /// (the paper's model).
    #[serde(default, skip_serializing_if = "FaultModel::is_none")]
    pub faults: FaultModel,
    /// How the network told to the methods reads its absent pairs
    /// (`"absent"` of the network JSON; the default is the paper's).
    #[serde(default, skip_serializing_if = "AbsentReading::is_default")]
    pub absent: AbsentReading,
}

impl InstanceConfig {
    /// `nodes` nodes, common range `radius`, error δ = `delta`, e_max = δ,
    /// no motion, the paper's 100 × 100 square.
    pub fn new(nodes: usize, radius: f64, delta: f64) -> Self {
        Self {
            nodes,
            side: DEFAULT_SIDE,
            ranges: Ranges::Common(radius),
            delta,
            e_max: None,
            d_max: 0.0,
            ranging: Ranging::default(),
            tell_ranges: false,
            faults: FaultModel::default(),
            absent: AbsentReading::default(),
        }
    }

    /// The measurement clip bound e_max.
    pub fn e_max(&self) -> f64 {
        self.e_max.unwrap_or(self.delta)
    }

    /// The bound the methods are told: ε = e_max + d_max.
    pub fn eps(&self) -> f64 {
        self.e_max() + self.d_max
    }

    /// The nominal range (see [`Ranges::nominal`]).
    pub fn radius(&self) -> f64 {
        self.ranges.nominal()
    }
}

/// A generated instance: truth and measurements.
#[derive(Debug, Clone)]
pub struct Instance {
    /// Its parameters.
    pub config: InstanceConfig,
    /// Its seed.
    pub seed: u64,
    /// The truth.
    pub scenario: Scenario,
    /// The measured network the methods see.
    pub network: Network,
    /// True heights, for an instance with altitudes.
    pub heights: Option<Vec<f64>>,
    /// The faults injected, in link order (empty without a fault model).
    pub faults: Vec<Fault>,
    /// The Cramér–Rao bound is computed up to this many rigid nodes
    /// (default [`DEFAULT_CRLB_MAX_NODES`]; its cost, the selected inverse
    /// of a simplicial Cholesky factor, grows much faster than the
    /// localization's: 6 min at 10,000 nodes of the scaling bench).
    pub crlb_max_nodes: usize,
    /// The `afala` method's settings (the other methods ignore them;
    /// default: the localizer's).
    pub afala: AfalaSettings,
    /// The Cramér–Rao bounds computed so far, shared by the methods run
    /// on this instance.
    bounds: BoundMemo,
}

/// One method run on one instance.
#[derive(Debug, Clone)]
pub struct Run {
    /// Method name.
    pub method: &'static str,
    /// The method's outcome (estimates in its own frame).
    pub outcome: Outcome,
    /// The estimates in the truth frame.
    pub aligned: Vec<Option<Point>>,
    /// The alignment used.
    pub motion: RigidMotion,
    /// The metrics.
    pub metrics: Metrics,
    /// Wall time of the method alone (seconds), without the metrics.
    pub seconds: f64,
}

fn stream(seed: u64, s: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(s);
    rng
}

impl Instance {
    /// Generates the instance of `config` with `seed`.
    ///
    /// # Errors
    /// [`SimError::BadParameter`] for parameters out of range.
    pub fn generate(config: &InstanceConfig, seed: u64) -> Result<Self, SimError> {
        if !config.ranging.is_paper() || config.tell_ranges {
            return Self::generate_ranging(config, seed);
        }
        let (measurement, motion, scenario) = Self::models_and_scenario(config, seed)?;
        let (mut err_rng, mut mot_rng) = (stream(seed, 1), stream(seed, 2));
        let mut edges: Vec<Edge> = scenario
            .links()
            .into_iter()
            .map(|(a, b, d)| {
                let m = motion.perturbation(&mut mot_rng);
                Edge {
                    a,
                    b,
                    distance: measurement.measure(d, m, &mut err_rng),
                }
            })
            .collect();
        let bound = ErrorBound::Motion {
            e_max: config.e_max(),
            d_max: config.d_max,
        };
        let faults = Self::inject(config, seed, &mut edges, |a, b| scenario.distance(a, b))?;
        let network =
            Network::with_bound(config.nodes, bound, &edges)?.with_absent(config.absent, &[])?;
        Ok(Self::assemble(config, seed, scenario, network, None).with_faults(faults))
    }

    /// What both generators check and draw first, from stream 0: the
    /// measurement and motion models (each parameter checked by name) and
    /// the placed nodes.
    fn models_and_scenario(
        config: &InstanceConfig,
        seed: u64,
    ) -> Result<(MeasurementModel, MotionModel, Scenario), SimError> {
        let measurement = MeasurementModel::with_clip(config.delta, config.e_max())?;
        let motion = MotionModel::new(config.d_max)?;
        let scenario = Scenario::generate(
            config.nodes,
            config.side,
            &config.ranges,
            &mut stream(seed, 0),
        )?;
        Ok((measurement, motion, scenario))
    }

    /// Applies the configured faults to `edges` from stream 5 (nothing,
    /// and no draw, without a fault model).
    fn inject(
        config: &InstanceConfig,
        seed: u64,
        edges: &mut Vec<Edge>,
        truth: impl Fn(NodeId, NodeId) -> f64,
    ) -> Result<Vec<Fault>, SimError> {
        if config.faults.is_none() {
            return config.faults.validate().map(|()| Vec::new());
        }
        config.faults.inject(edges, truth, &mut stream(seed, 5))
    }

    fn with_faults(mut self, faults: Vec<Fault>) -> Self {
        self.faults = faults;
        self
    }

    /// The instance of a generated network, with the default options.
    fn assemble(
        config: &InstanceConfig,
        seed: u64,
        scenario: Scenario,
        network: Network,
        heights: Option<Vec<f64>>,
    ) -> Self {
        Self {
            config: config.clone(),
            seed,
            scenario,
            network,
            heights,
            faults: Vec::new(),
            crlb_max_nodes: DEFAULT_CRLB_MAX_NODES,
            afala: AfalaSettings::default(),
            bounds: BoundMemo::default(),
        }
    }

    /// [`Instance::generate`] with a [`Ranging`] model or told ranges: the
    /// readings drawn from the model, the network told the same model
    /// (its `error_model`, `ranges`, `altitudes`).
    fn generate_ranging(config: &InstanceConfig, seed: u64) -> Result<Self, SimError> {
        let ranging = config.ranging;
        ranging.validate()?;
        // The measurement model only checks δ and e_max: `ranging` reads.
        let (_, motion, scenario) = Self::models_and_scenario(config, seed)?;
        let (mut err_rng, mut mot_rng) = (stream(seed, 1), stream(seed, 2));
        let mut nlos_rng = stream(seed, 3);
        let (heights, altitudes) = match ranging.altitude {
            Some(alt) => {
                let (z, told) = Ranging::heights(alt, config.nodes, &mut stream(seed, 4));
                (Some(z), Some(told))
            }
            None => (None, None),
        };
        let mut edges = Vec::new();
        for (a, b, g) in scenario.links() {
            // Links by 3-D distance when the nodes fly at different heights.
            let d = match &heights {
                Some(z) => g.hypot(z[a] - z[b]),
                None => g,
            };
            if d > scenario.ranges[a].min(scenario.ranges[b]) {
                continue;
            }
            let m = motion.perturbation(&mut mot_rng);
            // The error law applies to the distance when it was measured.
            let at_measurement = (d + m).abs();
            let distance = ranging.read(
                at_measurement,
                (config.delta, config.e_max()),
                &mut err_rng,
                &mut nlos_rng,
            )?;
            edges.push(Edge { a, b, distance });
        }
        let truth = |a: NodeId, b: NodeId| {
            let g = scenario.distance(a, b);
            heights.as_ref().map_or(g, |z| g.hypot(z[a] - z[b]))
        };
        let faults = Self::inject(config, seed, &mut edges, truth)?;
        let edges = edges.into_iter().map(EdgeSpec::from).collect();
        let spec = NetworkSpec {
            nodes: config.nodes,
            bound: ErrorBound::Motion {
                e_max: config.e_max(),
                d_max: config.d_max,
            },
            edges,
            ranges: config.tell_ranges.then(|| scenario.ranges.clone()),
            error_model: ranging.error_model(config.e_max()),
            altitudes,
            absent: config.absent,
            out_of_range: Vec::new(),
        };
        let network = Network::from_spec(&spec)?;
        Ok(Self::assemble(config, seed, scenario, network, heights).with_faults(faults))
    }

    /// The error variance of each link, in [`Network::edges`] order, or why
    /// there is none ([`Noise`]).
    pub fn noise(&self) -> Noise {
        let r = &self.config.ranging;
        match (r.no_variance(), r.law) {
            (Some(NoVariance::Altitudes), _) => Noise::Absent(CrlbAbsent::Altitudes),
            (Some(NoVariance::Biased), _) => Noise::Absent(CrlbAbsent::BiasedErrors),
            (None, crate::ranging::LosLaw::Constant) => Noise::Common(self.variance()),
            (None, crate::ranging::LosLaw::Affine { .. }) => {
                let (delta, e_max) = (self.config.delta, self.config.e_max());
                Noise::PerLink(
                    self.network
                        .edges()
                        .map(|e| {
                            let d = self.scenario.distance(e.a, e.b);
                            ErrorVariance::new(
                                r.sigma(d, delta, e_max),
                                r.los_bound(d, e_max),
                                self.config.d_max,
                            )
                            .map_or(0.0, |v| v.total())
                        })
                        .collect(),
                )
            }
        }
    }

    /// σ² of one measured distance under this instance's error model: the
    /// clipped Gaussian's variance plus d_max²/3 for the motion
    /// ([`afala_estimate::crlb::ErrorVariance`]).
    pub fn variance(&self) -> f64 {
        ErrorVariance::new(self.config.delta, self.config.e_max(), self.config.d_max)
            .map_or(0.0, |v| v.total())
    }

    /// The initial-triangle rule for this instance.
    pub fn initial(&self, choice: TriangleChoice, seed: u64) -> InitialTriangle {
        InitialTriangle::Choose {
            choice,
            seed,
            range: Some(self.config.radius()),
        }
    }

    /// Runs the method `kind` from the triangle chosen by `choice` with
    /// `triangle_seed`.
    ///
    /// # Errors
    /// [`SimError::Method`] when the method cannot start (no triangle).
    pub fn run(
        &self,
        kind: MethodKind,
        choice: TriangleChoice,
        triangle_seed: u64,
    ) -> Result<Run, SimError> {
        let method = afala_estimate::build(kind, self.config.radius(), self.afala.into());
        self.run_method(method.as_ref(), self.initial(choice, triangle_seed))
    }

    /// Runs any method from `initial`.
    ///
    /// # Errors
    /// [`SimError::Method`] when the method cannot start.
    pub fn run_method(
        &self,
        method: &dyn Method,
        initial: InitialTriangle,
    ) -> Result<Run, SimError> {
        let start = std::time::Instant::now();
        let outcome = method.localize(&self.network, initial)?;
        let seconds = start.elapsed().as_secs_f64();
        let truth = &self.scenario.positions;
        let from: Vec<Point> = outcome
            .initial
            .iter()
            .filter_map(|&v| outcome.estimates[v])
            .collect();
        let to: Vec<Point> = outcome.initial.iter().map(|&v| truth[v]).collect();
        let motion = if from.len() == 3 {
            RigidMotion::fit(&from, &to).unwrap_or_else(RigidMotion::identity)
        } else {
            RigidMotion::identity()
        };
        let aligned: Vec<Option<Point>> = outcome
            .estimates
            .iter()
            .map(|e| e.map(|p| motion.apply(p)))
            .collect();
        let mut metrics = evaluate(
            truth,
            &self.network,
            &outcome,
            &aligned,
            self.config.radius() / 2.0,
        );
        metrics.accuracy = accuracy_memo(
            truth,
            &self.network,
            &outcome,
            &self.noise(),
            self.config.radius() / 2.0,
            self.crlb_max_nodes,
            &self.bounds,
        );
        Ok(Run {
            method: method.name(),
            outcome,
            aligned,
            motion,
            metrics,
            seconds,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn instances_are_reproducible_and_errors_bounded() {
        let mut cfg = InstanceConfig::new(80, 30.0, 0.5);
        cfg.d_max = 0.4;
        let a = Instance::generate(&cfg, 11).unwrap();
        let b = Instance::generate(&cfg, 11).unwrap();
        assert_eq!(a.network, b.network);
        assert_eq!(a.scenario, b.scenario);
        assert!((a.network.eps() - 0.9).abs() < 1e-12);
        for e in a.network.edges() {
            let d = a.scenario.distance(e.a, e.b);
            assert!((e.distance - d).abs() <= 0.9 + 1e-12);
        }
        let c = Instance::generate(&cfg, 12).unwrap();
        assert_ne!(a.scenario, c.scenario);
    }

    #[test]
    fn a_fault_model_drops_and_corrupts_links_reproducibly() {
        use crate::faults::FaultKind;
        let clean = InstanceConfig::new(100, 30.0, 1.0);
        let cfg = InstanceConfig {
            faults: FaultModel {
                link_loss: 0.05,
                outliers: 0.02,
                ..FaultModel::default()
            },
            absent: AbsentReading::Unknown,
            ..clean.clone()
        };
        let (a, b) = (
            Instance::generate(&cfg, 3).unwrap(),
            Instance::generate(&cfg, 3).unwrap(),
        );
        let c = Instance::generate(&clean, 3).unwrap();
        assert_eq!((&a.network, &a.faults), (&b.network, &b.faults));
        assert_eq!(a.scenario, c.scenario);
        assert!(c.faults.is_empty());
        assert_eq!(a.network.absent_reading(), AbsentReading::Unknown);
        let dropped = a
            .faults
            .iter()
            .filter(|f| f.kind == FaultKind::Dropped)
            .count();
        assert!(dropped > 0 && a.faults.len() > dropped);
        assert_eq!(a.network.edge_count() + dropped, c.network.edge_count());
        for f in &a.faults {
            match f.kind {
                FaultKind::Dropped => assert!(!a.network.adjacent(f.a, f.b)),
                FaultKind::Outlier { reading } => {
                    assert_eq!(a.network.distance(f.a, f.b), Some(reading));
                    assert!((3.0..=10.0).contains(&(reading - f.truth)));
                }
            }
        }
        // Every other link keeps the reading of the clean instance.
        let faulted = |x, y| a.faults.iter().any(|f| (f.a, f.b) == (x, y));
        for e in a.network.edges().filter(|e| !faulted(e.a, e.b)) {
            assert_eq!(c.network.distance(e.a, e.b), Some(e.distance));
        }
    }

    #[test]
    fn exact_measurements_give_exact_estimates() {
        let cfg = InstanceConfig::new(100, 40.0, 0.0);
        let inst = Instance::generate(&cfg, 5).unwrap();
        let run = inst
            .run(MethodKind::Tla, TriangleChoice::Special, 5)
            .unwrap();
        assert!(run.metrics.localized > 50);
        assert!(run.metrics.mean_error.unwrap() < 1e-6);
        assert_eq!(run.metrics.flips, 0);
    }
}

//! The parameter grids of the paper's Figs. 5–8: which instance
//! configurations a sweep runs, with their panel and x value.

use serde::{Deserialize, Serialize};

use afala_core::methods::TriangleChoice;
use afala_core::settings::AfalaSettings;

use afala_core::network::AbsentReading;

use crate::faults::FaultModel;
use crate::instance::InstanceConfig;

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
    /// Not one of the paper's: flips and localized fraction against the
    /// fault rate (link loss read both ways, long outliers), `afala` under
    /// the fault budgets 0, 1 and 2 against SELA and TLA (docs/faults.md).
    Faults,
}

impl Figure {
    /// From the paper's number.
    ///
    /// ```
    /// use afala_sim::sweep::Figure;
    /// assert_eq!(Figure::from_number(7), Some(Figure::Fig7));
    /// assert_eq!(Figure::from_number(4), None);
    /// ```
    pub fn from_number(n: u32) -> Option<Self> {
        match n {
            5 => Some(Figure::Fig5),
            6 => Some(Figure::Fig6),
            7 => Some(Figure::Fig7),
            8 => Some(Figure::Fig8),
            _ => None,
        }
    }

    /// The paper's number (0 for [`Figure::Faults`], not one of the
    /// paper's; the CSV's `figure` column).
    pub fn number(self) -> u32 {
        match self {
            Figure::Fig5 => 5,
            Figure::Fig6 => 6,
            Figure::Fig7 => 7,
            Figure::Fig8 => 8,
            Figure::Faults => 0,
        }
    }

    /// The stem of the files a sweep writes: `fig5` … `fig8`, `faults`.
    ///
    /// ```
    /// use afala_sim::sweep::Figure;
    /// assert_eq!(Figure::Fig6.stem(), "fig6");
    /// assert_eq!(Figure::Faults.stem(), "faults");
    /// ```
    pub fn stem(self) -> String {
        match self {
            Figure::Faults => "faults".into(),
            f => format!("fig{}", f.number()),
        }
    }

    /// From the command line's name: `5` … `8` or `faults`.
    ///
    /// ```
    /// use afala_sim::sweep::Figure;
    /// assert_eq!(Figure::from_name("8"), Some(Figure::Fig8));
    /// assert_eq!(Figure::from_name("faults"), Some(Figure::Faults));
    /// assert_eq!(Figure::from_name("9"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "faults" => Some(Figure::Faults),
            n => n.parse().ok().and_then(Self::from_number),
        }
    }
}

/// The fault rates of [`Figure::Faults`]: 0 to 10 % in steps of 2 %.
pub const FAULT_RATES: [f64; 6] = [0.0, 0.02, 0.04, 0.06, 0.08, 0.1];

/// The fault budgets `afala` runs under in [`Figure::Faults`].
pub const FAULT_BUDGETS: [u32; 3] = [0, 1, 2];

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
    /// The `afala` method's settings on every instance
    /// ([`crate::instance::Instance::afala`]; flattened: a partial file
    /// carries `refine` and `initial_triangles`, and `joint` and `patch`
    /// when not the defaults).
    #[serde(flatten)]
    pub afala: AfalaSettings,
    /// The fault budgets `afala` runs under, one series each (empty: the
    /// one of `afala`; left out of a partial file when empty).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub budgets: Vec<u32>,
}

impl SweepSpec {
    /// The parameter grid of `figure`.
    ///
    /// ```
    /// use afala_sim::sweep::{Figure, SweepSpec};
    /// let spec = SweepSpec::paper(Figure::Fig7);
    /// assert_eq!(spec.points.len(), 7); // n = 50, 75, …, 200
    /// ```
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
                    afala: AfalaSettings::default(),
                    budgets: Vec::new(),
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
                    afala: AfalaSettings::default(),
                    budgets: Vec::new(),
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
                    afala: AfalaSettings::default(),
                    budgets: Vec::new(),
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
                    afala: AfalaSettings::default(),
                    budgets: Vec::new(),
                }
            }
            Figure::Faults => Self::fault_grid(),
        }
    }

    /// The grid of [`Figure::Faults`]: n = 100 in 100 × 100, δ = ε = 1, the
    /// special triangle; panels r ∈ {20, 30} × three fault kinds (link loss
    /// read as out of range, `loss-out_of_range`; link loss read as
    /// unknown, `loss-unknown`; long outliers by U[3, r/2],
    /// `outliers-long`), x the fault rate ([`FAULT_RATES`]).
    fn fault_grid() -> Self {
        let mut points = Vec::new();
        for r in [20.0, 30.0] {
            let kinds = [
                ("loss-out_of_range", AbsentReading::OutOfRange, false),
                ("loss-unknown", AbsentReading::Unknown, false),
                ("outliers-long", AbsentReading::OutOfRange, true),
            ];
            for (kind, absent, outliers) in kinds {
                for rate in FAULT_RATES {
                    let mut config = InstanceConfig::new(100, r, 1.0);
                    config.absent = absent;
                    config.faults = if outliers {
                        FaultModel {
                            outliers: rate,
                            outlier_magnitude: [3.0, r / 2.0],
                            ..FaultModel::default()
                        }
                    } else {
                        FaultModel {
                            link_loss: rate,
                            ..FaultModel::default()
                        }
                    };
                    points.push(SweepPoint {
                        index: points.len(),
                        // No comma: the CSV cell is the label without spaces.
                        panel: format!("r = {r} | {kind}"),
                        x: rate,
                        config,
                    });
                }
            }
        }
        Self {
            figure: Figure::Faults,
            title: "Faults (n = 100, δ = ε = 1, special triangle; afala under budgets 0, 1, 2)"
                .into(),
            x_name: "rate".into(),
            x_label: "fault rate (in-range links lost, or readings made outliers)".into(),
            points,
            triangles: vec![TriangleChoice::Special],
            afala: AfalaSettings::default(),
            budgets: FAULT_BUDGETS.to_vec(),
        }
    }

    /// This sweep with the fault model `faults` and the absent reading
    /// `absent` on every point (the paper's grids have neither), named in
    /// the title when either is not the default.
    ///
    /// ```
    /// use afala_core::network::AbsentReading;
    /// use afala_sim::faults::FaultModel;
    /// use afala_sim::sweep::{Figure, SweepSpec};
    /// let loss = FaultModel { link_loss: 0.05, ..FaultModel::default() };
    /// let spec = SweepSpec::paper(Figure::Fig6).with_faults(loss, AbsentReading::Unknown);
    /// assert!(spec.points.iter().all(|p| p.config.faults == loss));
    /// assert!(spec.title.ends_with("[link loss 0.05, absent unknown]"));
    /// let plain = SweepSpec::paper(Figure::Fig6);
    /// assert_eq!(plain.clone().with_faults(FaultModel::default(), AbsentReading::OutOfRange), plain);
    /// ```
    pub fn with_faults(mut self, faults: FaultModel, absent: AbsentReading) -> Self {
        for p in &mut self.points {
            p.config.faults = faults;
            p.config.absent = absent;
        }
        let mut said = Vec::new();
        if faults.link_loss > 0.0 {
            said.push(format!("link loss {}", faults.link_loss));
        }
        if faults.outliers > 0.0 {
            let [lo, hi] = faults.outlier_magnitude;
            said.push(format!(
                "outliers {} {} by {lo} to {hi}",
                faults.outliers,
                faults.outlier_sign.as_str()
            ));
        }
        if !absent.is_default() {
            said.push(format!("absent {absent}"));
        }
        if !said.is_empty() {
            self.title = format!("{} [{}]", self.title, said.join(", "));
        }
        self
    }

    /// The point of panel `panel` at x value `x` (`None` when there is
    /// none).
    ///
    /// ```
    /// use afala_sim::sweep::{Figure, SweepSpec};
    /// let spec = SweepSpec::paper(Figure::Fig6);
    /// assert_eq!(spec.point("r = 20", 1.0).unwrap().config.radius(), 20.0);
    /// assert!(spec.point("r = 25", 1.0).is_none());
    /// ```
    pub fn point(&self, panel: &str, x: f64) -> Option<&SweepPoint> {
        self.points.iter().find(|p| p.panel == panel && p.x == x)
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
        assert!(f6.budgets.is_empty());
    }

    #[test]
    fn the_fault_grid_nests_its_rates_per_panel() {
        let f = SweepSpec::paper(Figure::Faults);
        assert_eq!(f.points.len(), 2 * 3 * FAULT_RATES.len());
        assert_eq!(f.panels().len(), 6);
        assert_eq!(f.budgets, FAULT_BUDGETS);
        assert!(f.panels().iter().all(|p| !p.contains(',')));
        let unknown = f.point("r = 20 | loss-unknown", 0.04).unwrap();
        assert_eq!(unknown.config.absent, AbsentReading::Unknown);
        assert_eq!(unknown.config.faults.link_loss, 0.04);
        let long = f.point("r = 30 | outliers-long", 0.1).unwrap();
        assert_eq!(long.config.faults.outlier_magnitude, [3.0, 15.0]);
        assert_eq!(long.config.faults.link_loss, 0.0);
        assert!(f.points.iter().all(|p| p.config.eps() == 1.0));
    }
}

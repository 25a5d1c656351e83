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
    /// The `afala` method's settings on every instance
    /// ([`crate::instance::Instance::afala`]; flattened: a partial file
    /// carries `refine` and `initial_triangles`, and `joint` and `patch`
    /// when not the defaults).
    #[serde(flatten)]
    pub afala: AfalaSettings,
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
                }
            }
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
    }
}

//! The charts of a sweep: one per [`Quantity`], panels side by side, one
//! line per method and triangle rule.

use std::path::{Path, PathBuf};

use afala_core::methods::TriangleChoice;

use crate::SimError;
use crate::methods::MethodKind;
use crate::plot::{LineChart, Panel, Series, line_chart};

use super::row::Row;
use super::spec::SweepSpec;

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

    fn file(self) -> &'static str {
        match self {
            Quantity::Fraction => "fraction",
            Quantity::MeanError => "mean_error",
            Quantity::Flips => "flips",
            Quantity::Gross => "gross",
            Quantity::RmsOverCrlb => "rms_over_crlb",
        }
    }

    fn label(self) -> &'static str {
        match self {
            Quantity::Fraction => "localized nodes (%)",
            Quantity::MeanError => "mean estimation error (units, log scale)",
            Quantity::Flips => "flipped nodes per instance",
            Quantity::Gross => "gross errors (> r/2) per instance",
            Quantity::RmsOverCrlb => "RMS error after rigid fit / CRLB (median)",
        }
    }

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

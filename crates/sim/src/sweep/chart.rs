//! The charts of a sweep: one per [`Quantity`], panels side by side, one
//! line per method and triangle rule.

use std::path::{Path, PathBuf};

use afala_core::methods::TriangleChoice;

use crate::SimError;
use crate::methods::MethodKind;
use crate::plot::{LineChart, Panel, Series, line_chart};

use super::row::Row;
use super::run::combos;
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

/// The palette entry of a method's series under fault budget `budget`: its
/// own colour at 0, then the colours of methods a fault figure does not
/// draw (afala-grid's orange, robust-quad's purple), so no two series of
/// one chart share a colour and a dash.
fn budget_color(own: usize, budget: u32) -> usize {
    let spare = |m: MethodKind| MethodKind::ALL.iter().position(|&k| k == m).unwrap_or(0);
    match budget {
        0 => own,
        1 => spare(MethodKind::AfalaGrid),
        2 => spare(MethodKind::RobustQuad),
        _ => MethodKind::ALL.len(),
    }
}

/// Draws one chart per quantity (panels side by side, one line per method
/// and triangle rule, and per fault budget of `afala`) into `dir` as
/// `{stem}_{quantity}.{ext}` ([`super::Figure::stem`]); returns the files
/// written.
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
                // Reverse order: afala is drawn last, on top, its default
                // budget above the others.
                for (t, m, budget) in combos(spec, &methods).into_iter().rev() {
                    let points: Vec<(f64, f64)> = rows
                        .iter()
                        .filter(|r| {
                            r.panel == panel
                                && r.method == m
                                && r.triangle == t
                                && r.faults == budget
                        })
                        .map(|r| (r.x, q.value(r)))
                        .collect();
                    let mut label = m.to_string();
                    if budget > 0 {
                        label = format!("{label} --faults {budget}");
                    }
                    if two {
                        let rule = if t == TriangleChoice::Random {
                            "r"
                        } else {
                            "s"
                        };
                        label = format!("{label} ({rule}△)");
                    }
                    let own = MethodKind::ALL.iter().position(|&k| k == m).unwrap_or(0);
                    series.push(Series {
                        label,
                        points,
                        color: budget_color(own, budget),
                        dashed: t == TriangleChoice::Random || budget > 0,
                    });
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
        let path = dir.join(format!("{}_{}.{ext}", spec.figure.stem(), q.file()));
        line_chart(&path, &chart)?;
        files.push(path);
    }
    Ok(files)
}

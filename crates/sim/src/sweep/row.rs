//! [`Row`], the aggregate of one point × triangle rule × method, and its
//! CSV form. The header and every cell come from one table, [`COLUMNS`],
//! so a column cannot be added to one and forgotten in the other.

use std::io::Write;
use std::path::Path;

use serde::{Deserialize, Serialize};

use afala_core::methods::TriangleChoice;

use crate::SimError;
use crate::methods::MethodKind;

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
    /// The fault budget `afala` ran under (0 for the other methods; a CSV
    /// column only when some row has one, [`columns`]).
    #[serde(default)]
    pub faults: u32,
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

/// An optional number with six decimals, empty when absent.
fn opt6(v: Option<f64>) -> String {
    v.map(|e| format!("{e:.6}")).unwrap_or_default()
}

/// One CSV column: its header name and how a row's cell is written.
#[derive(Clone, Copy)]
pub struct Column {
    /// Header name.
    pub name: &'static str,
    /// The cell of a row (no quoting: no cell contains a comma).
    pub cell: fn(&Row) -> String,
}

/// The CSV columns in order. Precision is fixed per column (six decimals
/// for fractions and errors, four for per-instance rates and seconds) so
/// that the file is stable text; `mean_error` and `worst_seed` are empty
/// when there is nothing to report.
pub const COLUMNS: [Column; 28] = [
    Column {
        name: "figure",
        cell: |r| r.figure.to_string(),
    },
    // Panel labels are "r = 20": spaces dropped so the cell needs no quoting.
    Column {
        name: "panel",
        cell: |r| r.panel.replace(' ', ""),
    },
    Column {
        name: "point",
        cell: |r| r.point.to_string(),
    },
    Column {
        name: "x",
        cell: |r| r.x.to_string(),
    },
    Column {
        name: "nodes",
        cell: |r| r.nodes.to_string(),
    },
    Column {
        name: "radius",
        cell: |r| r.radius.to_string(),
    },
    Column {
        name: "delta",
        cell: |r| r.delta.to_string(),
    },
    Column {
        name: "epsilon",
        cell: |r| r.epsilon.to_string(),
    },
    Column {
        name: "d_max",
        cell: |r| r.d_max.to_string(),
    },
    Column {
        name: "triangle",
        cell: |r| r.triangle.as_str().to_string(),
    },
    Column {
        name: "method",
        cell: |r| r.method.to_string(),
    },
    Column {
        name: "instances",
        cell: |r| r.instances.to_string(),
    },
    Column {
        name: "failed",
        cell: |r| r.failed.to_string(),
    },
    Column {
        name: "fraction",
        cell: |r| format!("{:.6}", r.fraction),
    },
    Column {
        name: "mean_error",
        cell: |r| r.mean_error.map(|e| format!("{e:.6}")).unwrap_or_default(),
    },
    Column {
        name: "flips",
        cell: |r| r.flips.to_string(),
    },
    Column {
        name: "flips_per_instance",
        cell: |r| format!("{:.4}", r.flips_per_instance),
    },
    Column {
        name: "gross",
        cell: |r| r.gross.to_string(),
    },
    Column {
        name: "evaluated",
        cell: |r| r.evaluated.to_string(),
    },
    Column {
        name: "max_error",
        cell: |r| format!("{:.6}", r.max_error),
    },
    Column {
        name: "worst_seed",
        cell: |r| r.worst_seed.map(|s| s.to_string()).unwrap_or_default(),
    },
    Column {
        name: "method_seconds",
        cell: |r| format!("{:.4}", r.method_seconds),
    },
    Column {
        name: "rms_fit",
        cell: |r| opt6(r.rms_fit),
    },
    Column {
        name: "crlb",
        cell: |r| opt6(r.crlb),
    },
    Column {
        name: "ratio_median",
        cell: |r| opt6(r.ratio_median),
    },
    Column {
        name: "ratio_worst",
        cell: |r| opt6(r.ratio_worst),
    },
    Column {
        name: "ratio_instances",
        cell: |r| r.ratio_instances.to_string(),
    },
    Column {
        name: "gross_fit",
        cell: |r| r.gross_fit.to_string(),
    },
];

/// The `faults` column: the budget `afala` ran under.
pub const FAULTS_COLUMN: Column = Column {
    name: "faults",
    cell: |r| r.faults.to_string(),
};

/// The columns of the CSV of `rows`: [`COLUMNS`], then [`FAULTS_COLUMN`]
/// when some row ran under a fault budget (the paper's figures have none,
/// and their files keep their columns).
///
/// ```
/// use afala_sim::sweep::{COLUMNS, columns};
/// assert_eq!(columns(&[]).len(), COLUMNS.len());
/// ```
pub fn columns(rows: &[Row]) -> Vec<Column> {
    let mut out = COLUMNS.to_vec();
    if rows.iter().any(|r| r.faults > 0) {
        out.push(FAULTS_COLUMN);
    }
    out
}

/// The CSV header line of the paper's figures (without newline; a sweep
/// under fault budgets adds [`FAULTS_COLUMN`], [`columns`]).
///
/// ```
/// use afala_sim::sweep::csv_header;
/// assert!(csv_header().starts_with("figure,panel,point,x,"));
/// assert!(csv_header().ends_with(",method_seconds,rms_fit,crlb,ratio_median,ratio_worst,ratio_instances,gross_fit"));
/// ```
pub fn csv_header() -> String {
    COLUMNS.map(|c| c.name).join(",")
}

impl Row {
    /// This row as one CSV line (without newline), in [`COLUMNS`] order.
    pub fn csv_line(&self) -> String {
        COLUMNS.map(|c| (c.cell)(self)).join(",")
    }
}

/// The whole CSV text: header, then one line per row, each ending in a
/// newline, in the [`columns`] of `rows`.
pub fn csv_text(rows: &[Row]) -> String {
    let cols = columns(rows);
    let line = |cell: &dyn Fn(&Column) -> String| {
        let mut l = cols.iter().map(cell).collect::<Vec<_>>().join(",");
        l.push('\n');
        l
    };
    let mut s = line(&|c| c.name.to_string());
    for r in rows {
        s.push_str(&line(&|c| (c.cell)(r)));
    }
    s
}

/// Writes rows as CSV ([`csv_text`]).
///
/// # Errors
/// [`SimError::Io`].
pub fn write_csv(rows: &[Row], path: &Path) -> Result<(), SimError> {
    let io = |source| SimError::Io {
        path: path.display().to_string(),
        source,
    };
    let mut f = std::fs::File::create(path).map_err(io)?;
    f.write_all(csv_text(rows).as_bytes()).map_err(io)?;
    f.flush().map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row() -> Row {
        Row {
            figure: 6,
            panel: "r = 20".into(),
            point: 3,
            x: 0.5,
            nodes: 100,
            radius: 20.0,
            delta: 0.5,
            epsilon: 0.5,
            d_max: 0.0,
            triangle: TriangleChoice::Special,
            method: MethodKind::Tla,
            faults: 0,
            instances: 10,
            failed: 1,
            fraction: 0.25,
            mean_error: None,
            flips: 3,
            flips_per_instance: 0.3,
            gross: 2,
            evaluated: 40,
            max_error: 1.5,
            worst_seed: Some(42),
            method_seconds: 0.123456,
            rms_fit: Some(0.5),
            crlb: None,
            ratio_median: None,
            ratio_worst: None,
            ratio_instances: 0,
            gross_fit: 1,
        }
    }

    #[test]
    fn header_and_line_have_the_same_columns() {
        let line = row().csv_line();
        assert_eq!(line.split(',').count(), csv_header().split(',').count());
        assert_eq!(
            line,
            "6,r=20,3,0.5,100,20,0.5,0.5,0,special,tla,10,1,0.250000,,3,0.3000,2,40,1.500000,42,0.1235,0.500000,,,,0,1"
        );
    }

    #[test]
    fn text_is_header_then_rows() {
        let text = csv_text(&[row(), row()]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 3);
        assert_eq!(lines[0], csv_header());
        assert_eq!(lines[1], row().csv_line());
        assert!(text.ends_with('\n'));
        let budget = Row {
            method: MethodKind::Afala,
            faults: 2,
            ..row()
        };
        let text = csv_text(&[row(), budget]);
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines[0], format!("{},faults", csv_header()));
        assert_eq!(lines[1], format!("{},0", row().csv_line()));
        assert!(
            lines[2].ends_with(
                ",afala,10,1,0.250000,,3,0.3000,2,40,1.500000,42,0.1235,0.500000,,,,0,1,2"
            )
        );
    }
}

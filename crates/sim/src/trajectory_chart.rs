//! The figure of one tracking run ([`crate::trajectory`]): coverage, RMS
//! after the fit against the Cramér–Rao bound, and time, epoch by epoch,
//! for `afala track`, a fresh `localize` of each epoch and SELA run on each
//! epoch (`afala simulate --epochs N --plot F`, docs/tracking.md).
//!
//! ```
//! use afala_sim::trajectory::TrackingConfig;
//! use afala_sim::trajectory_chart::tracking_figure;
//! let cfg = TrackingConfig { nodes: 30, radius: 40.0, epochs: 2, ..TrackingConfig::default() };
//! let epochs = cfg.run(3)?;
//! let path = std::env::temp_dir().join(format!("afala-doc-track-{}.svg", std::process::id()));
//! tracking_figure(&path, "demo", &epochs)?;
//! assert!(std::fs::read_to_string(&path)?.contains("SELA per epoch"));
//! # std::fs::remove_file(&path).ok();
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::path::Path;

use crate::SimError;
use crate::methods::MethodKind;
use crate::plot::{LineChart, Panel, Series, chart_stack};
use crate::trajectory::{EpochMetrics, EpochSide};

/// The palette entry of `kind` ([`crate::plot::method_color`]).
fn color(kind: MethodKind) -> usize {
    MethodKind::ALL.iter().position(|&k| k == kind).unwrap_or(0)
}

/// Which method's metrics of an epoch a series shows.
type Pick = fn(&EpochMetrics) -> Option<&EpochSide>;

/// The grey after the methods' colours.
const GREY: usize = MethodKind::ALL.len();

/// Draws `epochs` (one run's metrics) into `path` (.svg or .png): three
/// rows over the epoch, each with the three methods — the localized share,
/// the RMS error after the rigid fit with the bound of the localized
/// nodes (log scale), and the seconds per epoch (log scale).
///
/// # Errors
/// [`SimError::Plot`] as [`chart_stack`].
pub fn tracking_figure(path: &Path, title: &str, epochs: &[EpochMetrics]) -> Result<(), SimError> {
    let methods: [(&str, usize, Pick); 3] = [
        ("afala track", color(MethodKind::Afala), |m| Some(&m.track)),
        ("localize per epoch", color(MethodKind::AfalaGrid), |m| {
            Some(&m.snapshot)
        }),
        ("SELA per epoch", color(MethodKind::Sela), |m| {
            m.sela.as_ref()
        }),
    ];
    let series = |value: fn(&EpochSide) -> Option<f64>| -> Vec<Series> {
        methods
            .iter()
            .map(|&(label, color, pick)| Series {
                label: label.into(),
                points: epochs
                    .iter()
                    .filter_map(|m| Some((m.epoch as f64, value(pick(m)?)?)))
                    .collect(),
                color,
                dashed: false,
            })
            .collect()
    };
    let row = |name: &str, y_label: &str, log_y, y_range, series| LineChart {
        title: format!("{title}: {name}"),
        x_label: "epoch".into(),
        y_label: y_label.into(),
        log_y,
        y_range,
        panels: vec![Panel {
            title: String::new(),
            series,
        }],
    };
    let mut rms = series(|s| s.rms_fit);
    rms.push(Series {
        label: "CRLB (localize's nodes)".into(),
        points: epochs
            .iter()
            .filter_map(|m| Some((m.epoch as f64, m.snapshot.crlb?)))
            .collect(),
        color: GREY,
        dashed: true,
    });
    let charts = [
        row(
            "coverage",
            "localized nodes (%)",
            false,
            Some((0.0, 105.0)),
            series(|s| Some(100.0 * s.fraction)),
        ),
        row(
            "accuracy",
            "RMS error after the fit (units)",
            true,
            None,
            rms,
        ),
        row(
            "time",
            "seconds per epoch",
            true,
            None,
            series(|s| Some(s.seconds)),
        ),
    ];
    chart_stack(path, &charts)
}

//! Figures with plotters: the network picture of the paper's Fig. 4
//! ([`network_figure`]), its estimates-only form for measured networks
//! ([`estimate_figure`], `afala localize --plot`) and the line charts of
//! Figs. 5–8 ([`line_chart`]), also stacked in one file ([`chart_stack`]).
//!
//! The backend follows the file extension: `.svg` (vector, text kept as
//! text in the `sans-serif` family) or `.png` (bitmap). Text is laid out and
//! rasterized in Rust from a bundled DejaVu Sans (`plot/font.rs` says why),
//! so drawing needs no system font, fontconfig or freetype.
//!
//! Only with the `plot` feature (on by default): a library user who only
//! simulates does not compile plotters.
//!
//! ```
//! use afala_sim::plot::{LineChart, Panel, Series, line_chart};
//! let chart = LineChart {
//!     title: "demo".into(),
//!     x_label: "δ (units)".into(),
//!     y_label: "localized nodes (%)".into(),
//!     log_y: false,
//!     y_range: Some((0.0, 105.0)),
//!     panels: vec![Panel {
//!         title: "r = 30".into(),
//!         series: vec![Series {
//!             label: "afala".into(),
//!             points: vec![(0.0, 100.0), (1.0, 90.0)],
//!             color: 0,
//!             dashed: false,
//!         }],
//!     }],
//! };
//! let path = std::env::temp_dir().join(format!("afala-doc-{}.svg", std::process::id()));
//! line_chart(&path, &chart)?;
//! assert!(std::fs::read_to_string(&path)?.contains("localized nodes (%)"));
//! # std::fs::remove_file(&path).ok();
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod backend;
mod chart;
mod estimates;
mod font;
mod legend;
mod network;
mod palette;

pub use chart::{LineChart, Panel, Series, chart_stack, line_chart};
pub use estimates::{EstimatePicture, estimate_figure};
pub use network::{NetworkPicture, network_figure};
pub use palette::method_color;

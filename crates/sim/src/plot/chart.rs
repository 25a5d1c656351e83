//! The line charts of the paper's Figs. 5–8: panels side by side sharing
//! their axes, one legend in a column on the right.

use std::path::Path;

use plotters::coord::Shift;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::prelude::*;

use super::backend::{DynResult, Figure, render};
use super::font::FAMILY;
use super::legend::{self, Entry, Marker, Swatch};
use super::palette::{self, line, method_look};
use crate::SimError;

/// One line of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) points; non-finite y values are skipped.
    pub points: Vec<(f64, f64)>,
    /// Index into the palette ([`method_color`](super::method_color)):
    /// a method's position in [`MethodKind::ALL`](crate::methods::MethodKind::ALL).
    pub color: usize,
    /// Dashed line (e.g. random triangle).
    pub dashed: bool,
}

/// One sub-chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Panel {
    /// Sub-chart title.
    pub title: String,
    /// Its lines.
    pub series: Vec<Series>,
}

/// A figure of side-by-side panels sharing axes labels.
#[derive(Debug, Clone, PartialEq)]
pub struct LineChart {
    /// Figure title.
    pub title: String,
    /// X axis label, with unit.
    pub x_label: String,
    /// Y axis label, with unit.
    pub y_label: String,
    /// Logarithmic y axis.
    pub log_y: bool,
    /// Fixed y range (else from the data).
    pub y_range: Option<(f64, f64)>,
    /// The panels, left to right.
    pub panels: Vec<Panel>,
}

/// Width of the legend column.
const LEGEND_WIDTH: u32 = 190;
/// On a log axis, values up to this count as exact zeros: they do not set
/// the range and are drawn on its lower edge.
const TINY: f64 = 1e-6;

/// Draws a line chart: panels side by side with common axes, one legend in
/// a column on the right. The file is SVG or PNG by its extension.
///
/// ```
/// use afala_sim::plot::{LineChart, Panel, Series, line_chart};
/// let chart = LineChart {
///     title: "mean error".into(),
///     x_label: "n (nodes)".into(),
///     y_label: "mean estimation error (units)".into(),
///     log_y: true,
///     y_range: None,
///     panels: vec![Panel {
///         title: "r = 30".into(),
///         series: vec![Series {
///             label: "tla".into(),
///             points: vec![(50.0, 0.4), (100.0, 0.2), (150.0, 0.0)],
///             color: 2,
///             dashed: false,
///         }],
///     }],
/// };
/// let path = std::env::temp_dir().join(format!("afala-doc-chart-{}.png", std::process::id()));
/// line_chart(&path, &chart)?;
/// assert!(std::fs::metadata(&path)?.len() > 0);
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`SimError::Plot`] for an unknown extension or a backend failure.
pub fn line_chart(path: &Path, chart: &LineChart) -> Result<(), SimError> {
    let w = (520 * chart.panels.len().max(1) as u32).max(860) + LEGEND_WIDTH;
    render(path, (w, 470), chart)
}

impl Figure for LineChart {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DynResult
    where
        DB::ErrorType: 'static,
    {
        self.draw_on(&root)?;
        root.present()?;
        Ok(())
    }
}

impl LineChart {
    /// Draws the chart on `root` (the whole figure, or one row of a stack).
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DynResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        let root = root.titled(&self.title, (FAMILY, 22))?;
        let (w, _) = root.dim_in_pixel();
        let (plots, legend_area) = root.split_horizontally(w.saturating_sub(LEGEND_WIDTH));
        let areas = plots.split_evenly((1, self.panels.len().max(1)));
        let (x, y) = ranges(self);
        for (area, panel) in areas.iter().zip(&self.panels) {
            let mut b = ChartBuilder::on(area);
            b.caption(&panel.title, (FAMILY, 18))
                .margin(10)
                .x_label_area_size(45)
                .y_label_area_size(60);
            if self.log_y {
                let mut c = b.build_cartesian_2d(x.0..x.1, (y.0..y.1).log_scale())?;
                draw_panel(&mut c, self, panel, y.0)?;
            } else {
                let mut c = b.build_cartesian_2d(x.0..x.1, y.0..y.1)?;
                draw_panel(&mut c, self, panel, f64::NEG_INFINITY)?;
            }
        }
        legend::rows(&legend_area, &legend(self), (10, 60), 1, 24, 15)?;
        Ok(())
    }
}

/// Line charts stacked top to bottom in one file, each with its own axes
/// and legend (e.g. quantities of different units over the same x).
///
/// ```
/// use afala_sim::plot::{LineChart, Panel, Series, chart_stack};
/// let row = |y_label: &str, y: f64| LineChart {
///     title: y_label.into(),
///     x_label: "epoch".into(),
///     y_label: y_label.into(),
///     log_y: false,
///     y_range: None,
///     panels: vec![Panel {
///         title: String::new(),
///         series: vec![Series { label: "track".into(), points: vec![(0.0, y), (1.0, y)], color: 0, dashed: false }],
///     }],
/// };
/// let path = std::env::temp_dir().join(format!("afala-doc-stack-{}.svg", std::process::id()));
/// chart_stack(&path, &[row("localized (%)", 97.0), row("s per epoch", 0.2)])?;
/// assert!(std::fs::read_to_string(&path)?.contains("s per epoch"));
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`SimError::Plot`] for an unknown extension or a backend failure.
pub fn chart_stack(path: &Path, charts: &[LineChart]) -> Result<(), SimError> {
    let panels = charts.iter().map(|c| c.panels.len()).max().unwrap_or(1);
    let w = (520 * panels.max(1) as u32).max(860) + LEGEND_WIDTH;
    render(path, (w, 400 * charts.len().max(1) as u32), &Stack(charts))
}

/// The rows of [`chart_stack`].
struct Stack<'a>(&'a [LineChart]);

impl Figure for Stack<'_> {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DynResult
    where
        DB::ErrorType: 'static,
    {
        root.fill(&WHITE)?;
        for (area, chart) in root
            .split_evenly((self.0.len().max(1), 1))
            .iter()
            .zip(self.0)
        {
            chart.draw_on(area)?;
        }
        root.present()?;
        Ok(())
    }
}

/// The axes' ranges, shared by every panel: x from the data, y from
/// [`LineChart::y_range`] or else the data, with headroom (on a log axis,
/// from a power of ten below the smallest value).
fn ranges(spec: &LineChart) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
    let points = spec
        .panels
        .iter()
        .flat_map(|p| p.series.iter().flat_map(|s| s.points.iter()))
        .filter(|p| p.1.is_finite());
    for &(x, y) in points {
        x0 = x0.min(x);
        x1 = x1.max(x);
        if !spec.log_y || y > TINY {
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
    }
    if !x0.is_finite() {
        (x0, x1) = (0.0, 1.0);
    }
    if x1 <= x0 {
        x1 = x0 + 1.0;
    }
    if !y0.is_finite() {
        (y0, y1) = (if spec.log_y { 1e-3 } else { 0.0 }, 1.0);
    }
    let y = match spec.y_range {
        Some(r) => r,
        None if spec.log_y => {
            let lo = 10f64.powf((y0 / 1.5).log10().floor());
            (lo, (y1 * 1.5).max(lo * 10.0))
        }
        None => (y0.min(0.0), if y1 > 0.0 { y1 * 1.08 } else { 1.0 }),
    };
    ((x0, x1), y)
}

/// Draws one panel's grid, axes and lines; y values below `floor` are drawn
/// at `floor` (a log axis cannot show zeros).
fn draw_panel<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    spec: &LineChart,
    panel: &Panel,
    floor: f64,
) -> DynResult
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .light_line_style(palette::GRID_LIGHT)
        .bold_line_style(palette::GRID_BOLD)
        .x_desc(&spec.x_label)
        .y_desc(&spec.y_label)
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 15))
        .y_label_formatter(&|v| tick(*v))
        .draw()?;
    for s in &panel.series {
        let points: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|p| p.1.is_finite())
            .map(|&(x, y)| (x, y.max(floor)))
            .collect();
        let look = Look::of(s);
        if s.dashed {
            chart.draw_series(DashedLineSeries::new(points.clone(), 7, 5, look.line))?;
        } else {
            chart.draw_series(LineSeries::new(points.clone(), look.line))?;
        }
        for p in points {
            look.marker.draw(chart.plotting_area(), p)?;
        }
    }
    Ok(())
}

/// How a series is drawn: solid with dots, or dashed with triangles.
struct Look {
    line: ShapeStyle,
    marker: Marker,
}

impl Look {
    fn of(s: &Series) -> Self {
        let m = method_look(s.color);
        Look {
            line: line(m.color, m.width),
            marker: if s.dashed {
                Marker::Triangle(m.color, 4)
            } else {
                Marker::Dot(m.color, 3)
            },
        }
    }
}

/// The legend: every distinct label once, by palette entry, solid before
/// dashed.
fn legend(spec: &LineChart) -> Vec<Entry> {
    let mut seen: Vec<&Series> = Vec::new();
    for s in spec.panels.iter().flat_map(|p| &p.series) {
        if !seen.iter().any(|t| t.label == s.label) {
            seen.push(s);
        }
    }
    seen.sort_by_key(|s| (s.color, s.dashed));
    seen.into_iter()
        .map(|s| {
            let look = Look::of(s);
            let swatch = if s.dashed {
                // Dashes thinner than a solid line would hide between.
                Swatch::DashedMark(line(method_look(s.color).color, 2), look.marker)
            } else {
                // Sela's 5-pixel halo would swamp a legend swatch.
                let ShapeStyle { stroke_width, .. } = look.line;
                Swatch::LineMark(
                    ShapeStyle {
                        stroke_width: stroke_width.min(4),
                        ..look.line
                    },
                    look.marker,
                )
            };
            Entry::new(s.label.clone(), swatch)
        })
        .collect()
}

/// Tick labels without trailing zeros: 0.001, 0.01, 0.1, 1, 10.
fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chart(log_y: bool, points: Vec<(f64, f64)>) -> LineChart {
        LineChart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            log_y,
            y_range: None,
            panels: vec![Panel {
                title: "p".into(),
                series: vec![
                    Series {
                        label: "b".into(),
                        points: points.clone(),
                        color: 3,
                        dashed: true,
                    },
                    Series {
                        label: "a".into(),
                        points,
                        color: 0,
                        dashed: false,
                    },
                    Series {
                        label: "a".into(),
                        points: vec![],
                        color: 0,
                        dashed: false,
                    },
                ],
            }],
        }
    }

    #[test]
    fn ticks_drop_trailing_zeros() {
        assert_eq!(tick(0.0), "0");
        assert_eq!(tick(0.001), "0.001");
        assert_eq!(tick(10.0), "10");
        assert_eq!(tick(2.5), "2.5");
    }

    #[test]
    fn log_ranges_ignore_zeros_and_start_at_a_power_of_ten() {
        let (x, y) = ranges(&chart(
            true,
            vec![(1.0, 0.0), (2.0, 0.3), (3.0, 4.0), (4.0, f64::NAN)],
        ));
        assert_eq!(x, (1.0, 3.0));
        assert_eq!(y.0, 0.1);
        assert!((y.1 - 6.0).abs() < 1e-12);
    }

    #[test]
    fn linear_ranges_include_zero_and_a_fixed_range_wins() {
        let c = chart(false, vec![(5.0, 2.0), (5.0, 3.0)]);
        let (x, y) = ranges(&c);
        assert_eq!(x, (5.0, 6.0));
        assert_eq!(y.0, 0.0);
        assert!((y.1 - 3.24).abs() < 1e-12);
        let fixed = LineChart {
            y_range: Some((0.0, 105.0)),
            ..c
        };
        assert_eq!(ranges(&fixed).1, (0.0, 105.0));
        // No data: a unit square, with the usual headroom.
        let (x, y) = ranges(&chart(false, vec![]));
        assert_eq!(x, (0.0, 1.0));
        assert!(y.0 == 0.0 && (y.1 - 1.08).abs() < 1e-12);
    }

    #[test]
    fn the_legend_lists_each_label_once_by_palette_entry() {
        let labels: Vec<String> = legend(&chart(false, vec![(0.0, 1.0)]))
            .into_iter()
            .map(|e| e.label)
            .collect();
        assert_eq!(labels, ["a", "b"]);
    }
}

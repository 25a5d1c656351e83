//! Figures with plotters: the network picture of the paper's Fig. 4 and the
//! line charts of Figs. 5–8. The backend follows the file extension: `.svg`
//! (vector, text as text) or `.png` (bitmap). PNG text is rasterized in
//! Rust (plotters' `ab_glyph`) from a bundled DejaVu Sans: no system font,
//! fontconfig or freetype is needed.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use afala_core::methods::Point;
use afala_core::network::NodeId;

use crate::SimError;

type DynResult = Result<(), Box<dyn std::error::Error>>;

fn plot_err(path: &Path, e: impl ToString) -> SimError {
    SimError::Plot {
        path: path.display().to_string(),
        message: e.to_string(),
    }
}

/// DejaVu Sans 2.37, Book (licence: `assets/fonts/LICENSE-DejaVu.txt`).
static DEJAVU_SANS: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// Registers the bundled font under the generic family every figure asks
/// for, once per process: plotters' `ab_glyph` backend finds no font at all
/// without it, and SVGs keep `font-family="sans-serif"`.
fn register_font() -> Result<(), &'static str> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font("sans-serif", FontStyle::Normal, DEJAVU_SANS).is_ok()
    });
    ok.then_some(())
        .ok_or("the bundled font DejaVuSans.ttf does not parse")
}

/// Draws on an SVG or PNG backend chosen by the extension of `path`.
fn with_backend(
    path: &Path,
    size: (u32, u32),
    svg: impl FnOnce(DrawingArea<SVGBackend, Shift>) -> DynResult,
    png: impl FnOnce(DrawingArea<BitMapBackend, Shift>) -> DynResult,
) -> Result<(), SimError> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    register_font().map_err(|e| plot_err(path, e))?;
    match ext.as_deref() {
        Some("svg") => {
            svg(SVGBackend::new(path, size).into_drawing_area()).map_err(|e| plot_err(path, e))
        }
        Some("png") => {
            png(BitMapBackend::new(path, size).into_drawing_area()).map_err(|e| plot_err(path, e))
        }
        _ => Err(plot_err(path, "the file name must end in .svg or .png")),
    }
}

/// What the network figure shows.
#[derive(Debug, Clone)]
pub struct NetworkPicture<'a> {
    /// Title (method and metrics).
    pub title: String,
    /// Side of the square.
    pub side: f64,
    /// True positions.
    pub truth: &'a [Point],
    /// Estimates in the truth frame.
    pub estimates: &'a [Option<Point>],
    /// The initial triangle.
    pub initial: [NodeId; 3],
    /// Links (drawn faintly), by true positions.
    pub links: &'a [(NodeId, NodeId)],
    /// Nodes counted as flipped (circled).
    pub flipped: &'a [NodeId],
}

/// Draws the network like the paper's Fig. 4: true positions (green),
/// estimates (red crosses) joined to them by black lines, unlocalized nodes
/// (black rings), the initial triangle (blue), flipped nodes circled, links
/// in light grey, with a legend.
///
/// # Errors
/// [`SimError::Plot`] for an unknown extension or a backend failure.
pub fn network_figure(path: &Path, pic: &NetworkPicture<'_>) -> Result<(), SimError> {
    with_backend(
        path,
        (820, 900),
        |a| draw_network(a, pic),
        |a| draw_network(a, pic),
    )
}

fn draw_network<DB: DrawingBackend>(
    root: DrawingArea<DB, Shift>,
    pic: &NetworkPicture<'_>,
) -> DynResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    // Frame: the square plus any estimate outside it.
    let (mut lo, mut hi) = (0.0f64, pic.side);
    for p in pic.estimates.iter().flatten() {
        lo = lo.min(p[0]).min(p[1]);
        hi = hi.max(p[0]).max(p[1]);
    }
    let pad = 0.03 * (hi - lo);
    let (lo, hi) = (lo - pad, hi + pad);
    let (w, h) = root.dim_in_pixel();
    let (root, legend_area) = root.split_vertically(h.saturating_sub(64));
    let mut chart = ChartBuilder::on(&root)
        .caption(&pic.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(lo..hi, lo..hi)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("x (units)")
        .y_desc("y (units)")
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    let t = |i: NodeId| (pic.truth[i][0], pic.truth[i][1]);
    let grey = RGBColor(215, 215, 215);
    chart
        .draw_series(
            pic.links
                .iter()
                .map(|&(a, b)| PathElement::new(vec![t(a), t(b)], grey.stroke_width(1))),
        )?
        .label("link")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], grey.stroke_width(2)));
    let joins: Vec<_> = (0..pic.truth.len())
        .filter_map(|i| pic.estimates[i].map(|e| (t(i), (e[0], e[1]))))
        .collect();
    chart
        .draw_series(
            joins
                .iter()
                .map(|&(a, b)| PathElement::new(vec![a, b], BLACK.stroke_width(1))),
        )?
        .label("truth-estimate")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], BLACK.stroke_width(1)));
    let green = RGBColor(0, 160, 0);
    let localized: Vec<NodeId> = (0..pic.truth.len())
        .filter(|&i| pic.estimates[i].is_some() && !pic.initial.contains(&i))
        .collect();
    chart
        .draw_series(
            localized
                .iter()
                .map(|&i| Circle::new(t(i), 3, green.filled())),
        )?
        .label("true position")
        .legend(move |(x, y)| Circle::new((x + 9, y), 4, green.filled()));
    chart
        .draw_series(
            localized
                .iter()
                .filter_map(|&i| pic.estimates[i])
                .map(|e| Cross::new((e[0], e[1]), 4, RED.stroke_width(2))),
        )?
        .label("estimate")
        .legend(|(x, y)| Cross::new((x + 9, y), 4, RED.stroke_width(2)));
    let unloc: Vec<NodeId> = (0..pic.truth.len())
        .filter(|&i| pic.estimates[i].is_none())
        .collect();
    chart
        .draw_series(
            unloc
                .iter()
                .map(|&i| Circle::new(t(i), 4, BLACK.stroke_width(2))),
        )?
        .label(format!("not localized ({})", unloc.len()))
        .legend(|(x, y)| Circle::new((x + 9, y), 4, BLACK.stroke_width(2)));
    let [o, p, q] = pic.initial;
    let blue = RGBColor(20, 60, 230);
    chart.draw_series(std::iter::once(PathElement::new(
        vec![t(o), t(p), t(q), t(o)],
        blue.stroke_width(2),
    )))?;
    chart
        .draw_series(
            pic.initial
                .iter()
                .map(|&i| Circle::new(t(i), 6, blue.filled())),
        )?
        .label("initial triangle")
        .legend(move |(x, y)| Circle::new((x + 9, y), 5, blue.filled()));
    if !pic.flipped.is_empty() {
        let magenta = RGBColor(200, 0, 200);
        chart
            .draw_series(
                pic.flipped
                    .iter()
                    .map(|&i| Circle::new(t(i), 9, magenta.stroke_width(2))),
            )?
            .label(format!("flipped ({})", pic.flipped.len()))
            .legend(move |(x, y)| Circle::new((x + 9, y), 6, magenta.stroke_width(2)));
    }
    // Legend in a strip under the chart, so it hides no node.
    let font = ("sans-serif", 14).into_font();
    let n_unloc = unloc.len();
    let n_flip = pic.flipped.len();
    let mut x = 60i32;
    let mut y = 16i32;
    let mut entry = |label: String, k: usize| -> DynResult {
        if k == 4 {
            (x, y) = (60, 42);
        }
        let c = (x + 10, y);
        match k {
            0 => legend_area.draw(&PathElement::new(
                vec![(x, y), (x + 20, y)],
                grey.stroke_width(3),
            ))?,
            1 => legend_area.draw(&PathElement::new(
                vec![(x, y), (x + 20, y)],
                BLACK.stroke_width(1),
            ))?,
            2 => legend_area.draw(&Circle::new(c, 4, green.filled()))?,
            3 => legend_area.draw(&Cross::new(c, 4, RED.stroke_width(2)))?,
            4 => legend_area.draw(&Circle::new(c, 4, BLACK.stroke_width(2)))?,
            5 => legend_area.draw(&Circle::new(c, 5, blue.filled()))?,
            _ => legend_area.draw(&Circle::new(c, 7, RGBColor(200, 0, 200).stroke_width(2)))?,
        }
        legend_area.draw(&Text::new(label.clone(), (x + 26, y - 8), font.clone()))?;
        x += 44 + 8 * label.chars().count() as i32;
        Ok(())
    };
    entry("link".into(), 0)?;
    entry("truth–estimate".into(), 1)?;
    entry("true position".into(), 2)?;
    entry("estimate".into(), 3)?;
    entry(format!("not localized ({n_unloc})"), 4)?;
    entry("initial triangle".into(), 5)?;
    if n_flip > 0 {
        entry(format!("flipped ({n_flip})"), 6)?;
    }
    let _ = w;
    root.present()?;
    Ok(())
}

/// One line of a chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// (x, y) points; non-finite y values are skipped.
    pub points: Vec<(f64, f64)>,
    /// Index into the palette ([`method_color`]).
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

/// The palette, by method order (afala, afala-grid, tla, sela, robust-quad).
pub fn method_color(i: usize) -> RGBColor {
    const P: [RGBColor; 6] = [
        RGBColor(214, 39, 40),
        RGBColor(255, 127, 14),
        RGBColor(31, 119, 180),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(90, 90, 90),
    ];
    P[i % P.len()]
}

/// Width of a series' line: wider for series drawn early, so a later series
/// lying exactly on top (e.g. `sela` = `tla` when no node needs
/// bilateration) leaves a visible halo. Series are drawn in the order given;
/// the sweeps give `afala` last so its line is on top.
fn stroke(color: usize) -> u32 {
    if color == 3 { 5 } else { 2 }
}

/// Draws a line chart: panels side by side with common axes, one legend in
/// a column on the right.
///
/// # Errors
/// [`SimError::Plot`] for an unknown extension or a backend failure.
pub fn line_chart(path: &Path, chart: &LineChart) -> Result<(), SimError> {
    let w = (520 * chart.panels.len().max(1) as u32).max(860) + LEGEND_WIDTH;
    with_backend(
        path,
        (w, 470),
        |a| draw_lines(a, chart),
        |a| draw_lines(a, chart),
    )
}

const LEGEND_WIDTH: u32 = 190;

/// Tick labels without trailing zeros: 0.001, 0.01, 0.1, 1, 10.
fn tick(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

fn draw_lines<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, spec: &LineChart) -> DynResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(&spec.title, ("sans-serif", 22))?;
    let (w, _) = root.dim_in_pixel();
    let (plots, legend_area) = root.split_horizontally(w.saturating_sub(LEGEND_WIDTH));
    let areas = plots.split_evenly((1, spec.panels.len().max(1)));
    // Values below this count as exact zeros on a log axis.
    const TINY: f64 = 1e-6;
    let pts = || {
        spec.panels
            .iter()
            .flat_map(|p| p.series.iter().flat_map(|s| s.points.iter()))
            .filter(|p| p.1.is_finite())
    };
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in pts() {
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
    let (y0, y1) = match spec.y_range {
        Some(r) => r,
        None if spec.log_y => {
            let lo = 10f64.powf((y0 / 1.5).log10().floor());
            (lo, (y1 * 1.5).max(lo * 10.0))
        }
        None => (y0.min(0.0), if y1 > 0.0 { y1 * 1.08 } else { 1.0 }),
    };
    let light = RGBColor(236, 236, 236);
    let bold = RGBColor(200, 200, 200);
    for (area, panel) in areas.iter().zip(&spec.panels) {
        let mut b = ChartBuilder::on(area);
        b.caption(&panel.title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(45)
            .y_label_area_size(60);
        if spec.log_y {
            let mut chart = b.build_cartesian_2d(x0..x1, (y0..y1).log_scale())?;
            chart
                .configure_mesh()
                .light_line_style(light)
                .bold_line_style(bold)
                .x_desc(&spec.x_label)
                .y_desc(&spec.y_label)
                .label_style(("sans-serif", 14))
                .axis_desc_style(("sans-serif", 15))
                .y_label_formatter(&|v| tick(*v))
                .draw()?;
            for s in &panel.series {
                let pts: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .copied()
                    .filter(|p| p.1.is_finite())
                    .map(|(x, y)| (x, y.max(y0)))
                    .collect();
                series(&mut chart, s, pts)?;
            }
        } else {
            let mut chart = b.build_cartesian_2d(x0..x1, y0..y1)?;
            chart
                .configure_mesh()
                .light_line_style(light)
                .bold_line_style(bold)
                .x_desc(&spec.x_label)
                .y_desc(&spec.y_label)
                .label_style(("sans-serif", 14))
                .axis_desc_style(("sans-serif", 15))
                .y_label_formatter(&|v| tick(*v))
                .draw()?;
            for s in &panel.series {
                let pts: Vec<(f64, f64)> = s
                    .points
                    .iter()
                    .copied()
                    .filter(|p| p.1.is_finite())
                    .collect();
                series(&mut chart, s, pts)?;
            }
        }
    }
    // The legend: every distinct label once, in order.
    let mut seen: Vec<&Series> = Vec::new();
    for s in spec.panels.iter().flat_map(|p| &p.series) {
        if !seen.iter().any(|t| t.label == s.label) {
            seen.push(s);
        }
    }
    seen.sort_by_key(|s| (s.color, s.dashed));
    let font = ("sans-serif", 15).into_font();
    for (k, s) in seen.iter().enumerate() {
        let y = 60 + 24 * k as i32;
        let color = method_color(s.color);
        if s.dashed {
            for x in [10, 24] {
                legend_area.draw(&PathElement::new(
                    vec![(x, y), (x + 9, y)],
                    color.stroke_width(2),
                ))?;
            }
            legend_area.draw(&TriangleMarker::new((22, y), 4, color.filled()))?;
        } else {
            legend_area.draw(&PathElement::new(
                vec![(10, y), (34, y)],
                color.stroke_width(stroke(s.color).min(4)),
            ))?;
            legend_area.draw(&Circle::new((22, y), 3, color.filled()))?;
        }
        legend_area.draw(&Text::new(s.label.clone(), (42, y - 8), font.clone()))?;
    }
    root.present()?;
    Ok(())
}

fn series<'a, DB, X, Y>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
    s: &Series,
    pts: Vec<(f64, f64)>,
) -> DynResult
where
    DB: DrawingBackend + 'a,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let color = method_color(s.color);
    let style = color.stroke_width(stroke(s.color));
    if s.dashed {
        chart.draw_series(DashedLineSeries::new(pts.clone(), 7, 5, style))?;
        chart.draw_series(
            pts.iter()
                .map(|&p| TriangleMarker::new(p, 4, color.filled())),
        )?;
    } else {
        chart.draw_series(LineSeries::new(pts.clone(), style))?;
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_svg_and_png_and_refuses_other_extensions() {
        let dir = std::env::temp_dir().join(format!("afala-plot-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let chart = LineChart {
            title: "t".into(),
            x_label: "δ (units)".into(),
            y_label: "localized (%)".into(),
            log_y: false,
            y_range: None,
            panels: vec![Panel {
                title: "r = 20".into(),
                series: vec![Series {
                    label: "afala".into(),
                    points: vec![(0.0, 1.0), (1.0, 0.5)],
                    color: 0,
                    dashed: false,
                }],
            }],
        };
        let svg = dir.join("c.svg");
        line_chart(&svg, &chart).unwrap();
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("<svg") && text.contains("afala"));
        line_chart(
            &dir.join("c.png"),
            &LineChart {
                log_y: true,
                ..chart.clone()
            },
        )
        .unwrap();
        assert!(line_chart(&dir.join("c.pdf"), &chart).is_err());
        let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [50.0, 50.0]];
        let est = [Some([0.0, 0.0]), Some([10.0, 0.0]), Some([5.0, 8.0]), None];
        let pic = NetworkPicture {
            title: "n".into(),
            side: 100.0,
            truth: &truth,
            estimates: &est,
            initial: [0, 1, 2],
            links: &[(0, 1)],
            flipped: &[],
        };
        network_figure(&dir.join("n.svg"), &pic).unwrap();
        std::fs::remove_dir_all(&dir).ok();
    }
}

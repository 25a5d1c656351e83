//! The network picture of the paper's Fig. 4: true positions, estimates,
//! the initial triangle and the nodes a method flipped.

use std::error::Error;
use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use afala_core::methods::Point;
use afala_core::network::NodeId;

use super::backend::{DynResult, Figure, render};
use super::font::FAMILY;
use super::legend::{self, Entry, Marker, Swatch};
use super::palette::{self, line};
use crate::SimError;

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

// The look of each layer, shared by the pictures (this one and
// `EstimatePicture`) and their legends.
pub(super) const LINK: ShapeStyle = line(palette::LINK, 1);
/// A 1-pixel light grey line is hard to see at legend size.
pub(super) const LINK_SWATCH: ShapeStyle = line(palette::LINK, 3);
const JOIN: ShapeStyle = line(palette::JOIN, 1);
const TRUTH: Marker = Marker::Dot(palette::TRUTH, 3);
pub(super) const ESTIMATE: Marker = Marker::Cross(palette::ESTIMATE, 4, 2);
pub(super) const UNLOCALIZED: Marker = Marker::Ring(palette::UNLOCALIZED, 4, 2);
pub(super) const INITIAL_EDGE: ShapeStyle = line(palette::INITIAL, 2);
pub(super) const INITIAL: Marker = Marker::Dot(palette::INITIAL, 6);
const FLIPPED: Marker = Marker::Ring(palette::FLIPPED, 9, 2);

/// Height of the legend strip under the chart.
pub(super) const LEGEND_HEIGHT: u32 = 64;

/// Draws the network like the paper's Fig. 4: true positions (green),
/// estimates (red crosses) joined to them by black lines, unlocalized nodes
/// (black rings), the initial triangle (blue), flipped nodes circled, links
/// in light grey, with a legend under the chart.
///
/// ```
/// use afala_sim::plot::{NetworkPicture, network_figure};
/// let truth = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [50.0, 50.0]];
/// let estimates = [Some([0.0, 0.0]), Some([10.0, 0.0]), Some([5.0, 8.0]), None];
/// let pic = NetworkPicture {
///     title: "tla".into(),
///     side: 100.0,
///     truth: &truth,
///     estimates: &estimates,
///     initial: [0, 1, 2],
///     links: &[(0, 1), (1, 2), (0, 2)],
///     flipped: &[],
/// };
/// let path = std::env::temp_dir().join(format!("afala-doc-net-{}.png", std::process::id()));
/// network_figure(&path, &pic)?;
/// assert!(std::fs::metadata(&path)?.len() > 0);
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`SimError::Plot`] for an unknown extension or a backend failure.
pub fn network_figure(path: &Path, pic: &NetworkPicture<'_>) -> Result<(), SimError> {
    render(path, (820, 900), pic)
}

impl Figure for NetworkPicture<'_> {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DynResult
    where
        DB::ErrorType: 'static,
    {
        let pic = self;
        root.fill(&WHITE)?;
        let (lo, hi) = frame(pic);
        let (_, h) = root.dim_in_pixel();
        // The legend goes in a strip under the chart, so it hides no node.
        let (root, legend_area) = root.split_vertically(h.saturating_sub(LEGEND_HEIGHT));
        let chart = chart(
            &root,
            &pic.title,
            (lo..hi, lo..hi),
            ("x (units)", "y (units)"),
        )?;
        let area = chart.plotting_area();
        let t = |i: NodeId| (pic.truth[i][0], pic.truth[i][1]);
        let n = pic.truth.len();
        // Layers from back to front.
        for &(a, b) in pic.links {
            area.draw(&PathElement::new([t(a), t(b)], LINK))?;
        }
        for (i, e) in pic.estimates.iter().enumerate() {
            if let Some(e) = e {
                area.draw(&PathElement::new([t(i), (e[0], e[1])], JOIN))?;
            }
        }
        let localized = (0..n).filter(|&i| pic.estimates[i].is_some() && !pic.initial.contains(&i));
        for i in localized.clone() {
            TRUTH.draw(area, t(i))?;
        }
        for e in localized.filter_map(|i| pic.estimates[i]) {
            ESTIMATE.draw(area, (e[0], e[1]))?;
        }
        let unlocalized: Vec<NodeId> = (0..n).filter(|&i| pic.estimates[i].is_none()).collect();
        for &i in &unlocalized {
            UNLOCALIZED.draw(area, t(i))?;
        }
        let [o, p, q] = pic.initial;
        area.draw(&PathElement::new([t(o), t(p), t(q), t(o)], INITIAL_EDGE))?;
        for &i in &pic.initial {
            INITIAL.draw(area, t(i))?;
        }
        for &i in pic.flipped {
            FLIPPED.draw(area, t(i))?;
        }
        let mut entries = vec![
            Entry::new("link", Swatch::Line(LINK_SWATCH)),
            Entry::new("truth–estimate", Swatch::Line(JOIN)),
            Entry::new("true position", Swatch::Mark(TRUTH)),
            Entry::new("estimate", Swatch::Mark(ESTIMATE)),
            Entry::new(
                format!("not localized ({})", unlocalized.len()),
                Swatch::Mark(UNLOCALIZED),
            ),
            Entry::new("initial triangle", Swatch::LineMark(INITIAL_EDGE, INITIAL)),
        ];
        if !pic.flipped.is_empty() {
            entries.push(Entry::new(
                format!("flipped ({})", pic.flipped.len()),
                Swatch::Mark(FLIPPED),
            ));
        }
        legend::rows(&legend_area, &entries, (60, 16), 4, 26, 14)?;
        root.present()?;
        Ok(())
    }
}

/// The chart of a network picture on `root`: its title, the ranges `x` ×
/// `y` and the axes' names, no mesh (shared with `EstimatePicture`).
pub(super) fn chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x, y): (Range<f64>, Range<f64>),
    (x_desc, y_desc): (&str, &str),
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>, Box<dyn Error>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(root)
        .caption(title, (FAMILY, 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(55)
        .build_cartesian_2d(x, y)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 16))
        .draw()?;
    Ok(chart)
}

/// The square shown: the deployment square plus any estimate outside it,
/// padded by 3 %.
fn frame(pic: &NetworkPicture<'_>) -> (f64, f64) {
    let (mut lo, mut hi) = (0.0f64, pic.side);
    for p in pic.estimates.iter().flatten() {
        lo = lo.min(p[0]).min(p[1]);
        hi = hi.max(p[0]).max(p[1]);
    }
    let pad = 0.03 * (hi - lo);
    (lo - pad, hi + pad)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_frame_holds_the_square_and_every_estimate() {
        let truth = [[0.0, 0.0], [10.0, 0.0]];
        let est = [Some([-20.0, 5.0]), None];
        let pic = NetworkPicture {
            title: String::new(),
            side: 100.0,
            truth: &truth,
            estimates: &est,
            initial: [0, 1, 0],
            links: &[],
            flipped: &[],
        };
        let (lo, hi) = frame(&pic);
        assert!(lo < -20.0 && hi > 100.0);
        assert!((hi - lo - 1.06 * 120.0).abs() < 1e-9);
    }
}

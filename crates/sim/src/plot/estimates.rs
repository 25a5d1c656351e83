//! The network picture without ground truth: a measured network's
//! estimates, its links and the initial triangle, in the localization's
//! own frame (what `afala localize --plot` draws).

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use afala_core::methods::Point;
use afala_core::network::NodeId;

use super::backend::{DynResult, Figure, render};
use super::font::FAMILY;
use super::legend::{self, Entry, Swatch};
use super::network::{
    ESTIMATE, INITIAL, INITIAL_EDGE, LEGEND_HEIGHT, LINK, LINK_SWATCH, UNLOCALIZED, chart,
};
use crate::SimError;

/// What the estimates picture shows.
#[derive(Debug, Clone)]
pub struct EstimatePicture<'a> {
    /// Title.
    pub title: String,
    /// Estimates per node (`None`: not localized, so not drawn).
    pub estimates: &'a [Option<Point>],
    /// The initial triangle.
    pub initial: [NodeId; 3],
    /// Measured links; those with both ends localized are drawn faintly.
    pub links: &'a [(NodeId, NodeId)],
}

/// Draws the estimates as [`network_figure`](super::network_figure) draws
/// them (red crosses, the initial triangle in blue, links in light grey),
/// each node labelled with its id; nodes not localized have no position,
/// and the legend counts them. SVG or PNG by the file's extension.
///
/// ```
/// use afala_sim::plot::{EstimatePicture, estimate_figure};
/// let estimates = [Some([0.0, 0.0]), Some([10.0, 0.0]), Some([5.0, 8.0]), None];
/// let pic = EstimatePicture {
///     title: "3 of 4 nodes localized".into(),
///     estimates: &estimates,
///     initial: [0, 1, 2],
///     links: &[(0, 1), (1, 2), (0, 2), (2, 3)],
/// };
/// let path = std::env::temp_dir().join(format!("afala-doc-est-{}.svg", std::process::id()));
/// estimate_figure(&path, &pic)?;
/// assert!(std::fs::read_to_string(&path)?.contains("not localized (1)"));
/// # std::fs::remove_file(&path).ok();
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// [`SimError::Plot`] for an unknown extension or a backend failure.
pub fn estimate_figure(path: &Path, pic: &EstimatePicture<'_>) -> Result<(), SimError> {
    render(path, (820, 900), pic)
}

impl Figure for EstimatePicture<'_> {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DynResult
    where
        DB::ErrorType: 'static,
    {
        let pic = self;
        root.fill(&WHITE)?;
        let ([x0, x1], [y0, y1]) = frame(pic.estimates);
        let (_, h) = root.dim_in_pixel();
        let (root, legend_area) = root.split_vertically(h.saturating_sub(LEGEND_HEIGHT));
        let axes = ("x (network frame)", "y (network frame)");
        let chart = chart(&root, &pic.title, (x0..x1, y0..y1), axes)?;
        let area = chart.plotting_area();
        let at = |i: NodeId| {
            pic.estimates
                .get(i)
                .copied()
                .flatten()
                .map(|z| (z[0], z[1]))
        };
        for &(a, b) in pic.links {
            if let (Some(a), Some(b)) = (at(a), at(b)) {
                area.draw(&PathElement::new([a, b], LINK))?;
            }
        }
        let corners: Vec<(f64, f64)> = pic.initial.iter().filter_map(|&v| at(v)).collect();
        if let [o, p, q] = corners[..] {
            area.draw(&PathElement::new([o, p, q, o], INITIAL_EDGE))?;
        }
        let label =
            TextStyle::from((FAMILY, 11).into_font()).pos(Pos::new(HPos::Left, VPos::Bottom));
        for (i, z) in pic.estimates.iter().enumerate() {
            let Some(z) = z else { continue };
            let mark = if pic.initial.contains(&i) {
                INITIAL
            } else {
                ESTIMATE
            };
            mark.draw(area, (z[0], z[1]))?;
            // The id beside the mark, a few pixels up and right.
            let id =
                EmptyElement::at((z[0], z[1])) + Text::new(i.to_string(), (5, -3), label.clone());
            area.draw(&id)?;
        }
        let unlocalized = pic.estimates.iter().filter(|e| e.is_none()).count();
        let entries = [
            Entry::new("link", Swatch::Line(LINK_SWATCH)),
            Entry::new("estimate", Swatch::Mark(ESTIMATE)),
            Entry::new("initial triangle", Swatch::LineMark(INITIAL_EDGE, INITIAL)),
            Entry::new(
                format!("not localized ({unlocalized}, not drawn)"),
                Swatch::Mark(UNLOCALIZED),
            ),
        ];
        legend::rows(&legend_area, &entries, (60, 16), 4, 26, 14)?;
        root.present()?;
        Ok(())
    }
}

/// The x and y ranges shown: a square around every estimate (its axes at
/// one scale, so shapes are not distorted), padded by 5 %; a unit square
/// when there are none.
fn frame(estimates: &[Option<Point>]) -> ([f64; 2], [f64; 2]) {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for z in estimates.iter().flatten() {
        for k in 0..2 {
            lo[k] = lo[k].min(z[k]);
            hi[k] = hi[k].max(z[k]);
        }
    }
    if estimates.iter().all(Option::is_none) {
        return ([0.0, 1.0], [0.0, 1.0]);
    }
    let half = 0.5 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-9) * 1.05;
    let mid = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    (
        [mid[0] - half, mid[0] + half],
        [mid[1] - half, mid[1] + half],
    )
}

#[cfg(test)]
mod tests {
    use super::frame;

    #[test]
    fn the_frame_is_a_square_around_every_estimate() {
        let ([x0, x1], [y0, y1]) = frame(&[Some([0.0, 0.0]), None, Some([10.0, 4.0])]);
        assert!(x0 < 0.0 && x1 > 10.0 && y0 < 0.0 && y1 > 4.0);
        assert!((x1 - x0 - (y1 - y0)).abs() < 1e-9);
        assert_eq!(frame(&[None]), ([0.0, 1.0], [0.0, 1.0]));
    }
}

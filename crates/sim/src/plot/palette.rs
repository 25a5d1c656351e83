//! Every colour and line width of the figures, named, in one place.

use plotters::style::{BLACK, RED, RGBAColor, RGBColor, ShapeStyle};

use crate::methods::MethodKind;

/// Links between nodes, drawn faintly behind everything.
pub(super) const LINK: RGBColor = RGBColor(215, 215, 215);
/// The line from a true position to its estimate.
pub(super) const JOIN: RGBColor = BLACK;
/// True positions of localized nodes.
pub(super) const TRUTH: RGBColor = RGBColor(0, 160, 0);
/// Estimates, in the truth frame.
pub(super) const ESTIMATE: RGBColor = RED;
/// Nodes the method left unlocalized.
pub(super) const UNLOCALIZED: RGBColor = BLACK;
/// The initial triangle.
pub(super) const INITIAL: RGBColor = RGBColor(20, 60, 230);
/// Nodes counted as flipped.
pub(super) const FLIPPED: RGBColor = RGBColor(200, 0, 200);
/// Minor grid lines of the charts.
pub(super) const GRID_LIGHT: RGBColor = RGBColor(236, 236, 236);
/// Major grid lines of the charts.
pub(super) const GRID_BOLD: RGBColor = RGBColor(200, 200, 200);

/// An opaque line of `color`, `width` pixels wide (a `const` stand-in for
/// plotters' `stroke_width`).
pub(super) const fn line(color: RGBColor, width: u32) -> ShapeStyle {
    ShapeStyle {
        color: RGBAColor(color.0, color.1, color.2, 1.0),
        filled: false,
        stroke_width: width,
    }
}

/// How the line of one palette entry looks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct MethodLook {
    /// Line and marker colour.
    pub color: RGBColor,
    /// Line width in pixels.
    pub width: u32,
}

/// Palette entry `index`: the methods in [`MethodKind::ALL`] order, then a
/// grey for anything else, then the same again.
pub(super) fn method_look(index: usize) -> MethodLook {
    let (color, width) = match MethodKind::ALL.get(index % (MethodKind::ALL.len() + 1)) {
        Some(MethodKind::Afala) => (RGBColor(214, 39, 40), 2),
        Some(MethodKind::AfalaGrid) => (RGBColor(255, 127, 14), 2),
        Some(MethodKind::Tla) => (RGBColor(31, 119, 180), 2),
        // Wider: when no node needs bilateration sela's line is tla's, and
        // the sweeps draw tla after it, so sela shows as a halo around tla.
        Some(MethodKind::Sela) => (RGBColor(44, 160, 44), 5),
        Some(MethodKind::RobustQuad) => (RGBColor(148, 103, 189), 2),
        None => (RGBColor(90, 90, 90), 2),
    };
    MethodLook { color, width }
}

/// The colour of palette entry `index` ([`Series::color`](super::Series)):
/// the methods in [`MethodKind::ALL`] order (afala, afala-grid, tla, sela,
/// robust-quad), then a grey, then the same again.
///
/// ```
/// use afala_sim::methods::MethodKind;
/// use afala_sim::plot::method_color;
/// let tla = MethodKind::ALL.iter().position(|&m| m == MethodKind::Tla).unwrap();
/// let c = method_color(tla);
/// assert_eq!((c.0, c.1, c.2), (31, 119, 180));
/// assert_eq!(method_color(0), method_color(6));
/// ```
pub fn method_color(index: usize) -> RGBColor {
    method_look(index).color
}

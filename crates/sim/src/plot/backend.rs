//! The file formats: a figure is drawn once, generically, on whichever
//! backend the file name's extension picks.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::font;
use crate::SimError;

/// What drawing code returns: backends' errors differ in type.
pub(super) type DynResult = Result<(), Box<dyn std::error::Error>>;

/// A figure that can be drawn on any backend. A trait rather than a
/// closure, because a closure cannot be generic over the backend type.
pub(super) trait Figure {
    /// Draws the whole figure on `root`.
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> DynResult
    where
        DB::ErrorType: 'static;
}

/// Draws `figure` into `path`, of `size` pixels: SVG for `.svg`, PNG for
/// `.png` (either case).
pub(super) fn render(path: &Path, size: (u32, u32), figure: &impl Figure) -> Result<(), SimError> {
    let err = |e: &dyn std::fmt::Display| SimError::Plot {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    font::register().map_err(|e| err(&e))?;
    let drawn = match ext.as_deref() {
        Some("svg") => figure.draw(SVGBackend::new(path, size).into_drawing_area()),
        Some("png") => figure.draw(BitMapBackend::new(path, size).into_drawing_area()),
        _ => return Err(err(&"the file name must end in .svg or .png")),
    };
    drawn.map_err(|e| err(&e))
}

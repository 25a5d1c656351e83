//! Marks and legends: a layer of a figure and its legend entry are drawn
//! from the same [`Marker`] and line style, so the two cannot disagree.

use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::backend::DynResult;
use super::font;

/// A point mark.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Marker {
    /// A filled disc of radius `.1`.
    Dot(RGBColor, u32),
    /// A circle of radius `.1`, line width `.2`.
    Ring(RGBColor, u32, u32),
    /// An ✕ of half-size `.1`, line width `.2`.
    Cross(RGBColor, u32, u32),
    /// A filled triangle of size `.1`.
    Triangle(RGBColor, u32),
}

impl Marker {
    /// Draws the mark centred on `at`, in `area`'s coordinates.
    pub(super) fn draw<DB, CT>(self, area: &DrawingArea<DB, CT>, at: CT::From) -> DynResult
    where
        DB: DrawingBackend,
        DB::ErrorType: 'static,
        CT: CoordTranslate,
    {
        match self {
            Marker::Dot(c, r) => area.draw(&Circle::new(at, r, c.filled()))?,
            Marker::Ring(c, r, w) => area.draw(&Circle::new(at, r, c.stroke_width(w)))?,
            Marker::Cross(c, s, w) => area.draw(&Cross::new(at, s, c.stroke_width(w)))?,
            Marker::Triangle(c, s) => area.draw(&TriangleMarker::new(at, s, c.filled()))?,
        }
        Ok(())
    }
}

/// What a legend entry shows before its text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Swatch {
    /// A line.
    Line(ShapeStyle),
    /// A mark.
    Mark(Marker),
    /// A solid line with a mark on it.
    LineMark(ShapeStyle, Marker),
    /// A dashed line with a mark on it.
    DashedMark(ShapeStyle, Marker),
}

/// Width of a swatch in pixels; its text starts [`GAP`] after it.
const SWATCH: i32 = 24;
/// Between a swatch and its text.
const GAP: i32 = 8;

impl Swatch {
    /// Draws the swatch with its left end at `(x, y)`, `y` its middle.
    fn draw<DB>(self, area: &DrawingArea<DB, Shift>, (x, y): (i32, i32)) -> DynResult
    where
        DB: DrawingBackend,
        DB::ErrorType: 'static,
    {
        let mid = (x + SWATCH / 2, y);
        let solid =
            |style: ShapeStyle| area.draw(&PathElement::new([(x, y), (x + SWATCH, y)], style));
        match self {
            Swatch::Line(style) => solid(style)?,
            Swatch::Mark(m) => m.draw(area, mid)?,
            Swatch::LineMark(style, m) => {
                solid(style)?;
                m.draw(area, mid)?;
            }
            Swatch::DashedMark(style, m) => {
                // Two dashes, as the dashed series is drawn: 9 on, 5 off.
                for x0 in [x, x + 14] {
                    area.draw(&PathElement::new([(x0, y), (x0 + 9, y)], style))?;
                }
                m.draw(area, mid)?;
            }
        }
        Ok(())
    }
}

/// One line of a legend.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Entry {
    /// Its text.
    pub label: String,
    /// Its mark.
    pub swatch: Swatch,
}

impl Entry {
    pub(super) fn new(label: impl Into<String>, swatch: Swatch) -> Self {
        Entry {
            label: label.into(),
            swatch,
        }
    }

    /// Draws the entry at `(x, y)` (`y` its middle); returns its width.
    fn draw<DB>(
        &self,
        area: &DrawingArea<DB, Shift>,
        (x, y): (i32, i32),
        size: u32,
    ) -> Result<i32, Box<dyn std::error::Error>>
    where
        DB: DrawingBackend,
        DB::ErrorType: 'static,
    {
        self.swatch.draw(area, (x, y))?;
        let style = TextStyle::from((font::FAMILY, size).into_font())
            .pos(Pos::new(HPos::Left, VPos::Center));
        area.draw(&Text::new(
            self.label.clone(),
            (x + SWATCH + GAP, y),
            style.clone(),
        ))?;
        let (w, _) = area.estimate_text_size(&self.label, &style)?;
        Ok(SWATCH + GAP + w as i32)
    }
}

/// Lays entries out in rows of `per_row` (1: a column), from `(x, y)`,
/// rows `pitch` pixels apart, text of `size` pixels; each entry takes the
/// width of its text, so long labels (counts) do not overlap the next.
pub(super) fn rows<DB>(
    area: &DrawingArea<DB, Shift>,
    entries: &[Entry],
    (x, y): (i32, i32),
    per_row: usize,
    pitch: i32,
    size: u32,
) -> DynResult
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
{
    for (r, row) in entries.chunks(per_row.max(1)).enumerate() {
        let mut at = x;
        for e in row {
            at += e.draw(area, (at, y + pitch * r as i32), size)? + 3 * GAP;
        }
    }
    Ok(())
}

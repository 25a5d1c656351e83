//! The one typeface of every figure: DejaVu Sans 2.37, bundled in the
//! crate (`assets/fonts/DejaVuSans.ttf`, licence in
//! `assets/fonts/LICENSE-DejaVu.txt`) and rasterized by plotters' pure-Rust
//! `ab_glyph` backend.
//!
//! Why bundled: plotters' default text backend asks fontconfig for a system
//! font and renders it with freetype, two C libraries whose development
//! packages every builder would need. A font compiled into the binary draws
//! the same text on every machine. DejaVu Sans is what that default found
//! on most Linux systems, so pictures look as they did; its licence (the
//! Bitstream Vera and Arev terms) allows redistribution with software.

use std::sync::OnceLock;

use plotters::style::{FontStyle, register_font};

/// The family every figure asks for. The bundled font is registered under
/// this generic name, so SVG files keep `font-family="sans-serif"` and a
/// viewer uses its own sans-serif face, while PNGs use DejaVu Sans.
pub(super) const FAMILY: &str = "sans-serif";

/// DejaVu Sans, Book (version 2.37).
static DEJAVU_SANS: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// Registers the bundled font with plotters, once per process; every
/// figure calls this before drawing, since plotters finds no font at all
/// without it.
///
/// # Errors
/// The bundled file does not parse as a font (a broken build).
pub(super) fn register() -> Result<(), &'static str> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok =
        *REGISTERED.get_or_init(|| register_font(FAMILY, FontStyle::Normal, DEJAVU_SANS).is_ok());
    if ok {
        Ok(())
    } else {
        Err("the bundled font DejaVuSans.ttf does not parse")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bundled_font_registers_and_measures_text() {
        register().unwrap();
        register().unwrap();
        let font = plotters::style::FontDesc::new(FAMILY.into(), 20.0, FontStyle::Normal);
        let (w, h) = font.box_size("localized").unwrap();
        assert!(w > 50 && h > 5, "{w} × {h}");
    }
}

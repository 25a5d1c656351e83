//! The methods by name ([`MethodKind`]), as `afala simulate --method`, the
//! sweeps and library users pick them.
//!
//! ```
//! use afala_core::methods::MethodKind;
//! let m: MethodKind = "sela".parse()?;
//! assert_eq!(m.build(30.0).name(), "sela");
//! assert!("nope".parse::<MethodKind>().is_err());
//! # Ok::<(), afala_core::methods::UnknownMethod>(())
//! ```

use crate::localizer::{LocalizerOptions, Plain, Refinement};

use serde::{Deserialize, Serialize};

use super::Method;
use super::afala::Afala;
use super::afala_grid::AfalaGrid;
use super::robust_quad::RobustQuad;
use super::sela::Sela;
use super::tla::Tla;

/// A method by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
pub enum MethodKind {
    /// Ours: certified side decisions.
    #[serde(rename = "afala")]
    Afala,
    /// The paper's sampled criterion and loop.
    #[serde(rename = "afala-grid")]
    AfalaGrid,
    /// Trilateration (Eren et al. 2004).
    #[serde(rename = "tla")]
    Tla,
    /// Shadow edges (Oliva et al. 2015).
    #[serde(rename = "sela")]
    Sela,
    /// Robust quads (Moore et al. 2004).
    #[serde(rename = "robust-quad")]
    RobustQuad,
}

// In the order tables and charts list them.
crate::names::by_name!(MethodKind, "method", {
    Afala => "afala",
    AfalaGrid => "afala-grid",
    Tla => "tla",
    Sela => "sela",
    RobustQuad => "robust-quad",
});

impl MethodKind {
    /// The name used on the command line and in outputs
    /// ([`MethodKind::as_str`]).
    pub fn name(self) -> &'static str {
        self.as_str()
    }

    /// The method, for a network with communication range `range` (SELA
    /// needs it; the others ignore it).
    pub fn build(self, range: f64) -> Box<dyn Method> {
        self.build_with(range, Refinement::default())
    }

    /// As [`MethodKind::build`], with `afala`'s estimation after the
    /// decisions set to `refinement` (the other methods ignore it).
    pub fn build_with(self, range: f64, refinement: Refinement) -> Box<dyn Method> {
        self.build_options(
            range,
            LocalizerOptions {
                refinement,
                ..LocalizerOptions::default()
            },
        )
    }

    /// As [`MethodKind::build`], with `afala` run with `options` (the
    /// other methods ignore them) and the [`Plain`] estimation
    /// (`afala_estimate::build` runs the global solve).
    pub fn build_options(self, range: f64, options: LocalizerOptions) -> Box<dyn Method> {
        match self {
            MethodKind::Afala => Box::new(Afala {
                options,
                estimator: Plain,
            }),
            MethodKind::AfalaGrid => Box::new(AfalaGrid),
            MethodKind::Tla => Box::new(Tla::new()),
            MethodKind::Sela => Box::new(Sela::new(range)),
            MethodKind::RobustQuad => Box::new(RobustQuad::new()),
        }
    }
}

/// A method name that is not one of [`MethodKind::ALL`].
pub type UnknownMethod = crate::names::UnknownName;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in MethodKind::ALL {
            assert_eq!(m.name().parse::<MethodKind>().unwrap(), m);
            assert_eq!(m.build(30.0).name(), m.name());
            let json = serde_json::to_string(&m).unwrap();
            assert_eq!(json, format!("{:?}", m.as_str()));
        }
        assert!("nope".parse::<MethodKind>().is_err());
    }
}

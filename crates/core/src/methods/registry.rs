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

use crate::localizer::{LocalizerOptions, Refinement};
use std::fmt;
use std::str::FromStr;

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

impl MethodKind {
    /// Every method, in the order tables and charts list them.
    pub const ALL: [MethodKind; 5] = [
        MethodKind::Afala,
        MethodKind::AfalaGrid,
        MethodKind::Tla,
        MethodKind::Sela,
        MethodKind::RobustQuad,
    ];

    /// The name used on the command line and in outputs.
    pub fn name(self) -> &'static str {
        match self {
            MethodKind::Afala => "afala",
            MethodKind::AfalaGrid => "afala-grid",
            MethodKind::Tla => "tla",
            MethodKind::Sela => "sela",
            MethodKind::RobustQuad => "robust-quad",
        }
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
                refine: refinement != Refinement::None,
                refinement,
                ..LocalizerOptions::default()
            },
        )
    }

    /// As [`MethodKind::build`], with `afala` run with `options` (the
    /// other methods ignore them).
    pub fn build_options(self, range: f64, options: LocalizerOptions) -> Box<dyn Method> {
        match self {
            MethodKind::Afala => Box::new(Afala { options }),
            MethodKind::AfalaGrid => Box::new(AfalaGrid),
            MethodKind::Tla => Box::new(Tla::new()),
            MethodKind::Sela => Box::new(Sela::new(range)),
            MethodKind::RobustQuad => Box::new(RobustQuad::new()),
        }
    }
}

impl fmt::Display for MethodKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A method name that is not one of [`MethodKind::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown method {0:?}: expected one of afala, afala-grid, tla, sela, robust-quad")]
pub struct UnknownMethod(pub String);

impl FromStr for MethodKind {
    type Err = UnknownMethod;
    fn from_str(s: &str) -> Result<Self, UnknownMethod> {
        MethodKind::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| UnknownMethod(s.to_owned()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for m in MethodKind::ALL {
            assert_eq!(m.name().parse::<MethodKind>().unwrap(), m);
            assert_eq!(m.build(30.0).name(), m.name());
        }
        assert!("nope".parse::<MethodKind>().is_err());
    }
}

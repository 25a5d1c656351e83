//! The methods by name, as `afala simulate --method` and the sweeps use them.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use afala_core::localizer::{LocalizerOptions, Refinement};
use afala_core::methods::Method;
use afala_core::methods::afala::Afala;
use afala_core::methods::afala_grid::AfalaGrid;
use afala_core::methods::robust_quad::RobustQuad;
use afala_core::methods::sela::Sela;
use afala_core::methods::tla::Tla;

/// A method by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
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
        match self {
            MethodKind::Afala => Box::new(Afala {
                options: LocalizerOptions {
                    refine: refinement != Refinement::None,
                    refinement,
                    ..LocalizerOptions::default()
                },
            }),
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

impl FromStr for MethodKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        MethodKind::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown method {s:?}: expected one of {}",
                    MethodKind::ALL.map(|m| m.name()).join(", ")
                )
            })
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

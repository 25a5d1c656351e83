//! `afala`: the certified method, a thin wrapper of the
//! [`crate::localizer::Localizer`].
//!
//! ```
//! use afala_core::methods::{afala::Afala, InitialTriangle, Method};
//! use afala_core::network::{Edge, Network};
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
//! let mut edges = Vec::new();
//! for a in 0..4 { for b in a + 1..4 {
//!     let d = ((pts[a][0] - pts[b][0]) as f64).hypot(pts[a][1] - pts[b][1]);
//!     edges.push(Edge { a, b, distance: d });
//! } }
//! let net = Network::new(4, 0.05, &edges)?;
//! let outcome = Afala::default().localize(&net, InitialTriangle::Given([0, 1, 2]))?;
//! assert_eq!(outcome.initial, [0, 1, 2]);
//! assert_eq!(outcome.references[3], Some([0, 1, 2]));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::localizer::{Estimator, Localizer, LocalizerOptions, Plain};
use crate::methods::{InitialTriangle, Method, MethodError, Outcome};
use crate::network::Network;

/// The `afala` method: certified side decisions, no flips while every
/// measurement is within ±ε, with the estimation `estimator` ([`Plain`]
/// by default; `afala_estimate::Afala` is the one with the global solve).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Afala<E = Plain> {
    /// Localizer tuning.
    pub options: LocalizerOptions,
    /// The estimation run with the decisions.
    pub estimator: E,
}

impl Default for Afala {
    fn default() -> Self {
        Self {
            options: LocalizerOptions::default(),
            estimator: Plain,
        }
    }
}

impl<E: Estimator + Clone + Sync> Method for Afala<E> {
    fn name(&self) -> &'static str {
        "afala"
    }

    fn localize(
        &self,
        network: &Network,
        initial: InitialTriangle,
    ) -> Result<Outcome, MethodError> {
        Ok(Localizer::new(self.options)
            .with_estimator(self.estimator.clone())
            .localize_from(network, initial)?
            .to_outcome())
    }
}

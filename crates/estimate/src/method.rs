//! [`Afala`]: the `afala` method with the [`Global`] estimation, and
//! [`build`], every method by name with it.

use afala_core::localizer::LocalizerOptions;
use afala_core::methods::{Method, MethodKind};

use crate::Global;

/// The `afala` method (certified side decisions, no flips while every
/// measurement is within ±ε) with the [`Global`] estimation: core's
/// [`afala_core::methods::afala::Afala`] with `estimator: Global`.
///
/// ```
/// use afala_core::localizer::LocalizerOptions;
/// use afala_core::methods::{InitialTriangle, Method};
/// use afala_core::network::Network;
/// use afala_estimate::{Afala, Global};
/// let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
/// let net = Network::from_positions(&pts, 30.0, 0.05)?;
/// let afala = Afala { options: LocalizerOptions::default(), estimator: Global };
/// let outcome = afala.localize(&net, InitialTriangle::Given([0, 1, 2]))?;
/// assert_eq!(outcome.references[3], Some([0, 1, 2]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub type Afala = afala_core::methods::afala::Afala<Global>;

/// As [`MethodKind::build_options`], with `afala` run with the [`Global`]
/// estimation ([`Afala`]).
///
/// ```
/// use afala_core::localizer::LocalizerOptions;
/// use afala_core::methods::MethodKind;
/// let m = afala_estimate::build(MethodKind::Afala, 30.0, LocalizerOptions::default());
/// assert_eq!(m.name(), "afala");
/// ```
pub fn build(kind: MethodKind, range: f64, options: LocalizerOptions) -> Box<dyn Method> {
    match kind {
        MethodKind::Afala => Box::new(Afala {
            options,
            estimator: Global,
        }),
        other => other.build_options(range, options),
    }
}

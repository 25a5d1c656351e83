//! Localization methods behind one trait: `afala` (ours), `afala-grid` (the
//! paper's sampled criterion and loop), and the baselines `tla`, `sela` and
//! `robust-quad` (docs/design.md §4).

use crate::network::Network;

// The vocabulary every method speaks, re-exported from its homes so that a
// method's imports stay in one place.
pub use crate::outcome::Outcome;
pub use crate::point::Point;
pub use crate::triangle::{InitialTriangle, MethodError, TriangleChoice};
pub use registry::{MethodKind, UnknownMethod};

/// A network localization method.
pub trait Method: Sync {
    /// Name as used by `afala simulate --method`.
    fn name(&self) -> &'static str;

    /// Localizes `network` from `initial`.
    ///
    /// # Errors
    /// [`MethodError`] when no usable initial triangle exists.
    fn localize(&self, network: &Network, initial: InitialTriangle)
    -> Result<Outcome, MethodError>;
}

pub mod afala;
pub mod afala_grid;
mod registry;
pub mod robust_quad;
pub mod sela;
pub mod tla;

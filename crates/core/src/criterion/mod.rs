//! Side-decision criteria behind one trait: the certified [`Exact`] test and
//! the paper's sampled [`Grid`] test.

mod cache;
mod exact;
mod grid;

pub use cache::RegionCache;
pub use exact::Exact;
pub use grid::Grid;

use crate::{ConfigError, Decision, LocalConfig};

/// A test that decides on which side of line o–p node `i` lies.
///
/// ```
/// use afala_core::{criterion::{Criterion, Exact}, LocalConfig, ThirdConstraint, Verdict};
/// let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::Measured(10.4))?;
/// let decision = Exact::default().decide(&cfg)?;
/// assert!(matches!(decision.verdict, Verdict::Opposite | Verdict::Same | Verdict::Ambiguous | Verdict::Inconsistent));
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
pub trait Criterion {
    /// Short name, as used by `afala check --method`.
    fn name(&self) -> &'static str;

    /// Decides the configuration.
    ///
    /// # Errors
    /// [`ConfigError`] when `cfg` is invalid (it is validated again here, so
    /// configurations built by hand cannot bypass the checks).
    fn decide(&self, cfg: &LocalConfig) -> Result<Decision, ConfigError>;

    /// Decides the configuration, reusing what `cache` holds for its
    /// reference (o, p, q) and leaving there what the next check of that
    /// reference can reuse. Always the same decision as
    /// [`Criterion::decide`]; criteria with nothing to reuse keep this
    /// default, which ignores the cache.
    ///
    /// # Errors
    /// As [`Criterion::decide`].
    fn decide_cached(
        &self,
        cfg: &LocalConfig,
        cache: &mut RegionCache,
    ) -> Result<Decision, ConfigError> {
        let _ = cache;
        self.decide(cfg)
    }
}

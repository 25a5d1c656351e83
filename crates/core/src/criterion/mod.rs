//! Side-decision criteria: a configuration in, a verdict out.
//!
//! The single criteria, behind one trait ([`Criterion`]): the certified
//! [`Exact`] test and the paper's sampled [`Grid`] test. The criteria that
//! read more than one configuration take their extra input as an argument:
//! [`Joint`] (Theorem 3, the neighbours w) and [`Propagation`] (Theorem 4,
//! a [`Patch`]). The [`Localizer`](crate::localizer::Localizer) asks each
//! of them through a stage of its decision pipeline (which references,
//! neighbours and patches to ask about, within which budget), in the order
//! its module documentation gives; a criterion here knows nothing of the
//! run.

mod cache;
mod exact;
mod grid;
mod joint;
mod joint_cache;
mod patch;
mod slicing;

pub use cache::{CheckCache, RegionCache};
pub use exact::Exact;
pub use grid::Grid;
pub use joint::{Joint, JointDecision, JointNeighbor};
pub use joint_cache::JointCache;
pub use patch::{Patch, PatchLink, PatchNode, Propagation};

use afala_geom::Reach;

use crate::{ConfigError, Decision, LocalConfig, ThirdConstraint};

/// A test that decides on which side of line o–p node `i` lies.
///
/// ```
/// use afala_core::{criterion::{Criterion, Exact, Grid}, LocalConfig, ThirdConstraint, Verdict};
/// // q ≈ (12.36, 13.08) and i ≈ (13.91, ±10.28): 2.9 apart on one side,
/// // 23.4 across the line.
/// let near = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(2.9))?;
/// let far = LocalConfig { third: ThirdConstraint::qi(23.4), ..near };
/// let criteria: [&dyn Criterion; 2] = [&Exact::default(), &Grid];
/// for criterion in criteria {
///     assert_eq!(criterion.decide(&near)?.verdict, Verdict::Same, "{}", criterion.name());
///     assert_eq!(criterion.decide(&far)?.verdict, Verdict::Opposite, "{}", criterion.name());
/// }
/// // A q–i distance no side allows, and one both allow.
/// let exact = Exact::default();
/// let none = LocalConfig { third: ThirdConstraint::qi(60.0), ..near };
/// assert_eq!(exact.decide(&none)?.verdict, Verdict::Inconsistent);
/// let both = LocalConfig { third: ThirdConstraint::RangeLower(1.0), ..near };
/// assert_eq!(exact.decide(&both)?.verdict, Verdict::Ambiguous);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
pub trait Criterion {
    /// What [`Criterion::decide_cached`] keeps between checks
    /// ([`RegionCache`] for [`Exact`], `()` for criteria with nothing to
    /// reuse). Not part of a `dyn Criterion`, which only decides uncached.
    type Cache: CheckCache
    where
        Self: Sized;

    /// Short name, as used by `afala check --method`.
    fn name(&self) -> &'static str;

    /// Decides the configuration: a function of `cfg` alone (the
    /// localizer asks a configuration once per localization and keeps the
    /// answer for its later runs and retries).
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
    /// ```
    /// use afala_core::criterion::{Criterion, Grid};
    /// use afala_core::{LocalConfig, ThirdConstraint};
    /// let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(23.4))?;
    /// let mut cache = <Grid as Criterion>::Cache::default();
    /// assert_eq!(Grid.decide_cached(&cfg, &mut cache)?, Grid.decide(&cfg)?);
    /// # Ok::<(), afala_core::ConfigError>(())
    /// ```
    ///
    /// # Errors
    /// As [`Criterion::decide`].
    fn decide_cached(
        &self,
        cfg: &LocalConfig,
        cache: &mut Self::Cache,
    ) -> Result<Decision, ConfigError>
    where
        Self: Sized,
    {
        let _ = cache;
        self.decide(cfg)
    }
}

/// The constraint a pair's knowledge puts on its distance.
pub(super) fn reach(cfg: &LocalConfig, c: ThirdConstraint) -> Result<Reach, ConfigError> {
    Ok(match c {
        ThirdConstraint::Measured(m) => Reach::Band(cfg.band(m)?),
        ThirdConstraint::RangeLower(d) => Reach::AtLeast(d),
    })
}

/// The half-width of a constraint's band (0 for a lower bound).
pub(super) fn reach_width(r: Reach) -> f64 {
    match r {
        Reach::Band(b) => b.half_width(),
        Reach::AtLeast(_) => 0.0,
    }
}

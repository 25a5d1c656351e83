//! [`Exact`]: the certified criterion (Theorems 1 and 2 as region-to-region
//! bounds, docs/design.md §1).

use afala_geom::{Band, DistanceBounds, Region, Ring, Side, SweptRing, Tolerance};

use super::{Criterion, RegionCache};
use crate::{ConfigError, Decision, LocalConfig, Measurement, ThirdConstraint, Verdict};

/// The certified side test.
///
/// Builds `R_q = Ring(o, b_oq) ∩ SR(S, b_pq) ∩ H⁺` and
/// `R_i^same/opp = Ring(o, b_oi) ∩ SR(S, b_pi) ∩ H^±` as outer
/// approximations, where `S = b_op` and each `b` is the band of one
/// measurement (`[d̂ − ε, d̂ + ε]` for a reading, `[lo, hi]` for an
/// interval), bounds the distances between R_q and each R_i, and excludes a
/// side when the bounds contradict the q–i constraint:
/// - Theorem 1 (no edge, `D_qi`): excluded when `max < D_qi`;
/// - Theorem 2 (edge, d_qi): excluded when `[min, max]` misses the band of
///   d_qi;
/// - an empty region is excluded.
///
/// Since every reported bound encloses the truth, an excluded side cannot
/// hold the true i while every distance is within its band: a decided
/// verdict never flips a node.
///
/// ```
/// use afala_core::{criterion::{Criterion, Exact}, LocalConfig, ThirdConstraint, Verdict};
/// // q ≈ (12.36, 13.08); i ≈ (13.91, ±10.28), measured 23.4 from q:
/// // only the opposite side is that far from q.
/// let cfg = LocalConfig::new(0.2, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(23.4))?;
/// let d = Exact::default().decide(&cfg)?;
/// assert_eq!(d.verdict, Verdict::Opposite);
/// assert!(d.opposite.unwrap().contains(23.4));
/// assert!(d.same.unwrap().max < 23.4 - 0.2);
/// // d_qi as an interval: the same measurement, read as [d − ε, d + ε].
/// let iv = LocalConfig { third: ThirdConstraint::qi([23.4 - 0.2, 23.4 + 0.2]), ..cfg };
/// assert_eq!(Exact::default().decide(&iv)?.verdict, Verdict::Opposite);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct Exact {
    /// Polygonization tolerance.
    pub tolerance: Tolerance,
}

impl Exact {
    /// The criterion with a given polygonization tolerance.
    pub fn with_tolerance(tolerance: Tolerance) -> Self {
        Self { tolerance }
    }

    /// R_q and R_i (upper side) for a validated configuration.
    ///
    /// # Errors
    /// [`ConfigError`] when `cfg` is invalid.
    pub fn regions(&self, cfg: &LocalConfig) -> Result<(Region, Region), ConfigError> {
        cfg.validate()?;
        Ok((
            self.region(cfg, cfg.oq, cfg.pq)?,
            self.region(cfg, cfg.oi, cfg.pi)?,
        ))
    }

    /// `Ring(o, b_o) ∩ SR(S, b_p) ∩ H⁺` for the configuration's base band S.
    fn region(
        &self,
        cfg: &LocalConfig,
        d_o: Measurement,
        d_p: Measurement,
    ) -> Result<Region, ConfigError> {
        Ok(Region::new(
            &Ring::with_band([0.0, 0.0], cfg.band(d_o)?)?,
            &SweptRing::over(cfg.band(cfg.op)?, cfg.band(d_p)?),
            Side::Upper,
            self.tolerance,
        )?)
    }

    /// Theorems 1 and 2 on built regions.
    fn decide_regions(
        cfg: &LocalConfig,
        rq: &Region,
        ri: &Region,
    ) -> Result<Decision, ConfigError> {
        if rq.is_empty() {
            return Ok(Decision {
                verdict: Verdict::Inconsistent,
                same: None,
                opposite: None,
            });
        }
        let qi = cfg.qi_band()?;
        let same = DistanceBounds::between(rq, ri);
        let opposite = DistanceBounds::between(rq, &ri.mirrored());
        let verdict = Verdict::from_exclusions(
            excluded(same, cfg.third, qi),
            excluded(opposite, cfg.third, qi),
        );
        Ok(Decision {
            verdict,
            same,
            opposite,
        })
    }
}

/// Whether a side with these bounds is excluded by the q–i constraint
/// (`qi`: the band of d_qi under Theorem 2). The band's lower end is
/// clamped at 0, which excludes nothing more: bounds are ≥ 0.
fn excluded(bounds: Option<DistanceBounds>, third: ThirdConstraint, qi: Option<Band>) -> bool {
    match (bounds, third, qi) {
        (None, _, _) => true,
        (Some(b), ThirdConstraint::RangeLower(limit), _) => b.max < limit,
        (Some(b), ThirdConstraint::Measured(_), Some(qi)) => !b.meets(qi.inner(), qi.outer()),
        // Not produced by `qi_band`; excluding nothing is the safe answer.
        (Some(_), ThirdConstraint::Measured(_), None) => false,
    }
}

impl Criterion for Exact {
    type Cache = RegionCache;

    fn name(&self) -> &'static str {
        "exact"
    }

    fn decide(&self, cfg: &LocalConfig) -> Result<Decision, ConfigError> {
        let (rq, ri) = self.regions(cfg)?;
        Self::decide_regions(cfg, &rq, &ri)
    }

    /// R_q comes from (and goes to) `cache`; R_i is always built.
    fn decide_cached(
        &self,
        cfg: &LocalConfig,
        cache: &mut RegionCache,
    ) -> Result<Decision, ConfigError> {
        cfg.validate()?;
        let key = RegionCache::key(
            [cfg.band(cfg.op)?, cfg.band(cfg.oq)?, cfg.band(cfg.pq)?],
            self.tolerance,
        );
        let rq = cache.get_or_build(key, || self.region(cfg, cfg.oq, cfg.pq))?;
        let ri = self.region(cfg, cfg.oi, cfg.pi)?;
        Self::decide_regions(cfg, rq, &ri)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(eps: f64, third: ThirdConstraint) -> LocalConfig {
        LocalConfig::new(eps, 20.1, 18.0, 15.2, 17.3, 12.0, third).unwrap()
    }

    #[test]
    fn decides_both_sides_by_theorem_2() {
        let bilaterate = |a: f64, b: f64| {
            let x = (a * a - b * b + 20.1 * 20.1) / (2.0 * 20.1);
            [x, (a * a - x * x).sqrt()]
        };
        let (q, i) = (bilaterate(18.0, 15.2), bilaterate(17.3, 12.0));
        let same_d = (q[0] - i[0]).hypot(q[1] - i[1]);
        let opp_d = (q[0] - i[0]).hypot(q[1] + i[1]);
        let e = Exact::default();
        assert_eq!(
            e.decide(&cfg(0.2, ThirdConstraint::qi(same_d)))
                .unwrap()
                .verdict,
            Verdict::Same
        );
        assert_eq!(
            e.decide(&cfg(0.2, ThirdConstraint::qi(opp_d)))
                .unwrap()
                .verdict,
            Verdict::Opposite
        );
        // A q–i distance neither side can have.
        assert_eq!(
            e.decide(&cfg(0.2, ThirdConstraint::qi(60.0)))
                .unwrap()
                .verdict,
            Verdict::Inconsistent
        );
    }

    #[test]
    fn theorem_1_excludes_the_near_side() {
        let e = Exact::default();
        // Same side is within ~3.5 of q; a non-neighbour must be farther than 10.
        let d = e
            .decide(&cfg(0.2, ThirdConstraint::RangeLower(10.0)))
            .unwrap();
        assert_eq!(d.verdict, Verdict::Opposite);
        assert!(d.same.unwrap().max < 10.0);
        // Both sides closer than the limit: inconsistent.
        let d = e
            .decide(&cfg(0.2, ThirdConstraint::RangeLower(40.0)))
            .unwrap();
        assert_eq!(d.verdict, Verdict::Inconsistent);
        // Limit below both: ambiguous.
        let d = e
            .decide(&cfg(0.2, ThirdConstraint::RangeLower(1.0)))
            .unwrap();
        assert_eq!(d.verdict, Verdict::Ambiguous);
    }

    #[test]
    fn eps_zero_works() {
        let e = Exact::default();
        let x = (18.0f64 * 18.0 - 15.2 * 15.2 + 20.1 * 20.1) / (2.0 * 20.1);
        let yq = (18.0f64 * 18.0 - x * x).sqrt();
        let xi = (17.3f64 * 17.3 - 12.0 * 12.0 + 20.1 * 20.1) / (2.0 * 20.1);
        let yi = (17.3f64 * 17.3 - xi * xi).sqrt();
        let same = (x - xi).hypot(yq - yi);
        let d = e.decide(&cfg(0.0, ThirdConstraint::qi(same))).unwrap();
        assert_eq!(d.verdict, Verdict::Same);
        let b = d.same.unwrap();
        assert!(b.min <= same && same <= b.max && b.max - b.min < 1e-6);
    }

    #[test]
    fn invalid_config_is_an_error() {
        let mut c = cfg(0.2, ThirdConstraint::qi(5.0));
        c.oi = f64::NAN.into();
        assert!(Exact::default().decide(&c).is_err());
    }
}

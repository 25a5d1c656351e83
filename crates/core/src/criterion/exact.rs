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
#[derive(Debug, Clone, Copy)]
pub struct Exact {
    /// Polygonization tolerance.
    pub tolerance: Tolerance,
    /// Bisections of S tried when a check is ambiguous (0: none): p is
    /// restricted to each piece in R_q and R_i alike, and a side is
    /// excluded when every piece excludes it (module `slicing`,
    /// docs/geometry.md "Slicing S"). The reported bounds stay those of
    /// the whole S.
    pub slice_depth: u32,
    /// A coarser tolerance tried first, or `None` (docs/performance.md).
    /// Sound at any tolerance (every one gives an outer approximation);
    /// the fine one runs only when the coarse check is ambiguous and a
    /// side is within reach of exclusion. Decisions then report the bounds
    /// of the tolerance that decided.
    pub coarse: Option<Tolerance>,
}

impl Default for Exact {
    /// τ = ε/400 ([`Tolerance::default`]), a coarse first pass at τ = ε/25
    /// and S bisected up to twice when ambiguous: measured in
    /// docs/performance.md (the coarse pass) and docs/coverage.md (slicing).
    fn default() -> Self {
        Self {
            tolerance: Tolerance::default(),
            slice_depth: 2,
            coarse: Some(Tolerance::RelativeToEps(1.0 / 25.0)),
        }
    }
}

impl Exact {
    /// The criterion with a given polygonization tolerance.
    pub fn with_tolerance(tolerance: Tolerance) -> Self {
        Self {
            tolerance,
            ..Self::default()
        }
    }

    /// The criterion with S bisected up to `depth` times when a check is
    /// ambiguous ([`Exact::slice_depth`]).
    ///
    /// ```
    /// use afala_core::{criterion::{Criterion, Exact}, LocalConfig, ThirdConstraint, Verdict};
    /// let cfg = LocalConfig::new(2.0, 20.1, 18.0, 15.2, 17.3, 12.0, ThirdConstraint::qi(3.0))?;
    /// let whole = Exact::default().sliced(0).decide(&cfg)?;
    /// let sliced = Exact::default().sliced(4).decide(&cfg)?;
    /// // Slicing decides whenever the whole S does, and never the other way.
    /// assert!(!whole.verdict.is_decided() || sliced.verdict == whole.verdict);
    /// assert_eq!(sliced.same, whole.same);
    /// # Ok::<(), afala_core::ConfigError>(())
    /// ```
    pub fn sliced(self, depth: u32) -> Self {
        Self {
            slice_depth: depth,
            ..self
        }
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
        self.region_on(cfg, d_o, d_p, cfg.band(cfg.op)?)
    }

    /// The check on the whole S at tolerance `tolerance`, R_q through
    /// `cache` when there is one.
    fn decide_at(
        &self,
        cfg: &LocalConfig,
        tolerance: Tolerance,
        cache: Option<&mut RegionCache>,
    ) -> Result<Decision, ConfigError> {
        let at = Self { tolerance, ..*self };
        let ri = at.region(cfg, cfg.oi, cfg.pi)?;
        match cache {
            Some(cache) => {
                let s = cfg.band(cfg.op)?;
                let key = RegionCache::key(
                    [s, cfg.band(cfg.oq)?, cfg.band(cfg.pq)?],
                    [s.inner(), s.outer()],
                    tolerance,
                );
                let rq = cache.get_or_build(key, || at.region(cfg, cfg.oq, cfg.pq))?;
                Self::decide_regions(cfg, rq, &ri)
            }
            None => Self::decide_regions(cfg, &at.region(cfg, cfg.oq, cfg.pq)?, &ri),
        }
    }

    /// The whole check: coarse first when [`Exact::coarse`] is set (then
    /// fine only if the coarse one is ambiguous with a side near
    /// exclusion), then slicing if still ambiguous.
    fn decide_with(
        &self,
        cfg: &LocalConfig,
        mut cache: Option<&mut RegionCache>,
    ) -> Result<Decision, ConfigError> {
        cfg.validate()?;
        let decision = match self.coarse {
            Some(coarse) => {
                let first = self.decide_at(cfg, coarse, cache.as_deref_mut())?;
                if first.verdict == Verdict::Ambiguous && near_exclusion(cfg, &first, coarse) {
                    self.decide_at(cfg, self.tolerance, cache.as_deref_mut())?
                } else {
                    first
                }
            }
            None => self.decide_at(cfg, self.tolerance, cache.as_deref_mut())?,
        };
        self.with_slicing(cfg, decision, cache)
    }

    /// `Ring(o, b_o) ∩ SR(segment, b_p) ∩ H⁺`: the region with p
    /// restricted to `segment` (S itself or a piece of it).
    pub(super) fn region_on(
        &self,
        cfg: &LocalConfig,
        d_o: Measurement,
        d_p: Measurement,
        segment: Band,
    ) -> Result<Region, ConfigError> {
        Ok(Region::new(
            &Ring::with_band([0.0, 0.0], cfg.band(d_o)?)?,
            &SweptRing::over(segment, cfg.band(d_p)?),
            Side::Upper,
            self.tolerance,
        )?)
    }

    /// An ambiguous `decision` re-decided with S sliced
    /// ([`Exact::slice_depth`]); others unchanged.
    fn with_slicing(
        &self,
        cfg: &LocalConfig,
        decision: Decision,
        cache: Option<&mut RegionCache>,
    ) -> Result<Decision, ConfigError> {
        if decision.verdict != Verdict::Ambiguous || self.slice_depth == 0 {
            return Ok(decision);
        }
        let [same, opposite] = self.excluded_sliced(cfg, cache)?;
        Ok(Decision {
            verdict: Verdict::from_exclusions(same, opposite),
            ..decision
        })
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

/// Whether a side of an ambiguous coarse decision could be excluded at a
/// finer tolerance. A finer region still contains the exact one, so its
/// bounds tighten the coarse ones by at most the coarse looseness: about
/// 2τ + margins (docs/geometry.md §6 measures it below 2 % of ε at
/// τ = ε/400). A side farther than `4τ + 0.05 ε` from exclusion is left
/// ambiguous; missing one only costs a decision, never soundness.
fn near_exclusion(cfg: &LocalConfig, decision: &Decision, coarse: Tolerance) -> bool {
    near_side(cfg, decision.same, coarse) || near_side(cfg, decision.opposite, coarse)
}

/// [`near_exclusion`] for one side's coarse bounds.
pub(super) fn near_side(
    cfg: &LocalConfig,
    bounds: Option<DistanceBounds>,
    coarse: Tolerance,
) -> bool {
    // Unreadable bands only make the check go on to the fine tolerance.
    let (Ok(width), Ok(qi)) = (cfg.resolution(), cfg.qi_band()) else {
        return true;
    };
    let slack = 4.0 * coarse.sagitta(width, cfg.scale()) + 0.05 * width;
    match (bounds, cfg.third, qi) {
        (None, _, _) => true,
        (Some(b), ThirdConstraint::Measured(_), Some(qi)) => {
            b.min + slack > qi.outer() || b.max - slack < qi.inner()
        }
        (Some(_), ThirdConstraint::Measured(_), None) => true,
        (Some(b), ThirdConstraint::RangeLower(limit), _) => b.max - slack < limit,
    }
}

/// Whether a side with these bounds is excluded by the q–i constraint
/// (`qi`: the band of d_qi under Theorem 2). The band's lower end is
/// clamped at 0, which excludes nothing more: bounds are ≥ 0.
pub(super) fn excluded(
    bounds: Option<DistanceBounds>,
    third: ThirdConstraint,
    qi: Option<Band>,
) -> bool {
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
        self.decide_with(cfg, None)
    }

    /// R_q comes from (and goes to) `cache`; R_i is always built.
    fn decide_cached(
        &self,
        cfg: &LocalConfig,
        cache: &mut RegionCache,
    ) -> Result<Decision, ConfigError> {
        self.decide_with(cfg, Some(cache))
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

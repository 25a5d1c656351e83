//! [`Grid`]: the paper's sampled side test, reproduced on purpose as the
//! baseline that the certified [`Exact`](super::Exact) criterion replaces.
//!
//! **Nothing this test reports is certified.** Its bounds are the least and
//! greatest distance over *sample pairs*, so the true extremes can lie
//! outside them, and a verdict can be wrong while every measurement is
//! within ±ε (docs/design.md §1 lists why; `tests/grid.rs`,
//! `grid_is_not_certified`, holds a configuration that it decides although
//! a consistent truth lies on the side it excludes). Use it to compare
//! against, never to decide where a wrong answer matters.
//!
//! # Regions (eqs. 8–18 and 22–28, as the paper's code builds them)
//!
//! Frame: o = (0, 0), p on the positive x-axis, s^∓ = d̂_op ∓ ε.
//!
//! - Annulus A(c, d) = closed outer polygon of radius d + ε minus the open
//!   inner polygon of radius max(0, d − ε), both centred at (c, 0).
//! - r_oq = A(0, d̂_oq); r_pq = A(s⁻, d̂_pq) ∪ A(s⁺, d̂_pq) — only the two
//!   **end rings** of eq. (11)/(16), not the rings of every p on the segment
//!   between them.
//! - R_q = r_oq ∩ r_pq ∩ H, R_i^same = r_oi ∩ r_pi ∩ H,
//!   R_i^opp = r_oi ∩ r_pi ∩ H', with H = {y > 0} (eq. 12) and
//!   H' = {y ≤ 0} (eq. 13).
//!
//! # What exactly is sampled
//!
//! - Every circle is the polygon through (c + R cos t_k, R sin t_k),
//!   t_k = 0.01·k for k = 0, 1, …, 628 (MATLAB's `t = 0:0.01:2*pi`: 629
//!   vertices, closed by the edge from t = 6.28 back to t = 0).
//! - Columns: the vertical lines x = k·ε/3 for every integer k (the grid is
//!   anchored at o). On each column the polygons' y-extents give the
//!   region's cross-section exactly (as a union of at most five closed
//!   intervals, after the set operations above and the half-plane clip).
//! - The **samples** of a region are the end points (x, y_lo) and (x, y_hi)
//!   of every interval of every column: the region's boundary where the
//!   column crosses it (a column touching the x-axis contributes y = 0, the
//!   boundary of the closure). Boundary pieces between two columns, such as
//!   region corners and steep arcs, are not sampled.
//! - Columns are only evaluated where the region can be (a range of x
//!   derived from the circles' radii, widened past the polygons); columns
//!   outside it would be empty, so this changes no sample. Should a region
//!   need more than [`MAX_COLUMNS`] columns (only when d̂_op − ε is tiny
//!   against the other distances), the step is coarsened to the smallest
//!   integer multiple of ε/3 that fits, so the test cannot hang.
//! - ε = 0: the step ε/3 would be 0, so the samples are the exact circle
//!   intersection points instead: R_q = {(x_q, +y_q)} when y_q > 0, R_i^same
//!   = {(x_i, +y_i)} when y_i > 0, R_i^opp = {(x_i, −y_i)}, with
//!   x = (d̂_o·² − d̂_p·² + d̂_op²)/(2 d̂_op), y = √(d̂_o·² − x²), and a region
//!   empty when d̂_o·² − x² < 0.
//!
//! Vertex and sample counts: each circle polygon has 629 vertices (six
//! circles per region, each evaluated in O(1) per column from a shared table
//! of cos/sin t_k); a region spans about 6(d̂_o· + d̂_p·)/d̂_op columns (the
//! x-extent of two crossing annuli is 2ε(d̂_o· + d̂_p·)/d̂_op, so the column
//! count does not depend on ε) with 2–4 samples per column (counts and
//! times measured in docs/performance.md, "The grid criterion's samples").
//! A base with d̂_op small against d̂_o·, d̂_p· costs more: samples grow
//! like 1/d̂_op and pairs like 1/d̂_op².
//!
//! # Decision (Algorithm 1, lines 12 and 21–22)
//!
//! Every sample of R_q is paired with every sample of R_i^X (X = same,
//! opposite), and:
//! - Theorem 1 (D = D_qi): side X is excluded when the greatest sampled pair
//!   distance is < D. The paper states Theorem 1 only for excluding q's own
//!   side (concluding "opposite"); like docs/design.md §1 it is applied to both
//!   sides here, so it can also conclude "same".
//! - Theorem 2 (I = [d̂_qi − ε, d̂_qi + ε], closed): side X is excluded when
//!   **no** sampled pair distance lies in I. Algorithm 1's line 12 literally
//!   asks for "d < d̂_qi − ε ∧ d > d̂_qi + ε", which no distance satisfies;
//!   this implements the evident intent, "every pair outside I". Because
//!   the samples are discrete, this is not the same as
//!   [min, max] ∩ I = ∅: sampled distances can jump over a narrow I.
//!   Algorithm 1 writes the "∃ a pair in I" test with strict inequalities;
//!   the theorem's closed interval is used for both. At
//!   ε = 0 the interval is widened by 10⁻⁹ × the configuration's scale, or
//!   f64 rounding alone would exclude every side. For 0 < ε below the
//!   polygons' resolution (an edge lies up to R(1 − cos 0.005) ≈ 1.25·10⁻⁵ R
//!   inside its circle: 5·10⁻⁴ at R = 40) the sampled distances are off by
//!   more than ε and rarely land in the 2ε-wide I, so Theorem 2 then tends
//!   to exclude both sides ([`Verdict::Inconsistent`]): the paper's method
//!   at that ε, kept as is.
//! - A region without samples is excluded (the paper's "∀" holds vacuously);
//!   R_q without samples gives [`Verdict::Inconsistent`].
//! - Verdict: exactly one side excluded gives the other, as in docs/design.md §1.
//!   The paper's condition (2) ("∃ a pair > D", resp. "∃ a pair in I") is
//!   applied as "the other side is not excluded": for Theorem 2 that is the
//!   same condition; for Theorem 1 it differs only when the greatest sampled
//!   distance equals D exactly.
//!
//! The reported `same`/`opposite` bounds are the least and greatest sampled
//! pair distances (`None` when either region has no samples).
//!
//! Files: this one decides; `polygon.rs` holds the circle polygons and
//! annuli, `intervals.rs` the column cross-sections, `sample.rs` the
//! columns and their samples.

use afala_geom::DistanceBounds;

use super::Criterion;
use crate::{ConfigError, Decision, LocalConfig, ThirdConstraint, Verdict};
use sample::sample_regions;

mod intervals;
mod polygon;
mod sample;

/// Angular step of the circle polygons, in radians.
pub const CIRCLE_STEP: f64 = 0.01;

/// Vertices per circle polygon: t = 0, 0.01, …, 6.28.
pub const CIRCLE_VERTICES: usize = 629;

/// Most columns evaluated for one region before the step is coarsened.
pub const MAX_COLUMNS: usize = 4096;

/// Widening of the interval I at ε = 0, relative to the configuration scale.
const EXACT_TOLERANCE: f64 = 1e-9;

/// The paper's sampled test (see the module documentation for exactly what
/// is sampled). Its bounds and verdicts are **not certified**.
///
/// ```
/// use afala_core::{criterion::{Criterion, Grid}, LocalConfig, ThirdConstraint, Verdict};
/// // q and i on opposite sides of line o–p, 20 apart; they are neighbours.
/// let cfg = LocalConfig::new(0.2, 20.0, 14.142, 14.142, 14.142, 14.142, ThirdConstraint::qi(20.0))?;
/// let decision = Grid.decide(&cfg)?;
/// assert_eq!(decision.verdict, Verdict::Opposite);
/// # Ok::<(), afala_core::ConfigError>(())
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct Grid;

impl Grid {
    /// The samples of R_q, R_i^same and R_i^opp, in the frame o = (0, 0),
    /// p on +x, q above: exactly the points the decision compares.
    ///
    /// # Errors
    /// [`ConfigError`] when `cfg` is invalid.
    pub fn samples(&self, cfg: &LocalConfig) -> Result<[Vec<[f64; 2]>; 3], ConfigError> {
        cfg.validate()?;
        sample_regions(cfg)
    }
}

impl Criterion for Grid {
    /// The samples depend on every distance of the configuration, so there
    /// is nothing to reuse between checks.
    type Cache = ();

    fn name(&self) -> &'static str {
        "grid"
    }

    fn decide(&self, cfg: &LocalConfig) -> Result<Decision, ConfigError> {
        cfg.validate()?;
        let [q, same, opp] = sample_regions(cfg)?;
        if q.is_empty() {
            return Ok(Decision {
                verdict: Verdict::Inconsistent,
                same: None,
                opposite: None,
            });
        }
        let tol = if cfg.resolution()? == 0.0 {
            EXACT_TOLERANCE * cfg.scale()
        } else {
            0.0
        };
        let interval = cfg
            .qi_band()?
            .map(|qi| ((qi.inner() - tol).max(0.0), qi.outer() + tol));
        let s = pair_stats(&q, &same, interval);
        let o = pair_stats(&q, &opp, interval);
        let excluded = |stats: &Option<PairStats>| match (stats, cfg.third) {
            (None, _) => true,
            (Some(st), ThirdConstraint::RangeLower(d)) => st.bounds.max < d,
            (Some(st), ThirdConstraint::Measured(_)) => !st.any_in_interval,
        };
        Ok(Decision {
            verdict: Verdict::from_exclusions(excluded(&s), excluded(&o)),
            same: s.map(|st| st.bounds),
            opposite: o.map(|st| st.bounds),
        })
    }
}

/// Least and greatest sampled pair distance, and whether any pair lies in
/// the interval of Theorem 2.
struct PairStats {
    bounds: DistanceBounds,
    any_in_interval: bool,
}

/// Compares every pair of `a × b`; `None` when either is empty.
fn pair_stats(a: &[[f64; 2]], b: &[[f64; 2]], interval: Option<(f64, f64)>) -> Option<PairStats> {
    if a.is_empty() || b.is_empty() {
        return None;
    }
    let (lo2, hi2) = interval.map_or((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi)| {
        (lo * lo, hi * hi)
    });
    // Structure of arrays, four lanes with their own accumulators, and plain
    // comparisons (not f64::min/max; no NaN can occur): the loop vectorizes.
    // Min and max do not depend on the order, so this is exactly the
    // all-pairs result.
    const LANES: usize = 4;
    let m = b.len().div_ceil(LANES) * LANES;
    let mut bx = vec![b[0][0]; m];
    let mut by = vec![b[0][1]; m];
    for (k, v) in b.iter().enumerate() {
        bx[k] = v[0];
        by[k] = v[1];
    }
    let mut min2 = [f64::INFINITY; LANES];
    let mut max2 = [0.0f64; LANES];
    let mut hits = [0u64; LANES];
    for u in a {
        for (cx, cy) in bx.chunks_exact(LANES).zip(by.chunks_exact(LANES)) {
            for l in 0..LANES {
                let dx = u[0] - cx[l];
                let dy = u[1] - cy[l];
                let d2 = dx * dx + dy * dy;
                min2[l] = if d2 < min2[l] { d2 } else { min2[l] };
                max2[l] = if d2 > max2[l] { d2 } else { max2[l] };
                hits[l] += u64::from(lo2 <= d2 && d2 <= hi2);
            }
        }
    }
    // Padding repeats b[0], which changes neither min, max nor "any hit".
    let min2 = min2
        .into_iter()
        .fold(f64::INFINITY, |x, y| if y < x { y } else { x });
    let max2 = max2
        .into_iter()
        .fold(0.0f64, |x, y| if y > x { y } else { x });
    let any = hits.iter().any(|&h| h > 0);
    Some(PairStats {
        bounds: DistanceBounds {
            min: min2.sqrt(),
            max: max2.sqrt(),
        },
        any_in_interval: any,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg(eps: f64, d: [f64; 5], third: ThirdConstraint) -> LocalConfig {
        LocalConfig::new(eps, d[0], d[1], d[2], d[3], d[4], third).unwrap()
    }

    /// Squares o = (0,0), p = (20,0), q = (10,10), i = (10,-10) or (10, 10+).
    const SQ: [f64; 5] = [
        20.0,
        14.142_135_623_730_951,
        14.142_135_623_730_951,
        14.142_135_623_730_951,
        14.142_135_623_730_951,
    ];

    #[test]
    fn opposite_when_qi_long() {
        for eps in [0.0, 0.02, 0.2] {
            let c = cfg(eps, SQ, ThirdConstraint::qi(20.0));
            let d = Grid.decide(&c).unwrap();
            assert_eq!(d.verdict, Verdict::Opposite, "eps = {eps}: {d:?}");
            let same = d.same.unwrap();
            let opp = d.opposite.unwrap();
            assert!(same.max < 2.0, "{same:?}");
            assert!(
                (opp.min - 20.0).abs() < 1.0 && opp.min <= opp.max,
                "{opp:?}"
            );
        }
    }

    #[test]
    fn same_when_qi_short() {
        for eps in [0.0, 0.02, 0.2] {
            let c = cfg(eps, SQ, ThirdConstraint::qi(0.0));
            let d = Grid.decide(&c).unwrap();
            assert_eq!(d.verdict, Verdict::Same, "eps = {eps}: {d:?}");
        }
    }

    #[test]
    fn theorem_one() {
        // q and i are not neighbours although the same side would put them
        // within D of each other: i is on the opposite side.
        let c = cfg(0.2, SQ, ThirdConstraint::RangeLower(15.0));
        assert_eq!(Grid.decide(&c).unwrap().verdict, Verdict::Opposite);
        // A small D excludes nothing.
        let c = cfg(0.2, SQ, ThirdConstraint::RangeLower(0.1));
        assert_eq!(Grid.decide(&c).unwrap().verdict, Verdict::Ambiguous);
        // A huge D excludes both.
        let c = cfg(0.2, SQ, ThirdConstraint::RangeLower(100.0));
        assert_eq!(Grid.decide(&c).unwrap().verdict, Verdict::Inconsistent);
    }

    #[test]
    fn empty_q_region_is_inconsistent() {
        // oq + pq < op: the rings around o and p do not meet.
        let c = cfg(0.1, [20.0, 5.0, 5.0, 14.0, 14.0], ThirdConstraint::qi(10.0));
        let d = Grid.decide(&c).unwrap();
        assert_eq!(d.verdict, Verdict::Inconsistent);
        assert!(d.same.is_none() && d.opposite.is_none());
    }

    #[test]
    fn invalid_config_is_an_error() {
        let mut c = cfg(0.2, SQ, ThirdConstraint::qi(20.0));
        c.op = 0.1.into();
        assert!(matches!(
            Grid.decide(&c),
            Err(ConfigError::DegenerateBase { .. })
        ));
        c.op = f64::NAN.into();
        assert!(matches!(
            Grid.decide(&c),
            Err(ConfigError::NotFinite { .. })
        ));
        c.op = 20.0.into();
        c.third = ThirdConstraint::RangeLower(-1.0);
        assert!(matches!(Grid.decide(&c), Err(ConfigError::Negative { .. })));
        assert!(Grid.samples(&c).is_err());
    }

    #[test]
    fn samples_lie_in_the_polygonal_regions() {
        let c = cfg(
            0.2,
            [20.1, 18.0, 15.2, 17.3, 12.0],
            ThirdConstraint::qi(10.4),
        );
        let [q, same, opp] = Grid.samples(&c).unwrap();
        assert!(!q.is_empty() && !same.is_empty() && !opp.is_empty());
        // Within the annulus of width ±ε, up to the inner polygon's sagitta.
        let near = |z: [f64; 2], c: f64, d: f64| {
            let r = ((z[0] - c).powi(2) + z[1].powi(2)).sqrt();
            r <= d + 0.2 + 1e-9 && r >= (d - 0.2) * (0.005f64).cos() - 1e-9
        };
        for z in &q {
            assert!(z[1] >= 0.0 && near(*z, 0.0, 18.0));
            assert!(near(*z, 19.9, 15.2) || near(*z, 20.3, 15.2));
        }
        for z in &same {
            assert!(z[1] >= 0.0 && near(*z, 0.0, 17.3));
        }
        for z in &opp {
            assert!(z[1] <= 0.0 && near(*z, 0.0, 17.3));
        }
        // Columns are on the grid x = k·ε/3.
        for z in q.iter().chain(&same) {
            let k = z[0] / (0.2 / 3.0);
            assert!((k - k.round()).abs() < 1e-6);
        }
    }

    #[test]
    fn degenerate_inputs_do_not_hang() {
        let thirds = [ThirdConstraint::qi(3.0), ThirdConstraint::RangeLower(3.0)];
        for third in thirds {
            for d in [
                [1e-3, 30.0, 30.0, 30.0, 30.0],
                [20.0, 0.0, 20.0, 0.0, 20.0],
                [20.0, 40.0, 20.0, 0.0, 0.0],
                [20.0, 1e6, 1e6, 1e6, 1e6],
            ] {
                for eps in [0.0, 1e-9, 1e-4, 0.3] {
                    if let Ok(c) = LocalConfig::new(eps, d[0], d[1], d[2], d[3], d[4], third) {
                        let _ = Grid.decide(&c).unwrap();
                    }
                }
            }
        }
    }
}

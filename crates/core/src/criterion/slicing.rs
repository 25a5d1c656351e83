//! Slicing S: the one p shared by every region of a check.
//!
//! R_q and R_i are each built over the whole segment S = [d̂_op − ε,
//! d̂_op + ε] of possible positions of p, as if q and i could see two
//! different p. The true configuration has one p. So when a check is
//! ambiguous, S is bisected, R_q and R_i are rebuilt with p restricted to
//! each piece, and a side is excluded only when it is excluded on every
//! piece (docs/geometry.md, "Slicing S"). A piece is bisected further only
//! while a side is still excluded on every piece tried so far and the
//! side's nominal configuration with p at the piece's middle (a real
//! configuration within every bound, see [`feasible_at`]) does not prove it
//! feasible there, up to [`Exact::slice_depth`] bisections.

use afala_geom::{Band, DistanceBounds, Region, Tolerance};

use super::RegionCache;
use super::exact::{Exact, excluded, near_side};
use crate::bilateration::circle_intersection;
use crate::{ConfigError, LocalConfig, ThirdConstraint};

/// Which sides (same, opposite) a test is about.
type Sides = [bool; 2];

impl Exact {
    /// The sides excluded for every p in S, by bisecting S from the whole
    /// segment (on which neither side is excluded: the caller's unsliced
    /// check was ambiguous).
    pub(super) fn excluded_sliced(
        &self,
        cfg: &LocalConfig,
        mut cache: Option<&mut RegionCache>,
    ) -> Result<Sides, ConfigError> {
        let s = cfg.band(cfg.op)?;
        let (lo, hi) = (s.inner(), s.outer());
        self.split(cfg, lo, hi, self.slice_depth, [true, true], &mut cache)
    }

    /// The sides of `want` excluded on both halves of [lo, hi].
    fn split(
        &self,
        cfg: &LocalConfig,
        lo: f64,
        hi: f64,
        depth: u32,
        want: Sides,
        cache: &mut Option<&mut RegionCache>,
    ) -> Result<Sides, ConfigError> {
        let mid = 0.5 * (lo + hi);
        if depth == 0 || !(lo < mid && mid < hi) {
            return Ok([false, false]);
        }
        let left = self.piece(cfg, lo, mid, depth - 1, want, cache)?;
        let want = [want[0] && left[0], want[1] && left[1]];
        if !(want[0] || want[1]) {
            return Ok(want);
        }
        let right = self.piece(cfg, mid, hi, depth - 1, want, cache)?;
        Ok([want[0] && right[0], want[1] && right[1]])
    }

    /// The sides of `want` excluded for every p in [lo, hi]: directly by the
    /// regions built on the piece, else on both of its halves.
    fn piece(
        &self,
        cfg: &LocalConfig,
        lo: f64,
        hi: f64,
        depth: u32,
        want: Sides,
        cache: &mut Option<&mut RegionCache>,
    ) -> Result<Sides, ConfigError> {
        // Coarse first, as the whole-S check ([`Exact::coarse`]); fine
        // when a wanted side is undecided but near exclusion.
        let first = self.coarse.unwrap_or(self.tolerance);
        let Some(bounds) = self.bounds_on(cfg, lo, hi, first, cache)? else {
            // R_q is empty: p is not in this piece, whatever side i is on.
            return Ok(want);
        };
        let qi = cfg.qi_band()?;
        let exclusions = |b: [Option<DistanceBounds>; 2]| {
            [excluded(b[0], cfg.third, qi), excluded(b[1], cfg.third, qi)]
        };
        let mut direct = exclusions(bounds);
        let near = (0..2).any(|s| want[s] && !direct[s] && near_side(cfg, bounds[s], first));
        if self.coarse.is_some() && near {
            // Both tolerances are certified: a side either excludes stays
            // excluded.
            let Some(fine) = self.bounds_on(cfg, lo, hi, self.tolerance, cache)? else {
                return Ok(want);
            };
            let fine = exclusions(fine);
            direct = [direct[0] || fine[0], direct[1] || fine[1]];
        }
        let mid = 0.5 * (lo + hi);
        let mut result = [want[0] && direct[0], want[1] && direct[1]];
        // Bisect for the wanted sides not excluded here, unless a real
        // configuration shows them feasible on this piece.
        let open = [
            want[0] && !direct[0] && !feasible_at(cfg, mid, 1.0),
            want[1] && !direct[1] && !feasible_at(cfg, mid, -1.0),
        ];
        if open[0] || open[1] {
            let halves = self.split(cfg, lo, hi, depth, open, cache)?;
            result = [result[0] || halves[0], result[1] || halves[1]];
        }
        Ok(result)
    }

    /// Bounds between R_q and R_i on each side with p restricted to
    /// [lo, hi]; `None` when R_q is empty there.
    fn bounds_on(
        &self,
        cfg: &LocalConfig,
        lo: f64,
        hi: f64,
        tolerance: Tolerance,
        cache: &mut Option<&mut RegionCache>,
    ) -> Result<Option<[Option<DistanceBounds>; 2]>, ConfigError> {
        let at = Self { tolerance, ..*self };
        let segment = Band::between(lo, hi)?;
        let ri = at.region_on(cfg, cfg.oi, cfg.pi, segment)?;
        let bounds = |rq: &Region| {
            (!rq.is_empty()).then(|| {
                [
                    DistanceBounds::between(rq, &ri),
                    DistanceBounds::between(rq, &ri.mirrored()),
                ]
            })
        };
        Ok(match cache {
            Some(cache) => {
                let bands = [cfg.band(cfg.op)?, cfg.band(cfg.oq)?, cfg.band(cfg.pq)?];
                let key = RegionCache::key(bands, [lo, hi], tolerance);
                bounds(cache.get_or_build(key, || at.region_on(cfg, cfg.oq, cfg.pq, segment))?)
            }
            None => bounds(&at.region_on(cfg, cfg.oq, cfg.pq, segment)?),
        })
    }
}

/// Whether side `side` (+1 same, −1 opposite) has a real configuration with
/// p = (x_p, 0): q and i at their nominal points for that p (every measured
/// distance to o and p exact, so within every bound) and their distance
/// compatible with the q–i constraint. Then no sound test excludes the side
/// on a piece containing x_p, and bisecting it is pointless.
fn feasible_at(cfg: &LocalConfig, xp: f64, side: f64) -> bool {
    let (Some((xq, yq)), Some((xi, yi))) = (
        circle_intersection(xp, cfg.oq.estimate(), cfg.pq.estimate()),
        circle_intersection(xp, cfg.oi.estimate(), cfg.pi.estimate()),
    ) else {
        return false;
    };
    let d = (xq - xi).hypot(yq - side * yi);
    // A relative slack keeps rounding from calling an infeasible side
    // feasible (that only stops the bisection early).
    let slack = 1e-9 * (xp.abs() + cfg.oq.estimate() + cfg.oi.estimate());
    match (cfg.third, cfg.qi_band()) {
        (ThirdConstraint::Measured(_), Ok(Some(qi))) => {
            qi.inner() + slack < d && d < qi.outer() - slack
        }
        (ThirdConstraint::Measured(_), _) => false,
        (ThirdConstraint::RangeLower(big_d), _) => d > big_d + slack,
    }
}

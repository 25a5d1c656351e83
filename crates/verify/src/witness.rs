//! Witness search: a *real* configuration on the side a criterion excluded.
//!
//! A witness for side X of a [`LocalConfig`] is a set of true positions
//! o = (0, 0), p = (x, 0) with x ∈ S = [d̂_op − ε, d̂_op + ε], q with y ≥ 0 and
//! i in the closed half-plane of X (relative to q), such that every one of
//! the five distances |o−p|, |o−q|, |p−q|, |o−i|, |p−i| is within ±ε of its
//! measurement and the q–i constraint holds:
//! - Theorem 2 (`Measured(d̂_qi)`): `| |q−i| − d̂_qi | ≤ ε`;
//! - Theorem 1 (`RangeLower(D_qi)`): `|q−i| > D_qi`.
//!
//! If a criterion excluded side X and a witness for X exists, the verdict is
//! refuted: those positions are a truth consistent with every measurement
//! that the verdict places on the wrong side.
//!
//! The search is over the five parameters (x, ρ_q, t_q, ρ_i, t_i), each in
//! its interval (shrunk by a relative `interior` margin so that the final
//! positions pass the checks despite rounding), with q and i placed by
//! bilateration. It minimises a continuous violation (triangle-inequality
//! gaps plus the q–i constraint's violation) from every corner of the box
//! and from random starts, by a pattern search with halving steps. A
//! candidate is only reported after [`Witness::verify`] re-checks it from
//! the positions alone.

use afala_core::point::dist;
use afala_core::{LocalConfig, Measurement, ThirdConstraint};
use afala_geom::Side;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// True positions of a configuration in the local frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Witness {
    /// o (the origin).
    pub o: [f64; 2],
    /// p (on the x-axis).
    pub p: [f64; 2],
    /// q (y ≥ 0).
    pub q: [f64; 2],
    /// i.
    pub i: [f64; 2],
}

/// The six true distances of a witness.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Distances {
    /// |o − p|.
    pub op: f64,
    /// |o − q|.
    pub oq: f64,
    /// |p − q|.
    pub pq: f64,
    /// |o − i|.
    pub oi: f64,
    /// |p − i|.
    pub pi: f64,
    /// |q − i|.
    pub qi: f64,
}

impl Witness {
    /// The true distances.
    pub fn distances(&self) -> Distances {
        Distances {
            op: dist(self.o, self.p),
            oq: dist(self.o, self.q),
            pq: dist(self.p, self.q),
            oi: dist(self.o, self.i),
            pi: dist(self.p, self.i),
            qi: dist(self.q, self.i),
        }
    }

    /// Checks every condition from the positions alone: frame (o at the
    /// origin, p on the x-axis), q in y ≥ `min_y`, i on side `side` at least
    /// `min_y` off the axis (`min_y = 0`: closed half-planes), every
    /// distance within its band (±ε of a reading, or the interval), and the
    /// q–i constraint.
    pub fn verify(&self, cfg: &LocalConfig, side: Side, min_y: f64) -> bool {
        if self.o != [0.0, 0.0] || self.p[1] != 0.0 {
            return false;
        }
        let iy = match side {
            Side::Upper => self.i[1],
            Side::Lower => -self.i[1],
        };
        if !(self.q[1] >= min_y && iy >= min_y) {
            return false;
        }
        let d = self.distances();
        // A reading's band is [max(0, d̂ − ε), d̂ + ε]: the test |t − d̂| ≤ ε
        // for t ≥ 0, the interval's ends otherwise.
        let within = |t: f64, m: Measurement| match (m, cfg.eps) {
            (Measurement::Reading(r), Some(e)) => (t - r).abs() <= e,
            _ => cfg.band(m).is_ok_and(|b| b.admits(t)),
        };
        let ok = within(d.op, cfg.op)
            && within(d.oq, cfg.oq)
            && within(d.pq, cfg.pq)
            && within(d.oi, cfg.oi)
            && within(d.pi, cfg.pi);
        ok && match cfg.third {
            ThirdConstraint::Measured(m) => within(d.qi, m),
            ThirdConstraint::RangeLower(big_d) => d.qi > big_d,
        }
    }

    /// Every deviation `true − measured` (from the reading, or the
    /// interval's midpoint) in units of the band's half-width (`qi` only for
    /// Theorem 2): within ±1 means within the band.
    pub fn deviations(&self, cfg: &LocalConfig) -> [(&'static str, f64, f64, f64); 6] {
        let d = self.distances();
        let dev = |t: f64, m: Measurement| {
            let w = cfg.band(m).map_or(0.0, |b| b.half_width());
            if w > 0.0 { (t - m.estimate()) / w } else { 0.0 }
        };
        let qi_measured = match cfg.third {
            ThirdConstraint::Measured(m) => m,
            ThirdConstraint::RangeLower(big_d) => Measurement::Reading(big_d),
        };
        let row = |name, m: Measurement, t: f64| (name, m.estimate(), t, dev(t, m));
        [
            row("op", cfg.op, d.op),
            row("oq", cfg.oq, d.oq),
            row("pq", cfg.pq, d.pq),
            row("oi", cfg.oi, d.oi),
            row("pi", cfg.pi, d.pi),
            row("qi", qi_measured, d.qi),
        ]
    }
}

/// Tuning of the search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// Random starts after the 32 corners.
    pub restarts: usize,
    /// Seed of the random starts.
    pub seed: u64,
    /// Required |y| of q and i (0: closed half-planes, as the criterion
    /// claims to exclude).
    pub min_y: f64,
    /// Intervals are shrunk by `interior · max(w, 1e-300)` on each side, w
    /// the band's half-width (and the q–i target likewise), so a found
    /// point survives rounding.
    pub interior: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        Self {
            restarts: 24,
            seed: 0,
            min_y: 0.0,
            interior: 1e-9,
        }
    }
}

/// The search problem for one configuration and side.
struct Problem {
    iv: [(f64, f64); 5],
    side: f64,
    third: ThirdConstraint,
    target: (f64, f64),
    min_y: f64,
    /// With `RangeLower`, push |q − i| down instead of up once feasible.
    minimize: bool,
}

/// Bilateration with the cosine clamped: continuous in the parameters.
/// Returns the point (with y ≥ 0) and the triangle-inequality gap.
fn place(x: f64, rho: f64, t: f64) -> ([f64; 2], f64) {
    let gap = (x - rho - t).max((rho - t).abs() - x).max(0.0);
    if rho <= 0.0 || x <= 0.0 {
        return ([0.0, 0.0], gap);
    }
    let f = ((rho * rho + x * x - t * t) / (2.0 * rho * x)).clamp(-1.0, 1.0);
    let th = f.acos();
    ([rho * th.cos(), rho * th.sin()], gap)
}

impl Problem {
    /// The problem of a validated configuration (`None` otherwise).
    fn new(cfg: &LocalConfig, side: Side, opts: &SearchOptions) -> Option<Self> {
        // Each band shrunk by its own interior margin; a band too thin to
        // shrink is kept as its midpoint.
        let iv = |m: Measurement| -> Option<(f64, f64)> {
            let b = cfg.band(m).ok()?;
            let shrink = opts.interior * b.half_width().max(1e-300);
            let (lo, hi) = (b.inner() + shrink, b.outer() - shrink);
            let mid = 0.5 * (b.inner() + b.outer());
            Some(if lo <= hi { (lo, hi) } else { (mid, mid) })
        };
        let target = match cfg.third {
            ThirdConstraint::Measured(m) => {
                let b = cfg.band(m).ok()?;
                let shrink = opts.interior * b.half_width().max(1e-300);
                // The unclamped lower end of a reading, as the search
                // always did (a distance is never below 0 anyway).
                let lo = match (m, cfg.eps) {
                    (Measurement::Reading(r), Some(e)) => r - e,
                    _ => b.inner(),
                };
                (lo + shrink, b.outer() - shrink)
            }
            ThirdConstraint::RangeLower(big_d) => {
                let shrink = opts.interior * cfg.resolution().ok()?.max(1e-300);
                (big_d + shrink + 1e-12 * cfg.scale(), f64::INFINITY)
            }
        };
        Some(Self {
            iv: [
                iv(cfg.op)?,
                iv(cfg.oq)?,
                iv(cfg.pq)?,
                iv(cfg.oi)?,
                iv(cfg.pi)?,
            ],
            side: match side {
                Side::Upper => 1.0,
                Side::Lower => -1.0,
            },
            third: cfg.third,
            target,
            min_y: opts.min_y,
            minimize: false,
        })
    }

    fn point(&self, u: &[f64; 5]) -> [f64; 5] {
        let mut v = [0.0; 5];
        for k in 0..5 {
            let (lo, hi) = self.iv[k];
            v[k] = lo + u[k].clamp(0.0, 1.0) * (hi - lo);
        }
        v
    }

    fn positions(&self, u: &[f64; 5]) -> (Witness, f64) {
        let v = self.point(u);
        let (q, gq) = place(v[0], v[1], v[2]);
        let (i, gi) = place(v[0], v[3], v[4]);
        let w = Witness {
            o: [0.0, 0.0],
            p: [v[0], 0.0],
            q,
            i: [i[0], self.side * i[1]],
        };
        (w, gq + gi)
    }

    /// Violation ≥ 0; 0 means a candidate witness.
    fn score(&self, u: &[f64; 5]) -> f64 {
        let (w, gaps) = self.positions(u);
        let d = dist(w.q, w.i);
        let viol = match self.third {
            ThirdConstraint::Measured(_) => (self.target.0 - d).max(d - self.target.1).max(0.0),
            ThirdConstraint::RangeLower(_) => (self.target.0 - d).max(0.0),
        };
        let ypen = if self.min_y > 0.0 {
            (self.min_y - w.q[1]).max(0.0) + (self.min_y - self.side * w.i[1]).max(0.0)
        } else {
            0.0
        };
        gaps + viol + ypen
    }

    /// For Theorem 1 the search also pushes |q−i| up once feasible, so a
    /// found witness is not on the edge of the constraint.
    fn objective(&self, u: &[f64; 5]) -> f64 {
        let s = self.score(u);
        match self.third {
            ThirdConstraint::RangeLower(_) if s == 0.0 => {
                let (w, _) = self.positions(u);
                let d = dist(w.q, w.i) * 1e-3;
                if self.minimize { d } else { -d }
            }
            _ => s,
        }
    }

    fn descend(&self, mut u: [f64; 5], budget: &mut usize) -> [f64; 5] {
        let mut f = self.objective(&u);
        let mut h = 0.5;
        while h > 1e-7 && *budget > 0 {
            let mut improved = false;
            for k in 0..5 {
                for dir in [1.0, -1.0] {
                    let mut c = u;
                    c[k] = (c[k] + dir * h).clamp(0.0, 1.0);
                    *budget = budget.saturating_sub(1);
                    let fc = self.objective(&c);
                    if fc < f {
                        u = c;
                        f = fc;
                        improved = true;
                    }
                }
            }
            if f <= 0.0 && !matches!(self.third, ThirdConstraint::RangeLower(_)) {
                break;
            }
            if !improved {
                h *= 0.5;
            }
        }
        u
    }
}

/// Searches for a witness of side `side` (the side of i; q is always in the
/// upper half-plane). `None` when none was found.
pub fn search(cfg: &LocalConfig, side: Side, opts: &SearchOptions) -> Option<Witness> {
    let pb = Problem::new(cfg, side, opts)?;
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut starts: Vec<[f64; 5]> = (0..32u32)
        .map(|m| std::array::from_fn(|k| f64::from((m >> k) & 1)))
        .collect();
    starts.push([0.5; 5]);
    for _ in 0..opts.restarts {
        starts.push(std::array::from_fn(|_| match rng.random_range(0..4) {
            0 => 0.0,
            1 => 1.0,
            _ => rng.random_range(0.0..=1.0),
        }));
    }
    let mut budget = 4000 * starts.len();
    for s in starts {
        let u = pb.descend(s, &mut budget);
        if pb.score(&u) == 0.0 {
            let (w, _) = pb.positions(&u);
            if w.verify(cfg, side, opts.min_y) {
                return Some(w);
            }
        }
    }
    None
}

/// The largest |q − i| over real configurations with i on `side` and every
/// distance within its band (the q–i constraint ignored), with the positions;
/// `None` when no configuration was found. A lower estimate of the true
/// maximum (it is attained by the returned positions).
pub fn max_qi(cfg: &LocalConfig, side: Side, opts: &SearchOptions) -> Option<(f64, Witness)> {
    extreme_qi(cfg, side, opts, false)
}

/// The least |q − i| over real configurations (see [`max_qi`]); an upper
/// estimate of the true minimum.
pub fn min_qi(cfg: &LocalConfig, side: Side, opts: &SearchOptions) -> Option<(f64, Witness)> {
    extreme_qi(cfg, side, opts, true)
}

fn extreme_qi(
    cfg: &LocalConfig,
    side: Side,
    opts: &SearchOptions,
    minimize: bool,
) -> Option<(f64, Witness)> {
    let mut c = *cfg;
    // |q − i| ≥ 0 always holds: the search is then pure optimisation.
    c.third = ThirdConstraint::RangeLower(-1.0);
    let mut pb = Problem::new(&c, side, opts)?;
    pb.target.0 = f64::NEG_INFINITY;
    pb.minimize = minimize;
    let mut rng = ChaCha8Rng::seed_from_u64(opts.seed);
    let mut best: Option<(f64, Witness)> = None;
    let mut budget = 4000 * (33 + opts.restarts);
    let mut starts: Vec<[f64; 5]> = (0..32u32)
        .map(|m| std::array::from_fn(|k| f64::from((m >> k) & 1)))
        .collect();
    for _ in 0..opts.restarts {
        starts.push(std::array::from_fn(|_| rng.random_range(0.0..=1.0)));
    }
    for s in starts {
        let u = pb.descend(s, &mut budget);
        if pb.score(&u) == 0.0 {
            let (w, _) = pb.positions(&u);
            let d = dist(w.q, w.i);
            let better = match best {
                None => true,
                Some((b, _)) => {
                    if minimize {
                        d < b
                    } else {
                        d > b
                    }
                }
            };
            if w.verify(&c, side, opts.min_y) && better {
                best = Some((d, w));
            }
        }
    }
    best
}

//! Test support shared by the unit tests: exact regions as predicates, and
//! points of them found by brute force over the measurement intervals.

use crate::{Band, Region, Ring, Side, SweptRing, Tolerance};

/// `Ring(o, a) ∩ SR(S, b) ∩ H` in the local frame: `S = [op − ε, op + ε]`,
/// `a`, `b` the bands of d_o and d_p (or any three bands).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Exact {
    pub ring: Ring,
    pub swept: SweptRing,
    pub side: Side,
}

impl Exact {
    pub fn new(eps: f64, op: f64, d_o: f64, d_p: f64, side: Side) -> Self {
        let band = |d| Band::around(d, eps).unwrap();
        Self::from_bands(band(op), band(d_o), band(d_p), side)
    }

    /// The region of three bands: S, the distance to o, the distance to p.
    pub fn from_bands(s: Band, to_o: Band, to_p: Band, side: Side) -> Self {
        Self {
            ring: Ring::with_band([0.0, 0.0], to_o).unwrap(),
            swept: SweptRing::over(s, to_p),
            side,
        }
    }

    /// The error scale the region builder uses.
    pub fn width(&self) -> f64 {
        self.ring
            .band()
            .half_width()
            .max(self.swept.band().half_width())
            .max(self.swept.segment_half_width())
    }

    /// The configuration of a true point `z` measured exactly (so the
    /// exact region is certainly not empty), on `z`'s side.
    pub fn around(eps: f64, op: f64, z: [f64; 2]) -> Self {
        let side = if z[1] >= 0.0 {
            Side::Upper
        } else {
            Side::Lower
        };
        Self::new(eps, op, z[0].hypot(z[1]), (z[0] - op).hypot(z[1]), side)
    }

    pub fn contains(&self, z: [f64; 2]) -> bool {
        self.ring.contains(z) && self.swept.contains(z) && self.side.contains(z)
    }

    /// The same sets with every band widened by `slack` on both ends.
    pub fn contains_within(&self, z: [f64; 2], slack: f64) -> bool {
        let (ring, swept) = (self.ring.band(), self.swept.band());
        let r = z[0].hypot(z[1]);
        let (from, to) = (self.swept.from(), self.swept.to());
        let near = (z[0] - z[0].clamp(from, to)).hypot(z[1]);
        let far = (z[0] - from).hypot(z[1]).max((z[0] - to).hypot(z[1]));
        let side = match self.side {
            Side::Upper => z[1] >= -slack,
            Side::Lower => z[1] <= slack,
        };
        r >= ring.inner() - slack
            && r <= ring.outer() + slack
            && near <= swept.outer() + slack
            && far >= swept.inner() - slack
            && side
    }

    pub fn region(&self) -> Region {
        Region::new(&self.ring, &self.swept, self.side, Tolerance::default()).unwrap()
    }

    /// Points of the exact region: every (ρ, x, t) of an `(n + 1)³` grid
    /// over the radius, segment and distance intervals (ends included,
    /// where the extremes are) that forms a triangle, placed at distance ρ
    /// from o and t from (x, 0), kept when the exact predicates agree.
    pub fn samples(&self, n: usize) -> Vec<[f64; 2]> {
        let (ring, swept) = (self.ring.band(), self.swept.band());
        let at = |lo: f64, hi: f64, k: usize| lo + (hi - lo) * k as f64 / n as f64;
        let mut out = Vec::new();
        for i in 0..=n {
            let rho = at(ring.inner(), ring.outer(), i);
            for j in 0..=n {
                let x = at(self.swept.from(), self.swept.to(), j);
                for k in 0..=n {
                    let t = at(swept.inner(), swept.outer(), k);
                    if rho == 0.0 {
                        continue;
                    }
                    let f = (rho * rho + x * x - t * t) / (2.0 * rho * x);
                    if !(-1.0..=1.0).contains(&f) {
                        continue;
                    }
                    let (c, s) = (f, (1.0 - f * f).max(0.0).sqrt());
                    let y = match self.side {
                        Side::Upper => rho * s,
                        Side::Lower => -rho * s,
                    };
                    let z = [rho * c, y];
                    if self.contains(z) {
                        out.push(z);
                    }
                }
            }
        }
        out
    }
}

/// Deterministic uniform numbers in [0, 1) (xorshift), for test inputs.
pub(crate) fn uniform(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed.max(1);
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A spread of configurations: ordinary crossings, thin and wide ε, a ring
/// that reaches o (no angular window), near-tangent rings, a base barely
/// longer than 2ε, points close to line o–p, and asymmetric intervals
/// (each of S, d_o, d_p with its own width and skew; an exact distance).
pub(crate) fn configurations() -> Vec<Exact> {
    let mut out = vec![
        Exact::new(0.2, 20.1, 18.0, 15.2, Side::Upper),
        Exact::new(0.2, 20.1, 17.3, 12.0, Side::Lower),
        Exact::new(0.01, 20.0, 14.142, 14.142, Side::Upper),
        Exact::new(2.0, 12.0, 9.0, 7.0, Side::Upper),
        Exact::new(0.5, 10.0, 0.3, 10.0, Side::Upper),
        Exact::new(0.1, 20.0, 12.0, 8.05, Side::Upper),
        Exact::new(0.1, 20.0, 25.0, 4.9, Side::Lower),
        Exact::new(0.3, 0.61, 5.0, 5.0, Side::Upper),
        Exact::new(0.05, 30.0, 10.0, 20.0 + 1e-3, Side::Upper),
    ];
    let mut next = uniform(0x5eed);
    for _ in 0..12 {
        let eps = 10f64.powf(-2.5 + 3.0 * next());
        let op = 2.5 * eps + 40.0 * next();
        let angle = std::f64::consts::PI * (next() - 0.5) * 2.0;
        let r = 0.5 + 40.0 * next();
        out.push(Exact::around(eps, op, [r * angle.cos(), r * angle.sin()]));
    }
    let iv = |lo: f64, hi: f64| Band::between(lo, hi).unwrap();
    out.push(Exact::from_bands(
        iv(19.9, 20.3),
        iv(17.0, 18.1),
        iv(15.15, 16.0),
        Side::Upper,
    ));
    out.push(Exact::from_bands(
        iv(12.0, 12.02),
        iv(8.0, 9.5),
        iv(7.0, 7.0),
        Side::Lower,
    ));
    out.push(Exact::from_bands(
        iv(29.0, 31.0),
        iv(10.0, 10.0),
        iv(20.0, 20.01),
        Side::Upper,
    ));
    for _ in 0..8 {
        // A true point, and bands around its distances whose ends lie
        // independently up to `w` below and above the truth.
        let w = 10f64.powf(-2.0 + 2.5 * next());
        let op = 2.5 * w + 40.0 * next();
        let angle = std::f64::consts::PI * (next() - 0.5) * 2.0;
        let r = 0.5 + 40.0 * next();
        let z = [r * angle.cos(), r * angle.sin()];
        let mut around = |d: f64| iv((d - w * next()).max(0.0), d + w * next());
        let (s, a, b) = (
            around(op),
            around(z[0].hypot(z[1])),
            around((z[0] - op).hypot(z[1])),
        );
        let side = if z[1] >= 0.0 {
            Side::Upper
        } else {
            Side::Lower
        };
        out.push(Exact::from_bands(s, a, b, side));
    }
    out
}

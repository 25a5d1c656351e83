//! The exact regions of one local configuration, as predicates.
//!
//! `Ring(o, b_o) ∩ SR(S, b_p) ∩ H` (each b the band of one measurement,
//! S the band of d_op) with the exact membership tests of
//! `afala-geom` ([`Ring::contains`], [`SweptRing::contains`],
//! [`Side::contains`]) and a sampler that produces points of the region from
//! the parametrisation "distance ρ from o, distance t from some p = (x, 0) on
//! S", favouring interval end points (where the extremes are).

use afala_geom::{Region, Ring, Side, SweptRing, Tolerance};
use rand::{Rng, RngExt};

/// One exact region of the local frame.
#[derive(Debug, Clone, Copy)]
pub struct ExactRegion {
    /// `Ring(o, b_o)`.
    pub ring: Ring,
    /// `SR(S, b_p)`.
    pub swept: SweptRing,
    /// The closed half-plane.
    pub side: Side,
}

impl ExactRegion {
    /// The region of a node measured `d_o` from o and `d_p` from p, with
    /// `S = [op − ε, op + ε]`. `None` when a value is invalid.
    pub fn new(eps: f64, op: f64, d_o: f64, d_p: f64, side: Side) -> Option<Self> {
        Some(Self {
            ring: Ring::new([0.0, 0.0], d_o, eps).ok()?,
            swept: SweptRing::new(op - eps, op + eps, d_p, eps).ok()?,
            side,
        })
    }

    /// Exact membership.
    pub fn contains(&self, z: [f64; 2]) -> bool {
        self.ring.contains(z) && self.swept.contains(z) && self.side.contains(z)
    }

    /// The certified outer polygons of this region.
    pub fn polygons(&self, tolerance: Tolerance) -> Option<Region> {
        Region::new(&self.ring, &self.swept, self.side, tolerance).ok()
    }

    /// A point of the region, or `None` when 64 draws found none. Picks ρ,
    /// x, t (end points with probability 1/2 each) and places z at
    /// distance ρ from o and t from (x, 0); keeps only points the exact
    /// predicates accept.
    pub fn sample(&self, rng: &mut impl Rng) -> Option<[f64; 2]> {
        for _ in 0..64 {
            let rho = pick(rng, self.ring.band().inner(), self.ring.band().outer());
            let x = pick(rng, self.swept.from(), self.swept.to());
            let t = pick(rng, self.swept.band().inner(), self.swept.band().outer());
            let Some(z) = afala_geom::apex(rho, x, t, self.side != Side::Upper) else {
                continue;
            };
            if self.contains(z) {
                return Some(z);
            }
        }
        None
    }

    /// Up to `n` sampled points.
    pub fn samples(&self, n: usize, rng: &mut impl Rng) -> Vec<[f64; 2]> {
        (0..n).filter_map(|_| self.sample(rng)).collect()
    }
}

fn pick(rng: &mut impl Rng, lo: f64, hi: f64) -> f64 {
    match rng.random_range(0..4) {
        0 => lo,
        1 => hi,
        _ if hi > lo => rng.random_range(lo..=hi),
        _ => lo,
    }
}

//! The paper's circle polygons (629 vertices, t_k = 0.01·k) and the
//! polygonal annuli built from them, read one vertical column at a time.

use std::f64::consts::TAU;
use std::sync::LazyLock;

use afala_geom::Band;

use super::intervals::Intervals;
use super::{CIRCLE_STEP, CIRCLE_VERTICES};

/// Index of the leftmost vertex (t = 3.14): the upper chain runs over
/// vertices 0..=LEFT, the lower chain over LEFT..=CIRCLE_VERTICES (the last
/// one being vertex 0 again).
const LEFT: usize = 314;

/// (cos t_k, sin t_k) for k = 0..=CIRCLE_VERTICES (the last entry closes the
/// polygon at vertex 0).
static UNIT: LazyLock<Vec<(f64, f64)>> = LazyLock::new(|| {
    let mut v: Vec<(f64, f64)> = (0..CIRCLE_VERTICES)
        .map(|k| {
            let t = k as f64 * CIRCLE_STEP;
            (t.cos(), t.sin())
        })
        .collect();
    v.push(v[0]);
    v
});

/// A circle polygon of radius `r` centred at (`c`, 0).
#[derive(Debug, Clone, Copy)]
pub(super) struct CirclePoly {
    c: f64,
    r: f64,
}

impl CirclePoly {
    fn vertex(&self, k: usize) -> (f64, f64) {
        let (cos, sin) = UNIT[k];
        (self.c + self.r * cos, self.r * sin)
    }

    /// The polygon's y-extent on the vertical line at `x`, if it meets it.
    fn extent(&self, x: f64) -> Option<(f64, f64)> {
        if self.r <= 0.0 {
            return (x == self.c).then_some((0.0, 0.0));
        }
        let xmin = self.vertex(LEFT).0;
        let xmax = self.vertex(0).0;
        if !(xmin <= x && x <= xmax) {
            return None;
        }
        let theta = ((x - self.c) / self.r).clamp(-1.0, 1.0).acos();
        // Upper chain: vertices 0..=LEFT, x decreasing; find the edge
        // (k, k + 1) with x_k >= x >= x_{k+1}.
        let mut k = ((theta / CIRCLE_STEP) as usize).min(LEFT - 1);
        while k > 0 && self.vertex(k).0 < x {
            k -= 1;
        }
        while k + 1 < LEFT && self.vertex(k + 1).0 > x {
            k += 1;
        }
        let hi = interpolate(self.vertex(k), self.vertex(k + 1), x);
        // Lower chain: vertices LEFT..=CIRCLE_VERTICES, x increasing; find
        // the edge (j, j + 1) with x_j <= x <= x_{j+1}.
        let mut j = (((TAU - theta) / CIRCLE_STEP) as usize).clamp(LEFT, CIRCLE_VERTICES - 1);
        while j > LEFT && self.vertex(j).0 > x {
            j -= 1;
        }
        while j + 1 < CIRCLE_VERTICES && self.vertex(j + 1).0 < x {
            j += 1;
        }
        let lo = interpolate(self.vertex(j), self.vertex(j + 1), x);
        Some((lo.min(hi), lo.max(hi)))
    }
}

/// y on the segment a–b at abscissa `x` (clamped to the segment).
fn interpolate(a: (f64, f64), b: (f64, f64), x: f64) -> f64 {
    let dx = b.0 - a.0;
    if dx == 0.0 {
        return 0.5 * (a.1 + b.1);
    }
    let t = ((x - a.0) / dx).clamp(0.0, 1.0);
    a.1 + t * (b.1 - a.1)
}

/// The polygonal annulus of eq. (8): outer polygon minus the open inner one.
#[derive(Debug, Clone, Copy)]
pub(super) struct Annulus {
    outer: CirclePoly,
    inner: Option<CirclePoly>,
}

impl Annulus {
    /// The annulus of the band's radii around `(c, 0)`.
    pub(super) fn new(c: f64, band: Band) -> Self {
        let r_in = band.inner();
        Self {
            outer: CirclePoly { c, r: band.outer() },
            inner: (r_in > 0.0).then_some(CirclePoly { c, r: r_in }),
        }
    }

    pub(super) fn column(&self, x: f64) -> Intervals {
        let mut out = Intervals::new();
        let Some((olo, ohi)) = self.outer.extent(x) else {
            return out;
        };
        match self.inner.and_then(|p| p.extent(x)) {
            None => out.push(olo, ohi),
            Some((ilo, ihi)) => {
                out.push(olo, ohi.min(ilo));
                out.push(olo.max(ihi), ohi);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leftmost_vertex_is_314() {
        let p = CirclePoly { c: 0.0, r: 1.0 };
        let min = (0..CIRCLE_VERTICES).min_by(|&a, &b| p.vertex(a).0.total_cmp(&p.vertex(b).0));
        assert_eq!(min, Some(LEFT));
        assert_eq!(UNIT.len(), CIRCLE_VERTICES + 1);
    }

    #[test]
    fn polygon_extent_matches_circle() {
        let p = CirclePoly { c: 3.0, r: 10.0 };
        for k in -99..=99 {
            let x = 3.0 + k as f64 * 0.1;
            let (lo, hi) = p.extent(x).unwrap();
            let exact = (100.0 - (x - 3.0).powi(2)).sqrt();
            // Inscribed polygon: within the sagitta of the exact circle.
            assert!(hi <= exact + 1e-12 && hi >= exact - 10.0 * (1.0 - (0.005f64).cos()) * 10.0);
            assert!(lo >= -exact - 1e-12 && lo <= -exact + 0.01);
        }
        assert!(p.extent(13.0001).is_none());
        assert!(p.extent(-7.0001).is_none());
    }
}

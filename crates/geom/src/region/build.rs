//! Building a [`Region`]: the window polygon cut by the capsule, minus the
//! lens, kept as its boundary segments, hull and box (or, at ε ≈ 0, an
//! interval-arithmetic box around the exact point).

use std::sync::OnceLock;

use super::outline::{capsule_polygon, estimate_half_extent, lens_polygon, window_polygon};
use super::{Construction, EXACT_EPS, Region, Shape, U, WHOLE_RADIUS};
use crate::clip::{boundary_minus_convex, clip_to_convex};
use crate::hull::convex_hull;
use crate::margin::inflation;
use crate::planar::bbox;
use crate::window::{Window, angular_window};
use crate::{Ring, SweptRing, Tolerance};

impl Region {
    /// The region on the upper side (`y ≥ 0`); the lower one is its mirror.
    pub(super) fn upper(ring: &Ring, swept: &SweptRing, tolerance: Tolerance) -> Self {
        let (ring_band, swept_band) = (ring.band(), swept.band());
        let a = [ring_band.inner(), ring_band.outer()];
        let b = [swept_band.inner(), swept_band.outer()];
        let s = [swept.from(), swept.to()];
        let scale = a[1].max(b[1]).max(s[1]).max(f64::MIN_POSITIVE);
        // The error scale: the widest of the three measurements' bands
        // (all ε for symmetric input; docs/geometry.md §1).
        let eps = ring_band
            .half_width()
            .max(swept_band.half_width())
            .max(swept.segment_half_width());
        if eps <= EXACT_EPS * scale {
            return Self::point_box(a, b, s, scale);
        }
        let tau = tolerance.sagitta(eps, scale);
        let window = angular_window(a, s, b, WHOLE_RADIUS * scale);
        if window == Window::Empty {
            return Self::empty();
        }
        // The margin depends on the extent of the inputs, which depends
        // (negligibly) on the margin: start from an estimate and grow it
        // until the built window fits it.
        let mut half_bound = estimate_half_extent(a, window) + 2.0 * tau + 1e-9 * scale;
        loop {
            let m = inflation(half_bound, scale);
            let sector = window_polygon(a, s, b, window, m, tau, scale);
            let (min, max) = bbox(&sector);
            let half = 0.5 * (max[0] - min[0]).max(max[1] - min[1]);
            if half > half_bound {
                half_bound = 2.0 * half;
                continue;
            }
            // Cut the capsule and lens to a box a little larger than the
            // window, so no clip edge runs through a window vertex (such
            // touching produces zero-area slivers in the overlay).
            let pad = 0.01 * (max[0] - min[0]).max(max[1] - min[1]) + m;
            let frame = ([min[0] - pad, min[1] - pad], [max[0] + pad, max[1] + pad]);
            let capsule = capsule_polygon(s, b[1] + m, tau, frame);
            let lens = lens_polygon(s, b[0] - m, tau, frame);
            // The capsule is convex: clip exactly in f64 (no snapping). The
            // convex lens is not subtracted into a polygon at all: the
            // bounds need only the boundary segments and the hull of
            // `cut \ lens°`, which come exactly from clipping each edge of
            // one against the other (`from_difference`).
            let cut = match capsule {
                Some(cap) => clip_to_convex(&sector, &cap),
                None => sector.clone(),
            };
            let region = match lens {
                _ if cut.len() < 3 => Self::empty(),
                Some(lens) => Self::from_difference(cut, lens, scale),
                None => Self::from_shape(Shape::Polygon(cut), scale, Construction::Polygons),
            };
            if region.is_empty() {
                // Cannot happen while the region is non-empty (the shape
                // contains it); kept as a sound belt against the unforeseen.
                return Self::from_shape(
                    Shape::Polygon(sector),
                    scale,
                    Construction::WindowFallback,
                );
            }
            return region;
        }
    }

    /// ε ≈ 0: the candidate point by interval arithmetic, as a small box.
    /// A point of the region has `x = (ρ² − t² + s²)/(2s)` and
    /// `y = √(ρ² − x²)` for some ρ, t, s in their intervals.
    fn point_box(a: [f64; 2], b: [f64; 2], s: [f64; 2], scale: f64) -> Self {
        let sq = |v: f64| v * v;
        let n_err = 8.0 * U * (sq(a[1]) + sq(b[1]) + sq(s[1]));
        let n_lo = sq(a[0]) - sq(b[1]) + sq(s[0]) - n_err;
        let n_hi = sq(a[1]) - sq(b[0]) + sq(s[1]) + n_err;
        let x_lo = if n_lo >= 0.0 {
            n_lo / (2.0 * s[1])
        } else {
            n_lo / (2.0 * s[0])
        };
        let x_hi = if n_hi >= 0.0 {
            n_hi / (2.0 * s[0])
        } else {
            n_hi / (2.0 * s[1])
        };
        let pad = 4.0 * U * x_lo.abs().max(x_hi.abs()) + 1e-15 * scale;
        let (x_lo, x_hi) = ((x_lo - pad).max(-a[1]), (x_hi + pad).min(a[1]));
        if x_lo > x_hi {
            return Self::empty();
        }
        let x2_max = sq(x_lo).max(sq(x_hi));
        let x2_min = if x_lo <= 0.0 && x_hi >= 0.0 {
            0.0
        } else {
            sq(x_lo).min(sq(x_hi))
        };
        let y_err = 8.0 * U * (sq(a[1]) + x2_max);
        let y2_lo = sq(a[0]) - x2_max - y_err;
        let y2_hi = sq(a[1]) - x2_min + y_err;
        if y2_hi < 0.0 {
            return Self::empty();
        }
        let y_lo = y2_lo.max(0.0).sqrt() * (1.0 - 4.0 * U);
        let y_hi = y2_hi.sqrt() * (1.0 + 4.0 * U) + 1e-15 * scale;
        let rect = vec![[x_lo, y_lo], [x_hi, y_lo], [x_hi, y_hi], [x_lo, y_hi]];
        Self::from_shape(Shape::Polygon(rect), scale, Construction::PointBox)
    }

    /// A plain polygon: its edges and hull.
    pub(super) fn from_shape(shape: Shape, scale: f64, construction: Construction) -> Self {
        let mut segments = Vec::new();
        if let Shape::Polygon(v) = &shape {
            for k in 0..v.len() {
                let (p, q) = (v[k], v[(k + 1) % v.len()]);
                if p != q {
                    segments.push([p, q]);
                }
            }
        }
        Self::finish(shape, segments, scale, construction)
    }

    /// `outer` minus the interior of the convex `hole`, described by its
    /// boundary without building it ([`boundary_minus_convex`]). The
    /// region's vertices are among these segments' endpoints, so their hull
    /// is the region's hull.
    fn from_difference(outer: Vec<[f64; 2]>, hole: Vec<[f64; 2]>, scale: f64) -> Self {
        Self::from_differences(outer, vec![hole], scale)
    }

    /// `outer` minus the interiors of the convex `holes`, as
    /// [`Region::from_difference`].
    pub(super) fn from_differences(
        outer: Vec<[f64; 2]>,
        holes: Vec<Vec<[f64; 2]>>,
        scale: f64,
    ) -> Self {
        let segments = boundary_minus_convex(&outer, &holes);
        Self::finish(
            Shape::Minus(outer, holes),
            segments,
            scale,
            Construction::Polygons,
        )
    }

    pub(super) fn finish(
        shape: Shape,
        segments: Vec<[[f64; 2]; 2]>,
        scale: f64,
        construction: Construction,
    ) -> Self {
        let (min, max) = bbox(segments.iter().flatten());
        // Every vertex starts a segment, except where a chain of segments
        // ends without closing: those ends are added once.
        let mut points = Vec::with_capacity(segments.len() + 8);
        for (k, s) in segments.iter().enumerate() {
            points.push(s[0]);
            if segments[(k + 1) % segments.len()][0] != s[1] {
                points.push(s[1]);
            }
        }
        let hull = convex_hull(points);
        let bbox = (!segments.is_empty()).then_some((min, max));
        let shape = if segments.is_empty() {
            Shape::Empty
        } else {
            shape
        };
        Self {
            shape,
            polygons: OnceLock::new(),
            hull,
            segments,
            bbox,
            scale,
            construction,
            canonical: true,
        }
    }

    /// The reflection across the x-axis (exact in floating point).
    ///
    /// ```
    /// use afala_geom::{Region, Ring, Side, SweptRing, Tolerance};
    /// let ring = Ring::new([0.0, 0.0], 18.0, 0.2)?;
    /// let swept = SweptRing::new(19.9, 20.3, 15.2, 0.2)?;
    /// let upper = Region::new(&ring, &swept, Side::Upper, Tolerance::default())?;
    /// let lower = Region::new(&ring, &swept, Side::Lower, Tolerance::default())?;
    /// assert_eq!(upper.mirrored().segments(), lower.segments());
    /// # Ok::<(), afala_geom::GeomError>(())
    /// ```
    pub fn mirrored(&self) -> Self {
        let flip = |v: &[[f64; 2]]| -> Vec<[f64; 2]> { v.iter().map(|p| [p[0], -p[1]]).collect() };
        // Reflection reverses orientation: reverse the convex hole so it
        // stays counter-clockwise.
        let shape = match &self.shape {
            Shape::Empty => Shape::Empty,
            Shape::Polygon(v) => Shape::Polygon(flip(v)),
            Shape::Minus(outer, holes) => Shape::Minus(
                flip(outer),
                holes
                    .iter()
                    .map(|hole| {
                        let mut h = flip(hole);
                        h.reverse();
                        h
                    })
                    .collect(),
            ),
        };
        Self {
            shape,
            polygons: OnceLock::new(),
            hull: self.hull.iter().map(|v| [v[0], -v[1]]).collect(),
            segments: self
                .segments
                .iter()
                .map(|[p, q]| [[p[0], -p[1]], [q[0], -q[1]]])
                .collect(),
            bbox: self
                .bbox
                .map(|(min, max)| ([min[0], -max[1]], [max[0], -min[1]])),
            scale: self.scale,
            construction: self.construction,
            canonical: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Side;
    use crate::planar::cross;
    use crate::testing::{Exact, configurations, uniform};

    #[test]
    fn emptiness_is_claimed_only_when_certain() {
        let mut next = uniform(17);
        let mut empty = 0;
        for _ in 0..300 {
            let eps = 10f64.powf(-2.0 + 2.5 * next());
            let op = 2.5 * eps + 30.0 * next();
            let (d_o, d_p) = (40.0 * next(), 40.0 * next());
            let side = if next() < 0.5 {
                Side::Upper
            } else {
                Side::Lower
            };
            let e = Exact::new(eps, op, d_o, d_p, side);
            if e.region().is_empty() {
                empty += 1;
                let inside = e.samples(16);
                assert!(
                    inside.is_empty(),
                    "{e:?} claimed empty, holds {:?}",
                    inside[0]
                );
            }
        }
        // The draw is wide enough that emptiness is exercised at all.
        assert!(empty > 30, "only {empty} empty regions");
    }

    #[test]
    fn feasible_regions_are_built_from_polygons() {
        for e in configurations() {
            let r = e.region();
            assert!(!r.is_empty(), "{e:?}");
            assert_eq!(r.construction(), Construction::Polygons, "{e:?}");
        }
    }

    #[test]
    fn zero_eps_gives_a_tiny_box_around_the_point() {
        let e = Exact::new(0.0, 20.0, 13.0, 11.0, Side::Upper);
        let r = e.region();
        assert_eq!(r.construction(), Construction::PointBox);
        let x = (13.0f64 * 13.0 - 11.0 * 11.0 + 400.0) / 40.0;
        let truth = [x, (13.0f64 * 13.0 - x * x).sqrt()];
        assert!(r.contains(truth));
        let (min, max) = r.bounding_box().unwrap();
        assert!(max[0] - min[0] < 1e-9 && max[1] - min[1] < 1e-9);
        // Circles that cannot meet at ε = 0.
        assert!(
            Exact::new(0.0, 20.0, 5.0, 5.0, Side::Upper)
                .region()
                .is_empty()
        );
    }

    #[test]
    fn hull_holds_every_boundary_point() {
        for e in configurations() {
            let r = e.region();
            let hull = r.hull();
            assert!(hull.len() >= 3, "{e:?}");
            let n = hull.len();
            // Counter-clockwise on the upper side; mirroring reverses it.
            let turn = cross(hull[0], hull[1], hull[2]).signum();
            let tol = 1e-12 * r.scale() * r.scale();
            for k in 0..n {
                let (a, b) = (hull[k], hull[(k + 1) % n]);
                for p in r.segments().iter().flatten() {
                    assert!(
                        turn * cross(a, b, *p) >= -tol,
                        "{e:?}: {p:?} outside the hull"
                    );
                }
            }
        }
    }

    #[test]
    fn boundary_stays_within_the_tolerance_of_the_exact_region() {
        for e in configurations() {
            let r = e.region();
            let eps = e.width();
            // τ = ε/400 by default; arcs stray at most τ, the margin is
            // far smaller: 4τ is loose and still says "within about τ".
            let slack = 4.0 * eps / 400.0 + 1e-9 * r.scale();
            for p in r.segments().iter().flatten() {
                assert!(e.contains_within(*p, slack), "{e:?}: {p:?} strays");
            }
        }
    }

    #[test]
    fn mirror_is_the_lower_side() {
        for e in configurations() {
            let other = Exact {
                side: e.side.opposite(),
                ..e
            };
            let (r, m) = (e.region(), other.region());
            assert_eq!(r.mirrored().segments(), m.segments());
            assert_eq!(r.mirrored().hull(), m.hull());
            assert_eq!(r.mirrored().bounding_box(), m.bounding_box());
            assert_eq!(r.mirrored().mirrored().segments(), r.segments());
        }
    }
}

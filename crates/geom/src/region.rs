//! [`Region`]: a certified polygonal outer approximation of
//! `Ring(o, d_o) ∩ SR(S, d_p) ∩ H`.

use std::f64::consts::{FRAC_PI_2, PI};

use std::sync::OnceLock;

use geo::{BooleanOps, Coord, LineString, MultiPolygon, Polygon};

use crate::arc::{
    circumscribed, circumscribed_step, inscribed, inscribed_step, partition, partition_with,
    seen_angles,
};
use crate::clip::{
    clip_convex_to_box, clip_to_convex, edge_boxes, inside_convex, segment_inside_polygon,
    segment_outside_convex, winding,
};
use crate::error::GeomError;
use crate::margin::inflation;
use crate::window::{Window, angular_window};
use crate::{Ring, Side, SweptRing, Tolerance};

/// Below `EXACT_EPS · scale` the error bound is treated as zero: regions are
/// then boxes from interval arithmetic around the exact candidate point.
const EXACT_EPS: f64 = 1e-9;
/// Inner radii below `WHOLE_RADIUS · scale` give no angular window.
const WHOLE_RADIUS: f64 = 1e-6;
const U: f64 = f64::EPSILON;

/// The point set, as built.
#[derive(Debug, Clone)]
enum Shape {
    /// Nothing.
    Empty,
    /// A polygon (a vertex loop; it may carry zero-width bridges from
    /// Sutherland–Hodgman clipping).
    Polygon(Vec<[f64; 2]>),
    /// A polygon minus the interior of a convex, counter-clockwise polygon.
    Minus(Vec<[f64; 2]>, Vec<[f64; 2]>),
}

/// How a region's polygons were obtained (for diagnostics and tests).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Construction {
    /// Certainly empty.
    Empty,
    /// Window polygon cut by the capsule, minus the lens (exact clipping).
    Polygons,
    /// The boolean result came back empty although the region is not
    /// certainly empty: the (larger, still sound) window polygon is used.
    WindowFallback,
    /// ε ≈ 0: an interval-arithmetic box around the exact point.
    PointBox,
}

/// A polygonal set certified to contain
/// `Ring(o, d_o) ∩ SR(S, d_p) ∩ H` (H the closed half-plane of `side`),
/// and within about the tolerance τ of it.
///
/// Every outer boundary is replaced by a circumscribed polygon, every removed
/// disk by an inscribed one, and all of them are grown by a margin that
/// covers f64 rounding (and i_overlay's snapping, for [`Region::polygons`]);
/// see docs/geometry.md. So the polygons contain the exact region.
///
/// ```
/// use afala_geom::{Region, Ring, Side, SweptRing, Tolerance};
/// // o = (0,0); p somewhere on [19.9, 20.3] × {0}; q measured 18 from o, 15.2 from p.
/// let eps = 0.2;
/// let ring = Ring::new([0.0, 0.0], 18.0, eps)?;
/// let swept = SweptRing::new(20.1 - eps, 20.1 + eps, 15.2, eps)?;
/// let rq = Region::new(&ring, &swept, Side::Upper, Tolerance::default())?;
/// assert!(!rq.is_empty());
/// // The bilateration point is inside.
/// let x = (18.0f64.powi(2) - 15.2f64.powi(2) + 20.1f64.powi(2)) / (2.0 * 20.1);
/// let y = (18.0f64.powi(2) - x * x).sqrt();
/// assert!(rq.contains([x, y]));
/// assert!(!rq.contains([x, -y]));
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
#[derive(Debug, Clone)]
pub struct Region {
    shape: Shape,
    /// The shape as geo polygons, built on first request (tests, plots):
    /// the bounds never need it.
    polygons: OnceLock<MultiPolygon<f64>>,
    hull: Vec<[f64; 2]>,
    segments: Vec<[[f64; 2]; 2]>,
    bbox: Option<([f64; 2], [f64; 2])>,
    scale: f64,
    construction: Construction,
}

impl Region {
    /// Builds the region in the local frame: `ring` must be centred at the
    /// origin (it is `Ring(o, d̂_o·)`), `swept` lies on the positive x-axis
    /// (it is `SR(S, d̂_p·)`), `side` selects the closed half-plane.
    ///
    /// # Errors
    /// [`GeomError::NotInFrame`] when the ring is not centred at the origin;
    /// [`GeomError::OutOfRange`] when the segment does not lie on the
    /// positive x-axis (`s⁻ ≤ 0`).
    pub fn new(
        ring: &Ring,
        swept: &SweptRing,
        side: Side,
        tolerance: Tolerance,
    ) -> Result<Self, GeomError> {
        let c = ring.center();
        if c != [0.0, 0.0] {
            return Err(GeomError::NotInFrame { x: c[0], y: c[1] });
        }
        if swept.from() <= 0.0 {
            return Err(GeomError::OutOfRange {
                what: "segment start",
                requirement: "> 0 (o and p must be apart)",
                value: swept.from(),
            });
        }
        let upper = Self::upper(ring, swept, tolerance);
        Ok(match side {
            Side::Upper => upper,
            Side::Lower => upper.mirrored(),
        })
    }

    /// The empty region.
    pub fn empty() -> Self {
        Self {
            shape: Shape::Empty,
            polygons: OnceLock::new(),
            hull: Vec::new(),
            segments: Vec::new(),
            bbox: None,
            scale: 0.0,
            construction: Construction::Empty,
        }
    }

    fn upper(ring: &Ring, swept: &SweptRing, tolerance: Tolerance) -> Self {
        let a = [ring.inner(), ring.outer()];
        let b = [swept.inner(), swept.outer()];
        let s = [swept.from(), swept.to()];
        let scale = a[1].max(b[1]).max(s[1]).max(f64::MIN_POSITIVE);
        let eps = ring.eps().max(swept.eps());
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
            let (min, max) = bbox_of(&sector);
            let half = 0.5 * (max[0] - min[0]).max(max[1] - min[1]);
            if half > half_bound {
                half_bound = 2.0 * half;
                continue;
            }
            // Cut the capsule and lens to a box a little larger than the
            // window, so no clip edge runs through a window vertex (such
            // touching produces zero-area slivers in the overlay).
            let pad = 0.01 * (max[0] - min[0]).max(max[1] - min[1]) + m;
            let (min, max) = ([min[0] - pad, min[1] - pad], [max[0] + pad, max[1] + pad]);
            let capsule = capsule_polygon(s, b[1] + m, tau, min, max);
            let lens = lens_polygon(s, b[0] - m, tau, min, max);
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
    fn from_shape(shape: Shape, scale: f64, construction: Construction) -> Self {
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
    /// boundary without building it: the parts of outer's edges outside
    /// the hole and the parts of the hole's edges inside outer. The
    /// region's vertices are among these segments' endpoints, so their hull
    /// is the region's hull.
    fn from_difference(outer: Vec<[f64; 2]>, hole: Vec<[f64; 2]>, scale: f64) -> Self {
        let mut segments = Vec::with_capacity(outer.len() + hole.len() + 4);
        let (hmin, hmax) = bbox_of(&hole);
        for k in 0..outer.len() {
            let (p, q) = (outer[k], outer[(k + 1) % outer.len()]);
            // An edge whose box misses the hole's box lies wholly outside it.
            let misses = p[0].max(q[0]) < hmin[0]
                || p[0].min(q[0]) > hmax[0]
                || p[1].max(q[1]) < hmin[1]
                || p[1].min(q[1]) > hmax[1];
            if misses {
                segments.push([p, q]);
            } else if p != q {
                segment_outside_convex(p, q, &hole, &mut segments);
            }
        }
        let (omin, omax) = bbox_of(&outer);
        let boxes = edge_boxes(&outer);
        let mut scratch = Vec::with_capacity(8);
        for k in 0..hole.len() {
            let (a, b) = (hole[k], hole[(k + 1) % hole.len()]);
            let misses = a[0].max(b[0]) < omin[0]
                || a[0].min(b[0]) > omax[0]
                || a[1].max(b[1]) < omin[1]
                || a[1].min(b[1]) > omax[1];
            if a != b && !misses {
                segment_inside_polygon(a, b, &outer, &boxes, &mut scratch, &mut segments);
            }
        }
        segments.retain(|[p, q]| p != q);
        Self::finish(
            Shape::Minus(outer, hole),
            segments,
            scale,
            Construction::Polygons,
        )
    }

    fn finish(
        shape: Shape,
        segments: Vec<[[f64; 2]; 2]>,
        scale: f64,
        construction: Construction,
    ) -> Self {
        let mut min = [f64::INFINITY; 2];
        let mut max = [f64::NEG_INFINITY; 2];
        for seg in &segments {
            for p in seg {
                for k in 0..2 {
                    min[k] = min[k].min(p[k]);
                    max[k] = max[k].max(p[k]);
                }
            }
        }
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
        }
    }

    /// True when the exact region is certainly empty.
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The reflection across the x-axis (exact in floating point).
    pub fn mirrored(&self) -> Self {
        let flip = |v: &[[f64; 2]]| -> Vec<[f64; 2]> { v.iter().map(|p| [p[0], -p[1]]).collect() };
        // Reflection reverses orientation: reverse the convex hole so it
        // stays counter-clockwise.
        let shape = match &self.shape {
            Shape::Empty => Shape::Empty,
            Shape::Polygon(v) => Shape::Polygon(flip(v)),
            Shape::Minus(outer, hole) => {
                let mut h = flip(hole);
                h.reverse();
                Shape::Minus(flip(outer), h)
            }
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
        }
    }

    /// The outer approximation as geo polygons (built on first call, with
    /// geo's `BooleanOps` for a removed lens; the bounds do not use it).
    pub fn polygons(&self) -> &MultiPolygon<f64> {
        self.polygons.get_or_init(|| match &self.shape {
            Shape::Empty => MultiPolygon(Vec::new()),
            Shape::Polygon(v) => MultiPolygon(vec![to_polygon(v)]),
            Shape::Minus(outer, hole) => {
                MultiPolygon(vec![to_polygon(outer)]).difference(&to_polygon(hole))
            }
        })
    }

    /// Vertices of the convex hull (the maximum distance to any set is
    /// attained at one of them).
    pub fn hull(&self) -> &[[f64; 2]] {
        &self.hull
    }

    /// Boundary segments of all polygons, holes included.
    pub fn segments(&self) -> &[[[f64; 2]; 2]] {
        &self.segments
    }

    /// Bounding box `(min, max)`, `None` when empty.
    pub fn bounding_box(&self) -> Option<([f64; 2], [f64; 2])> {
        self.bbox
    }

    /// Length scale of the configuration the region was built from.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// How the polygons were obtained.
    pub fn construction(&self) -> Construction {
        self.construction
    }

    /// Total number of polygon vertices.
    pub fn vertex_count(&self) -> usize {
        self.segments.len()
    }

    /// Membership in the outer approximation (boundary included). Every
    /// point of the exact region passes.
    pub fn contains(&self, z: [f64; 2]) -> bool {
        let Some((min, max)) = self.bbox else {
            return false;
        };
        if z[0] < min[0] || z[0] > max[0] || z[1] < min[1] || z[1] > max[1] {
            return false;
        }
        let inside = match &self.shape {
            Shape::Empty => false,
            Shape::Polygon(v) => winding(v, z) != 0,
            Shape::Minus(outer, hole) => winding(outer, z) != 0 && !inside_convex(hole, z),
        };
        inside || self.on_boundary(z)
    }

    /// Membership for a point known to lie off the boundary (farther than
    /// rounding from every segment), where the winding test alone decides.
    pub(crate) fn contains_off_boundary(&self, z: [f64; 2]) -> bool {
        match &self.shape {
            Shape::Empty => false,
            Shape::Polygon(v) => winding(v, z) != 0,
            Shape::Minus(outer, hole) => winding(outer, z) != 0 && !inside_convex(hole, z),
        }
    }

    fn on_boundary(&self, z: [f64; 2]) -> bool {
        let tol = 1e-12 * self.scale.max(1.0);
        self.segments
            .iter()
            .any(|&[p, q]| crate::bounds::point_segment_distance(z, p, q) <= tol)
    }
}

/// Vertices of the convex hull (Andrew's monotone chain). Collinear points
/// are dropped; they never carry a maximum distance alone.
fn convex_hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<[f64; 2]> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &p in iter {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

fn to_polygon(v: &[[f64; 2]]) -> Polygon<f64> {
    Polygon::new(
        LineString(v.iter().map(|p| Coord { x: p[0], y: p[1] }).collect()),
        vec![],
    )
}

fn bbox_of(v: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let mut min = [f64::INFINITY; 2];
    let mut max = [f64::NEG_INFINITY; 2];
    for p in v {
        for k in 0..2 {
            min[k] = min[k].min(p[k]);
            max[k] = max[k].max(p[k]);
        }
    }
    (min, max)
}

/// Half the larger side of the exact window's bounding box.
fn estimate_half_extent(a: [f64; 2], window: Window) -> f64 {
    let (lo, hi, inner) = match window {
        Window::Sector { lo, hi } => (lo, hi, a[0]),
        _ => (0.0, PI, 0.0),
    };
    let mut pts = Vec::with_capacity(8);
    for th in [lo, hi] {
        for r in [inner, a[1]] {
            pts.push([r * th.cos(), r * th.sin()]);
        }
    }
    for th in [0.0, FRAC_PI_2, PI] {
        if th >= lo && th <= hi {
            pts.push([a[1] * th.cos(), a[1] * th.sin()]);
        }
    }
    let (min, max) = bbox_of(&pts);
    0.5 * (max[0] - min[0]).max(max[1] - min[1])
}

/// The annular sector (or half disk) containing the region grown by `m`:
/// radii `[a⁻ − m, a⁺ + m]`, angles widened by `asin(m / a⁻)`.
fn window_polygon(
    a: [f64; 2],
    s: [f64; 2],
    b: [f64; 2],
    window: Window,
    m: f64,
    tau: f64,
    scale: f64,
) -> Vec<[f64; 2]> {
    let o = [0.0, 0.0];
    let outer = a[1] + m;
    let mut out = Vec::new();
    if let Window::Sector { lo, hi } = window {
        let inner = a[0] - m;
        if inner > 0.5 * a[0] {
            let widen = (m / a[0]).asin() * (1.0 + 1e-9) + 4.0 * U;
            let (from, to) = (lo - widen, hi + widen);
            // Each arc is fine (sagitta τ) only over the angles where it
            // can bound the region, and 4× coarser (sagitta 16τ) elsewhere:
            // there the capsule or the lens polygon cuts it away, because
            // the band between the circle and its coarse pieces misses
            // SR(S, b) grown by more than those polygons' own sagitta and
            // margin (`arc_window`). Coarse pieces are sound anyway; this
            // only keeps them from showing in the result.
            let coarse = 16.0 * tau;
            let slack = 2.0 * tau + 2.0 * m;
            let grown = [b[0] - slack, b[1] + slack];
            let band = [a[1] - slack, outer + coarse + slack];
            let angles = partition_with(
                from,
                to,
                arc_window(band, s, grown, scale),
                circumscribed_step(outer, tau),
                circumscribed_step(outer, coarse),
            );
            circumscribed(o, outer, &angles, &mut out);
            let band = [inner - coarse - slack, a[0] + slack];
            let mut angles = partition_with(
                from,
                to,
                arc_window(band, s, grown, scale),
                inscribed_step(inner, tau),
                inscribed_step(inner, coarse),
            );
            angles.reverse();
            inscribed(o, inner, &angles, &mut out);
            return out;
        }
    }
    // Whole upper half disk, grown by m: circumscribed arc over [0, π],
    // closed along y = −m.
    let angles = partition(0.0, PI, None, circumscribed_step(outer, tau));
    circumscribed(o, outer, &angles, &mut out);
    out.push([-outer, -m]);
    out.push([outer, -m]);
    out
}

/// The angles where the band of radii `band` around o meets `SR(s, b)` in
/// the upper half-plane: `None` (everywhere) when no window is claimed, an
/// empty range when they cannot meet.
fn arc_window(band: [f64; 2], s: [f64; 2], b: [f64; 2], scale: f64) -> Option<(f64, f64)> {
    match angular_window(band, s, [b[0].max(0.0), b[1]], WHOLE_RADIUS * scale) {
        Window::Empty => Some((0.0, 0.0)),
        Window::Sector { lo, hi } => Some((lo, hi)),
        Window::Whole => None,
    }
}

/// The capsule `Capsule(S, radius)` circumscribed, clipped to the box;
/// `None` when the box lies inside the capsule (no cut needed).
fn capsule_polygon(
    s: [f64; 2],
    radius: f64,
    tau: f64,
    min: [f64; 2],
    max: [f64; 2],
) -> Option<Vec<[f64; 2]>> {
    let corners = [
        [min[0], min[1]],
        [max[0], min[1]],
        [max[0], max[1]],
        [min[0], max[1]],
    ];
    let dist_to_s = |p: [f64; 2]| (p[0] - p[0].clamp(s[0], s[1])).hypot(p[1]);
    if corners
        .iter()
        .all(|&p| dist_to_s(p) < radius * (1.0 - 1e-12))
    {
        return None;
    }
    let step = circumscribed_step(radius, tau);
    let mut poly = Vec::new();
    let right = [s[1], 0.0];
    let angles = partition(
        -FRAC_PI_2,
        FRAC_PI_2,
        seen_angles(right, min, max, -FRAC_PI_2, FRAC_PI_2),
        step,
    );
    circumscribed(right, radius, &angles, &mut poly);
    let left = [s[0], 0.0];
    let angles = partition(
        FRAC_PI_2,
        3.0 * FRAC_PI_2,
        seen_angles(left, min, max, FRAC_PI_2, 3.0 * FRAC_PI_2),
        step,
    );
    circumscribed(left, radius, &angles, &mut poly);
    let clipped = clip_convex_to_box(&poly, min, max);
    // An empty cut would mean the capsule misses the window, which the
    // window test excludes; keeping the window alone is the sound choice.
    (clipped.len() >= 3).then_some(clipped)
}

/// The removed lens `D°(s⁻, radius) ∩ D°(s⁺, radius)` inscribed, clipped to
/// the box; `None` when it is empty or misses the box.
fn lens_polygon(
    s: [f64; 2],
    radius: f64,
    tau: f64,
    min: [f64; 2],
    max: [f64; 2],
) -> Option<Vec<[f64; 2]>> {
    let half = 0.5 * (s[1] - s[0]);
    if radius <= half * (1.0 + 1e-9) + 1e-300 {
        return None;
    }
    let h = (radius * radius - half * half).sqrt();
    let (lens_min, lens_max) = ([s[1] - radius, -h], [s[0] + radius, h]);
    if lens_max[0] < min[0] || lens_min[0] > max[0] || lens_max[1] < min[1] || lens_min[1] > max[1]
    {
        return None;
    }
    let alpha = h.atan2(half);
    let step = inscribed_step(radius, tau);
    let mut poly = Vec::new();
    let left = [s[0], 0.0];
    let angles = partition(
        -alpha,
        alpha,
        seen_angles(left, min, max, -alpha, alpha),
        step,
    );
    inscribed(left, radius, &angles, &mut poly);
    let right = [s[1], 0.0];
    let angles = partition(
        PI - alpha,
        PI + alpha,
        seen_angles(right, min, max, PI - alpha, PI + alpha),
        step,
    );
    if angles.len() > 2 {
        inscribed(right, radius, &angles[1..angles.len() - 1], &mut poly);
    }
    let clipped = clip_convex_to_box(&poly, min, max);
    (clipped.len() >= 3).then_some(clipped)
}

//! [`Region`]: a certified polygonal outer approximation of
//! `Ring(o, d_o) ∩ SR(S, d_p) ∩ H`.
//!
//! Building and querying live apart: `build.rs` turns the rings into the
//! region's boundary (cutting the window polygon of `outline.rs` by the
//! capsule and the lens), `query.rs` answers membership and hands the
//! boundary, hull and box to the distance bounds.

use std::sync::OnceLock;

use geo::MultiPolygon;

use crate::error::GeomError;
use crate::{Ring, Side, SweptRing, Tolerance};

mod build;
mod cut;
mod outline;
mod query;

/// Below `EXACT_EPS · scale` the error bound is treated as zero: regions are
/// then boxes from interval arithmetic around the exact candidate point.
const EXACT_EPS: f64 = 1e-9;
/// Inner radii below `WHOLE_RADIUS · scale` give no angular window.
const WHOLE_RADIUS: f64 = 1e-6;
/// The rounding allowances below are counted in units of f64's epsilon.
const U: f64 = f64::EPSILON;

/// The point set, as built.
#[derive(Debug, Clone)]
enum Shape {
    /// Nothing.
    Empty,
    /// A polygon (a vertex loop; it may carry zero-width bridges from
    /// Sutherland–Hodgman clipping).
    Polygon(Vec<[f64; 2]>),
    /// A polygon minus the interiors of convex, counter-clockwise polygons
    /// (the lens; the removed sets of [`Region::within_reach`]).
    Minus(Vec<[f64; 2]>, Vec<Vec<[f64; 2]>>),
}

/// How a region's polygons were obtained (for diagnostics and tests).
///
/// ```
/// use afala_geom::{Construction, Region, Ring, Side, SweptRing, Tolerance};
/// let tol = Tolerance::default();
/// let build = |eps: f64, d_p: f64| -> Result<Region, afala_geom::GeomError> {
///     Region::new(&Ring::new([0.0, 0.0], 18.0, eps)?,
///         &SweptRing::new(20.1 - eps, 20.1 + eps, d_p, eps)?, Side::Upper, tol)
/// };
/// assert_eq!(build(0.2, 15.2)?.construction(), Construction::Polygons);
/// assert_eq!(build(0.0, 15.2)?.construction(), Construction::PointBox);
/// // 18 + 1 < 20.1 − 0.2 − 0.2: the rings cannot meet.
/// assert_eq!(build(0.2, 1.0)?.construction(), Construction::Empty);
/// # Ok::<(), afala_geom::GeomError>(())
/// ```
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
    /// Whether hull and segments are those `finish` builds from the shape
    /// (false for a mirror image: the reflected ones, the same sets in
    /// another order), so that a cut that removes nothing may hand them
    /// back instead of building them again.
    canonical: bool,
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
    ///
    /// ```
    /// use afala_geom::{GeomError, Region, Ring, Side, SweptRing, Tolerance};
    /// let swept = SweptRing::new(19.9, 20.3, 15.2, 0.2)?;
    /// let off_frame = Ring::new([1.0, 0.0], 18.0, 0.2)?;
    /// assert!(matches!(
    ///     Region::new(&off_frame, &swept, Side::Upper, Tolerance::default()),
    ///     Err(GeomError::NotInFrame { .. })
    /// ));
    /// # Ok::<(), GeomError>(())
    /// ```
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
    ///
    /// ```
    /// use afala_geom::Region;
    /// let r = Region::empty();
    /// assert!(r.is_empty() && r.bounding_box().is_none() && !r.contains([0.0, 0.0]));
    /// ```
    pub fn empty() -> Self {
        Self {
            shape: Shape::Empty,
            polygons: OnceLock::new(),
            hull: Vec::new(),
            segments: Vec::new(),
            bbox: None,
            scale: 0.0,
            construction: Construction::Empty,
            canonical: true,
        }
    }
}

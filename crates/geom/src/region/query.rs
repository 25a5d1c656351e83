//! Querying a built [`Region`]: membership, and the boundary, hull and box
//! the distance bounds work from.

use geo::{BooleanOps, Coord, LineString, MultiPolygon, Polygon};

use super::{Construction, Region, Shape};
use crate::clip::{inside_convex, winding};

impl Region {
    /// True when the exact region is certainly empty.
    pub fn is_empty(&self) -> bool {
        self.segments.is_empty()
    }

    /// The outer approximation as geo polygons (built on first call, with
    /// geo's `BooleanOps` for a removed lens; the bounds do not use it).
    ///
    /// ```
    /// use afala_geom::{Region, Ring, Side, SweptRing, Tolerance};
    /// use geo::Area;
    /// let r = Region::new(&Ring::new([0.0, 0.0], 18.0, 0.2)?,
    ///     &SweptRing::new(19.9, 20.3, 15.2, 0.2)?, Side::Upper, Tolerance::default())?;
    /// // Two crossing annuli of width 0.4: a small quadrilateral-like patch.
    /// let area = r.polygons().unsigned_area();
    /// assert!(area > 0.1 && area < 1.0, "{area}");
    /// # Ok::<(), afala_geom::GeomError>(())
    /// ```
    pub fn polygons(&self) -> &MultiPolygon<f64> {
        self.polygons.get_or_init(|| match &self.shape {
            Shape::Empty => MultiPolygon(Vec::new()),
            Shape::Polygon(v) => MultiPolygon(vec![to_polygon(v)]),
            Shape::Minus(outer, holes) => holes
                .iter()
                .fold(MultiPolygon(vec![to_polygon(outer)]), |acc, hole| {
                    acc.difference(&to_polygon(hole))
                }),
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
        self.contains_off_boundary(z) || self.on_boundary(z)
    }

    /// Membership for a point known to lie off the boundary (farther than
    /// rounding from every segment), where the winding test alone decides.
    pub(crate) fn contains_off_boundary(&self, z: [f64; 2]) -> bool {
        match &self.shape {
            Shape::Empty => false,
            Shape::Polygon(v) => winding(v, z) != 0,
            Shape::Minus(outer, holes) => {
                winding(outer, z) != 0 && !holes.iter().any(|hole| inside_convex(hole, z))
            }
        }
    }

    fn on_boundary(&self, z: [f64; 2]) -> bool {
        let tol = 1e-12 * self.scale.max(1.0);
        self.segments
            .iter()
            .any(|&[p, q]| crate::bounds::point_segment_distance(z, p, q) <= tol)
    }
}

fn to_polygon(v: &[[f64; 2]]) -> Polygon<f64> {
    Polygon::new(
        LineString(v.iter().map(|p| Coord { x: p[0], y: p[1] }).collect()),
        vec![],
    )
}

#[cfg(test)]
mod tests {
    use geo::{Contains, Coord};

    use super::*;
    use crate::bounds::point_segment_distance;
    use crate::testing::configurations;

    #[test]
    fn every_exact_point_is_contained() {
        for e in configurations() {
            let r = e.region();
            let inside = e.samples(12);
            assert!(!inside.is_empty(), "{e:?}");
            for z in inside {
                assert!(r.contains(z), "{e:?}: exact point {z:?} outside");
            }
        }
    }

    /// A grid over the bounding box: what `contains` accepts lies near the
    /// exact region (points of the lens, beyond the capsule or across the
    /// axis are refused), and the winding test alone agrees off the
    /// boundary, as do geo's polygons.
    #[test]
    fn contains_refuses_what_is_far_from_the_region() {
        for e in configurations() {
            let r = e.region();
            let (min, max) = r.bounding_box().unwrap();
            let eps = e.width();
            let slack = 4.0 * eps / 400.0 + 1e-9 * r.scale();
            let polys = r.polygons();
            let n = 40;
            let (mut inside, mut outside) = (0, 0);
            for i in 0..=n {
                for j in 0..=n {
                    let z = [
                        min[0] + (max[0] - min[0]) * i as f64 / n as f64,
                        min[1] + (max[1] - min[1]) * j as f64 / n as f64,
                    ];
                    let c = r.contains(z);
                    if c {
                        inside += 1;
                        assert!(e.contains_within(z, slack), "{e:?}: {z:?} accepted");
                    } else {
                        outside += 1;
                    }
                    let clearance = r
                        .segments()
                        .iter()
                        .map(|&[p, q]| point_segment_distance(z, p, q))
                        .fold(f64::INFINITY, f64::min);
                    if clearance > 1e-6 * r.scale() {
                        assert_eq!(r.contains_off_boundary(z), c, "{e:?}: {z:?}");
                        let geo_says = polys.contains(&Coord { x: z[0], y: z[1] });
                        assert_eq!(geo_says, c, "{e:?}: geo disagrees at {z:?}");
                    }
                }
            }
            assert!(
                inside > 0 && outside > 0,
                "{e:?}: {inside} in, {outside} out"
            );
        }
    }

    #[test]
    fn accessors_describe_the_boundary() {
        for e in configurations() {
            let r = e.region();
            assert_eq!(r.vertex_count(), r.segments().len());
            let (min, max) = r.bounding_box().unwrap();
            for p in r.segments().iter().flatten() {
                assert!(p[0] >= min[0] && p[0] <= max[0] && p[1] >= min[1] && p[1] <= max[1]);
                // Boundary points count as inside.
                assert!(r.contains(*p), "{e:?}: boundary point {p:?}");
            }
            assert!(r.scale() >= e.ring.band().outer());
        }
    }

    #[test]
    fn the_empty_region_holds_nothing() {
        let r = Region::empty();
        assert!(r.is_empty());
        assert_eq!(r.construction(), Construction::Empty);
        assert!(r.hull().is_empty() && r.segments().is_empty() && r.vertex_count() == 0);
        assert!(r.bounding_box().is_none() && r.polygons().0.is_empty());
        assert!(!r.contains([0.0, 0.0]) && !r.contains_off_boundary([0.0, 0.0]));
        assert!(r.mirrored().is_empty());
    }
}

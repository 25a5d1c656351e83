//! Cutting a [`Region`] by what a measurement to another region allows:
//! [`Region::within_reach`].

use super::{Construction, Region, Shape};
use crate::clip::{HalfPlane, boundary_minus_one_more, clip_to_halfplanes};
use crate::dilation::dilation_outer;
use crate::far::near_all_inner;
use crate::margin::inflation;
use crate::planar::{bbox, disjoint};
use crate::{Reach, Tolerance};

impl Region {
    /// An outer approximation of the points x of `self` that satisfy
    /// `reach` to some point y of `from`: `{x ∈ self : ∃ y ∈ from,
    /// |x − y| ∈ band}` for [`Reach::Band`], `{x ∈ self : maxdist(x, from)
    /// ≥ D}` for [`Reach::AtLeast`] (docs/geometry.md §9).
    ///
    /// Such an x lies within `b = band.outer()` of from's hull (so inside
    /// the support half-planes of `hull ⊕ disk(b)`, which clip self's
    /// outer polygon) and is not closer than `a = reach.inner()` to every hull
    /// vertex (so outside an inner polygon of `⋂_v D°(v, a)`, removed like
    /// the lens). Arcs are polygonized to the sagitta of `tolerance` at
    /// error scale `width`. Empty when either region is.
    ///
    /// ```
    /// use afala_geom::{Band, Reach, Region, Ring, Side, SweptRing, Tolerance};
    /// let eps = 0.5;
    /// let s = SweptRing::new(20.0 - eps, 20.0 + eps, 16.0, eps)?;
    /// let w = Region::new(&Ring::new([0.0, 0.0], 12.0, eps)?, &s, Side::Upper, Tolerance::default())?;
    /// let q = Region::new(&Ring::new([0.0, 0.0], 16.0, eps)?,
    ///     &SweptRing::new(20.0 - eps, 20.0 + eps, 12.0, eps)?, Side::Upper, Tolerance::default())?;
    /// // w ≈ (7.2, 9.6) and q ≈ (12.8, 9.6) are 5.6 apart: on w's upper
    /// // side a distance of 5.6 fits, one of 25 does not.
    /// let near = w.within_reach(&q, Reach::Band(Band::around(5.6, eps)?), Tolerance::default(), eps);
    /// assert!(!near.is_empty() && near.contains([7.2, 9.6]));
    /// let far = w.within_reach(&q, Reach::AtLeast(25.0), Tolerance::default(), eps);
    /// assert!(far.is_empty());
    /// # Ok::<(), afala_geom::GeomError>(())
    /// ```
    pub fn within_reach(
        &self,
        from: &Region,
        reach: Reach,
        tolerance: Tolerance,
        width: f64,
    ) -> Region {
        match Cut::new(self, from, reach, tolerance, width) {
            Some(cut) => cut.apply(self),
            None => Region::empty(),
        }
    }

    /// `[self.within_reach(…), self.mirrored().within_reach(…)]`, bit for
    /// bit, with the dilation and the removed set built once: the mirror
    /// image has the same extent and scale, so both cuts use the same
    /// polygons (the halves of a region on both sides of line o–p).
    ///
    /// ```
    /// use afala_geom::{Band, Reach, Region, Ring, Side, SweptRing, Tolerance};
    /// let eps = 0.5;
    /// let tol = Tolerance::default();
    /// let s = SweptRing::new(20.0 - eps, 20.0 + eps, 16.0, eps)?;
    /// let w = Region::new(&Ring::new([0.0, 0.0], 12.0, eps)?, &s, Side::Upper, tol)?;
    /// let q = Region::new(&Ring::new([0.0, 0.0], 16.0, eps)?,
    ///     &SweptRing::new(20.0 - eps, 20.0 + eps, 12.0, eps)?, Side::Upper, tol)?;
    /// let reach = Reach::Band(Band::around(5.6, eps)?);
    /// let [up, down] = w.within_reach_and_mirrored(&q, reach, tol, eps);
    /// assert_eq!(up.hull(), w.within_reach(&q, reach, tol, eps).hull());
    /// // q is above: w's lower half is 19.2 from it, too far for 5.6.
    /// assert!(!up.is_empty() && down.is_empty());
    /// # Ok::<(), afala_geom::GeomError>(())
    /// ```
    pub fn within_reach_and_mirrored(
        &self,
        from: &Region,
        reach: Reach,
        tolerance: Tolerance,
        width: f64,
    ) -> [Region; 2] {
        match Cut::new(self, from, reach, tolerance, width) {
            Some(cut) => [cut.apply(self), cut.apply(&self.mirrored())],
            None => [Region::empty(), Region::empty()],
        }
    }
}

/// A region's outer polygon, the polygon a cut clips it to, and its holes.
type Parts<'r> = (&'r [[f64; 2]], Vec<[f64; 2]>, &'r [Vec<[f64; 2]>]);

/// What a cut removes from a region: outside `dilation` (when the reach
/// is bounded) and inside `near` (when not empty), built from `from` and
/// the extent of the region cut (its margin and tolerance).
struct Cut {
    dilation: Option<Vec<HalfPlane>>,
    near: Option<Vec<[f64; 2]>>,
    scale: f64,
}

impl Cut {
    /// `None` when either region is empty (so is the cut).
    fn new(
        region: &Region,
        from: &Region,
        reach: Reach,
        tolerance: Tolerance,
        width: f64,
    ) -> Option<Self> {
        let (Some((lo, hi)), Some((flo, fhi))) = (region.bbox, from.bbox) else {
            return None;
        };
        let scale = region.scale.max(from.scale).max(f64::MIN_POSITIVE);
        let tau = tolerance.sagitta(width, scale);
        let half = [lo[0], lo[1], hi[0], hi[1], flo[0], flo[1], fhi[0], fhi[1]]
            .iter()
            .fold(0.0f64, |a, v| a.max(v.abs()));
        let m = inflation(half, scale);
        Some(Self {
            dilation: reach
                .outer()
                .and_then(|b| dilation_outer(from.hull(), b, m, tau, scale)),
            near: near_all_inner(from.hull(), reach.inner(), m, tau),
            scale,
        })
    }

    /// `region` cut (a region of the extent the cut was built for).
    fn apply(&self, region: &Region) -> Region {
        if self.removes_nothing_of(region) {
            return Region {
                scale: self.scale,
                construction: Construction::Polygons,
                ..region.clone()
            };
        }
        self.rebuild(region)
    }

    /// Whether the cut leaves `region` as it is: every half-plane holds
    /// the outer polygon's box (which the clip tests first, keeping every
    /// vertex) and the removed set, if any, misses it (so it is dropped).
    /// [`Cut::rebuild`] would then build the region's boundary, hull and
    /// box again from the same polygons, as they are when the region was
    /// built from them (not mirrored). The patch makes many such cuts
    /// (docs/performance.md, "Savings with the same answers").
    fn removes_nothing_of(&self, region: &Region) -> bool {
        let (Shape::Polygon(outer) | Shape::Minus(outer, _)) = &region.shape else {
            return false;
        };
        if !region.canonical || outer.len() < 3 {
            return false;
        }
        let (lo, hi) = bbox(outer.iter());
        let corners = [lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]];
        self.dilation.as_ref().is_none_or(|planes| {
            planes.iter().all(|&(u, h)| {
                corners
                    .iter()
                    .all(|p| h - (u[0] * p[0] + u[1] * p[1]) >= 0.0)
            })
        }) && self
            .near
            .as_ref()
            .is_none_or(|near| disjoint(bbox(near.iter()), (lo, hi)))
    }

    /// `region` cut, built from its polygons: from the region's own
    /// boundary where the cut only adds a hole ([`Cut::one_more_hole`]),
    /// else from scratch.
    fn rebuild(&self, region: &Region) -> Region {
        self.one_more_hole(region)
            .unwrap_or_else(|| self.rebuilt_whole(region))
    }

    /// The region's outer polygon, that polygon clipped by the dilation,
    /// and the region's holes.
    fn parts<'r>(&self, region: &'r Region) -> Option<Parts<'r>> {
        let (before, holes): (&[[f64; 2]], &[Vec<[f64; 2]>]) = match &region.shape {
            Shape::Empty => return None,
            Shape::Polygon(v) => (v, &[]),
            Shape::Minus(outer, holes) => (outer, holes),
        };
        let outer = match &self.dilation {
            Some(dilation) => clip_to_halfplanes(before, dilation),
            None => before.to_vec(),
        };
        Some((before, outer, holes))
    }

    /// [`Cut::rebuilt_whole`] of `region`, bit for bit, when the outer
    /// polygon comes out of the clip unchanged, the region's boundary is
    /// the one `finish` built from its shape and every hole of it stays:
    /// its boundary cut by the new hole (`boundary_minus_one_more`).
    /// Most cuts of the patch are "at least D" cuts, which add a hole and
    /// leave the outer polygon as it is. `None` otherwise.
    fn one_more_hole(&self, region: &Region) -> Option<Region> {
        if !region.canonical {
            return None;
        }
        let (before, outer, holes) = self.parts(region)?;
        let same = outer.len() == before.len()
            && outer
                .iter()
                .zip(before)
                .all(|(a, b)| a[0].to_bits() == b[0].to_bits() && a[1].to_bits() == b[1].to_bits());
        if !same || outer.len() < 3 {
            return None;
        }
        let reach = bbox(outer.iter());
        let meets = |h: &Vec<[f64; 2]>| !disjoint(bbox(h.iter()), reach);
        if !holes.iter().all(meets) {
            return None;
        }
        let hole = self.near.as_ref().filter(|h| meets(h));
        let segments = match hole {
            Some(h) => boundary_minus_one_more(&outer, holes, &region.segments, h),
            None => region.segments.clone(),
        };
        let mut holes = holes.to_vec();
        holes.extend(hole.cloned());
        let shape = if holes.is_empty() {
            Shape::Polygon(outer)
        } else {
            Shape::Minus(outer, holes)
        };
        Some(Region::finish(
            shape,
            segments,
            self.scale,
            Construction::Polygons,
        ))
    }

    /// `region` cut, its boundary computed from its polygons.
    fn rebuilt_whole(&self, region: &Region) -> Region {
        let Some((_, outer, holes)) = self.parts(region) else {
            return Region::empty();
        };
        if outer.len() < 3 {
            return Region::empty();
        }
        let mut holes = holes.to_vec();
        if let Some(near) = &self.near {
            holes.push(near.clone());
        }
        // A hole whose box misses the outer polygon's removes nothing of
        // it: dropping it leaves the same point set, and keeps the
        // boundary computation (every outer edge against every hole) short
        // when a region is cut many times (the patch, docs/geometry.md §10).
        let reach = bbox(outer.iter());
        holes.retain(|h| !disjoint(bbox(h.iter()), reach));
        if holes.is_empty() {
            Region::from_shape(Shape::Polygon(outer), self.scale, Construction::Polygons)
        } else {
            Region::from_differences(outer, holes, self.scale)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Band;
    use crate::testing::{configurations, uniform};

    fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
        (a[0] - b[0]).hypot(a[1] - b[1])
    }

    /// Every sampled exact point x of one region that has a sampled exact
    /// point y of another at a distance the constraint admits stays in the
    /// cut, for bands around |x − y| and for "at least" bounds up to
    /// maxdist(x, samples); and the cut does remove points.
    #[test]
    fn the_cut_holds_every_feasible_point() {
        let all = configurations();
        let mut next = uniform(77);
        let (mut kept, mut removed) = (0, 0);
        let tol = Tolerance::default();
        for (k, a) in all.iter().enumerate() {
            let b = &all[(k + 3) % all.len()];
            let (ra, rb) = (a.region(), b.region());
            let (xs, ys) = (a.samples(6), b.samples(6));
            for x in xs.iter().take(12) {
                let y = ys[(next() * ys.len() as f64) as usize % ys.len()];
                let d = dist(*x, y);
                let width = 0.01 + 2.0 * next();
                let lo = (d - width * next()).max(0.0);
                let band = Band::between(lo, d + width * next()).unwrap();
                let cut = ra.within_reach(&rb, Reach::Band(band), tol, a.width());
                assert!(
                    cut.contains(*x),
                    "{a:?} / {b:?}: {x:?} at {d} from {y:?} lost"
                );
                let far = ys.iter().map(|y| dist(*x, *y)).fold(0.0, f64::max);
                let at_least = far * (1.0 - 0.05 * next());
                let cut = ra.within_reach(&rb, Reach::AtLeast(at_least), tol, a.width());
                assert!(cut.contains(*x), "{a:?} / {b:?}: {x:?} ≥ {at_least} lost");
                // A band clear of every sampled distance removes x when the
                // band is far from all of b.
                let near = ys
                    .iter()
                    .map(|y| dist(*x, *y))
                    .fold(f64::INFINITY, f64::min);
                let tight = Band::around(0.5 * near, 0.01 * near).unwrap();
                if ra
                    .within_reach(&rb, Reach::Band(tight), tol, a.width())
                    .contains(*x)
                {
                    kept += 1;
                } else {
                    removed += 1;
                }
            }
        }
        assert!(removed > 20, "the cut removed only {removed} (kept {kept})");
    }

    /// Cutting a region and its mirror image at once gives the two cuts
    /// made one by one, bit for bit.
    #[test]
    fn the_pair_is_the_two_cuts() {
        let all = configurations();
        let tol = Tolerance::default();
        for (k, a) in all.iter().enumerate() {
            let b = &all[(k + 5) % all.len()];
            let (ra, rb) = (a.region(), b.region());
            let d = 0.5 * (rb.hull()[0][0] - ra.hull()[0][0]).hypot(rb.hull()[0][1]);
            for reach in [
                Reach::Band(Band::around(d.abs(), a.width()).unwrap()),
                Reach::AtLeast(d.abs()),
            ] {
                let [up, down] = ra.within_reach_and_mirrored(&rb, reach, tol, a.width());
                let one = ra.within_reach(&rb, reach, tol, a.width());
                let other = ra.mirrored().within_reach(&rb, reach, tol, a.width());
                assert_eq!(up.hull(), one.hull());
                assert_eq!(down.hull(), other.hull());
                assert_eq!(up.segments(), one.segments());
                assert_eq!(down.segments(), other.segments());
            }
        }
    }

    /// A cut that removes nothing hands back the region as rebuilding it
    /// would (boundary, hull, box and scale, bit for bit), and such cuts
    /// and real ones both occur.
    #[test]
    fn a_cut_that_removes_nothing_is_the_rebuilt_region() {
        let all = configurations();
        let tol = Tolerance::default();
        let (mut kept, mut cut) = (0, 0);
        for (k, a) in all.iter().enumerate() {
            let b = &all[(k + 3) % all.len()];
            let (ra, rb) = (a.region(), b.region());
            let near = rb.within_reach(&ra, Reach::AtLeast(0.0), tol, b.width());
            for (h, g) in [(&ra, &rb), (&ra, &near), (&ra.mirrored(), &rb)] {
                let d = crate::DistanceBounds::between(h, g).unwrap();
                for reach in [
                    Reach::Band(Band::between(0.0, 2.0 * d.max + 1.0).unwrap()),
                    Reach::Band(Band::between(0.5 * d.min, 0.5 * (d.min + d.max) + 0.1).unwrap()),
                    Reach::AtLeast(0.5 * (d.min + d.max)),
                    Reach::AtLeast(0.0),
                ] {
                    let Some(c) = Cut::new(h, g, reach, tol, a.width()) else {
                        continue;
                    };
                    let (fast, slow) = (c.apply(h), c.rebuild(h));
                    assert_eq!(fast.segments(), slow.segments());
                    assert_eq!(fast.hull(), slow.hull());
                    assert_eq!(fast.bounding_box(), slow.bounding_box());
                    assert_eq!(fast.scale().to_bits(), slow.scale().to_bits());
                    if c.removes_nothing_of(h) {
                        kept += 1;
                    } else {
                        cut += 1;
                    }
                }
            }
        }
        assert!(kept > 20 && cut > 20, "{kept} kept, {cut} cut");
    }

    /// Chains of cuts, "at least D" ones (a hole more, the outer polygon
    /// as it is) among bands: where a cut only adds a hole, the boundary
    /// built from the region's own is the one built from scratch, bit for
    /// bit, and that happens often.
    #[test]
    fn one_more_hole_is_the_cut_from_scratch() {
        let all = configurations();
        let tol = Tolerance::default();
        let (mut incremental, mut total) = (0, 0);
        for (k, a) in all.iter().enumerate() {
            let mut h = a.region();
            for step in 1..6 {
                let g = all[(k + step) % all.len()].region();
                let Some(d) = crate::DistanceBounds::between(&h, &g) else {
                    break;
                };
                let reach = if step % 3 == 0 {
                    Reach::Band(Band::between(d.min, 0.5 * (d.min + d.max) + 0.1).unwrap())
                } else {
                    Reach::AtLeast(d.min + (0.3 + 0.1 * step as f64) * (d.max - d.min))
                };
                let Some(c) = Cut::new(&h, &g, reach, tol, a.width()) else {
                    break;
                };
                let slow = c.rebuilt_whole(&h);
                total += 1;
                if let Some(fast) = c.one_more_hole(&h) {
                    incremental += 1;
                    assert_eq!(fast.segments(), slow.segments());
                    assert_eq!(fast.hull(), slow.hull());
                    assert_eq!(fast.bounding_box(), slow.bounding_box());
                    assert_eq!(fast.scale().to_bits(), slow.scale().to_bits());
                    assert_eq!(fast.is_empty(), slow.is_empty());
                }
                if slow.is_empty() {
                    break;
                }
                h = slow;
            }
        }
        assert!(
            incremental > 20 && incremental < total,
            "{incremental} of {total}"
        );
    }

    #[test]
    fn empty_inputs_give_empty_cuts() {
        let r = configurations()[0].region();
        let any = Reach::AtLeast(0.0);
        let tol = Tolerance::default();
        assert!(r.within_reach(&Region::empty(), any, tol, 0.2).is_empty());
        assert!(Region::empty().within_reach(&r, any, tol, 0.2).is_empty());
        // Nothing required: the region itself (its boundary, bit for bit).
        let same = r.within_reach(&r, any, tol, 0.2);
        assert_eq!(same.hull(), r.hull());
    }
}

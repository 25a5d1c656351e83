//! Clipping a convex polygon to an axis-aligned box (Sutherland–Hodgman,
//! exact for a convex subject). Used to cut the capsule and lens polygons
//! down to the window the region lies in, so the boolean operations see few
//! vertices and a small extent (hence a fine snapping grid).

use crate::planar::{Aabb, bbox, cross, disjoint, segment_box};

/// `poly` ∩ box, for a convex `poly` given as its vertex loop (not closed).
pub(crate) fn clip_convex_to_box(poly: &[[f64; 2]], min: [f64; 2], max: [f64; 2]) -> Vec<[f64; 2]> {
    let mut cur: Vec<[f64; 2]> = poly.to_vec();
    // (axis, bound, keep when coordinate >= bound?)
    for (axis, bound, keep_greater) in [
        (0usize, min[0], true),
        (0, max[0], false),
        (1, min[1], true),
        (1, max[1], false),
    ] {
        if cur.is_empty() {
            break;
        }
        let inside = |p: &[f64; 2]| {
            if keep_greater {
                p[axis] >= bound
            } else {
                p[axis] <= bound
            }
        };
        let mut next = Vec::with_capacity(cur.len() + 4);
        for k in 0..cur.len() {
            let a = cur[k];
            let b = cur[(k + 1) % cur.len()];
            let (ia, ib) = (inside(&a), inside(&b));
            if ia {
                next.push(a);
            }
            if ia != ib {
                let t = (bound - a[axis]) / (b[axis] - a[axis]);
                let mut p = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
                p[axis] = bound;
                next.push(p);
            }
        }
        cur = next;
    }
    cur
}

/// `subject` ∩ `clip` for any simple `subject` and a convex,
/// counter-clockwise `clip` (Sutherland–Hodgman). When the intersection has
/// several parts, the output joins them by zero-width edges running along
/// the clip boundary: the point set enclosed is still exactly the
/// intersection, and the extra edges only add boundary points that are
/// limits of it (harmless for maxima; never larger than the truth for minima).
pub(crate) fn clip_to_convex(subject: &[[f64; 2]], clip: &[[f64; 2]]) -> Vec<[f64; 2]> {
    clip_by(
        subject,
        (0..clip.len()).filter_map(|k| {
            let a = clip[k];
            let b = clip[(k + 1) % clip.len()];
            let e = [b[0] - a[0], b[1] - a[1]];
            (e != [0.0, 0.0])
                .then_some(move |p: &[f64; 2]| e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0]))
        }),
    )
}

/// A closed half-plane `{x : u·x ≤ h}` as `(u, h)`.
pub(crate) type HalfPlane = ([f64; 2], f64);

/// `subject` ∩ every half-plane of `planes` (Sutherland–Hodgman, as
/// [`clip_to_convex`]). Clipping by the half-planes themselves, rather than
/// by the edges of a polygon built from their meets, keeps each cut exactly
/// where its plane is: the edge between two meets a few ulps apart can
/// point anywhere (fuzz finding 10).
pub(crate) fn clip_to_halfplanes(subject: &[[f64; 2]], planes: &[HalfPlane]) -> Vec<[f64; 2]> {
    clip_by(
        subject,
        planes
            .iter()
            .map(|&(u, h)| move |p: &[f64; 2]| h - (u[0] * p[0] + u[1] * p[1])),
    )
}

/// `subject` cut by each `side` in turn, keeping the points where it is
/// ≥ 0 (each side affine, so the crossing is found by interpolation).
fn clip_by<F: Fn(&[f64; 2]) -> f64>(
    subject: &[[f64; 2]],
    sides_of: impl IntoIterator<Item = F>,
) -> Vec<[f64; 2]> {
    let mut cur: Vec<[f64; 2]> = subject.to_vec();
    let mut next = Vec::with_capacity(subject.len() + 8);
    let (lo, hi) = bbox(subject);
    let corners = [lo, [hi[0], lo[1]], hi, [lo[0], hi[1]]];
    let mut sides = Vec::with_capacity(subject.len() + 8);
    for side in sides_of {
        if cur.is_empty() {
            break;
        }
        // Most capsule edges are far from the subject: skip those whose
        // half-plane holds the subject's bounding box (four points) or
        // every current vertex (then it holds the subject).
        if corners.iter().all(|p| side(p) >= 0.0) {
            continue;
        }
        sides.clear();
        sides.extend(cur.iter().map(&side));
        if sides.iter().all(|&v| v >= 0.0) {
            continue;
        }
        next.clear();
        for j in 0..cur.len() {
            let j1 = if j + 1 == cur.len() { 0 } else { j + 1 };
            let (p, q) = (cur[j], cur[j1]);
            let (sp, sq) = (sides[j], sides[j1]);
            if sp >= 0.0 {
                next.push(p);
            }
            if (sp >= 0.0) != (sq >= 0.0) {
                let t = sp / (sp - sq);
                next.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
            }
        }
        std::mem::swap(&mut cur, &mut next);
    }
    cur
}

/// True when `z` is strictly inside the convex, counter-clockwise `k`.
pub(crate) fn inside_convex(k: &[[f64; 2]], z: [f64; 2]) -> bool {
    (0..k.len()).all(|j| cross(k[j], k[(j + 1) % k.len()], z) > 0.0)
}

/// Winding number of the closed polygon `poly` around `z` (nonzero:
/// inside). Zero-width bridges (an edge and its reverse) cancel, so the
/// Sutherland–Hodgman outputs are handled.
pub(crate) fn winding(poly: &[[f64; 2]], z: [f64; 2]) -> i32 {
    let mut w = 0;
    for j in 0..poly.len() {
        let (a, b) = (poly[j], poly[(j + 1) % poly.len()]);
        if a[1] <= z[1] {
            if b[1] > z[1] && cross(a, b, z) > 0.0 {
                w += 1;
            }
        } else if b[1] <= z[1] && cross(a, b, z) < 0.0 {
            w -= 1;
        }
    }
    w
}

/// The parts of segment p–q outside the interior of the convex,
/// counter-clockwise `k` (Cyrus–Beck): none, one or two segments. Points
/// on k's boundary count as outside (k is an open removed set).
pub(crate) fn segment_outside_convex(
    p: [f64; 2],
    q: [f64; 2],
    k: &[[f64; 2]],
    out: &mut Vec<[[f64; 2]; 2]>,
) {
    let d = [q[0] - p[0], q[1] - p[1]];
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for j in 0..k.len() {
        let (a, b) = (k[j], k[(j + 1) % k.len()]);
        let e = [b[0] - a[0], b[1] - a[1]];
        let f0 = e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0]);
        let fd = e[0] * d[1] - e[1] * d[0];
        if fd == 0.0 {
            if f0 <= 0.0 {
                // Parallel and on or outside this edge: no interior point.
                out.push([p, q]);
                return;
            }
        } else {
            let t = -f0 / fd;
            if fd > 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
        if t0 >= t1 {
            out.push([p, q]);
            return;
        }
    }
    let at = |t: f64| [p[0] + t * d[0], p[1] + t * d[1]];
    if t0 > 0.0 {
        out.push([p, at(t0)]);
    }
    if t1 < 1.0 {
        out.push([at(t1), q]);
    }
}

/// The parts of segment a–b inside (or on) the polygon `poly`: the segment
/// is split where it crosses poly's edges and each piece kept when its
/// midpoint is inside. `boxes[j]` is the bounding box of poly's edge j
/// (edges whose box misses the segment's cannot cross it).
pub(crate) fn segment_inside_polygon(
    a: [f64; 2],
    b: [f64; 2],
    poly: &[[f64; 2]],
    boxes: &[Aabb],
    ts: &mut Vec<f64>,
    out: &mut Vec<[[f64; 2]; 2]>,
) {
    let d = [b[0] - a[0], b[1] - a[1]];
    let own = segment_box(a, b);
    ts.clear();
    ts.extend([0.0, 1.0]);
    for (j, edge) in boxes.iter().enumerate() {
        if disjoint(*edge, own) {
            continue;
        }
        let (p, q) = (poly[j], poly[(j + 1) % poly.len()]);
        let e = [q[0] - p[0], q[1] - p[1]];
        let den = d[0] * e[1] - d[1] * e[0];
        if den == 0.0 {
            continue;
        }
        let w = [p[0] - a[0], p[1] - a[1]];
        let t = (w[0] * e[1] - w[1] * e[0]) / den;
        let u = (w[0] * d[1] - w[1] * d[0]) / den;
        if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
            ts.push(t);
        }
    }
    ts.sort_unstable_by(f64::total_cmp);
    let at = |t: f64| [a[0] + t * d[0], a[1] + t * d[1]];
    for w in ts.windows(2) {
        if w[1] > w[0] && winding(poly, at(0.5 * (w[0] + w[1]))) != 0 {
            out.push([at(w[0]), at(w[1])]);
        }
    }
}

/// The boundary of `outer` minus the interiors of the convex,
/// counter-clockwise `holes`, as segments, without building the
/// difference: the parts of outer's edges outside every hole, and the
/// parts of each hole's edges inside (or on) outer and outside every other
/// hole. The difference's boundary lies in their union, so their endpoints
/// hold its vertices (its hull) and the segments its boundary (its least
/// distances).
pub(crate) fn boundary_minus_convex(
    outer: &[[f64; 2]],
    holes: &[Vec<[f64; 2]>],
) -> Vec<[[f64; 2]; 2]> {
    let mut cutter = Holes::new(holes);
    let mut segments = Vec::with_capacity(outer.len() + 8);
    for k in 0..outer.len() {
        let (p, q) = (outer[k], outer[(k + 1) % outer.len()]);
        if p != q {
            cutter.outside_all(p, q, usize::MAX, &mut segments);
        }
    }
    let mut inner = Inside::new(outer);
    for (h, hole) in holes.iter().enumerate() {
        inner.hole_edges(hole, h, &mut cutter, &mut segments);
    }
    segments.retain(|[p, q]| p != q);
    segments
}

/// [`boundary_minus_convex`] of `outer` and `holes` followed by `hole`,
/// from `before`, the boundary of `outer` and `holes` alone (as
/// [`boundary_minus_convex`] gave it): the same segments in the same
/// order, bit for bit. The full computation cuts every piece by the holes
/// in their order, so by the new hole last: cutting each segment of
/// `before` by it does the same operations (the degenerate pieces
/// `before` no longer holds give no segment either way); the new hole's
/// own edges come last, as there.
pub(crate) fn boundary_minus_one_more(
    outer: &[[f64; 2]],
    holes: &[Vec<[f64; 2]>],
    before: &[[[f64; 2]; 2]],
    hole: &[[f64; 2]],
) -> Vec<[[f64; 2]; 2]> {
    let mut last = Holes::new(std::slice::from_ref(&hole));
    let mut segments = Vec::with_capacity(before.len() + 8);
    for &[p, q] in before {
        last.outside_all(p, q, usize::MAX, &mut segments);
    }
    let mut cutter = Holes::new(holes);
    Inside::new(outer).hole_edges(hole, usize::MAX, &mut cutter, &mut segments);
    segments.retain(|[p, q]| p != q);
    segments
}

/// Convex holes with their boxes, and two work lists reused across
/// segments: [`Holes::outside_all`] runs once per edge of every polygon,
/// and the patch cuts regions tens of thousands of times.
struct Holes<'h, H> {
    holes: &'h [H],
    boxes: Vec<Aabb>,
    pieces: Vec<[[f64; 2]; 2]>,
    next: Vec<[[f64; 2]; 2]>,
}

impl<'h, H: AsRef<[[f64; 2]]>> Holes<'h, H> {
    fn new(holes: &'h [H]) -> Self {
        Self {
            holes,
            boxes: holes.iter().map(|h| bbox(h.as_ref())).collect(),
            pieces: Vec::with_capacity(8),
            next: Vec::with_capacity(8),
        }
    }

    /// The pieces of segment p–q outside every hole but `skip`, cut by
    /// the holes in their order, appended to `out`.
    fn outside_all(&mut self, p: [f64; 2], q: [f64; 2], skip: usize, out: &mut Vec<[[f64; 2]; 2]>) {
        let (pieces, next) = (&mut self.pieces, &mut self.next);
        pieces.clear();
        pieces.push([p, q]);
        for (k, hole) in self.holes.iter().enumerate() {
            if k == skip || pieces.is_empty() {
                continue;
            }
            next.clear();
            for &[a, b] in pieces.iter() {
                // A piece whose box misses the hole's box lies wholly outside it.
                if disjoint(segment_box(a, b), self.boxes[k]) {
                    next.push([a, b]);
                } else if a != b {
                    segment_outside_convex(a, b, hole.as_ref(), next);
                }
            }
            std::mem::swap(pieces, next);
        }
        out.extend_from_slice(pieces);
    }
}

/// The outer polygon of a difference, with the boxes of the whole and of
/// its edges, and work lists reused across the holes.
struct Inside<'o> {
    outer: &'o [[f64; 2]],
    outer_box: Aabb,
    boxes: Vec<Aabb>,
    scratch: Vec<f64>,
    inside: Vec<[[f64; 2]; 2]>,
}

impl<'o> Inside<'o> {
    fn new(outer: &'o [[f64; 2]]) -> Self {
        Self {
            outer,
            outer_box: bbox(outer),
            boxes: edge_boxes(outer),
            scratch: Vec::with_capacity(8),
            inside: Vec::new(),
        }
    }

    /// The parts of `hole`'s edges inside (or on) the outer polygon and
    /// outside every hole of `cutter` but `skip` (its own index there).
    fn hole_edges<H: AsRef<[[f64; 2]]>>(
        &mut self,
        hole: &[[f64; 2]],
        skip: usize,
        cutter: &mut Holes<'_, H>,
        out: &mut Vec<[[f64; 2]; 2]>,
    ) {
        for k in 0..hole.len() {
            let (a, b) = (hole[k], hole[(k + 1) % hole.len()]);
            if a == b || disjoint(segment_box(a, b), self.outer_box) {
                continue;
            }
            self.inside.clear();
            segment_inside_polygon(
                a,
                b,
                self.outer,
                &self.boxes,
                &mut self.scratch,
                &mut self.inside,
            );
            for &[c, d] in &self.inside {
                cutter.outside_all(c, d, skip, out);
            }
        }
    }
}

/// Bounding boxes of a closed polygon's edges.
pub(crate) fn edge_boxes(poly: &[[f64; 2]]) -> Vec<Aabb> {
    (0..poly.len())
        .map(|j| segment_box(poly[j], poly[(j + 1) % poly.len()]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Signed area of a vertex loop.
    fn area(v: &[[f64; 2]]) -> f64 {
        (0..v.len())
            .map(|k| {
                let (a, b) = (v[k], v[(k + 1) % v.len()]);
                a[0] * b[1] - a[1] * b[0]
            })
            .sum::<f64>()
            / 2.0
    }

    #[test]
    fn clips_square_corner() {
        let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]];
        let out = clip_convex_to_box(&sq, [1.0, 1.0], [3.0, 3.0]);
        let a = area(&out);
        assert!((a.abs() - 1.0).abs() < 1e-12);
        assert!(clip_convex_to_box(&sq, [5.0, 5.0], [6.0, 6.0]).is_empty());
    }

    #[test]
    fn clips_concave_subject_by_triangle() {
        // An L shape clipped by a large triangle keeps its area.
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        let tri = [[-1.0, -1.0], [10.0, -1.0], [-1.0, 10.0]];
        let out = clip_to_convex(&l, &tri);
        let a = area(&out);
        assert!((a - 3.0).abs() < 1e-12);
        // Cut by the half-plane x + y ≤ 2 (as a big triangle): area 2 − 0.
        let cut = [[-10.0, -10.0], [22.0, -10.0], [-10.0, 22.0]];
        let out = clip_to_convex(&l, &cut);
        let a = area(&out);
        assert!((a - 3.0).abs() < 1e-12);
    }
}

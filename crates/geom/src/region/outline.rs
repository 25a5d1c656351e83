//! The three polygons a region is cut from, each an outer (or, for the
//! removed lens, inner) approximation of its exact set: the annular window,
//! the capsule `Capsule(S, b⁺)` and the lens `D°(s⁻, b⁻) ∩ D°(s⁺, b⁻)`.

use std::f64::consts::{FRAC_PI_2, PI};

use super::{U, WHOLE_RADIUS};
use crate::arc::{
    circumscribed, circumscribed_step, inscribed, inscribed_step, partition, partition_with,
    seen_angles,
};
use crate::clip::clip_convex_to_box;
use crate::planar::{Aabb, bbox, disjoint};
use crate::window::{Window, angular_window};

/// Half the larger side of the exact window's bounding box.
pub(super) fn estimate_half_extent(a: [f64; 2], window: Window) -> f64 {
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
    let (min, max) = bbox(&pts);
    0.5 * (max[0] - min[0]).max(max[1] - min[1])
}

/// The annular sector (or half disk) containing the region grown by `m`:
/// radii `[a⁻ − m, a⁺ + m]`, angles widened by `asin(m / a⁻)`.
pub(super) fn window_polygon(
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

/// The capsule `Capsule(S, radius)` circumscribed, clipped to `frame`;
/// `None` when the frame lies inside the capsule (no cut needed).
pub(super) fn capsule_polygon(
    s: [f64; 2],
    radius: f64,
    tau: f64,
    frame: Aabb,
) -> Option<Vec<[f64; 2]>> {
    let (min, max) = frame;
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
    let (left, right) = ([s[0], 0.0], [s[1], 0.0]);
    let mut poly = Vec::new();
    let angles = arc_angles(right, -FRAC_PI_2, FRAC_PI_2, step, frame);
    circumscribed(right, radius, &angles, &mut poly);
    let angles = arc_angles(left, FRAC_PI_2, 3.0 * FRAC_PI_2, step, frame);
    circumscribed(left, radius, &angles, &mut poly);
    let clipped = clip_convex_to_box(&poly, min, max);
    // An empty cut would mean the capsule misses the window, which the
    // window test excludes; keeping the window alone is the sound choice.
    (clipped.len() >= 3).then_some(clipped)
}

/// The removed lens `D°(s⁻, radius) ∩ D°(s⁺, radius)` inscribed, clipped to
/// `frame`; `None` when it is empty or misses the frame.
pub(super) fn lens_polygon(
    s: [f64; 2],
    radius: f64,
    tau: f64,
    frame: Aabb,
) -> Option<Vec<[f64; 2]>> {
    let half = 0.5 * (s[1] - s[0]);
    if radius <= half * (1.0 + 1e-9) + 1e-300 {
        return None;
    }
    let h = (radius * radius - half * half).sqrt();
    if disjoint(([s[1] - radius, -h], [s[0] + radius, h]), frame) {
        return None;
    }
    let alpha = h.atan2(half);
    let step = inscribed_step(radius, tau);
    let (left, right) = ([s[0], 0.0], [s[1], 0.0]);
    let mut poly = Vec::new();
    let angles = arc_angles(left, -alpha, alpha, step, frame);
    inscribed(left, radius, &angles, &mut poly);
    let angles = arc_angles(right, PI - alpha, PI + alpha, step, frame);
    // The arcs meet at the lens's two corners, which the first arc holds.
    if angles.len() > 2 {
        inscribed(right, radius, &angles[1..angles.len() - 1], &mut poly);
    }
    let clipped = clip_convex_to_box(&poly, frame.0, frame.1);
    (clipped.len() >= 3).then_some(clipped)
}

/// The angles of an arc around `centre` from `from` to `to`: pieces of at
/// most `step` where the arc can be seen from `frame`, coarse elsewhere.
fn arc_angles(centre: [f64; 2], from: f64, to: f64, step: f64, frame: Aabb) -> Vec<f64> {
    partition(
        from,
        to,
        seen_angles(centre, frame.0, frame.1, from, to),
        step,
    )
}

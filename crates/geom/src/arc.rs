//! Polygonal replacements for circular arcs: circumscribed polylines for
//! outer boundaries (they contain the disk sector) and inscribed polylines
//! for removed disks (they lie inside it). Resolution is adaptive: fine
//! pieces only over the angles where the region of interest is, coarse
//! elsewhere. Both constructions are sound at any resolution; only their
//! tightness depends on it.

use std::f64::consts::FRAC_PI_2;

/// Coarsest piece: a circumscribed vertex then lies at R / cos(π/8) ≈ 1.08 R.
const COARSE: f64 = FRAC_PI_2 / 2.0;
/// Most pieces in one span. Degenerate windows (a base barely longer than
/// ε makes a region a whole half-annulus) would otherwise ask for
/// thousands; coarser pieces stay sound and only loosen the bounds there.
const MAX_PIECES: f64 = 256.0;

/// Largest piece angle whose circumscribed polygon strays at most `tau`
/// outside a circle of radius `r`: `r (1/cos(Δ/2) − 1) ≤ τ`.
pub(crate) fn circumscribed_step(r: f64, tau: f64) -> f64 {
    if r <= 0.0 {
        return COARSE;
    }
    (2.0 * (r / (r + tau)).acos()).clamp(1e-9, COARSE)
}

/// Largest piece angle whose inscribed chord has sagitta at most `tau` on a
/// circle of radius `r`: `r (1 − cos(Δ/2)) ≤ τ`.
pub(crate) fn inscribed_step(r: f64, tau: f64) -> f64 {
    if r <= tau {
        return COARSE;
    }
    (2.0 * (1.0 - tau / r).acos()).clamp(1e-9, COARSE)
}

/// Angles `from = φ₀ < … < φ_k = to`: gaps at most `fine_step` inside
/// `fine` (all of `[from, to]` when `None`), at most the coarse step outside.
pub(crate) fn partition(from: f64, to: f64, fine: Option<(f64, f64)>, fine_step: f64) -> Vec<f64> {
    partition_with(from, to, fine, fine_step, COARSE)
}

/// [`partition`] with gaps at most `other_step` outside `fine`.
pub(crate) fn partition_with(
    from: f64,
    to: f64,
    fine: Option<(f64, f64)>,
    fine_step: f64,
    other_step: f64,
) -> Vec<f64> {
    let other_step = other_step.clamp(fine_step, COARSE);
    let pieces =
        |lo: f64, hi: f64, step: f64| ((hi - lo) / step).ceil().clamp(1.0, MAX_PIECES) as usize;
    let mut out = Vec::with_capacity(
        match fine {
            None => pieces(from, to, fine_step),
            Some((lo, hi)) => pieces(lo.clamp(from, to), hi.clamp(from, to), fine_step) + 8,
        } + 1,
    );
    out.push(from);
    let push_span = |lo: f64, hi: f64, step: f64, out: &mut Vec<f64>| {
        if hi <= lo {
            return;
        }
        let n = ((hi - lo) / step).ceil().clamp(1.0, MAX_PIECES) as usize;
        for k in 1..=n {
            out.push(if k == n {
                hi
            } else {
                lo + (hi - lo) * k as f64 / n as f64
            });
        }
    };
    match fine {
        None => push_span(from, to, fine_step, &mut out),
        Some((lo, hi)) => {
            let lo = lo.clamp(from, to);
            let hi = hi.clamp(from, to);
            if hi <= lo {
                push_span(from, to, other_step, &mut out);
            } else {
                push_span(from, lo, other_step, &mut out);
                push_span(lo, hi, fine_step, &mut out);
                push_span(hi, to, other_step, &mut out);
            }
        }
    }
    out
}

fn at(c: [f64; 2], r: f64, phi: f64) -> [f64; 2] {
    let (s, co) = phi.sin_cos();
    [c[0] + r * co, c[1] + r * s]
}

/// Circumscribed polyline over the tangent points `angles`: starts and ends
/// on the circle (at the first and last tangent points) and puts one vertex
/// where consecutive tangent lines meet. Inside each wedge between
/// consecutive tangent points it lies outside the circle, so the polygon it
/// bounds with the centre contains the disk sector.
pub(crate) fn circumscribed(c: [f64; 2], r: f64, angles: &[f64], out: &mut Vec<[f64; 2]>) {
    let Some((&first, rest)) = angles.split_first() else {
        return;
    };
    out.reserve(angles.len() + 1);
    out.push(at(c, r, first));
    let mut prev = first;
    for &phi in rest {
        let half = 0.5 * (phi - prev);
        out.push(at(c, r / half.cos(), prev + half));
        prev = phi;
    }
    out.push(at(c, r, prev));
}

/// Inscribed polyline: one vertex on the circle at every angle.
pub(crate) fn inscribed(c: [f64; 2], r: f64, angles: &[f64], out: &mut Vec<[f64; 2]>) {
    out.extend(angles.iter().map(|&phi| at(c, r, phi)));
}

/// The angles under which the box `[min, max]` is seen from `c`, in the
/// branch of `[from, to]` they overlap; `None` when `c` is in or next to the
/// box, in which case every angle matters.
pub(crate) fn seen_angles(
    c: [f64; 2],
    min: [f64; 2],
    max: [f64; 2],
    from: f64,
    to: f64,
) -> Option<(f64, f64)> {
    let pad = 1e-9 * (max[0] - min[0]).max(max[1] - min[1]).max(1e-300);
    if c[0] >= min[0] - pad && c[0] <= max[0] + pad && c[1] >= min[1] - pad && c[1] <= max[1] + pad
    {
        return None;
    }
    let centre = [
        0.5 * (min[0] + max[0]) - c[0],
        0.5 * (min[1] + max[1]) - c[1],
    ];
    let reference = centre[1].atan2(centre[0]);
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for corner in [
        [min[0], min[1]],
        [max[0], min[1]],
        [max[0], max[1]],
        [min[0], max[1]],
    ] {
        let a = (corner[1] - c[1]).atan2(corner[0] - c[0]);
        let mut d = a - reference;
        while d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        }
        while d < -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        lo = lo.min(reference + d);
        hi = hi.max(reference + d);
    }
    // Widen a hair: the corners' angles carry rounding error.
    lo -= 1e-9;
    hi += 1e-9;
    for shift in [-1.0, 0.0, 1.0, -2.0, 2.0] {
        let (l, h) = (
            lo + shift * std::f64::consts::TAU,
            hi + shift * std::f64::consts::TAU,
        );
        if h >= from && l <= to {
            return Some((l, h));
        }
    }
    Some((from, from))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circumscribed_contains_circle_points() {
        let c = [1.0, -2.0];
        let r = 7.0;
        let angles = partition(-1.0, 2.0, Some((0.0, 0.5)), circumscribed_step(r, 1e-3));
        let mut poly = vec![c];
        circumscribed(c, r, &angles, &mut poly);
        // Every polyline vertex is at least r from the centre and at most r + τ
        // from it inside the fine range.
        for w in angles.windows(2) {
            let mid = 0.5 * (w[0] + w[1]);
            let v = at(c, r / (0.5 * (w[1] - w[0])).cos(), mid);
            let d = (v[0] - c[0]).hypot(v[1] - c[1]);
            assert!(d >= r);
            if w[0] >= 0.0 && w[1] <= 0.5 {
                assert!(d - r <= 1e-3 * (1.0 + 1e-9), "excess {}", d - r);
            }
        }
    }

    #[test]
    fn partition_respects_steps() {
        let a = partition(0.0, 3.0, Some((1.0, 1.1)), 0.01);
        assert_eq!(a.first(), Some(&0.0));
        assert_eq!(a.last(), Some(&3.0));
        for w in a.windows(2) {
            assert!(w[1] > w[0]);
            assert!(w[1] - w[0] <= COARSE + 1e-12);
            if w[0] >= 1.0 - 1e-12 && w[1] <= 1.1 + 1e-12 {
                assert!(w[1] - w[0] <= 0.01 + 1e-12);
            }
        }
    }

    #[test]
    fn seen_angles_cover_box() {
        let (lo, hi) = seen_angles([0.0, 0.0], [5.0, 1.0], [6.0, 2.0], -1.0, 1.0).unwrap();
        for p in [[5.0f64, 1.0f64], [6.0, 2.0], [5.0, 2.0], [6.0, 1.0]] {
            let a = p[1].atan2(p[0]);
            assert!(a >= lo && a <= hi);
        }
        assert!(seen_angles([5.5, 1.5], [5.0, 1.0], [6.0, 2.0], -1.0, 1.0).is_none());
    }
}

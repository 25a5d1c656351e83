//! The samples: every column x = k·ε/3 where a region can be, and the end
//! points of the region's cross-section on it (ε = 0: the exact circle
//! intersections). With intervals, ε is the configuration's resolution
//! (the widest band's half-width) and each annulus has its band's radii.

use afala_geom::Band;

use super::polygon::Annulus;
use super::{CIRCLE_STEP, MAX_COLUMNS};
use crate::{ConfigError, LocalConfig};

/// Samples of R_q, R_i^same, R_i^opp.
pub(super) fn sample_regions(cfg: &LocalConfig) -> Result<[Vec<[f64; 2]>; 3], ConfigError> {
    let resolution = cfg.resolution()?;
    let [op, oq, pq, oi, pi] = [cfg.op, cfg.oq, cfg.pq, cfg.oi, cfg.pi].map(|m| cfg.band(m));
    let (op, oq, pq, oi, pi) = (op?, oq?, pq?, oi?, pi?);
    if resolution == 0.0 {
        // Every band is a single distance.
        return Ok(exact_points(
            op.inner(),
            [oq.inner(), pq.inner()],
            [oi.inner(), pi.inner()],
        ));
    }
    let pair = |to_o: Band, to_p: Band| RingPair {
        step: resolution / 3.0,
        to_o,
        to_p,
        ends: (op.inner(), op.outer()),
    };
    // R_q is q's side only (H); R_i is sampled on both.
    let q = pair(oq, pq).samples().upper;
    let SideSamples {
        upper: same,
        lower: opp,
    } = pair(oi, pi).samples();
    Ok([q, same, opp])
}

/// ε = 0: the exact intersection points of the circles |z| = `a` and
/// |z − (op, 0)| = `b` for q's and i's (a, b), split by H / H'.
fn exact_points(op: f64, [oq, pq]: [f64; 2], [oi, pi]: [f64; 2]) -> [Vec<[f64; 2]>; 3] {
    let point = |a: f64, b: f64| crate::bilateration::circle_intersection(op, a, b);
    let q = match point(oq, pq) {
        Some((x, y)) if y > 0.0 => vec![[x, y]],
        _ => Vec::new(),
    };
    let (same, opp) = match point(oi, pi) {
        Some((x, y)) if y > 0.0 => (vec![[x, y]], vec![[x, -y]]),
        Some((x, y)) => (Vec::new(), vec![[x, -y]]),
        None => (Vec::new(), Vec::new()),
    };
    [q, same, opp]
}

/// One region pair to sample: `r_o ∩ (A(s⁻, b) ∪ A(s⁺, b))` with
/// `r_o = A(0, a)`, on the columns `x = k·step`.
#[derive(Debug, Clone, Copy)]
struct RingPair {
    /// Column spacing before any coarsening (ε/3).
    step: f64,
    /// `a`: the band of the distance to o.
    to_o: Band,
    /// `b`: the band of the distance to p, at either end of S.
    to_p: Band,
    /// `(s⁻, s⁺)`.
    ends: (f64, f64),
}

/// Samples split by the half-planes: `upper` in H = {y > 0}, `lower` in
/// H' = {y ≤ 0}.
#[derive(Debug, Clone, Default, PartialEq)]
struct SideSamples {
    upper: Vec<[f64; 2]>,
    lower: Vec<[f64; 2]>,
}

impl RingPair {
    /// The samples of the pair's region in H and in H'.
    fn samples(&self) -> SideSamples {
        let mut out = SideSamples::default();
        let (step, a, b) = (self.step, self.to_o, self.to_p);
        let (sm, sp) = self.ends;
        let ro = Annulus::new(0.0, a);
        let rm = Annulus::new(sm, b);
        let rp = Annulus::new(sp, b);
        // Where the polygonal region can be: points of the polygonal annuli have
        // |z − c| in [r_in·cos(0.005), r_out] (an inscribed polygon contains the
        // disk of radius r·cos(half its widest angular gap)), so on each crossing
        // x = (|z|² − |z − s|² + s²)/(2s) lies in the range below.
        let shrink = (0.5 * CIRCLE_STEP).cos();
        let (a_in, a_out) = (a.inner() * shrink, a.outer());
        let (b_in, b_out) = (b.inner() * shrink, b.outer());
        let margin = 1e-9 * (a_out + b_out + sp);
        let ranges: Vec<(f64, f64)> = [sm, sp]
            .iter()
            .map(|&s| {
                let lo = ((a_in * a_in - b_out * b_out + s * s) / (2.0 * s))
                    .max(-a_out)
                    .max(s - b_out)
                    - margin;
                let hi = ((a_out * a_out - b_in * b_in + s * s) / (2.0 * s))
                    .min(a_out)
                    .min(s + b_out)
                    + margin;
                (lo, hi)
            })
            .filter(|&(lo, hi)| lo <= hi)
            .collect();
        let Some(hull_lo) = ranges.iter().map(|r| r.0).reduce(f64::min) else {
            return out;
        };
        let hull_hi = ranges.iter().map(|r| r.1).fold(hull_lo, f64::max);
        // Coarsen to an integer multiple of ε/3 (still anchored at o) when the
        // range needs more than MAX_COLUMNS columns, or when column indices
        // would exceed 2^50 (ε below f64 resolution at this x).
        let need = ((hull_hi - hull_lo) / MAX_COLUMNS as f64)
            .max(hull_lo.abs().max(hull_hi.abs()) * 2f64.powi(-50));
        let step = if need > step {
            step * (need / step).ceil()
        } else {
            step
        };
        let mut columns: Vec<(i64, i64)> = ranges
            .iter()
            .map(|&(lo, hi)| {
                (
                    (lo / step).ceil() as i64 - 1,
                    (hi / step).floor() as i64 + 1,
                )
            })
            .collect();
        columns.sort_unstable();
        let mut merged: Vec<(i64, i64)> = Vec::with_capacity(2);
        for (lo, hi) in columns {
            match merged.last_mut() {
                Some(last) if lo <= last.1.saturating_add(1) => last.1 = last.1.max(hi),
                _ => merged.push((lo, hi)),
            }
        }
        for (lo, hi) in merged {
            for k in lo..=hi {
                sample_column(&ro, &rm, &rp, k as f64 * step, &mut out);
            }
        }
        out
    }
}

/// The samples of column `x`: end points of the cross-section of
/// r_o ∩ (r⁻ ∪ r⁺), split by H / H'.
fn sample_column(ro: &Annulus, rm: &Annulus, rp: &Annulus, x: f64, out: &mut SideSamples) {
    let cross = ro.column(x);
    if cross.as_slice().is_empty() {
        return;
    }
    let region = cross.intersect(&rm.column(x).union(&rp.column(x)));
    for &(ylo, yhi) in region.as_slice() {
        // H = {y > 0}: the part of [ylo, yhi] above the axis.
        if yhi > 0.0 {
            push_samples(&mut out.upper, x, ylo.max(0.0), yhi);
        }
        // H' = {y <= 0}.
        if ylo <= 0.0 {
            push_samples(&mut out.lower, x, ylo, yhi.min(0.0));
        }
    }
}

fn push_samples(out: &mut Vec<[f64; 2]>, x: f64, lo: f64, hi: f64) {
    out.push([x, lo]);
    if hi > lo {
        out.push([x, hi]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The column range skips only empty columns: scanning every column of
    /// the ring around o gives the same samples.
    #[test]
    fn column_range_loses_no_sample() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for case in 0..300 {
            let eps = [0.02, 0.2, 1.0][case % 3];
            let op = 3.0 + 40.0 * next();
            let (a, b) = (1.0 + 45.0 * next(), 1.0 + 45.0 * next());
            let (sm, sp) = (op - eps, op + eps);
            let step = eps / 3.0;
            let (ba, bb) = (Band::around(a, eps).unwrap(), Band::around(b, eps).unwrap());
            let pair = RingPair {
                step,
                to_o: ba,
                to_p: bb,
                ends: (sm, sp),
            };
            let ranged = pair.samples();
            let ro = Annulus::new(0.0, ba);
            let rm = Annulus::new(sm, bb);
            let rp = Annulus::new(sp, bb);
            let mut scanned = SideSamples::default();
            let kmax = ((a + eps) / step).ceil() as i64 + 2;
            for k in -kmax..=kmax {
                sample_column(&ro, &rm, &rp, k as f64 * step, &mut scanned);
            }
            assert_eq!(
                ranged, scanned,
                "case {case}: a {a} b {b} op {op} eps {eps}"
            );
        }
    }
}

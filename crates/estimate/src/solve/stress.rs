//! Stress majorization of a layout against target distances between all
//! pairs (Kamada–Kawai weights 1/δ², the node-by-node Guttman update of
//! Gansner, Koren and North 2004).
//!
//! The MDS start ([`crate::solve::mds`]) lays nodes out from shortest-path
//! distances by an eigen-decomposition, which fits the long distances best
//! and lets the short ones go: a cluster behind a thin bridge comes out
//! squeezed or swung. Majorizing the stress Σ w_st (‖x_s − x_t‖ − δ_st)²
//! with w = δ⁻² weights every pair by its relative error, so the local
//! geometry is restored while the global one stays; each update moves one
//! node to the weighted mean of where each other node says it should be,
//! which never raises the stress. On the Fig. 6 networks this start
//! reaches the least-squares optimum near the truth where the MDS layout
//! alone did not (docs/accuracy.md, "Stress majorization of the MDS
//! start").
//!
//! ```
//! use afala_core::point::dist;
//! use afala_estimate::solve::stress::majorize;
//! // Three points that should form a 3-4-5 triangle, laid out on a line.
//! let target = [0.0, 3.0, 4.0, 3.0, 0.0, 5.0, 4.0, 5.0, 0.0];
//! let mut layout = [[0.0, 0.0], [3.0, 0.1], [0.0, -4.0]];
//! majorize(&mut layout, &target, 200);
//! let d = |a: usize, b: usize| dist(layout[a], layout[b]);
//! assert!((d(0, 1) - 3.0).abs() < 1e-6 && (d(1, 2) - 5.0).abs() < 1e-6);
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use afala_core::point::{Point, dist};

/// `sweeps` passes of the node-by-node update over `layout`, towards the
/// distances `target` (row major, `layout.len()`², symmetric; pairs at a
/// target that is not finite and positive carry no weight). A node whose
/// update is not finite stays where it is.
pub fn majorize(layout: &mut [Point], target: &[f64], sweeps: usize) {
    let m = layout.len();
    if target.len() != m * m {
        return;
    }
    for _ in 0..sweeps {
        for s in 0..m {
            let (mut sx, mut sy, mut sw) = (0.0, 0.0, 0.0);
            let zs = layout[s];
            for (t, &zt) in layout.iter().enumerate() {
                let goal = target[s * m + t];
                if t == s || !(goal > 0.0 && goal.is_finite()) {
                    continue;
                }
                let w = 1.0 / (goal * goal);
                let (dx, dy) = (zs[0] - zt[0], zs[1] - zt[1]);
                let len = dist(zs, zt);
                // Coincident points: no direction, the pair pulls to t.
                let (ux, uy) = if len > 0.0 {
                    (dx / len, dy / len)
                } else {
                    (0.0, 0.0)
                };
                sx += w * (zt[0] + goal * ux);
                sy += w * (zt[1] + goal * uy);
                sw += w;
            }
            let z = [sx / sw, sy / sw];
            if sw > 0.0 && z[0].is_finite() && z[1].is_finite() {
                layout[s] = z;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stress(layout: &[Point], target: &[f64]) -> f64 {
        let m = layout.len();
        let mut sum = 0.0;
        for s in 0..m {
            for t in s + 1..m {
                let goal = target[s * m + t];
                sum += (dist(layout[s], layout[t]) - goal).powi(2) / (goal * goal);
            }
        }
        sum
    }

    /// Each sweep never raises the weighted stress, from scrambled starts
    /// towards a grid's distances, and the sweeps lower it far.
    #[test]
    fn sweeps_never_raise_the_stress() {
        let truth: Vec<Point> = (0..25).map(|k| [(k % 5) as f64, (k / 5) as f64]).collect();
        let m = truth.len();
        let target: Vec<f64> = (0..m * m)
            .map(|k| dist(truth[k / m], truth[k % m]))
            .collect();
        for seed in 0..5u64 {
            let mut layout: Vec<Point> = (0..m as u64)
                .map(|k| {
                    let h = (k + 1) * 0x9E37_79B9 + seed * 7919;
                    [(h % 97) as f64 / 20.0, (h % 89) as f64 / 20.0]
                })
                .collect();
            let first = stress(&layout, &target);
            let mut last = first;
            for _ in 0..100 {
                majorize(&mut layout, &target, 1);
                let now = stress(&layout, &target);
                assert!(now <= last * (1.0 + 1e-12), "seed {seed}: {last} -> {now}");
                last = now;
            }
            // Stress is not convex: a scrambled start can end in a local
            // minimum, but far below where it began.
            assert!(last < 0.5 * first, "seed {seed}: {first} -> {last}");
        }
    }

    /// A target of another size, or sweeps 0, leaves the layout alone; a
    /// pair at a non-finite or non-positive target carries no weight.
    #[test]
    fn bad_targets_change_nothing() {
        let mut layout = [[0.0, 0.0], [1.0, 0.0]];
        majorize(&mut layout, &[0.0, 2.0], 10);
        assert_eq!(layout, [[0.0, 0.0], [1.0, 0.0]]);
        majorize(&mut layout, &[0.0, f64::NAN, f64::NAN, 0.0], 10);
        assert_eq!(layout, [[0.0, 0.0], [1.0, 0.0]]);
        majorize(&mut layout, &[0.0, 2.0, 2.0, 0.0], 0);
        assert_eq!(layout, [[0.0, 0.0], [1.0, 0.0]]);
    }
}

//! The convex hull of a region's boundary points: the maximum distance
//! between two regions is attained at hull vertices, so the bounds only
//! ever compare hulls.

use crate::planar::cross;

/// Vertices of the convex hull of `pts`, counter-clockwise (Andrew's
/// monotone chain). Collinear points are dropped; they never carry a
/// maximum distance alone. Fewer than three distinct points come back
/// sorted and deduplicated.
pub(crate) fn convex_hull(mut pts: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    pts.sort_unstable_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::clip::winding;

    /// Deterministic points scattered over a disk (xorshift).
    fn scatter(n: usize, mut seed: u64) -> Vec<[f64; 2]> {
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| {
                let (r, t) = (10.0 * next().sqrt(), std::f64::consts::TAU * next());
                [r * t.cos(), r * t.sin()]
            })
            .collect()
    }

    #[test]
    fn hull_holds_every_point_and_is_convex() {
        for seed in 1..20 {
            let pts = scatter(200, seed);
            let hull = convex_hull(pts.clone());
            assert!(hull.len() >= 3);
            let n = hull.len();
            for k in 0..n {
                // Strictly convex, counter-clockwise.
                assert!(cross(hull[k], hull[(k + 1) % n], hull[(k + 2) % n]) > 0.0);
                // Every input point on the inner side of every edge.
                for &p in &pts {
                    assert!(cross(hull[k], hull[(k + 1) % n], p) >= 0.0, "{p:?}");
                }
            }
            // Hull vertices are input points.
            assert!(hull.iter().all(|v| pts.contains(v)));
            let inner = [0.0, 0.0];
            assert_ne!(winding(&hull, inner), 0);
        }
    }

    #[test]
    fn collinear_and_repeated_points_are_dropped() {
        let square = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [2.0, 0.0],
            [2.0, 2.0],
            [2.0, 2.0],
            [0.0, 2.0],
            [1.0, 1.0],
        ];
        assert_eq!(
            convex_hull(square),
            vec![[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
        );
    }

    #[test]
    fn degenerate_inputs() {
        assert!(convex_hull(Vec::new()).is_empty());
        assert_eq!(convex_hull(vec![[1.0, 1.0]; 3]), vec![[1.0, 1.0]]);
        assert_eq!(
            convex_hull(vec![[3.0, 0.0], [1.0, 0.0]]),
            vec![[1.0, 0.0], [3.0, 0.0]]
        );
        // All collinear: the two ends.
        let line: Vec<[f64; 2]> = (0..5).map(|k| [k as f64, 2.0 * k as f64]).collect();
        assert_eq!(convex_hull(line), vec![[0.0, 0.0], [4.0, 8.0]]);
    }
}

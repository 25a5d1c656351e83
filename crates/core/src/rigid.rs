//! [`RigidMotion`]: the rigid motion, reflection allowed, that best fits a
//! set of point pairs in the least-squares sense (orthogonal Procrustes /
//! Kabsch without the determinant correction).
//!
//! Anchor-free estimates are defined up to such a motion. To compare them
//! with known positions (surveyed points, a simulation's truth), fit the
//! motion on the nodes whose positions are known and apply it to all:
//!
//! ```
//! use afala_core::RigidMotion;
//! // Estimates in the network frame, and the same three nodes surveyed.
//! let est = [[0.0, 0.0], [10.0, 0.0], [4.0, 7.0]];
//! let known = [[5.0, 5.0], [5.0, 15.0], [-2.0, 9.0]]; // turned a quarter, moved
//! let fit = RigidMotion::fit(&est, &known).expect("two or more finite pairs");
//! let z = fit.apply([10.0, 0.0]);
//! assert!((z[0] - 5.0).abs() < 1e-9 && (z[1] - 15.0).abs() < 1e-9);
//! assert!(!fit.reflects());
//! ```
//!
//! The simulator fits it on the initial triangle (the paper's error,
//! docs/design.md §5).

use nalgebra::{Matrix2, Vector2};

use crate::point::Point;

/// x ↦ R x + t with R orthogonal (det ±1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidMotion {
    /// The orthogonal part.
    pub rotation: Matrix2<f64>,
    /// The translation.
    pub translation: Vector2<f64>,
}

impl RigidMotion {
    /// The identity.
    pub fn identity() -> Self {
        Self {
            rotation: Matrix2::identity(),
            translation: Vector2::zeros(),
        }
    }

    /// True when the motion includes a reflection (det R < 0).
    pub fn reflects(&self) -> bool {
        self.rotation.determinant() < 0.0
    }

    /// Applies the motion to a point.
    pub fn apply(&self, p: Point) -> Point {
        let v = self.rotation * Vector2::new(p[0], p[1]) + self.translation;
        [v.x, v.y]
    }

    /// The least-squares rigid motion (reflection allowed) taking `from[k]`
    /// onto `to[k]`. `None` for fewer than two pairs, different lengths or
    /// non-finite input. With coincident `from` points the rotation is the
    /// identity.
    pub fn fit(from: &[Point], to: &[Point]) -> Option<Self> {
        if from.len() != to.len() || from.len() < 2 {
            return None;
        }
        if from.iter().chain(to).flatten().any(|c| !c.is_finite()) {
            return None;
        }
        let k = from.len() as f64;
        let centroid = |ps: &[Point]| {
            ps.iter().fold(Vector2::zeros(), |s: Vector2<f64>, p| {
                s + Vector2::new(p[0], p[1])
            }) / k
        };
        let (ca, cb) = (centroid(from), centroid(to));
        // H = Σ (a − ā)(b − b̄)ᵀ; H = U Σ Vᵀ; R = V Uᵀ maximizes tr(R H).
        let mut h = Matrix2::zeros();
        for (a, b) in from.iter().zip(to) {
            let a = Vector2::new(a[0], a[1]) - ca;
            let b = Vector2::new(b[0], b[1]) - cb;
            h += a * b.transpose();
        }
        let rotation = if h.norm() == 0.0 {
            Matrix2::identity()
        } else {
            let svd = h.svd(true, true);
            let (u, v_t) = (svd.u?, svd.v_t?);
            v_t.transpose() * u.transpose()
        };
        let translation = cb - rotation * ca;
        Some(Self {
            rotation,
            translation,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn motion(angle: f64, reflect: bool, t: [f64; 2]) -> RigidMotion {
        let (s, c) = angle.sin_cos();
        let mut r = Matrix2::new(c, -s, s, c);
        if reflect {
            r *= Matrix2::new(1.0, 0.0, 0.0, -1.0);
        }
        RigidMotion {
            rotation: r,
            translation: Vector2::new(t[0], t[1]),
        }
    }

    #[test]
    fn recovers_a_known_rotation_and_a_known_reflection() {
        let pts = [[0.0, 0.0], [20.0, 0.0], [7.0, 15.0], [3.0, -4.0]];
        for &reflect in &[false, true] {
            for &angle in &[0.0, 0.7, -2.5, 3.1] {
                let m = motion(angle, reflect, [40.0, -13.0]);
                let moved: Vec<Point> = pts.iter().map(|&p| m.apply(p)).collect();
                let fit = RigidMotion::fit(&pts[..3], &moved[..3]).unwrap();
                assert_eq!(fit.reflects(), reflect);
                assert!((fit.rotation - m.rotation).norm() < 1e-10);
                for (p, q) in pts.iter().zip(&moved) {
                    let a = fit.apply(*p);
                    assert_abs_diff_eq!(a[0], q[0], epsilon = 1e-9);
                    assert_abs_diff_eq!(a[1], q[1], epsilon = 1e-9);
                }
            }
        }
    }

    #[test]
    fn noisy_fit_is_close_and_degenerate_input_is_handled() {
        let pts = [[0.0, 0.0], [20.0, 0.0], [7.0, 15.0]];
        let m = motion(1.0, true, [5.0, 5.0]);
        let mut moved: Vec<Point> = pts.iter().map(|&p| m.apply(p)).collect();
        moved[0][0] += 0.01;
        let fit = RigidMotion::fit(&pts, &moved).unwrap();
        assert!(fit.reflects());
        assert!((fit.rotation - m.rotation).norm() < 1e-3);
        assert!(RigidMotion::fit(&pts[..1], &moved[..1]).is_none());
        assert!(RigidMotion::fit(&pts, &moved[..2]).is_none());
        let same = [[1.0, 1.0], [1.0, 1.0]];
        let f = RigidMotion::fit(&same, &[[3.0, 3.0], [3.0, 3.0]]).unwrap();
        assert_eq!(f.apply([1.0, 1.0]), [3.0, 3.0]);
    }
}

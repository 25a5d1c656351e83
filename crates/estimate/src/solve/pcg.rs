//! Preconditioned conjugate gradients for a symmetric positive definite
//! system given as an operator: what the global solve
//! ([`crate::solve::global`]) uses on networks too large to factor the
//! whole normal matrix at every step.
//!
//! ```
//! use afala_estimate::solve::pcg::pcg;
//! // [[4, 1], [1, 3]] x = [1, 2], preconditioned by the diagonal.
//! let apply = |x: &[f64], y: &mut [f64]| {
//!     y[0] = 4.0 * x[0] + x[1];
//!     y[1] = x[0] + 3.0 * x[1];
//! };
//! let jacobi = |r: &[f64], z: &mut [f64]| {
//!     z[0] = r[0] / 4.0;
//!     z[1] = r[1] / 3.0;
//! };
//! let mut x = vec![0.0; 2];
//! let out = pcg(apply, jacobi, &[1.0, 2.0], &mut x, 1e-12, 10);
//! assert!(out.converged);
//! assert!((x[0] - 1.0 / 11.0).abs() < 1e-12 && (x[1] - 7.0 / 11.0).abs() < 1e-12);
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

/// How a [`pcg`] run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PcgOutcome {
    /// Iterations run (operator applications).
    pub iterations: usize,
    /// ‖b − A x‖ / ‖b‖ at the end (0 for b = 0).
    pub relative_residual: f64,
    /// Whether the tolerance was reached.
    pub converged: bool,
}

/// Solves `A x = b` from `x = 0` by conjugate gradients preconditioned by
/// `precondition` (`z ← M⁻¹ r`, M symmetric positive definite), until
/// ‖r‖ ≤ `tolerance` · ‖b‖ or `max_iterations`. `x` holds the last
/// iterate either way: each iterate lowers the A-norm of the error, so a
/// truncated run still gives a descent direction for a least-squares step.
/// A breakdown (a non-positive or non-finite curvature) stops the run with
/// the iterate before it.
pub fn pcg(
    mut apply: impl FnMut(&[f64], &mut [f64]),
    mut precondition: impl FnMut(&[f64], &mut [f64]),
    b: &[f64],
    x: &mut [f64],
    tolerance: f64,
    max_iterations: usize,
) -> PcgOutcome {
    let n = b.len();
    x.iter_mut().for_each(|v| *v = 0.0);
    let norm_b = dot(b, b).sqrt();
    if !(norm_b > 0.0) {
        return PcgOutcome {
            iterations: 0,
            relative_residual: 0.0,
            converged: true,
        };
    }
    let mut r = b.to_vec();
    let mut z = vec![0.0; n];
    precondition(&r, &mut z);
    let mut d = z.clone();
    let mut ad = vec![0.0; n];
    let mut rz = dot(&r, &z);
    let mut relative_residual = 1.0;
    for k in 0..max_iterations {
        apply(&d, &mut ad);
        let curvature = dot(&d, &ad);
        if !(curvature > 0.0 && curvature.is_finite() && rz.is_finite()) {
            return PcgOutcome {
                iterations: k,
                relative_residual,
                converged: false,
            };
        }
        let alpha = rz / curvature;
        for i in 0..n {
            x[i] += alpha * d[i];
            r[i] -= alpha * ad[i];
        }
        relative_residual = dot(&r, &r).sqrt() / norm_b;
        if relative_residual <= tolerance {
            return PcgOutcome {
                iterations: k + 1,
                relative_residual,
                converged: true,
            };
        }
        precondition(&r, &mut z);
        let rz_next = dot(&r, &z);
        let beta = rz_next / rz;
        rz = rz_next;
        for i in 0..n {
            d[i] = z[i] + beta * d[i];
        }
    }
    PcgOutcome {
        iterations: max_iterations,
        relative_residual,
        converged: false,
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1-D Laplacian plus a shift: CG without a preconditioner reaches
    /// the solution in at most n steps, and the residual it reports is the
    /// true one.
    #[test]
    fn solves_a_tridiagonal_system_and_reports_the_true_residual() {
        let n = 50;
        let apply = |x: &[f64], y: &mut [f64]| {
            for i in 0..n {
                let left = if i > 0 { x[i - 1] } else { 0.0 };
                let right = if i + 1 < n { x[i + 1] } else { 0.0 };
                y[i] = 2.1 * x[i] - left - right;
            }
        };
        let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).sin()).collect();
        let mut x = vec![0.0; n];
        let identity = |r: &[f64], z: &mut [f64]| z.copy_from_slice(r);
        let out = pcg(apply, identity, &b, &mut x, 1e-10, n);
        assert!(out.converged, "{out:?}");
        let mut ax = vec![0.0; n];
        apply(&x, &mut ax);
        let res = distance(&ax, &b);
        let norm_b = b.iter().map(|v| v * v).sum::<f64>().sqrt();
        assert!(res / norm_b <= 1e-9, "{res}");
        // Truncated: not converged, but the reported residual is honest.
        let out = pcg(apply, identity, &b, &mut x, 1e-14, 3);
        assert!(!out.converged);
        assert_eq!(out.iterations, 3);
        apply(&x, &mut ax);
        let res = distance(&ax, &b);
        assert!((res / norm_b - out.relative_residual).abs() < 1e-9);
    }

    /// ‖a − b‖.
    fn distance(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    #[test]
    fn zero_right_hand_side_and_breakdown_stop_cleanly() {
        let mut x = vec![1.0; 3];
        let apply = |x: &[f64], y: &mut [f64]| y.copy_from_slice(x);
        let id = |r: &[f64], z: &mut [f64]| z.copy_from_slice(r);
        let out = pcg(apply, id, &[0.0; 3], &mut x, 1e-9, 5);
        assert!(out.converged && x == [0.0; 3]);
        // An indefinite operator: the first curvature is negative.
        let neg = |x: &[f64], y: &mut [f64]| y.iter_mut().zip(x).for_each(|(y, x)| *y = -x);
        let out = pcg(neg, id, &[1.0, 0.0, 0.0], &mut x, 1e-9, 5);
        assert!(!out.converged && out.iterations == 0 && x == [0.0; 3]);
    }
}

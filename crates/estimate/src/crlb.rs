//! The Cramér–Rao lower bound (CRLB) of anchor-free positions from
//! pairwise distances, with the gauge (two translations, one rotation)
//! removed the way the best rigid fit removes it.
//!
//! # Model
//! Each measured link a–b gives `d̂ = |t_a − t_b| + e` with independent
//! errors of variance σ² ([`ErrorVariance`]: the clipped Gaussian of the
//! paper plus the uniform motion term). The Fisher information of the 2n
//! coordinates is `J = Σ_links σ⁻² (e_a − e_b)(e_a − e_b)ᵀ ⊗ u uᵀ`, `u` the
//! unit vector a → b at the true positions. `J` is singular along the
//! infinitesimal rigid motions; when the graph is rigid its null space is
//! exactly their span G (orthonormal: translation x, translation y,
//! rotation about the centroid), and the bound on positions modulo rigid
//! motions is `J⁺`, whose trace is the least mean squared error after a
//! rigid fit (to first order).
//!
//! # Computation (sparse, exact)
//! Pin three coordinates (both of a node `a` near the centroid, one of a
//! neighbour `b`): the reduced `J_r` is sparse positive definite; its
//! inverse padded with zeros, `C`, is a generalized inverse of `J`, and for
//! any generalized inverse `J⁺ = P C P` with `P = I − G Gᵀ`. So the diagonal
//! 2×2 blocks of `J⁺` need only the diagonal of `C` (the selected inverse of
//! the sparse Cholesky factor, [`crate::solve::sparse`]), `C G` (three
//! solves) and `Gᵀ C G`; no dense matrix is formed. The rank test is the
//! factorization itself: a non-rigid graph makes `J_r` singular and the
//! bound is reported absent ([`CrlbError`]), never as a number.
//!
//! ```
//! use afala_estimate::crlb::{crlb, ErrorVariance};
//! // A unit square with both diagonals: rigid.
//! let truth = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
//! let links = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (1, 3)];
//! let var = ErrorVariance::new(0.1, 0.1, 0.0).unwrap();
//! let bound = crlb(&truth, &links, &[true; 4], var.total()).unwrap();
//! assert_eq!(bound.nodes, 4);
//! assert!(bound.rms > 0.0 && bound.rms < 0.1);
//! // Without the diagonals the square can shear: no bound.
//! assert!(crlb(&truth, &links[..4], &[true; 4], var.total()).is_err());
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use thiserror::Error;

use crate::solve::sparse::{SparseError, SpdPattern};
use afala_core::network::{Network, NodeId};
use afala_core::point::Point;

/// Why the bound is absent.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CrlbError {
    /// Fewer than three nodes, or no link among them.
    #[error("fewer than 3 nodes or no links: no bound")]
    TooSmall,
    /// σ² is not finite and positive.
    #[error("error variance {0} must be finite and > 0")]
    Variance(f64),
    /// The Fisher information has more than the three rigid motions in its
    /// null space (the subgraph is not rigid at the true positions).
    #[error("the subgraph is not rigid (Fisher information singular: {0})")]
    NotRigid(SparseError),
    /// A true position is not finite.
    #[error("non-finite position")]
    NonFinite,
}

/// The variance of one measured distance under the simulator's error
/// model: a Gaussian N(0, δ²) clipped to ±`clip`, plus an independent
/// uniform motion term U[−d_max, d_max] (variance d_max²/3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorVariance {
    /// Variance of the clipped Gaussian.
    pub clipped: f64,
    /// Variance of the motion term.
    pub motion: f64,
}

impl ErrorVariance {
    /// The variance for δ, clip bound and d_max; `None` unless all are
    /// finite and ≥ 0.
    ///
    /// ```
    /// use afala_estimate::crlb::ErrorVariance;
    /// let v = ErrorVariance::new(1.0, 1.0, 0.0).unwrap();
    /// // Clipping N(0, 1) at ±1: 0.198748 inside plus 1² · P(|X| > 1) = 0.317311.
    /// assert!((v.clipped - 0.516_058_6).abs() < 1e-6);
    /// assert!((ErrorVariance::new(0.0, 0.0, 3.0).unwrap().total() - 3.0).abs() < 1e-12);
    /// ```
    pub fn new(delta: f64, clip: f64, d_max: f64) -> Option<Self> {
        let ok = |x: f64| x.is_finite() && x >= 0.0;
        if !(ok(delta) && ok(clip) && ok(d_max)) {
            return None;
        }
        Some(Self {
            clipped: clipped_gaussian_variance(delta, clip),
            motion: d_max * d_max / 3.0,
        })
    }

    /// σ² = clipped + motion.
    pub fn total(&self) -> f64 {
        self.clipped + self.motion
    }
}

/// E[clamp(X, −c, c)²] for X ~ N(0, δ²): `∫_{−c}^{c} x² φ_δ + c² P(|X| > c)`,
/// by composite Simpson on [0, c] with 4,096 intervals (the integrand is
/// smooth; the error is below 1e-13 relative).
pub fn clipped_gaussian_variance(delta: f64, clip: f64) -> f64 {
    if delta == 0.0 || clip == 0.0 {
        return 0.0;
    }
    // Beyond 40 δ the clip changes nothing in f64.
    let c = clip.min(40.0 * delta);
    let m = 4096;
    let h = c / m as f64;
    let pdf =
        |x: f64| (-(x / delta).powi(2) / 2.0).exp() / (delta * (2.0 * std::f64::consts::PI).sqrt());
    let (mut second, mut mass) = (0.0, 0.0);
    for k in 0..=m {
        let x = k as f64 * h;
        let w = if k == 0 || k == m {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        };
        second += w * x * x * pdf(x);
        mass += w * pdf(x);
    }
    let (second, mass) = (2.0 * second * h / 3.0, 2.0 * mass * h / 3.0);
    // Beyond 40 δ the tail mass is below 1e-300: only rounding is left.
    let tail = if clip > c {
        0.0
    } else {
        c * c * (1.0 - mass).max(0.0)
    };
    second + tail
}

/// The bound over the nodes with `members[i]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Crlb {
    /// √tr of node i's 2×2 block of J⁺ (the least RMS error of node i after
    /// the fit); `None` for non-members.
    pub per_node: Vec<Option<f64>>,
    /// √(tr J⁺ / nodes): the least RMS error over the members.
    pub rms: f64,
    /// Members.
    pub nodes: usize,
}

/// The CRLB of the positions `truth[i]` of the `members` from the `links`
/// (pairs of node ids; links touching a non-member are ignored), each
/// measured with error variance `variance` (see the module docs).
///
/// # Errors
/// [`CrlbError`] when the bound does not exist or cannot be computed;
/// then no number is given.
pub fn crlb(
    truth: &[Point],
    links: &[(NodeId, NodeId)],
    members: &[bool],
    variance: f64,
) -> Result<Crlb, CrlbError> {
    if !(variance.is_finite() && variance > 0.0) {
        return Err(CrlbError::Variance(variance));
    }
    let w = 1.0 / variance;
    weighted(truth, links, members, |_| w)
}

/// [`crlb`] with its own variance per link (`variances[k]` for
/// `links[k]`): an error that grows with distance (`a + b·d`).
///
/// ```
/// use afala_estimate::crlb::{crlb, crlb_per_link};
/// let truth = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
/// let links = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (1, 3)];
/// let common = crlb(&truth, &links, &[true; 4], 0.01)?;
/// let same = crlb_per_link(&truth, &links, &[0.01; 6], &[true; 4])?;
/// assert!((common.rms - same.rms).abs() < 1e-15);
/// // Noisier diagonals: a larger bound.
/// let worse = crlb_per_link(&truth, &links, &[0.01, 0.01, 0.01, 0.01, 0.04, 0.04], &[true; 4])?;
/// assert!(worse.rms > common.rms);
/// assert!(crlb_per_link(&truth, &links, &[0.01; 5], &[true; 4]).is_err());
/// # Ok::<(), afala_estimate::crlb::CrlbError>(())
/// ```
///
/// # Errors
/// As [`crlb`]; [`CrlbError::Variance`] for a variance that is not finite
/// and positive, or a list of another length than `links`.
pub fn crlb_per_link(
    truth: &[Point],
    links: &[(NodeId, NodeId)],
    variances: &[f64],
    members: &[bool],
) -> Result<Crlb, CrlbError> {
    if variances.len() != links.len() {
        return Err(CrlbError::Variance(f64::NAN));
    }
    if let Some(&v) = variances.iter().find(|&&v| !(v.is_finite() && v > 0.0)) {
        return Err(CrlbError::Variance(v));
    }
    weighted(truth, links, members, |k| 1.0 / variances[k])
}

/// The bound with link `k` weighted by `weight(k)` = 1/σ_k².
fn weighted(
    truth: &[Point],
    links: &[(NodeId, NodeId)],
    members: &[bool],
    weight: impl Fn(usize) -> f64,
) -> Result<Crlb, CrlbError> {
    let n = truth.len();
    let mut index = vec![usize::MAX; n];
    let mut ids = Vec::new();
    for i in 0..n {
        if members.get(i).copied().unwrap_or(false) {
            if !(truth[i][0].is_finite() && truth[i][1].is_finite()) {
                return Err(CrlbError::NonFinite);
            }
            index[i] = ids.len();
            ids.push(i);
        }
    }
    let m = ids.len();
    let links: Vec<(usize, usize, [f64; 2], f64)> = links
        .iter()
        .enumerate()
        .filter(|&(_, &(a, b))| {
            a < n && b < n && a != b && index[a] != usize::MAX && index[b] != usize::MAX
        })
        .filter_map(|(k, &(a, b))| {
            let (dx, dy) = (truth[b][0] - truth[a][0], truth[b][1] - truth[a][1]);
            let len = dx.hypot(dy);
            (len > 0.0).then(|| (index[a], index[b], [dx / len, dy / len], weight(k)))
        })
        .collect();
    if m < 3 || links.is_empty() {
        return Err(CrlbError::TooSmall);
    }
    let pos: Vec<Point> = ids.iter().map(|&i| truth[i]).collect();
    let centroid = pos
        .iter()
        .fold([0.0, 0.0], |s, p| [s[0] + p[0], s[1] + p[1]]);
    let centroid = [centroid[0] / m as f64, centroid[1] / m as f64];
    // Gauge: pin x, y of the member nearest the centroid and, of its
    // farthest linked member b, the coordinate rotation moves most.
    let d2c = |k: usize| (pos[k][0] - centroid[0]).powi(2) + (pos[k][1] - centroid[1]).powi(2);
    let a = (0..m)
        .min_by(|&x, &y| d2c(x).total_cmp(&d2c(y)))
        .unwrap_or(0);
    let far = |k: usize| (pos[k][0] - pos[a][0]).hypot(pos[k][1] - pos[a][1]);
    let b = links
        .iter()
        .filter_map(|&(x, y, _, _)| match (x == a, y == a) {
            (true, _) => Some(y),
            (_, true) => Some(x),
            _ => None,
        })
        .max_by(|&x, &y| far(x).total_cmp(&far(y)))
        .ok_or(CrlbError::NotRigid(SparseError::NotPositiveDefinite(0)))?;
    let b_coord = if (pos[b][0] - pos[a][0]).abs() >= (pos[b][1] - pos[a][1]).abs() {
        1
    } else {
        0
    };
    let pinned = [2 * a, 2 * a + 1, 2 * b + b_coord];
    let mut red = vec![usize::MAX; 2 * m];
    let mut r = 0;
    for (v, slot) in red.iter_mut().enumerate() {
        if !pinned.contains(&v) {
            *slot = r;
            r += 1;
        }
    }
    // Upper-triangle entries of J_r.
    let mut entries = Vec::with_capacity(links.len() * 10);
    let mut values = Vec::with_capacity(links.len() * 10);
    let mut push = |i: usize, j: usize, v: f64| {
        let (ri, rj) = (red[i], red[j]);
        if ri != usize::MAX && rj != usize::MAX && ri <= rj {
            entries.push((ri, rj));
            values.push(v);
        }
    };
    for &(x, y, u, w) in &links {
        for p in 0..2 {
            for q in 0..2 {
                let v = w * u[p] * u[q];
                push(2 * x + p, 2 * x + q, v);
                push(2 * y + p, 2 * y + q, v);
                push(2 * x + p, 2 * y + q, -v);
                push(2 * y + p, 2 * x + q, -v);
            }
        }
    }
    let factor = SpdPattern::new(r, &entries)
        .and_then(|p| p.factor(&values))
        .map_err(CrlbError::NotRigid)?;
    // Orthonormal gauge basis G (2m × 3).
    let sm = (m as f64).sqrt();
    let rot: Vec<[f64; 2]> = pos
        .iter()
        .map(|p| [-(p[1] - centroid[1]), p[0] - centroid[0]])
        .collect();
    let rn = rot
        .iter()
        .map(|v| v[0] * v[0] + v[1] * v[1])
        .sum::<f64>()
        .sqrt();
    if !(rn > 0.0) {
        return Err(CrlbError::TooSmall);
    }
    let g = |v: usize, k: usize| -> f64 {
        let (node, c) = (v / 2, v % 2);
        match k {
            0 => f64::from(c == 0) / sm,
            1 => f64::from(c == 1) / sm,
            _ => rot[node][c] / rn,
        }
    };
    // C G, column by column.
    let mut cg = vec![[0.0; 3]; 2 * m];
    #[allow(clippy::needless_range_loop)] // k indexes columns of CG and G
    for k in 0..3 {
        let mut rhs: Vec<f64> = (0..2 * m)
            .filter(|&v| red[v] != usize::MAX)
            .map(|v| g(v, k))
            .collect();
        factor.solve_in_place(&mut rhs);
        for v in 0..2 * m {
            if red[v] != usize::MAX {
                cg[v][k] = rhs[red[v]];
            }
        }
    }
    let mut gcg = [[0.0; 3]; 3];
    #[allow(clippy::needless_range_loop)] // v, k, l index G, CG and GᵀCG alike
    for v in 0..2 * m {
        for k in 0..3 {
            for l in 0..3 {
                gcg[k][l] += g(v, k) * cg[v][l];
            }
        }
    }
    let z = factor.selected_inverse();
    let mut per_node = vec![None; n];
    let mut total = 0.0;
    for (k, &node) in ids.iter().enumerate() {
        let mut t = 0.0;
        for c in 0..2 {
            let v = 2 * k + c;
            let cvv = if red[v] == usize::MAX {
                0.0
            } else {
                z.get(red[v], red[v]).unwrap_or(0.0)
            };
            // (P C P)_vv = C_vv − 2 (G (CG)ᵀ)_vv + (G GᵀCG Gᵀ)_vv.
            let gv = [g(v, 0), g(v, 1), g(v, 2)];
            let cross: f64 = (0..3).map(|l| gv[l] * cg[v][l]).sum();
            let quad: f64 = (0..3)
                .map(|p| (0..3).map(|q| gv[p] * gcg[p][q] * gv[q]).sum::<f64>())
                .sum();
            t += cvv - 2.0 * cross + quad;
        }
        // Rounding can leave a tiny negative value only for a near-zero
        // bound; the bound is ≥ 0 by construction.
        let t = t.max(0.0);
        total += t;
        per_node[node] = Some(t.sqrt());
    }
    let rms = (total / m as f64).sqrt();
    if !rms.is_finite() {
        return Err(CrlbError::NonFinite);
    }
    Ok(Crlb {
        per_node,
        rms,
        nodes: m,
    })
}

/// How much a localization's geometry amplifies its measurement errors:
/// the RMS bound of [`crlb_per_link`] at the estimates `est` over their
/// placed nodes and the links among them, each with the variance of its
/// interval's half-width, over the RMS half-width (every link with unit
/// variance where a half-width is 0). Dimensionless: 1 means positions
/// can be known about as well as one distance. A graph held together by
/// a nearly flexible part shows a large dilution; the localizer reads it
/// to choose among runs from several initial triangles
/// ([`LocalizerOptions::dilution_limit`](afala_core::localizer::LocalizerOptions::dilution_limit)).
///
/// ```
/// use afala_estimate::crlb::dilution;
/// use afala_core::network::{Edge, Network};
/// let e = |a, b, distance| Edge { a, b, distance };
/// let d = 2f64.sqrt();
/// // A unit square with both diagonals, then with a fifth node hung on
/// // two links that are nearly one line (an almost flat triangle).
/// let square = [e(0, 1, 1.0), e(1, 2, 1.0), e(2, 3, 1.0), e(3, 0, 1.0), e(0, 2, d), e(1, 3, d)];
/// let h = 0.2501f64.sqrt();
/// let net = Network::new(5, 0.1, &[&square[..], &[e(0, 4, h), e(1, 4, h)]].concat())?;
/// let mut est = vec![Some([0.0, 0.0]), Some([1.0, 0.0]), Some([1.0, 1.0]), Some([0.0, 1.0]), None];
/// let firm = dilution(&net, &est)?;
/// est[4] = Some([0.5, -0.01]);
/// let weak = dilution(&net, &est)?;
/// assert!(firm < 1.0 && weak > 10.0, "{firm} {weak}");
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
///
/// # Errors
/// As [`crlb`]: no number where the bound does not exist (for instance a
/// placed set that is not rigid).
pub fn dilution(net: &Network, est: &[Option<Point>]) -> Result<f64, CrlbError> {
    let at: Vec<Point> = est.iter().map(|z| z.unwrap_or([0.0, 0.0])).collect();
    let members: Vec<bool> = (0..at.len()).map(|i| est[i].is_some()).collect();
    let mut links = Vec::new();
    let mut widths = Vec::new();
    for e in net.edges() {
        if members.get(e.a) == Some(&true) && members.get(e.b) == Some(&true) {
            let band = afala_core::network::link_band(net, e.a, e.b);
            links.push((e.a, e.b));
            widths.push(band.map_or(0.0, |b| b.half_width()));
        }
    }
    let all_wide = widths.iter().all(|&h| h > 0.0 && h.is_finite());
    let variances: Vec<f64> = if all_wide {
        widths.iter().map(|h| h * h).collect()
    } else {
        vec![1.0; widths.len()]
    };
    let scale = if all_wide {
        (variances.iter().sum::<f64>() / variances.len() as f64).sqrt()
    } else {
        1.0
    };
    Ok(crlb_per_link(&at, &links, &variances, &members)?.rms / scale)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    fn lcg(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn graph(n: usize, r: f64, seed: u64) -> (Vec<Point>, Vec<(usize, usize)>) {
        let mut rnd = lcg(seed);
        let pts: Vec<Point> = (0..n).map(|_| [50.0 * rnd(), 50.0 * rnd()]).collect();
        let mut links = Vec::new();
        for a in 0..n {
            for b in a + 1..n {
                if (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]) < r {
                    links.push((a, b));
                }
            }
        }
        (pts, links)
    }

    fn dense_pinv_traces(pts: &[Point], links: &[(usize, usize)], var: f64) -> Vec<f64> {
        let n = pts.len();
        let mut j = DMatrix::<f64>::zeros(2 * n, 2 * n);
        for &(a, b) in links {
            let (dx, dy) = (pts[b][0] - pts[a][0], pts[b][1] - pts[a][1]);
            let l = dx.hypot(dy);
            let u = [dx / l, dy / l];
            for p in 0..2 {
                for q in 0..2 {
                    let v = u[p] * u[q] / var;
                    j[(2 * a + p, 2 * a + q)] += v;
                    j[(2 * b + p, 2 * b + q)] += v;
                    j[(2 * a + p, 2 * b + q)] -= v;
                    j[(2 * b + p, 2 * a + q)] -= v;
                }
            }
        }
        let pinv = j.pseudo_inverse(1e-9).unwrap();
        (0..n)
            .map(|i| pinv[(2 * i, 2 * i)] + pinv[(2 * i + 1, 2 * i + 1)])
            .collect()
    }

    #[test]
    fn matches_the_dense_pseudo_inverse() {
        for seed in 0..6 {
            let (pts, links) = graph(25 + 5 * seed as usize, 30.0, seed);
            let dense = dense_pinv_traces(&pts, &links, 0.3);
            let b = crlb(&pts, &links, &vec![true; pts.len()], 0.3).unwrap();
            for (i, &d) in dense.iter().enumerate() {
                let s = b.per_node[i].unwrap().powi(2);
                assert!((s - d).abs() <= 1e-9 * d, "node {i}: {s} vs {d}");
            }
            let mean = dense.iter().sum::<f64>() / dense.len() as f64;
            assert!((b.rms.powi(2) - mean).abs() <= 1e-9 * mean);
        }
    }

    #[test]
    fn invariant_to_rigid_motions_of_the_truth() {
        let (pts, links) = graph(30, 30.0, 42);
        let base = crlb(&pts, &links, &[true; 30], 1.0).unwrap();
        let (s, c) = 2.1f64.sin_cos();
        let moved: Vec<Point> = pts
            .iter()
            .map(|p| [c * p[0] - s * p[1] + 1e3, -(s * p[0] + c * p[1]) - 7.0])
            .collect();
        let other = crlb(&moved, &links, &[true; 30], 1.0).unwrap();
        for i in 0..30 {
            let (x, y) = (base.per_node[i].unwrap(), other.per_node[i].unwrap());
            assert!((x - y).abs() <= 1e-9 * x, "{x} {y}");
        }
    }

    #[test]
    fn scales_with_the_variance_and_reports_non_rigid_graphs() {
        let (pts, links) = graph(20, 35.0, 3);
        let a = crlb(&pts, &links, &[true; 20], 1.0).unwrap();
        let b = crlb(&pts, &links, &[true; 20], 4.0).unwrap();
        assert!((b.rms - 2.0 * a.rms).abs() < 1e-9 * a.rms);
        // A path is not rigid.
        let path: Vec<(usize, usize)> = (0..19).map(|i| (i, i + 1)).collect();
        assert!(matches!(
            crlb(&pts, &path, &[true; 20], 1.0),
            Err(CrlbError::NotRigid(_))
        ));
        assert!(crlb(&pts, &links, &[true; 20], 0.0).is_err());
        assert!(crlb(&pts[..2], &[(0, 1)], &[true; 2], 1.0).is_err());
    }

    #[test]
    fn clipped_variance_limits() {
        // No clip in effect: δ²; clip at 0: 0; heavy clip: ≈ clip².
        assert!((clipped_gaussian_variance(0.5, 100.0) - 0.25).abs() < 1e-12);
        assert_eq!(clipped_gaussian_variance(0.5, 0.0), 0.0);
        assert!((clipped_gaussian_variance(100.0, 0.01) - 1e-4).abs() < 1e-8);
        let (d, c) = (0.7, 0.7);
        let v = clipped_gaussian_variance(d, c);
        assert!(v < d * d && v > 0.5 * d * d);
    }
}

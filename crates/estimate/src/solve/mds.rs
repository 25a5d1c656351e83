//! A start for the global solve that does not depend on the order in which
//! nodes were placed: classical multidimensional scaling (MDS-MAP, Shang et
//! al. 2003) of the shortest-path distances among the placed nodes, fitted
//! (reflection allowed) onto the current estimates.
//!
//! Sequential placement carries an ill-conditioned early bilateration into
//! everything placed from it; when that folds a region, the side-keeping
//! solve cannot leave the fold (docs/accuracy.md). MDS sees every measured
//! distance at once, so its errors are smooth, long-range distortions that
//! the least-squares solve removes, not folds. It only proposes a start:
//! the localizer keeps its result only if every certified side holds there
//! ([`crate::solve::global::sides_hold`]) and the cost is lower.
//!
//! ```
//! use afala_core::network::Network;
//! use afala_estimate::solve::mds::mds_start;
//! // A 4 × 4 grid with unit spacing, links up to √2; estimates distorted.
//! let truth: Vec<[f64; 2]> = (0..16).map(|k| [(k % 4) as f64, (k / 4) as f64]).collect();
//! let net = Network::from_positions(&truth, 1.5, 0.0)?;
//! let distorted: Vec<Option<[f64; 2]>> =
//!     truth.iter().map(|p| Some([p[0] * 1.3, p[1] + 0.2 * p[0] * p[0]])).collect();
//! let start = mds_start(&net, &distorted, 1000, 0).expect("connected");
//! // Path distances overestimate the diagonal ones a little, but the
//! // layout is the grid's, up to a rigid motion.
//! let d = |a: usize, b: usize| {
//!     let (p, q) = (start[a].unwrap(), start[b].unwrap());
//!     (p[0] - q[0]).hypot(p[1] - q[1])
//! };
//! assert!((d(0, 3) - 3.0).abs() < 0.3 && (d(0, 12) - 3.0).abs() < 0.3);
//! # Ok::<(), afala_core::network::NetworkError>(())
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use crate::solve::stress::majorize;
use afala_core::network::Network;
use afala_core::point::Point;
use afala_core::rigid::RigidMotion;

/// The MDS layout of the placed nodes of `estimates` (`None` elsewhere),
/// refined by `sweeps` passes of stress majorization towards the same
/// shortest-path distances ([`crate::solve::stress`]; 0: none), fitted
/// onto the estimates; `None` when there are more than `max_nodes`
/// placed nodes (the dense distance matrix costs n² memory), fewer than 3,
/// or they are not connected through links among themselves.
pub fn mds_start(
    net: &Network,
    estimates: &[Option<Point>],
    max_nodes: usize,
    sweeps: usize,
) -> Option<Vec<Option<Point>>> {
    let n = net.len().min(estimates.len());
    let ids: Vec<usize> = (0..n).filter(|&i| estimates[i].is_some()).collect();
    let m = ids.len();
    if !(3..=max_nodes).contains(&m) {
        return None;
    }
    let mut index = vec![usize::MAX; n];
    for (k, &i) in ids.iter().enumerate() {
        index[i] = k;
    }
    // Squared shortest-path distances, row by row (Dijkstra from each node).
    let mut d2 = vec![0.0; m * m];
    let mut dist = vec![f64::INFINITY; m];
    for s in 0..m {
        dist.iter_mut().for_each(|v| *v = f64::INFINITY);
        dist[s] = 0.0;
        let mut heap = BinaryHeap::new();
        heap.push((Reverse(Key(0.0)), s));
        while let Some((Reverse(Key(du)), u)) = heap.pop() {
            if du > dist[u] {
                continue;
            }
            for &(v, w) in net.neighbors(ids[u]) {
                let kv = index.get(v).copied().unwrap_or(usize::MAX);
                if kv == usize::MAX {
                    continue;
                }
                let alt = du + w;
                if alt < dist[kv] {
                    dist[kv] = alt;
                    heap.push((Reverse(Key(alt)), kv));
                }
            }
        }
        if dist.iter().any(|d| !d.is_finite()) {
            return None;
        }
        for (t, d) in dist.iter().enumerate() {
            d2[s * m + t] = d * d;
        }
    }
    let paths: Vec<f64> = if sweeps > 0 {
        d2.iter().map(|v| v.sqrt()).collect()
    } else {
        Vec::new()
    };
    // B = −½ J D² J (double centring), in place.
    let mean_row: Vec<f64> = (0..m)
        .map(|s| d2[s * m..(s + 1) * m].iter().sum::<f64>() / m as f64)
        .collect();
    let mean_all = mean_row.iter().sum::<f64>() / m as f64;
    for s in 0..m {
        for t in 0..m {
            d2[s * m + t] = -0.5 * (d2[s * m + t] - mean_row[s] - mean_row[t] + mean_all);
        }
    }
    let (vectors, values) = top_two(&d2, m)?;
    let mut layout: Vec<Point> = (0..m)
        .map(|k| {
            [
                vectors[0][k] * values[0].max(0.0).sqrt(),
                vectors[1][k] * values[1].max(0.0).sqrt(),
            ]
        })
        .collect();
    majorize(&mut layout, &paths, sweeps);
    let current: Vec<Point> = ids.iter().filter_map(|&i| estimates[i]).collect();
    let fit = RigidMotion::fit(&layout, &current)?;
    let mut out = vec![None; estimates.len()];
    for (k, &i) in ids.iter().enumerate() {
        let z = fit.apply(layout[k]);
        if !(z[0].is_finite() && z[1].is_finite()) {
            return None;
        }
        out[i] = Some(z);
    }
    Some(out)
}

/// The two leading eigenpairs of the symmetric `m × m` matrix `b` (row
/// major) by subspace iteration with Rayleigh–Ritz, from a deterministic
/// start; `None` when they do not come out finite.
fn top_two(b: &[f64], m: usize) -> Option<([Vec<f64>; 2], [f64; 2])> {
    let mut v: [Vec<f64>; 2] = [
        (0..m).map(|k| 1.0 + (k as f64 * 0.7).sin()).collect(),
        (0..m).map(|k| (k as f64 * 1.3).cos()).collect(),
    ];
    let mul = |x: &[f64]| -> Vec<f64> {
        (0..m)
            .map(|s| {
                b[s * m..(s + 1) * m]
                    .iter()
                    .zip(x)
                    .map(|(a, x)| a * x)
                    .sum()
            })
            .collect()
    };
    let dot = |a: &[f64], c: &[f64]| a.iter().zip(c).map(|(x, y)| x * y).sum::<f64>();
    let mut values = [0.0; 2];
    for _ in 0..200 {
        let w = [mul(&v[0]), mul(&v[1])];
        // Rayleigh–Ritz on span(w): orthonormalize, then the 2 × 2 problem.
        let n0 = dot(&w[0], &w[0]).sqrt();
        if !(n0 > 0.0) {
            return None;
        }
        let q0: Vec<f64> = w[0].iter().map(|x| x / n0).collect();
        let c = dot(&q0, &w[1]);
        let r1: Vec<f64> = w[1].iter().zip(&q0).map(|(x, q)| x - c * q).collect();
        let n1 = dot(&r1, &r1).sqrt();
        if !(n1 > 0.0) {
            return None;
        }
        let q1: Vec<f64> = r1.iter().map(|x| x / n1).collect();
        let (bq0, bq1) = (mul(&q0), mul(&q1));
        let (h00, h01, h11) = (dot(&q0, &bq0), dot(&q0, &bq1), dot(&q1, &bq1));
        // Eigenvectors of [[h00, h01], [h01, h11]], larger eigenvalue first.
        let half = 0.5 * (h00 - h11);
        let root = (half * half + h01 * h01).sqrt();
        let l0 = 0.5 * (h00 + h11) + root;
        let l1 = 0.5 * (h00 + h11) - root;
        let theta = 0.5 * (2.0 * h01).atan2(h00 - h11);
        let (cs, sn) = (theta.cos(), theta.sin());
        let next = [
            q0.iter().zip(&q1).map(|(a, b)| cs * a + sn * b).collect(),
            q0.iter().zip(&q1).map(|(a, b)| -sn * a + cs * b).collect(),
        ];
        let converged = (l0 - values[0]).abs() <= 1e-10 * l0.abs()
            && (l1 - values[1]).abs() <= 1e-10 * l0.abs();
        values = [l0, l1];
        v = next;
        if converged {
            break;
        }
    }
    values.iter().all(|x| x.is_finite()).then_some((v, values))
}

/// A total order on finite distances for the Dijkstra heap.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Key(f64);

impl Eq for Key {}

impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Key {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With every pair linked, the path distances are the distances, and
    /// classical MDS recovers the layout exactly (up to the fit); the exact
    /// layout is a fixed point of the majorization.
    #[test]
    fn a_complete_graph_is_recovered_exactly() {
        let truth = [[0.0, 0.0], [4.0, 1.0], [1.0, 5.0], [6.0, 6.0], [3.0, 2.5]];
        let net = Network::from_positions(&truth, 100.0, 0.0).unwrap();
        let start: Vec<Option<Point>> = truth.iter().map(|&p| Some(p)).collect();
        for sweeps in [0, 30] {
            let mds = mds_start(&net, &start, 10, sweeps).unwrap();
            for (z, t) in mds.iter().zip(&truth) {
                let z = z.unwrap();
                assert!(
                    (z[0] - t[0]).abs() < 1e-6 && (z[1] - t[1]).abs() < 1e-6,
                    "{sweeps} sweeps: {z:?} {t:?}"
                );
            }
        }
    }

    #[test]
    fn too_many_too_few_or_disconnected_gives_none() {
        let truth = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [50.0, 50.0]];
        let net = Network::from_positions(&truth, 2.0, 0.0).unwrap();
        let all: Vec<Option<Point>> = truth.iter().map(|&p| Some(p)).collect();
        assert!(mds_start(&net, &all, 10, 30).is_none(), "node 3 is cut off");
        let three = [all[0], all[1], all[2], None];
        assert!(mds_start(&net, &three, 10, 30).is_some());
        assert!(mds_start(&net, &three, 2, 30).is_none());
        assert!(mds_start(&net, &[all[0], all[1], None, None], 10, 30).is_none());
    }
}

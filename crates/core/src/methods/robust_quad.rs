//! `robust-quad`: trilateration through robust quadrilaterals, after Moore,
//! Leonard, Rus and Teller, "Robust distributed network localization with
//! noisy range measurements" (SenSys 2004).
//!
//! A triangle is *robust* when b·sin²θ > d_min, b its shortest side and θ its
//! smallest angle (all from measured distances). A node i is localized when
//! it and three localized, mutually adjacent neighbours a, b, c form a robust
//! quad: all six distances measured and all four triangles abc, abi, aci, bci
//! robust. Its position is trilaterated from a, b, c, then refined by least
//! squares over all of its localized neighbours, starting from that solution.
//!
//! d_min: Moore et al. derive d_min from the noise level so that a flip needs
//! an error beyond the threshold with small probability, and use d_min ≈ 3σ
//! in their experiments. Our errors are bounded by ε (the clip bound, σ = δ
//! for the measurement part), so the default is **d_min = 3ε**: an error of ε
//! on each of the sides cannot fold a triangle of height ≳ b·sin²θ, and with
//! ε = δ it is Moore's 3σ. With ε = 0 it degenerates to "not collinear".
//! We tried d_min = 2ε first: with every side off by up to ε, a truly flat
//! triangle (sides 8.5, 9.4, 18.0) was measured as robust (b·sin²θ ≈ 1.07 >
//! 2ε = 1 at ε = 0.5) and the quad placed its fourth node 40 units away, on
//! the mirror side; 3ε rejects that case.
//! [`RobustQuad::with_dmin`] overrides it.
//!
//! `references`: as for `tla` (the best-conditioned pair of the fit's
//! anchors and a localized node adjacent to both, see
//! `tla::anchor_reference`), falling back to the quad (a, b, c).

use crate::methods::tla::{anchor_reference, initial_frame, localized_anchors, trilaterate};
use crate::methods::{InitialTriangle, Method, MethodError, Outcome};
use crate::network::{Network, NodeId};
use std::collections::VecDeque;

/// Robust-quad trilateration (Moore et al. 2004).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RobustQuad {
    d_min: Option<f64>,
}

impl RobustQuad {
    /// The method with d_min = 3ε (ε from the network).
    pub fn new() -> Self {
        Self { d_min: None }
    }

    /// The method with a fixed robustness threshold d_min.
    pub fn with_dmin(d_min: f64) -> Self {
        Self { d_min: Some(d_min) }
    }

    /// The threshold used for `network`.
    pub fn d_min(&self, network: &Network) -> f64 {
        self.d_min.unwrap_or(3.0 * network.eps())
    }
}

/// b·sin²θ of the triangle with sides `s` (b shortest, θ opposite it);
/// 0 when the sides violate the triangle inequality.
pub fn robustness(s: [f64; 3]) -> f64 {
    let mut s = s;
    s.sort_by(f64::total_cmp);
    let [b, l1, l2] = s;
    if l1 <= 0.0 || l2 <= 0.0 {
        return 0.0;
    }
    let c = (l1 * l1 + l2 * l2 - b * b) / (2.0 * l1 * l2);
    if !(-1.0..=1.0).contains(&c) {
        return 0.0;
    }
    b * (1.0 - c * c)
}

impl Method for RobustQuad {
    fn name(&self) -> &'static str {
        "robust-quad"
    }

    fn localize(
        &self,
        network: &Network,
        initial: InitialTriangle,
    ) -> Result<Outcome, MethodError> {
        let (tri, mut est) = initial_frame(network, initial)?;
        let n = network.len();
        let d_min = self.d_min(network);
        let robust = |a: NodeId, b: NodeId, c: NodeId| -> bool {
            match (
                network.distance(a, b),
                network.distance(a, c),
                network.distance(b, c),
            ) {
                (Some(x), Some(y), Some(z)) => robustness([x, y, z]) > d_min,
                _ => false,
            }
        };
        let mut refs: Vec<Option<[NodeId; 3]>> = vec![None; n];
        let mut queue: VecDeque<NodeId> = tri.iter().copied().collect();
        while let Some(j) = queue.pop_front() {
            for &(i, _) in network.neighbors(j) {
                if est[i].is_some() {
                    continue;
                }
                // Localized neighbours of i other than j, adjacent to j.
                let cands: Vec<NodeId> = network
                    .neighbors(i)
                    .iter()
                    .map(|&(k, _)| k)
                    .filter(|&k| k != j && est[k].is_some() && network.adjacent(j, k))
                    .collect();
                let mut found = None;
                'search: for (x, &a) in cands.iter().enumerate() {
                    if !robust(i, j, a) {
                        continue;
                    }
                    for &b in &cands[x + 1..] {
                        if network.adjacent(a, b)
                            && robust(j, a, b)
                            && robust(i, j, b)
                            && robust(i, a, b)
                        {
                            found = Some([j, a, b]);
                            break 'search;
                        }
                    }
                }
                let Some(quad) = found else { continue };
                let anchors: Vec<_> = quad
                    .iter()
                    .filter_map(|&k| Some((est[k]?, network.distance(i, k)?)))
                    .collect();
                let Some(start) = trilaterate(&anchors, None) else {
                    continue;
                };
                let all = localized_anchors(network, &est, i);
                let x = trilaterate(&all, Some(start)).unwrap_or(start);
                est[i] = Some(x);
                refs[i] = anchor_reference(network, &est, i, x).or(Some(quad));
                queue.push_back(i);
            }
        }
        Ok(Outcome {
            initial: tri,
            estimates: est,
            references: refs,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::methods::Point;

    fn net(points: &[Point], r: f64, eps: f64) -> Network {
        Network::from_positions(points, r, eps).unwrap()
    }

    #[test]
    fn robustness_of_known_triangles() {
        // Equilateral side 2: b = 2, θ = 60°, sin² = 3/4.
        assert!((robustness([2.0, 2.0, 2.0]) - 1.5).abs() < 1e-12);
        assert_eq!(robustness([1.0, 1.0, 3.0]), 0.0);
    }

    #[test]
    fn thin_quads_are_refused() {
        // Node 3 almost on line 0-1: triangle 0,1,3 is not robust at eps 1.
        let pts = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [5.0, 0.5]];
        let network = net(&pts, 100.0, 1.0);
        let out = RobustQuad::new()
            .localize(&network, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        assert!(out.estimates[3].is_none());
        let exact = net(&pts, 100.0, 0.0);
        let out = RobustQuad::new()
            .localize(&exact, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        let e = out.estimates[3].unwrap();
        assert!((e[0] - 5.0).abs() < 1e-7 && (e[1] - 0.5).abs() < 1e-7);
        assert!(out.references[3].is_some());
    }
}

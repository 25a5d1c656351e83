//! `sela`: trilateration extended by shadow edges, after Oliva, Panzieri,
//! Pascucci and Setola, "Sensor networks localization: extending
//! trilateration via shadow edges" (IEEE TAC 2015).
//!
//! A node with at least three localized, non-collinear neighbours is
//! trilaterated (least squares over all of them). Only when no node can be
//! trilaterated any more, a node with exactly two usable localized neighbours
//! o, p is bilaterated: of the two candidates, every one that lies within the
//! range r of a localized *non*-neighbour (a "shadow edge": not being
//! neighbours means being more than r apart) is dropped; the node is accepted
//! when exactly one candidate remains. The method knows r and ignores
//! measurement errors.
//!
//! `references`: for a bilaterated node, (o, p, j) with j the localized
//! non-neighbour nearest to the dropped candidate (the node that decided the
//! side); for trilaterated nodes, the anchors of the fit as in `tla`.

use crate::methods::tla::{bilaterate, initial_frame, trilaterate_to_fixed_point};
use crate::methods::{InitialTriangle, Method, MethodError, Outcome, Point};
use crate::network::{Network, NodeId};
use crate::point::dist;

/// Shadow-edge localization (Oliva et al. 2015) with common range `r`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sela {
    range: f64,
}

impl Sela {
    /// The method for a network with common communication range `range`.
    pub fn new(range: f64) -> Self {
        Self { range }
    }

    /// The communication range the method assumes.
    pub fn range(&self) -> f64 {
        self.range
    }
}

impl Method for Sela {
    fn name(&self) -> &'static str {
        "sela"
    }

    fn localize(
        &self,
        network: &Network,
        initial: InitialTriangle,
    ) -> Result<Outcome, MethodError> {
        let (tri, mut est) = initial_frame(network, initial)?;
        let n = network.len();
        let mut refs: Vec<Option<[NodeId; 3]>> = vec![None; n];
        loop {
            // Trilateration first, to a fixed point.
            trilaterate_to_fixed_point(network, &mut est, &mut refs);
            let mut changed = false;
            // Then one bilateration (the lowest id that succeeds), and back to
            // trilateration.
            for i in 0..n {
                if est[i].is_some() {
                    continue;
                }
                if let Some((x, r)) = self.bilaterate_node(network, &est, i) {
                    est[i] = Some(x);
                    refs[i] = r;
                    changed = true;
                    break;
                }
            }
            if !changed {
                break;
            }
        }
        Ok(Outcome {
            initial: tri,
            estimates: est,
            references: refs,
        })
    }
}

impl Sela {
    /// Shadow-edge bilateration of `i` from its two localized neighbours of
    /// lowest id (when it has exactly two, or more but all collinear, the
    /// first two are used).
    fn bilaterate_node(
        &self,
        network: &Network,
        est: &[Option<Point>],
        i: NodeId,
    ) -> Option<(Point, Option<[NodeId; 3]>)> {
        let loc: Vec<(NodeId, f64)> = network
            .neighbors(i)
            .iter()
            .copied()
            .filter(|&(j, _)| est[j].is_some())
            .collect();
        if loc.len() < 2 {
            return None;
        }
        let (o, d_o) = loc[0];
        let (p, d_p) = loc[1];
        let (po, pp) = (est[o]?, est[p]?);
        let (left, right) = bilaterate(po, pp, d_o, d_p)?;
        let same = dist(left, right) < 1e-9;
        // The localized non-neighbour nearest to a candidate, if within r.
        let shadow = |c: Point| -> Option<(NodeId, f64)> {
            let mut best: Option<(NodeId, f64)> = None;
            for (j, e) in est.iter().enumerate() {
                let Some(e) = e else { continue };
                if j == i || network.adjacent(i, j) {
                    continue;
                }
                let d = dist(c, *e);
                if d <= self.range && best.is_none_or(|(_, b)| d < b) {
                    best = Some((j, d));
                }
            }
            best
        };
        let (sl, sr) = (shadow(left), shadow(right));
        match (sl, sr) {
            (None, None) if same => Some((left, None)),
            (None, Some((j, _))) => Some((left, Some([o, p, j]))),
            (Some((j, _)), None) => Some((right, Some([o, p, j]))),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn net(points: &[Point], r: f64) -> Network {
        Network::from_positions(points, r, 0.0).unwrap()
    }

    #[test]
    fn shadow_edge_resolves_a_bilateration() {
        // 0, 1, 2 initial; node 3 sees only 0 and 1; its mirror image would be
        // within r of 2, which it does not see.
        let pts = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [5.0, -4.0]];
        let network = net(&pts, 11.0);
        assert!(!network.adjacent(2, 3));
        let out = Sela::new(11.0)
            .localize(&network, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        let e = out.estimates[3].unwrap();
        assert!(
            (e[0] - 5.0).abs() < 1e-9 && (e[1] + 4.0).abs() < 1e-9,
            "{e:?}"
        );
        assert_eq!(out.references[3], Some([0, 1, 2]));
    }

    #[test]
    fn no_shadow_no_decision() {
        // With a (wrongly) small assumed range, no candidate is shadowed.
        let pts = [[0.0, 0.0], [10.0, 0.0], [5.0, 8.0], [5.0, -9.0]];
        let network = net(&pts, 11.0);
        let out = Sela::new(0.5)
            .localize(&network, InitialTriangle::Given([0, 1, 2]))
            .unwrap();
        assert!(out.estimates[3].is_none());
    }
}

//! The polish pass: side-preserving re-refinement of every placed node once
//! localization has ended.

use super::Refinement;
use super::run::Run;
use crate::criterion::Criterion;
use crate::estimate::refine;
use crate::network::NodeId;
use crate::point::{Point, orient};

impl<C: Criterion> Run<'_, C> {
    /// Side-preserving global re-refinement (see
    /// [`LocalizerOptions::polish_passes`]).
    pub fn polish(&mut self) {
        let opts = self.loc.options;
        if opts.polish_passes == 0 || opts.refinement == Refinement::None {
            return;
        }
        let n = self.net.len();
        // Placed nodes in localization order, and for each node the nodes
        // whose reference contains it (compressed rows).
        let mut seq: Vec<NodeId> = (0..n).filter(|&i| self.provenance[i].is_some()).collect();
        seq.sort_unstable_by_key(|&i| self.nodes[i].step());
        let mut dep_off = vec![0usize; n + 1];
        for &j in &seq {
            if let Some(p) = &self.provenance[j] {
                for v in p.reference {
                    dep_off[v + 1] += 1;
                }
            }
        }
        for v in 0..n {
            dep_off[v + 1] += dep_off[v];
        }
        let mut fill = dep_off.clone();
        let mut deps = vec![0usize; dep_off[n]];
        for &j in &seq {
            if let Some(p) = &self.provenance[j] {
                for v in p.reference {
                    deps[fill[v]] = j;
                    fill[v] += 1;
                }
            }
        }
        let mut anchors = std::mem::take(&mut self.anchors);
        for _ in 0..opts.polish_passes {
            for &i in &seq {
                let Some(prov) = &self.provenance[i] else {
                    continue;
                };
                let [o, p, _] = prov.reference;
                let (Some(oh), Some(ph), Some(zi)) = (self.est(o), self.est(p), self.est(i)) else {
                    continue;
                };
                let side = orient(oh, ph, zi).signum();
                self.anchors_of(i, &mut anchors);
                let moved = refine(zi, &anchors, oh, ph, side, opts.refine_iterations);
                if moved == zi || !(moved[0].is_finite() && moved[1].is_finite()) {
                    continue;
                }
                self.set_estimate(i, moved);
                let ok = self.side_holds(i)
                    && deps[dep_off[i]..dep_off[i + 1]]
                        .iter()
                        .all(|&j| self.side_holds(j));
                if !ok {
                    self.set_estimate(i, zi);
                }
            }
        }
        self.anchors = anchors;
    }

    /// True when the estimates of `j` and its reference show the certified
    /// side (docs/design.md §1: the orientation product equals the verdict's),
    /// with both points clearly off line ô–p̂.
    fn side_holds(&self, j: NodeId) -> bool {
        crate::estimate::side_holds_by(|v| self.est(v), j, self.provenance[j].as_ref())
    }

    /// Moves the estimate of placed node `i` to `z` (its step is kept).
    fn set_estimate(&mut self, i: NodeId, z: Point) {
        if let Some((_, step)) = self.nodes[i].placed {
            self.nodes[i].placed = Some((z, step));
        }
    }
}

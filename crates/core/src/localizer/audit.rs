//! The search audit ([`LocalizerOptions::audit`](super::LocalizerOptions::audit)):
//! after a run, every reference of every node left unlocalized whose
//! members are all localized is handed to the criterion; those it decides
//! are references the search skipped. The audit re-derives the references
//! from scratch (every pair of localized neighbours as the base, no
//! screening), so it checks the search's bookkeeping instead of sharing it.

use super::run::Run;
use crate::criterion::Criterion;
use crate::network::NodeId;
use crate::point::orient;
use crate::{LocalConfig, Verdict};

use super::screen::norm;

impl<C: Criterion> Run<'_, C> {
    /// The number of decidable references of unlocalized nodes.
    pub fn skipped_decidable(&mut self) -> u64 {
        let net = self.net;
        let mut count = 0;
        for i in 0..net.len() {
            if self.nodes[i].placed.is_some() {
                continue;
            }
            let stamp = self.mark_neighbors(i);
            let base: Vec<(NodeId, f64)> = net
                .neighbors(i)
                .iter()
                .copied()
                .filter(|&(j, _)| self.nodes[j].placed.is_some())
                .collect();
            for (a, &(o, oi)) in base.iter().enumerate() {
                for &(p, pi) in &base[a + 1..] {
                    let Some((op, oh, ph)) = self.usable_base(o, p) else {
                        continue;
                    };
                    let base_len = norm(ph[0] - oh[0], ph[1] - oh[1]);
                    for (q, oq, pq) in net.common_neighbors(o, p) {
                        let Some(qh) = self.est(q).filter(|_| q != i) else {
                            continue;
                        };
                        let oq_len = norm(qh[0] - oh[0], qh[1] - oh[1]);
                        if !(orient(oh, ph, qh).abs() > 1e-9 * base_len * oq_len) {
                            continue;
                        }
                        let Some(third) = self.third_constraint(q, i, stamp) else {
                            continue;
                        };
                        let Ok(cfg) = LocalConfig::new(net.eps(), op, oq, pq, oi, pi, third) else {
                            continue;
                        };
                        if let Ok(d) = self.loc.criterion.decide(&cfg)
                            && matches!(d.verdict, Verdict::Same | Verdict::Opposite)
                        {
                            count += 1;
                        }
                    }
                }
            }
        }
        count
    }
}

//! Decisions carried from the previous epoch of a tracked swarm
//! ([`Theorem::Carried`](crate::provenance::Theorem::Carried),
//! docs/geometry.md §12 "Carried sides"): the first stage of a tracker's
//! pipeline. A carried node is accepted with its previous reference and
//! verdict as soon as o, p and q are placed in this run, and placed on
//! that side as a decided node is; the rest go on to the criteria.

use super::Run;
use crate::criterion::Criterion;
use crate::localizer::pipeline::{Found, Stage};
use crate::localizer::screen::Candidate;
use crate::network::NodeId;
use crate::provenance::Provenance;

/// The carried decisions as a stage: one per node, checked against the
/// run's network by [`Localizer::localize_carried`](crate::localizer::Localizer::localize_carried).
pub(in crate::localizer) struct CarriedStage<'c> {
    pub carried: &'c [Option<Provenance>],
}

impl<C: Criterion> Stage<C> for CarriedStage<'_> {
    type Cache = ();
    type State = ();

    fn start(&self, _: usize) {}

    fn visit(
        &self,
        run: &mut Run<'_, C>,
        i: NodeId,
        _: u32,
        _: &mut (),
        _: &mut (),
    ) -> Option<Found> {
        let prov = self.carried.get(i)?.as_ref()?;
        let [o, p, q] = prov.reference;
        run.est(q)?;
        let (op, _, _) = run.usable_base(o, p)?;
        let d = |a, b| run.net.distance(a, b);
        let cand = Candidate {
            score: 0.0,
            swapped: false,
            o,
            p,
            q,
            op,
            oq: d(o, q)?,
            pq: d(p, q)?,
            oi: d(o, i)?,
            pi: d(p, i)?,
            third: prov.config.third,
        };
        let estimate = run.estimate(i, &cand, prov.verdict)?;
        Some(Found {
            provenance: prov.clone(),
            estimate,
        })
    }
}

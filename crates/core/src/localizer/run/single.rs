//! The single checks (Theorems 1–2 with the localizer's [`Criterion`]):
//! the first stage of the [`Pipeline`](crate::localizer::pipeline::Pipeline),
//! run at every visit on the references new since the node's previous one.

use super::Run;
use crate::criterion::{CheckCache, Criterion};
use crate::localizer::LocalizeStats;
use crate::localizer::pipeline::{Found, Stage};
use crate::localizer::screen::{Base, Candidate, Screen, norm, screen};
use crate::localizer::suspects::reference_violation;
use crate::network::NodeId;
use crate::point::orient;
use crate::provenance::{FaultCase, FaultEvidence, Theorem};
use crate::{Decision, LocalConfig, Verdict};

/// The single checks as a stage.
pub(in crate::localizer) struct SingleStage;

/// The single checks' decisions per (i, o, p, q), with the configuration
/// each was decided on: a later search (a retry of the node, another run
/// of the same localization) that asks the same configuration again gets
/// the decision the criterion gave.
pub(in crate::localizer) type SingleVerdicts =
    std::collections::HashMap<[NodeId; 4], (LocalConfig, Decision)>;

/// What the single checks keep for one run.
pub(in crate::localizer) struct SingleState<K> {
    /// The criterion's cache (R_q of recent references: many nodes are
    /// checked against the same one in quick succession).
    regions: K,
    /// Criterion calls spent per node (against
    /// [`LocalizerOptions::max_checks_per_node`](crate::localizer::LocalizerOptions::max_checks_per_node)).
    checks: Vec<u32>,
}

/// The stage's cache and state, borrowed for one visit.
struct Books<'b, C: Criterion> {
    verdicts: &'b mut SingleVerdicts,
    state: &'b mut SingleState<C::Cache>,
    /// [`LocalizerOptions::max_checks_per_node`](crate::localizer::LocalizerOptions::max_checks_per_node).
    budget: usize,
}

impl<C: Criterion> Books<'_, C> {
    /// Whether `i` may still be checked.
    fn within_budget(&self, i: NodeId) -> bool {
        (self.state.checks[i] as usize) < self.budget
    }
}

impl<C: Criterion> Stage<C> for SingleStage {
    type Cache = SingleVerdicts;
    type State = SingleState<C::Cache>;

    fn start(&self, nodes: usize) -> Self::State {
        SingleState {
            regions: C::Cache::default(),
            checks: vec![0; nodes],
        }
    }

    /// Tries the new references of `i`, clearly decisive ones at once, the
    /// rest best-ranked first; the first decided one.
    fn visit(
        &self,
        run: &mut Run<'_, C>,
        i: NodeId,
        since: u32,
        cache: &mut SingleVerdicts,
        state: &mut Self::State,
    ) -> Option<Found> {
        let mut books = Books {
            verdicts: cache,
            state,
            budget: run.loc.options.max_checks_per_node,
        };
        let mut cands = std::mem::take(&mut run.cands);
        cands.clear();
        let found = match run.new_references(i, since, &mut cands, &mut books) {
            Some(found) => Some(found),
            None => run.decide_ranked(i, &mut cands, &mut books),
        };
        run.cands = cands;
        found
    }

    fn finish(&self, state: &Self::State, stats: &mut LocalizeStats) {
        stats.reused_regions = state.regions.hits();
    }
}

impl<C: Criterion> Run<'_, C> {
    /// Enumerates the references of `i` with at least one member localized
    /// after clock `t` into `cands`, screened and scored. A reference scoring
    /// at least [`LocalizerOptions::early_score`](crate::localizer::LocalizerOptions::early_score)
    /// is checked at once (in dense networks it almost always decides, and
    /// ranking everything would cost more than the check); the first one
    /// that decides ends the enumeration and is returned.
    fn new_references(
        &mut self,
        i: NodeId,
        t: u32,
        cands: &mut Vec<Candidate>,
        books: &mut Books<'_, C>,
    ) -> Option<Found> {
        let net = self.net;
        let opts = self.loc.options;
        let stamp = self.mark_neighbors(i);
        let mut base = std::mem::take(&mut self.base);
        base.clear();
        base.extend(net.neighbors(i).iter().filter_map(|&(j, d)| {
            let step = self.nodes[j].step();
            (step != 0).then_some((j, d, step))
        }));
        base.sort_unstable_by_key(|&(j, _, step)| (step, j));
        base.truncate(opts.max_base_neighbors.max(2));
        let mut found = None;
        // Every pair of localized neighbours, in both orders: the regions
        // of (o, p) and (p, o) are different outer approximations of the
        // same set (p's uncertainty is swept, o's is not), and either may
        // decide. The earlier-localized end as o is tried first.
        let pairs = (0..base.len())
            .flat_map(|a| (a + 1..base.len()).map(move |b| (a, b)))
            .flat_map(|(a, b)| [(a, b, false), (b, a, true)]);
        'pairs: for (a, b, swapped) in pairs {
            let (o, oi, step_o) = base[a];
            let (p, pi, step_p) = base[b];
            let Some((op, oh, ph)) = self.usable_base(o, p) else {
                continue;
            };
            let base_len = norm(ph[0] - oh[0], ph[1] - oh[1]);
            let base_new = step_o.max(step_p) > t;
            let geometry = Base::new(op, oi, pi);
            for (q, oq, pq) in net.common_neighbors(o, p) {
                let step_q = self.nodes[q].step();
                if step_q == 0 || q == i || !(base_new || step_q > t) {
                    continue;
                }
                self.nodes[i].seen = true;
                self.stats.candidates += 1;
                let Some(qh) = self.est(q) else { continue };
                // q̂ must be clearly off line ô–p̂ to define a side.
                let oq_len = norm(qh[0] - oh[0], qh[1] - oh[1]);
                if !(orient(oh, ph, qh).abs() > 1e-9 * base_len * oq_len) {
                    continue;
                }
                let Some(third) = self.third_constraint(q, i, stamp) else {
                    // D_qi ≤ 0 excludes nothing.
                    self.stats.screened += 1;
                    continue;
                };
                let score = match screen(&geometry, oq, pq, third, self.eps) {
                    Screen::SurelyAmbiguous => {
                        self.stats.screened += 1;
                        continue;
                    }
                    Screen::Score(s) => s,
                };
                let cand = Candidate {
                    score,
                    swapped,
                    o,
                    p,
                    q,
                    op,
                    oq,
                    pq,
                    oi,
                    pi,
                    third,
                };
                if !swapped && score >= opts.early_score && books.within_budget(i) {
                    if let Some(f) = self.check(i, &cand, books) {
                        found = Some(f);
                        break 'pairs;
                    }
                } else {
                    cands.push(cand);
                }
            }
        }
        self.base = base;
        found
    }

    /// Decides `i` from its candidate references, best score first (ties in
    /// enumeration order), those with the base in localization order before
    /// the swapped ones, within the node's budget of criterion calls;
    /// references the budget leaves untried are counted
    /// ([`LocalizeStats::over_budget`](crate::localizer::LocalizeStats::over_budget)).
    fn decide_ranked(
        &mut self,
        i: NodeId,
        cands: &mut [Candidate],
        books: &mut Books<'_, C>,
    ) -> Option<Found> {
        cands.sort_by(|a, b| a.swapped.cmp(&b.swapped).then(b.score.total_cmp(&a.score)));
        for (k, cand) in cands.iter().enumerate() {
            if !books.within_budget(i) {
                self.stats.over_budget += (cands.len() - k) as u64;
                return None;
            }
            if let Some(found) = self.check(i, cand, books) {
                return Some(found);
            }
        }
        None
    }

    /// Runs the criterion on one reference; `Some` when it decides a side.
    fn check(&mut self, i: NodeId, cand: &Candidate, books: &mut Books<'_, C>) -> Option<Found> {
        if self.reads_banned(i, cand) {
            return None;
        }
        let Ok(cfg) = self.config(i, cand) else {
            self.stats.errors += 1;
            return None;
        };
        self.stats.checks += 1;
        books.state.checks[i] += 1;
        let key = [i, cand.o, cand.p, cand.q];
        let decided = match books.verdicts.get(&key) {
            Some(&(asked, decision)) if asked == cfg => Ok(decision),
            _ => {
                let decided = self
                    .loc
                    .criterion
                    .decide_cached(&cfg, &mut books.state.regions);
                if let Ok(decision) = decided {
                    books.verdicts.insert(key, (cfg, decision));
                }
                decided
            }
        };
        match decided {
            Ok(decision) => match decision.verdict {
                Verdict::Same | Verdict::Opposite => {
                    let faults = match self.fault_evidence(i, cand, decision.verdict) {
                        Ok(faults) => faults,
                        Err(()) => {
                            self.stats.fault_rejected += 1;
                            return None;
                        }
                    };
                    self.place_decided(i, cand, cfg, decision, faults)
                }
                Verdict::Ambiguous => {
                    self.stats.ambiguous += 1;
                    None
                }
                Verdict::Inconsistent => {
                    self.stats.inconsistent += 1;
                    self.nodes[i].inconsistent = true;
                    let reference = [cand.o, cand.p, cand.q];
                    if let Some(v) =
                        reference_violation(self.net, &self.loc.criterion, reference, i)
                    {
                        self.violations.push(v);
                    }
                    None
                }
            },
            Err(_) => {
                self.stats.errors += 1;
                None
            }
        }
    }

    /// `i` placed by a decided reference, with the evidence of its fault
    /// budget; `None` (an error counted) when the estimate is not finite.
    fn place_decided(
        &mut self,
        i: NodeId,
        cand: &Candidate,
        cfg: LocalConfig,
        decision: Decision,
        faults: Option<FaultEvidence>,
    ) -> Option<Found> {
        let Some(z) = self.estimate(i, cand, decision.verdict) else {
            self.stats.errors += 1;
            return None;
        };
        let mut found = Found::new(cand, cfg, decision, Theorem::of(&cfg), z);
        found.provenance.faults = faults;
        Some(found)
    }

    /// Under a fault budget K > 0 ([`LocalizerOptions::faults`](crate::localizer::LocalizerOptions::faults)),
    /// the evidence that `verdict` of `i` for `cand` survives any K wrong
    /// readings ([`FaultEvidence`]); `Ok(None)` without a budget, `Err`
    /// when the cases do not certify it.
    fn fault_evidence(
        &mut self,
        i: NodeId,
        cand: &Candidate,
        verdict: Verdict,
    ) -> Result<Option<FaultEvidence>, ()> {
        let budget = self.loc.options.faults;
        if budget == 0 {
            return Ok(None);
        }
        let reference = [cand.o, cand.p, cand.q];
        let configs = FaultEvidence::configs(self.net, reference, i, budget).ok_or(())?;
        let mut cases = Vec::with_capacity(configs.len());
        for (blamed, config) in configs {
            self.stats.checks += 1;
            let got = self.loc.criterion.decide(&config).map_err(|_| ())?.verdict;
            if got != verdict && got != Verdict::Inconsistent {
                return Err(());
            }
            cases.push(FaultCase {
                blamed,
                config,
                verdict: got,
            });
        }
        let evidence = FaultEvidence { budget, cases };
        if evidence.certifies(verdict) {
            Ok(Some(evidence))
        } else {
            Err(())
        }
    }
}

//! [`FaultEvidence`]: what a decision taken under a fault budget K rests
//! on, and the one home of how its configurations are read off a network.
//!
//! A decision of i relative to q across o–p reads at most six readings
//! (o–p, o–q, p–q, o–i, p–i and q–i when measured) and, for Theorem 1, the
//! bound D of the absent q–i. Under a budget K it is accepted only if every
//! way of blaming at most K of those readings still decides the same side:
//! for each set F of at most K of them, the configuration with the
//! readings of F replaced by what the rest of the network implies for
//! their pairs under the K − |F| faults left ([`FaultEvidence::configs`]),
//! and D raised from the (K + 1)-th longest link instead of the longest
//! ([`robust_max_lower`]). Whatever readings are wrong, one of these
//! configurations is the one with exactly the wrong readings of the
//! decision replaced, and every interval of it holds the truth
//! (docs/geometry.md §13).

use serde::{Deserialize, Serialize};

use super::through;
use crate::bi_boundary::absent_lower;
use crate::network::{Network, NodeId, link_band};
use crate::{LocalConfig, Measurement, ThirdConstraint, Verdict};

/// The configurations a decision under a fault budget was checked on, with
/// their verdicts ([`crate::provenance::Provenance::faults`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FaultEvidence {
    /// The budget K: how many readings may be wrong.
    pub budget: u32,
    /// One case per set of at most K readings of the decision, the empty
    /// set first.
    pub cases: Vec<FaultCase>,
}

/// One case of a [`FaultEvidence`]: the readings blamed, the
/// configuration without them, and what the criterion said of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FaultCase {
    /// The pairs whose readings are replaced (each `[a, b]` with a < b).
    pub blamed: Vec<[NodeId; 2]>,
    /// The configuration with those readings replaced by their implied
    /// intervals.
    pub config: LocalConfig,
    /// Its verdict: the decided side, or `Inconsistent` (the blamed set
    /// cannot be the wrong one: the rest contradicts itself).
    pub verdict: Verdict,
}

impl FaultEvidence {
    /// Whether the cases certify `verdict`: each decides it or is
    /// inconsistent, and at least one decides it. Under at most K wrong
    /// readings, the case blaming exactly the wrong readings of the
    /// decision holds the truth, so it is consistent and decides the true
    /// side.
    ///
    /// ```
    /// use afala_core::provenance::{FaultCase, FaultEvidence};
    /// use afala_core::{LocalConfig, ThirdConstraint, Verdict};
    /// let config = LocalConfig::new(0.1, 10.0, 9.0, 8.0, 7.0, 6.0, ThirdConstraint::qi(5.0))?;
    /// let case = |verdict| FaultCase { blamed: vec![], config, verdict };
    /// let ev = FaultEvidence { budget: 1, cases: vec![case(Verdict::Same), case(Verdict::Inconsistent)] };
    /// assert!(ev.certifies(Verdict::Same));
    /// assert!(!ev.certifies(Verdict::Opposite));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn certifies(&self, verdict: Verdict) -> bool {
        matches!(verdict, Verdict::Same | Verdict::Opposite)
            && self
                .cases
                .iter()
                .all(|c| c.verdict == verdict || c.verdict == Verdict::Inconsistent)
            && self.cases.iter().any(|c| c.verdict == verdict)
    }

    /// The cases of node `i` with `reference` in `net` under budget `k`,
    /// without their verdicts: every set F of at most `k` of the
    /// decision's readings ([`decision_readings`]), the empty set first
    /// and then by size, each with its configuration. `None` when a pair of
    /// the reference is not measured, D is unavailable, a blamed pair has
    /// fewer than K − |F| + 1 nodes to imply it through, or a
    /// configuration is invalid: the decision then cannot be certified
    /// under the budget.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::provenance::FaultEvidence;
    /// // A 3 × 3 grid 10 apart, every pair within 25 measured.
    /// let pts: Vec<[f64; 2]> = (0..9).map(|k| [10.0 * (k % 3) as f64, 10.0 * (k / 3) as f64]).collect();
    /// let mut edges = Vec::new();
    /// for a in 0..9 { for b in a + 1..9 {
    ///     let d = (pts[a][0] - pts[b][0]).hypot(pts[a][1] - pts[b][1]);
    ///     if d < 25.0 { edges.push(Edge { a, b, distance: d }); }
    /// } }
    /// let net = Network::new(9, 0.1, &edges)?;
    /// let cases = FaultEvidence::configs(&net, [0, 1, 3], 4, 1).unwrap();
    /// // Six readings (q–i measured): the empty set and each one alone.
    /// assert_eq!(cases.len(), 7);
    /// assert!(cases[0].0.is_empty() && cases[1].0.len() == 1);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn configs(
        net: &Network,
        reference: [NodeId; 3],
        i: NodeId,
        k: u32,
    ) -> Option<Vec<(Vec<[NodeId; 2]>, LocalConfig)>> {
        let [o, p, q] = reference;
        if [o, p, q, i].iter().any(|&v| v >= net.len()) {
            return None;
        }
        let readings = decision_readings(net, reference, i)?;
        let members = [o, p, q, i];
        let mut out = Vec::new();
        for blamed in subsets(readings.len(), k as usize) {
            let left = k - blamed.len() as u32;
            let blamed_pairs: Vec<[NodeId; 2]> = blamed.iter().map(|&b| readings[b]).collect();
            let value = |a: NodeId, b: NodeId| -> Option<Measurement> {
                if blamed_pairs.contains(&pair(a, b)) {
                    implied_robust(net, a, b, &members, left)
                } else {
                    net.measurement(a, b)
                }
            };
            let third = match net.measurement(q, i) {
                Some(_) => ThirdConstraint::Measured(value(q, i)?),
                None => ThirdConstraint::RangeLower(absent_lower(
                    net,
                    |v| robust_max_lower(net, v, k),
                    q,
                    i,
                )?),
            };
            let config = LocalConfig::from_measurements(
                Some(net.eps()),
                [
                    value(o, p)?,
                    value(o, q)?,
                    value(p, q)?,
                    value(o, i)?,
                    value(p, i)?,
                ],
                third,
            )
            .ok()?;
            out.push((blamed_pairs, config));
        }
        Some(out)
    }
}

/// The pair a–b as `[min, max]`, the form suspects and blamed readings use.
pub(crate) fn pair(a: NodeId, b: NodeId) -> [NodeId; 2] {
    [a.min(b), a.max(b)]
}

/// The readings a decision of `i` with `reference` reads, as pairs: o–p,
/// o–q, p–q, o–i, p–i, and q–i when it is measured. `None` when one of the
/// first five is not measured.
pub fn decision_readings(
    net: &Network,
    [o, p, q]: [NodeId; 3],
    i: NodeId,
) -> Option<Vec<[NodeId; 2]>> {
    let mut out = Vec::with_capacity(6);
    for (a, b) in [(o, p), (o, q), (p, q), (o, i), (p, i)] {
        net.measurement(a, b)?;
        out.push(pair(a, b));
    }
    if net.measurement(q, i).is_some() {
        out.push(pair(q, i));
    }
    Some(out)
}

/// L of node `v` when up to `k` readings may be wrong: the (k + 1)-th
/// largest lower end of its links (at least one of the k + 1 largest is
/// right, and its true distance is at most the range), capped by
/// [`Network::max_neighbor_lower`]. `None` with at most k links.
pub fn robust_max_lower(net: &Network, v: NodeId, k: u32) -> Option<f64> {
    let mut lows: Vec<f64> = net
        .try_neighbors(v)?
        .iter()
        .filter_map(|&(u, _)| link_band(net, v, u).map(|b| b.inner()))
        .collect();
    let k = k as usize;
    if lows.len() <= k {
        return None;
    }
    lows.sort_unstable_by(|a, b| b.total_cmp(a));
    Some(lows[k].min(net.max_neighbor_lower(v)?))
}

/// The interval of |a − b| implied through the common neighbours of a and
/// b outside `members` when up to `k` of those paths may hold a wrong
/// reading: the (k + 1)-th largest lower end and the (k + 1)-th smallest
/// upper end of the triangle-inequality intervals ([`through`]). The paths
/// through distinct nodes share no reading, so at most k of them are
/// wrong, and every right one holds the truth. `None` with at most k paths.
fn implied_robust(
    net: &Network,
    a: NodeId,
    b: NodeId,
    members: &[NodeId],
    k: u32,
) -> Option<Measurement> {
    let (mut lows, mut highs) = (Vec::new(), Vec::new());
    for (u, _, _) in net.common_neighbors(a, b) {
        if members.contains(&u) {
            continue;
        }
        if let Some((lo, hi)) = through(net, a, u, b) {
            lows.push(lo);
            highs.push(hi);
        }
    }
    let k = k as usize;
    if lows.len() <= k {
        return None;
    }
    lows.sort_unstable_by(|x, y| y.total_cmp(x));
    highs.sort_unstable_by(|x, y| x.total_cmp(y));
    let (lo, hi) = (lows[k].max(0.0), highs[k]);
    (lo <= hi && hi.is_finite()).then_some(Measurement::Interval([lo, hi]))
}

/// The subsets of `0..n` of at most `k` elements, the empty set first, then
/// by size, each in increasing order.
fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    let mut out = vec![Vec::new()];
    let mut start = 0;
    for _ in 0..k.min(n) {
        let end = out.len();
        for s in start..end {
            let from = out[s].last().map_or(0, |&l| l + 1);
            for e in from..n {
                let mut next = out[s].clone();
                next.push(e);
                out.push(next);
            }
        }
        start = end;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsets_count_the_binomials() {
        assert_eq!(subsets(6, 0).len(), 1);
        assert_eq!(subsets(6, 1).len(), 7);
        assert_eq!(subsets(6, 2).len(), 22);
        assert_eq!(subsets(2, 5).len(), 4);
        assert_eq!(subsets(3, 2)[4], vec![0, 1]);
    }
}

//! Suspect readings: every inconsistency the localizer meets names the
//! readings that can explain it, so that a reading beyond its bound is
//! never silent.
//!
//! Three inconsistencies are certain (they cannot happen with every
//! reading within its bound):
//!
//! * a measured triangle whose intervals violate the triangle inequality
//!   (one side's lower end above the sum of the other two upper ends);
//! * a reading whose lower end is beyond the range its ends were given
//!   (a linked pair is within range);
//! * a reference whose regions the criterion found empty
//!   ([`Verdict::Inconsistent`](crate::Verdict::Inconsistent)).
//!
//! Each names a set of readings one of which must be wrong. The suspects
//! are a small set of readings that explains them all, chosen greedily:
//! the reading in the most unexplained sets first (a long outlier on one
//! link makes every triangle and reference through it inconsistent, so it
//! is the one picked, not its honest neighbours).

use std::collections::{HashMap, HashSet};

use serde::{Deserialize, Serialize};

use crate::criterion::Criterion;
use crate::network::{Network, NodeId, link_band};
use crate::provenance::{FaultEvidence, Provenance, Theorem, decision_readings};

/// A reading the localizer found inconsistent with the others: the pair
/// a–b (a < b) and why.
///
/// ```
/// use afala_core::localizer::{Suspect, SuspectWhy};
/// let s = Suspect { a: 1, b: 4, why: SuspectWhy::TriangleInequality };
/// assert_eq!(serde_json::to_string(&s)?, r#"{"a":1,"b":4,"why":"triangle_inequality"}"#);
/// # Ok::<(), serde_json::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Suspect {
    /// The smaller end.
    pub a: NodeId,
    /// The larger end.
    pub b: NodeId,
    /// The first inconsistency it explains.
    pub why: SuspectWhy,
}

/// What made a reading a [`Suspect`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SuspectWhy {
    /// Its lower end is beyond the range of its ends.
    BeyondRange,
    /// A measured triangle through it violates the triangle inequality.
    TriangleInequality,
    /// A reference reading it had empty regions.
    InconsistentReference,
}

/// A set of readings (pairs a < b) one of which must be wrong.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Violation {
    pub readings: Vec<[NodeId; 2]>,
    pub why: SuspectWhy,
}

/// The inconsistencies of the measurements alone: the readings beyond
/// their range and the measured triangles violating the triangle
/// inequality. Each triangle is visited once (from its smallest pair).
pub(super) fn network_violations(net: &Network) -> Vec<Violation> {
    let band = |a, b| link_band(net, a, b).map(|m| (m.inner(), m.outer()));
    let mut out = Vec::new();
    for a in 0..net.len() {
        for &(b, _) in net.neighbors(a) {
            if b <= a {
                continue;
            }
            let Some(ab) = band(a, b) else { continue };
            if let (Some(ra), Some(rb)) = (net.range(a), net.range(b))
                && ab.0 > ra.min(rb)
            {
                out.push(Violation {
                    readings: vec![[a, b]],
                    why: SuspectWhy::BeyondRange,
                });
            }
            for (c, _, _) in net.common_neighbors(a, b) {
                if c <= b {
                    continue;
                }
                let (Some(ac), Some(bc)) = (band(a, c), band(b, c)) else {
                    continue;
                };
                // Rounded so that a triangle exactly on the limit is kept.
                let over =
                    |x: (f64, f64), y: (f64, f64), z: (f64, f64)| x.0 > (y.1 + z.1) * (1.0 + 1e-12);
                if over(ab, ac, bc) || over(ac, ab, bc) || over(bc, ab, ac) {
                    out.push(Violation {
                        readings: vec![[a, b], [a, c], [b, c]],
                        why: SuspectWhy::TriangleInequality,
                    });
                }
            }
        }
    }
    out
}

/// The violation of an inconsistent reference of `i`: the readings that
/// can explain it. Each reading of the decision is blamed alone (replaced
/// by what its other paths imply, [`FaultEvidence::configs`]); those whose
/// blame leaves the criterion consistent are named. When the configuration
/// is consistent with no reading blamed but with D taken from the second
/// longest link, the longest links of q and i (which set D) are named
/// instead. All the readings when nothing narrows them.
pub(super) fn reference_violation(
    net: &Network,
    criterion: &impl Criterion,
    reference: [NodeId; 3],
    i: NodeId,
) -> Option<Violation> {
    let all = decision_readings(net, reference, i)?;
    let consistent = |c: &crate::LocalConfig| {
        criterion
            .decide(c)
            .is_ok_and(|d| d.verdict != crate::Verdict::Inconsistent)
    };
    let mut readings: Vec<[NodeId; 2]> = Vec::new();
    if let Some(cases) = FaultEvidence::configs(net, reference, i, 1) {
        let [_, _, q] = reference;
        let absent_qi = net.measurement(q, i).is_none();
        if absent_qi && cases.first().is_some_and(|(_, c)| consistent(c)) {
            readings.extend([q, i].iter().filter_map(|&v| longest_link(net, v)));
        } else {
            readings.extend(
                cases
                    .iter()
                    .skip(1)
                    .filter(|(_, c)| consistent(c))
                    .flat_map(|(blamed, _)| blamed.iter().copied()),
            );
        }
    }
    if readings.is_empty() {
        readings = all;
    }
    Some(Violation {
        readings,
        why: SuspectWhy::InconsistentReference,
    })
}

/// The link of `v` with the largest lower end (the one that sets L).
fn longest_link(net: &Network, v: NodeId) -> Option<[NodeId; 2]> {
    net.try_neighbors(v)?
        .iter()
        .filter_map(|&(u, _)| link_band(net, v, u).map(|b| (b.inner(), u)))
        .max_by(|x, y| x.0.total_cmp(&y.0))
        .map(|(_, u)| [v.min(u), v.max(u)])
}

/// A small set of readings meeting every violation (greedy: the reading
/// in the most unmet ones first; among those, the one whose reading
/// disagrees most with the estimates, `residual`; then the smaller pair),
/// each with the reason of the first violation it met; sorted by pair.
///
/// The residual only orders readings that explain as many violations: a
/// violation names readings one of which must be wrong, and which of them
/// is chosen changes no soundness argument (what rests on any suspect is
/// re-decided). A long outlier on a link met by one measured triangle
/// ties with its two honest sides; the solve, pulled by the honest
/// majority of the readings, misses it by most.
pub(super) fn explain(
    violations: &[Violation],
    residual: impl Fn([NodeId; 2]) -> f64,
) -> Vec<Suspect> {
    let mut met = vec![false; violations.len()];
    let mut out = Vec::new();
    loop {
        let mut counts: HashMap<[NodeId; 2], (usize, usize)> = HashMap::new();
        for (k, v) in violations.iter().enumerate() {
            if met[k] {
                continue;
            }
            for &r in &v.readings {
                counts.entry(r).or_insert((0, k)).0 += 1;
            }
        }
        let Some((&[a, b], &(_, first))) = counts.iter().max_by(|x, y| {
            x.1.0
                .cmp(&y.1.0)
                .then(residual(*x.0).total_cmp(&residual(*y.0)))
                .then(y.0.cmp(x.0))
        }) else {
            break;
        };
        for (k, v) in violations.iter().enumerate() {
            if !met[k] && v.readings.contains(&[a, b]) {
                met[k] = true;
            }
        }
        out.push(Suspect {
            a,
            b,
            why: violations[first].why,
        });
    }
    out.sort_unstable();
    out
}

/// How far the reading of a–b is from the distance of the estimates of a
/// and b (0 when either is not estimated or the pair is not measured).
pub(super) fn residual(
    net: &Network,
    estimates: &[Option<crate::Point>],
    [a, b]: [NodeId; 2],
) -> f64 {
    match (
        estimates.get(a).copied().flatten(),
        estimates.get(b).copied().flatten(),
        net.distance(a, b),
    ) {
        (Some(x), Some(y), Some(d)) => (crate::point::dist(x, y) - d).abs(),
        _ => 0.0,
    }
}

/// The readings of `net` between nodes of a decision (the reference, the
/// node, its joint neighbours and patch members): a superset of what the
/// decision read directly. Theorems 3 and 4 also read intervals implied
/// through other nodes, which this does not list ([`rests_on`] refuses
/// them).
fn touched(net: &Network, prov: &Provenance, i: NodeId) -> Vec<[NodeId; 2]> {
    let [o, p, q] = prov.reference;
    let mut nodes = vec![o, p, q, i];
    nodes.extend(prov.joint.iter().chain(&prov.chain).map(|j| j.node));
    if let Some(patch) = &prov.patch {
        nodes.extend(&patch.members);
    }
    let mut out = Vec::new();
    for (k, &a) in nodes.iter().enumerate() {
        for &b in &nodes[k + 1..] {
            if a != b && net.measurement(a, b).is_some() {
                out.push([a.min(b), a.max(b)]);
            }
        }
    }
    out
}

/// Whether the decision of `i` may rest on a reading of `banned`: one of
/// its readings is banned, or it is a theorem 3 or 4 decision (whose
/// implied intervals read further readings) while anything is banned.
pub(super) fn rests_on(
    net: &Network,
    prov: &Provenance,
    i: NodeId,
    banned: &HashSet<[NodeId; 2]>,
) -> bool {
    !banned.is_empty()
        && (matches!(
            prov.theorem,
            Theorem::Three | Theorem::Four | Theorem::Carried
        ) || touched(net, prov, i).iter().any(|r| banned.contains(r)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::network::Edge;

    #[test]
    fn a_long_reading_is_the_one_explaining_its_triangles() {
        // A square with both diagonals; 0–2 read 10 long.
        let s = 10.0 * 2f64.sqrt();
        let e = |a, b, distance| Edge { a, b, distance };
        let edges = [
            e(0, 1, 10.0),
            e(1, 2, 10.0),
            e(2, 3, 10.0),
            e(0, 3, 10.0),
            e(0, 2, s + 10.0),
            e(1, 3, s),
        ];
        let net = Network::new(4, 0.1, &edges).unwrap();
        let violations = network_violations(&net);
        assert_eq!(violations.len(), 2);
        let suspects = explain(&violations, |_| 0.0);
        assert_eq!(
            suspects,
            vec![Suspect {
                a: 0,
                b: 2,
                why: SuspectWhy::TriangleInequality
            }]
        );
        assert!(explain(&[], |_| 0.0).is_empty());
    }

    #[test]
    fn a_tie_goes_to_the_reading_the_estimates_miss_most() {
        let t = |r: [NodeId; 2]| Violation {
            readings: vec![[0, 1], [0, 2], r],
            why: SuspectWhy::TriangleInequality,
        };
        let one = [t([1, 2])];
        let by_pair = explain(&one, |_| 0.0);
        assert_eq!((by_pair[0].a, by_pair[0].b), (0, 1));
        let by_residual = explain(&one, |r| if r == [1, 2] { 4.0 } else { 0.5 });
        assert_eq!((by_residual[0].a, by_residual[0].b), (1, 2));
        // A reading in more violations wins whatever the residuals.
        let two = [t([1, 2]), t([1, 3])];
        let shared = explain(&two, |r| if r == [1, 2] { 9.0 } else { 0.0 });
        assert_eq!((shared[0].a, shared[0].b), (0, 1));
    }
}

//! Sides carried from epoch to epoch without being decided again
//! (docs/geometry.md §12, "Carried sides").
//!
//! Node i decided at epoch k − 1 against reference (o, p, q) keeps its
//! verdict at epoch k when neither i nor q can have crossed line o–p: for
//! each of them a certified margin ([`side_margin`]) of its distance from
//! the line at k − 1 against the motion bounds, helped by what the epoch-k
//! intervals say of that distance, is positive. Both sides kept, the
//! relation of i to q across o–p (the verdict) is the same at k, whatever
//! the epoch's initial triangle: a verdict, like every decision, is a
//! relation between true positions of one epoch.
//!
//! ```
//! use afala_core::tracker::side_margin;
//! // o = (0, 0), p = (20, 0), i = (9, 12): 12 from the line, ±0.5 intervals.
//! let band = |d: f64| [d - 0.5, d + 0.5];
//! let tri = [band(20.0), band(15.0), band(11.0f64.hypot(12.0))];
//! // Everyone moved at most 0.2: i stays on its side.
//! assert!(side_margin(tri, tri, [0.2; 3]).is_some());
//! // Moving 12 could take i across.
//! assert!(side_margin(tri, tri, [12.0; 3]).is_none());
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use serde::{Deserialize, Serialize};

use crate::LocalConfig;
use crate::network::{Network, NodeId, link_band};
use crate::provenance::{Provenance, Theorem};
use crate::{Measurement, ThirdConstraint};

use super::Motion;

/// A closed interval `[lo, hi]` holding a true distance.
pub type Interval = [f64; 2];

fn dn(x: f64) -> f64 {
    x.next_down()
}

fn up(x: f64) -> f64 {
    x.next_up()
}

/// Whether `[lo, hi]` is a finite interval of non-negative distances.
fn valid([lo, hi]: Interval) -> bool {
    lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo <= hi
}

/// A certified lower bound of x's distance from line o–p, from the
/// intervals of d_op, d_ox and d_px; 0 when x may be on the line or the
/// intervals are not valid. Where the foot parameter t
/// (t = 1/2 + (d_ox² − d_px²) / (2 d_op²)) is certified to stay on one side of 0 and of 1, the
/// distance is monotone in each side length over the box of intervals and
/// its minimum is Heron's formula at one corner; otherwise Heron's formula
/// with every factor at its lower end. Rounded down (docs/geometry.md §12,
/// "Carried sides").
///
/// ```
/// use afala_core::tracker::height_lower;
/// let h = height_lower([[10.0, 10.0], [10.0, 10.0], [10.0, 10.0]]);
/// assert!(h <= 75f64.sqrt() && h > 75f64.sqrt() - 1e-12);
/// assert_eq!(height_lower([[10.0, 10.0], [4.0, 5.0], [5.0, 6.0]]), 0.0);
/// ```
pub fn height_lower(tri: [Interval; 3]) -> f64 {
    let [a, b, c] = tri;
    if !(valid(a) && valid(b) && valid(c)) || a[1] <= 0.0 {
        return 0.0;
    }
    let corner = foot_range(tri).and_then(|[t_lo, t_hi]| {
        // ∂h²/∂b has the sign of 1 − t, ∂h²/∂c that of t, ∂h²/∂a that of
        // −t (1 − t): the minimum is where each is smallest.
        let (t_neg, t_pos) = (t_hi < 0.0, t_lo > 0.0);
        let (past_p, before_p) = (t_lo > 1.0, t_hi < 1.0);
        if !((t_neg || t_pos) && (past_p || before_p)) {
            return None;
        }
        let inside = t_pos && before_p;
        let a = if inside { a[1] } else { a[0] };
        let b = if before_p { b[0] } else { b[1] };
        let c = if t_pos { c[0] } else { c[1] };
        Some(heron([a, a], [b, b], [c, c]))
    });
    corner.unwrap_or_else(|| heron(a, b, c))
}

/// Heron's formula for the height over side a, each factor of
/// 16 A² = (a + b + c)(−a + b + c)(a − b + c)(a + b − c) at its lower end
/// over the intervals, rounded down; 0 when a factor may vanish.
fn heron(a: Interval, b: Interval, c: Interval) -> f64 {
    let factors = [
        dn(dn(a[0] + b[0]) + c[0]),
        dn(dn(b[0] + c[0]) - a[1]),
        dn(dn(a[0] + c[0]) - b[1]),
        dn(dn(a[0] + b[0]) - c[1]),
    ];
    if factors.iter().any(|&f| !(f > 0.0)) {
        return 0.0;
    }
    let product = factors.iter().fold(1.0, |acc, &f| dn(acc * f));
    let h = dn(dn(product.sqrt()) / up(2.0 * a[1]));
    if h.is_finite() { h.max(0.0) } else { 0.0 }
}

/// The range `[t_lo, t_hi]` of x's foot parameter along o–p (the foot is
/// o + t (p − o)): t = 1/2 + (d_ox² − d_px²) / (2 d_op²), its ends rounded
/// outward. `None` when d_op may be 0 or an interval is not valid.
fn foot_range([a, b, c]: [Interval; 3]) -> Option<Interval> {
    if !(valid(a) && valid(b) && valid(c) && a[0] > 0.0) {
        return None;
    }
    let n_lo = dn(dn(b[0] * b[0]) - up(c[1] * c[1]));
    let n_hi = up(up(b[1] * b[1]) - dn(c[0] * c[0]));
    let (d_lo, d_hi) = (2.0 * dn(a[0] * a[0]), 2.0 * up(a[1] * a[1]));
    if !(d_lo > 0.0 && d_hi.is_finite()) {
        return None;
    }
    let lo = dn(n_lo / if n_lo >= 0.0 { d_hi } else { d_lo });
    let hi = up(n_hi / if n_hi >= 0.0 { d_lo } else { d_hi });
    let range = [dn(0.5 + lo), up(0.5 + hi)];
    (range[0].is_finite() && range[1].is_finite()).then_some(range)
}

/// The certified margin by which node x keeps its side of line o–p from
/// one epoch to the next (docs/geometry.md §12, "Carried sides"):
/// `before` and `now` are the intervals of d_op, d_ox and d_px at the
/// previous epoch and at this one, `motion` the displacement bounds of o,
/// p and x since. With h the lower bound of x's distance from the line
/// before ([`height_lower`]), t ∈ [t_lo, t_hi] its foot parameter,
/// μ_f = max|1 − t| m_o + max|t| m_p, sin θ ≤ (m_o + m_p)/L (L the lower
/// end of d_op before) and h₂ the lower bound of the distance now, the
/// margin is h cos θ − m_x − μ_f + h₂, every step rounded toward a
/// smaller margin. `Some(margin)` when it is positive (x cannot have
/// crossed the line), `None` otherwise.
///
/// ```
/// use afala_core::tracker::side_margin;
/// let tri = [[20.0, 20.0], [15.0, 15.0], [11.0f64.hypot(12.0); 2]];
/// // Nobody moved: the margin is the height before plus the height now.
/// let m = side_margin(tri, tri, [0.0; 3]).unwrap();
/// assert!((m - 24.0).abs() < 1e-9);
/// ```
pub fn side_margin(before: [Interval; 3], now: [Interval; 3], motion: [f64; 3]) -> Option<f64> {
    let [m_o, m_p, m_x] = motion;
    if !motion.iter().all(|m| m.is_finite() && *m >= 0.0) {
        return None;
    }
    let h = height_lower(before);
    let [t_lo, t_hi] = foot_range(before)?;
    let far_o = up((1.0 - t_lo).abs()).max(up((1.0 - t_hi).abs()));
    let far_p = up(t_lo.abs()).max(up(t_hi.abs()));
    let mu_f = up(up(far_o * m_o) + up(far_p * m_p));
    let sin = up(up(m_o + m_p) / before[0][0]);
    if !(sin < 1.0) {
        return None;
    }
    let cos = dn(dn(1.0 - up(sin * sin)).max(0.0).sqrt()).max(0.0);
    let g = dn(dn(h * cos) - up(m_x + mu_f));
    let margin = dn(g + height_lower(now));
    (margin > 0.0).then_some(margin)
}

/// What a carried decision rested on ([`Theorem::Carried`]): the
/// reference triangles' intervals at the previous epoch (the intervals of
/// this epoch are the provenance's `config`), the motion bounds since, and
/// the margins of i and q ([`side_margin`]) they give.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CarriedSide {
    /// The intervals of d_op, d_oq, d_pq, d_oi and d_pi at the previous
    /// epoch.
    pub previous: [Interval; 5],
    /// The motion bounds of o, p, q and i since the previous epoch.
    pub motions: [f64; 4],
    /// The margins of i and of q (both positive).
    pub margins: [f64; 2],
}

impl CarriedSide {
    /// The carried side of a decision whose five intervals (d_op, d_oq,
    /// d_pq, d_oi, d_pi) were `previous` and are `now`, with `motions` of
    /// o, p, q and i: `None` unless both i and q keep their side of o–p.
    ///
    /// ```
    /// use afala_core::tracker::CarriedSide;
    /// let b = |d: f64| [d - 0.1, d + 0.1];
    /// // o = (0, 0), p = (20, 0), q = (10, 10), i = (8, −9).
    /// let five = [b(20.0), b(200f64.sqrt()), b(200f64.sqrt()), b(145f64.sqrt()), b(12f64.hypot(9.0))];
    /// assert!(CarriedSide::new(five, five, [0.2; 4]).is_some());
    /// // A base that may turn freely carries nothing.
    /// assert!(CarriedSide::new(five, five, [12.0; 4]).is_none());
    /// ```
    pub fn new(previous: [Interval; 5], now: [Interval; 5], motions: [f64; 4]) -> Option<Self> {
        let [m_o, m_p, m_q, m_i] = motions;
        let tri = |f: [Interval; 5], x: usize, y: usize| [f[0], f[x], f[y]];
        let i = side_margin(tri(previous, 3, 4), tri(now, 3, 4), [m_o, m_p, m_i])?;
        let q = side_margin(tri(previous, 1, 2), tri(now, 1, 2), [m_o, m_p, m_q])?;
        Some(Self {
            previous,
            motions,
            margins: [i, q],
        })
    }

    /// Whether the margins, computed again from `previous`, the motions
    /// and the intervals of `config` (this epoch's), are the stored ones,
    /// both positive.
    pub fn recheck(&self, config: &LocalConfig) -> bool {
        let Some(now) = config_intervals(config) else {
            return false;
        };
        Self::new(self.previous, now, self.motions).is_some_and(|again| again == *self)
    }
}

/// The five intervals of a configuration (d_op, d_oq, d_pq, d_oi, d_pi).
fn config_intervals(config: &LocalConfig) -> Option<[Interval; 5]> {
    let band = |m: Measurement| config.band(m).ok().map(|b| [b.inner(), b.outer()]);
    Some([
        band(config.op)?,
        band(config.oq)?,
        band(config.pq)?,
        band(config.oi)?,
        band(config.pi)?,
    ])
}

/// The five pairs of a reference (o, p, q) and node i, in
/// [`CarriedSide::previous`]'s order.
fn five_pairs([o, p, q]: [NodeId; 3], i: NodeId) -> [(NodeId, NodeId); 5] {
    [(o, p), (o, q), (p, q), (o, i), (p, i)]
}

/// The five intervals of reference `reference` and node `i` in `net`;
/// `None` unless all five pairs are linked.
pub(crate) fn network_intervals(
    net: &Network,
    reference: [NodeId; 3],
    i: NodeId,
) -> Option<[Interval; 5]> {
    let mut out = [[0.0; 2]; 5];
    for (slot, (a, b)) in out.iter_mut().zip(five_pairs(reference, i)) {
        let band = link_band(net, a, b)?;
        *slot = [band.inner(), band.outer()];
    }
    Some(out)
}

/// The configuration a carried decision of `i` records from `net`: the
/// five measurements of its reference and, for q–i, the measurement or the
/// always-true "at least 0" (the carried rule reads no third constraint).
/// `None` unless all five pairs are linked.
pub fn carried_config(net: &Network, reference: [NodeId; 3], i: NodeId) -> Option<LocalConfig> {
    let [op, oq, pq, oi, pi] = five_pairs(reference, i).map(|(a, b)| net.measurement(a, b));
    let third = match net.measurement(reference[2], i) {
        Some(m) => ThirdConstraint::Measured(m),
        None => ThirdConstraint::RangeLower(0.0),
    };
    LocalConfig::from_measurements(Some(net.eps()), [op?, oq?, pq?, oi?, pi?], third).ok()
}

/// The decisions of the previous epoch that carry to this one: for each
/// node decided before (`previous`, on the network `before`), a
/// [`Theorem::Carried`] provenance on `now` when its reference's five
/// pairs are linked in both networks and [`CarriedSide::new`] keeps both
/// i's and q's side under `motion`; `None` for the rest.
pub fn carried_decisions(
    before: &Network,
    previous: &[Option<Provenance>],
    now: &Network,
    motion: &Motion,
) -> Vec<Option<Provenance>> {
    let n = now.len();
    let carry = |i: NodeId, prov: &Provenance| -> Option<Provenance> {
        let reference = prov.reference;
        if reference.iter().chain([&i]).any(|&v| v >= n) {
            return None;
        }
        let [o, p, q] = reference;
        let motions = [o, p, q, i].map(|v| motion.of(v));
        let side = CarriedSide::new(
            network_intervals(before, reference, i)?,
            network_intervals(now, reference, i)?,
            motions,
        )?;
        Some(Provenance {
            reference,
            theorem: Theorem::Carried,
            verdict: prov.verdict,
            same: None,
            opposite: None,
            config: carried_config(now, reference, i)?,
            step: 0,
            joint: None,
            chain: Vec::new(),
            patch: None,
            faults: None,
            carried: Some(side),
        })
    };
    (0..n)
        .map(|i| previous.get(i)?.as_ref().and_then(|prov| carry(i, prov)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::point::{dist, orient};
    use proptest::prelude::*;

    #[test]
    fn a_node_near_the_line_is_not_carried_and_one_far_from_it_is() {
        let tri = |x: [f64; 2], w: f64| {
            let (o, p) = ([0.0, 0.0], [20.0, 0.0]);
            [dist(o, p), dist(o, x), dist(p, x)].map(|d| [d - w, d + w])
        };
        let near = tri([8.0, 0.5], 0.05);
        assert!(side_margin(near, near, [0.2; 3]).is_none());
        let far = tri([8.0, 6.0], 0.05);
        assert!(side_margin(far, far, [0.2; 3]).is_some());
        // Wide intervals give no height: nothing carries.
        let wide = tri([8.0, 6.0], 5.0);
        assert_eq!(height_lower(wide), 0.0);
        assert!(side_margin(wide, wide, [0.0; 3]).is_none());
        // A base shorter than the motion of its ends turns freely.
        assert!(side_margin(far, far, [10.0, 10.0, 0.0]).is_none());
    }

    #[test]
    fn bad_intervals_and_motions_carry_nothing() {
        let good = [[20.0, 20.2], [10.0, 10.2], [12.0, 12.2]];
        assert!(side_margin(good, good, [0.1; 3]).is_some());
        let mut bad = good;
        bad[1] = [f64::NAN, 10.0];
        assert!(side_margin(bad, good, [0.1; 3]).is_none());
        assert!(side_margin(good, good, [f64::NAN, 0.1, 0.1]).is_none());
        assert!(side_margin(good, good, [-0.1, 0.1, 0.1]).is_none());
    }

    /// A swarm of 30 nodes on a jittered grid, moving 0.3 per epoch over
    /// 12 epochs, ranged within ±0.3: sides carry, no node is on the wrong
    /// side of its reference at any epoch, and every carried provenance
    /// re-checks and matches the epoch's network and the previous one's.
    #[test]
    fn a_tracked_swarm_carries_sides_and_flips_none() {
        use crate::bi_boundary::BiBoundary;
        use crate::localizer::Localizer;
        use crate::network::{Edge, EdgeSpec};
        use crate::tracker::Tracker;
        // A small deterministic generator (xorshift), no dependency.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut rnd = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let (n, eps, m, range) = (30, 0.3, 0.3, 16.0);
        let mut pts: Vec<[f64; 2]> = (0..n)
            .map(|k| {
                [
                    8.0 * (k % 6) as f64 + 3.0 * rnd(),
                    8.0 * (k / 6) as f64 + 3.0 * rnd(),
                ]
            })
            .collect();
        let mut tracker = Tracker::new(n, eps, Localizer::default()).unwrap();
        let mut before: Option<crate::network::Network> = None;
        let mut carried_total = 0;
        for epoch in 0..12 {
            if epoch > 0 {
                for p in &mut pts {
                    let (r, a) = (rnd(), std::f64::consts::TAU * rnd());
                    *p = [p[0] + r * m * a.cos(), p[1] + r * m * a.sin()];
                }
            }
            let mut edges = Vec::new();
            for a in 0..n {
                for b in a + 1..n {
                    let d = dist(pts[a], pts[b]);
                    if d < range {
                        let distance = d + eps * (2.0 * rnd() - 1.0);
                        edges.push(EdgeSpec::from(Edge { a, b, distance }));
                    }
                }
            }
            let out = tracker.update(&edges, &Motion::Global(m)).unwrap();
            let net = tracker.network().unwrap();
            let bb = BiBoundary::new(net);
            for i in 0..n {
                let Some(prov) = out.provenance(i) else {
                    continue;
                };
                assert!(prov.matches_network(net, &bb, i), "epoch {epoch} node {i}");
                assert_eq!(prov.recheck(), Ok(true), "epoch {epoch} node {i}");
                let [o, p, q] = prov.reference;
                let side = orient(pts[o], pts[p], pts[i]) * orient(pts[o], pts[p], pts[q]);
                let want = if prov.verdict == crate::Verdict::Same {
                    1.0
                } else {
                    -1.0
                };
                assert!(
                    side * want > 0.0,
                    "epoch {epoch}: node {i} is on the wrong side"
                );
                if prov.theorem == Theorem::Carried {
                    carried_total += 1;
                    assert!(prov.matches_previous(before.as_ref().unwrap(), i));
                }
            }
            before = Some(net.clone());
        }
        assert!(carried_total > 100, "only {carried_total} sides carried");
    }

    /// One point moved by at most `m` in the direction `angle`.
    fn moved(x: [f64; 2], (r, angle): (f64, f64), m: f64) -> [f64; 2] {
        [x[0] + r * m * angle.cos(), x[1] + r * m * angle.sin()]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]
        /// Whenever the rule carries x's side, x is on the same side of
        /// o–p after every move within the bounds, with every interval
        /// holding its true distance (anywhere within it).
        #[test]
        fn a_carried_side_never_changes(
            pts in proptest::collection::vec((-20.0..20.0f64, -20.0..20.0f64), 3),
            steps in proptest::collection::vec((0.0..=1.0f64, 0.0..std::f64::consts::TAU), 3),
            motion in proptest::collection::vec(0.0..3.0f64, 3),
            widths in proptest::collection::vec((0.0..1.0f64, 0.0..1.0f64), 6),
        ) {
            let before: Vec<[f64; 2]> = pts.iter().map(|&(x, y)| [x, y]).collect();
            let after: Vec<[f64; 2]> = (0..3).map(|v| moved(before[v], steps[v], motion[v])).collect();
            let tri = |z: &[[f64; 2]], w: &[(f64, f64)]| {
                let d = [dist(z[0], z[1]), dist(z[0], z[2]), dist(z[1], z[2])];
                [0, 1, 2].map(|k| [(d[k] - w[k].0).max(0.0), d[k] + w[k].1])
            };
            let (b, a) = (tri(&before, &widths[..3]), tri(&after, &widths[3..]));
            if side_margin(b, a, [motion[0], motion[1], motion[2]]).is_some() {
                let s0 = orient(before[0], before[1], before[2]);
                let s1 = orient(after[0], after[1], after[2]);
                prop_assert!(s0 * s1 > 0.0, "{before:?} -> {after:?}: {s0} vs {s1}");
            }
        }
    }
}

//! [`Provenance`]: why a node was placed where it is, in enough detail to
//! re-check the decision independently.

use afala_geom::DistanceBounds;
use serde::{Deserialize, Serialize};

use crate::bi_boundary::{BiBoundary, absent_lower};
use crate::criterion::{Criterion, Exact, Joint, JointNeighbor, Propagation};
use crate::network::link_band;
use crate::network::{Network, NodeId};
use crate::tracker::{CarriedSide, carried_config};
use crate::{ConfigError, LocalConfig, Measurement, ThirdConstraint, Verdict};

mod fault_evidence;
mod patch_use;

pub(crate) use fault_evidence::pair;
pub use fault_evidence::{FaultCase, FaultEvidence, decision_readings, robust_max_lower};
pub use patch_use::PatchUse;

/// Which theorem decided the side (Guo et al., §IV).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(into = "u8", try_from = "u8")]
pub enum Theorem {
    /// Theorem 1 (bilateration): q and i are not neighbours; the range lower
    /// bound D_qi excludes a side. Serialized as `1`.
    One,
    /// Theorem 2 (trilateration): d̂_qi was measured. Serialized as `2`.
    Two,
    /// The joint criterion ([`Joint`]): q and another node w (localized
    /// or not) together excluded the side ([`Provenance::joint`]). Serialized as `3`.
    Three,
    /// The propagation criterion ([`Propagation`]): the patch of nodes
    /// around the reference excluded the side ([`Provenance::patch`]).
    /// Serialized as `4`.
    Four,
    /// Carried from the previous epoch of a tracked swarm: neither i nor q
    /// can have crossed line o–p since the decision
    /// ([`Provenance::carried`], [`CarriedSide`]). Serialized as `5`.
    Carried,
}

impl Theorem {
    /// The theorem a configuration is decided by.
    pub fn of(cfg: &LocalConfig) -> Self {
        match cfg.third {
            ThirdConstraint::RangeLower(_) => Theorem::One,
            ThirdConstraint::Measured(_) => Theorem::Two,
        }
    }
}

impl From<Theorem> for u8 {
    fn from(t: Theorem) -> u8 {
        match t {
            Theorem::One => 1,
            Theorem::Two => 2,
            Theorem::Three => 3,
            Theorem::Four => 4,
            Theorem::Carried => 5,
        }
    }
}

/// A theorem number other than 1, 2, 3, 4 or 5.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("theorem must be 1, 2, 3, 4 or 5, got {0}")]
pub struct UnknownTheorem(pub u8);

impl TryFrom<u8> for Theorem {
    type Error = UnknownTheorem;
    fn try_from(v: u8) -> Result<Self, UnknownTheorem> {
        match v {
            1 => Ok(Theorem::One),
            2 => Ok(Theorem::Two),
            3 => Ok(Theorem::Three),
            4 => Ok(Theorem::Four),
            5 => Ok(Theorem::Carried),
            _ => Err(UnknownTheorem(v)),
        }
    }
}

/// How a localized node's side was decided.
///
/// `config` holds the measured distances exactly as the criterion saw them,
/// so anyone can run it through [`Exact`] again ([`Provenance::recheck`]) and
/// compare it with the network ([`Provenance::matches_network`]).
///
/// ```
/// use afala_core::bi_boundary::BiBoundary;
/// use afala_core::localizer::Localizer;
/// use afala_core::methods::InitialTriangle;
/// use afala_core::network::{Edge, Network};
/// // A unit of four: triangle 0-1-2 and node 3 measured to all three.
/// let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
/// let mut edges = Vec::new();
/// for a in 0..4 { for b in a + 1..4 {
///     let d = ((pts[a][0] - pts[b][0]) as f64).hypot(pts[a][1] - pts[b][1]);
///     edges.push(Edge { a, b, distance: d });
/// } }
/// let net = Network::new(4, 0.05, &edges)?;
/// let result = Localizer::default().localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
/// let prov = result.provenance(3).expect("node 3 is localized");
/// assert_eq!(prov.reference, [0, 1, 2]);
/// assert!(prov.recheck()?);                 // Exact agrees again
/// let bb = BiBoundary::new(&net);
/// assert!(prov.matches_network(&net, &bb, 3)); // and its inputs are the measured ones
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Provenance {
    /// The reference (o, p, q): line o–p and the side of q.
    pub reference: [NodeId; 3],
    /// Theorem 1 (no q–i edge) or Theorem 2 (q–i measured).
    pub theorem: Theorem,
    /// `Same` or `Opposite`: i relative to q across line o–p.
    pub verdict: Verdict,
    /// Certified bounds between R_q and R_i on q's side (`None`: empty).
    pub same: Option<DistanceBounds>,
    /// Certified bounds between R_q and R_i on the other side (`None`:
    /// empty).
    pub opposite: Option<DistanceBounds>,
    /// The configuration the verdict was decided from.
    pub config: LocalConfig,
    /// Localization step: 1 for the initial triangle, then 2, 3, … in the
    /// order nodes were placed (a node's references were all placed at
    /// earlier steps).
    pub step: u32,
    /// With [`Theorem::Three`]: the node w (localized or not) whose measurements,
    /// with `config`, excluded the side ([`Joint`]); absent otherwise, and
    /// when i's region cut by q alone was empty.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint: Option<JointUse>,
    /// With [`Theorem::Three`]: the nodes w whose cuts of i's region, in
    /// this order, came before `joint` excluded the side ([`Joint::chain`]);
    /// empty when `joint` alone did.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub chain: Vec<JointUse>,
    /// With [`Theorem::Four`]: the patch whose propagation excluded the
    /// side ([`Propagation`]); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub patch: Option<PatchUse>,
    /// Under a fault budget K > 0: the configurations with every set of at
    /// most K of the decision's readings blamed, each of which decided the
    /// same side or was inconsistent ([`FaultEvidence`]); absent with no
    /// budget.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub faults: Option<FaultEvidence>,
    /// With [`Theorem::Carried`]: the previous epoch's intervals and the
    /// motion bounds the carried verdict rests on (`config` holds this
    /// epoch's intervals); absent otherwise.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub carried: Option<CarriedSide>,
}

/// The joint neighbour of a [`Theorem::Three`] decision: which node, and
/// its measurements as the criterion saw them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct JointUse {
    /// The node w.
    pub node: NodeId,
    /// Its measurements to o, p, q and i.
    pub neighbor: JointNeighbor,
}

impl JointUse {
    /// What node `w` gives as a joint neighbour of `i` for `reference`
    /// in `net`: its measurements to o and p, and to q and i (measured, or
    /// the bound of [`absent_lower`]). When only one of o–w and p–w is
    /// measured, the other is the interval the measured pairs imply
    /// ([`JointUse::implied_band`]). `None` when neither is measured or a
    /// bound is unavailable.
    pub fn from_network(
        net: &Network,
        bb: &BiBoundary,
        reference: [NodeId; 3],
        i: NodeId,
        w: NodeId,
    ) -> Option<JointNeighbor> {
        Self::neighbor_with(net, |v| bb.max_lower(v), reference, i, w)
    }

    /// [`JointUse::from_network`] with L (the largest lower end of a
    /// node's links, [`BiBoundary::max_lower`]) from `max_lower`: the one
    /// home of a joint neighbour's constraints, for the localizer (which
    /// keeps L per node) and for the check of a provenance.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::provenance::JointUse;
    /// // o = 0, p = 1, q = 2, i = 3, w = 4; w is linked to o, p and q.
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let edges = [e(0, 1, 10.0), e(0, 2, 7.0), e(1, 2, 6.0), e(0, 3, 5.0),
    ///              e(1, 3, 8.0), e(0, 4, 6.0), e(1, 4, 7.0), e(2, 4, 4.0), e(3, 4, 3.0)];
    /// let net = Network::new(5, 0.1, &edges)?;
    /// let w = JointUse::neighbor_with(&net, |_| None, [0, 1, 2], 3, 4).unwrap();
    /// assert_eq!(w.ow, 6.0.into());
    /// // w = 3 and i = 2 are not linked, and without L there is no bound for them.
    /// assert!(JointUse::neighbor_with(&net, |_| None, [0, 1, 4], 2, 3).is_none());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn neighbor_with(
        net: &Network,
        max_lower: impl Fn(NodeId) -> Option<f64>,
        [o, p, q]: [NodeId; 3],
        i: NodeId,
        w: NodeId,
    ) -> Option<JointNeighbor> {
        if [o, p, q, i, w].iter().any(|&v| v >= net.len()) {
            return None;
        }
        let pair = |a, b| Self::pair_constraint(net, &max_lower, a, b);
        let (ow, pw) = match (net.measurement(o, w), net.measurement(p, w)) {
            (Some(ow), Some(pw)) => (ow, pw),
            (Some(ow), None) => (ow, Self::implied_band(net, &max_lower, [p, o, q], w)?),
            (None, Some(pw)) => (Self::implied_band(net, &max_lower, [o, p, q], w)?, pw),
            (None, None) => return None,
        };
        Some(JointNeighbor {
            ow,
            pw,
            qw: pair(q, w)?,
            wi: pair(w, i)?,
        })
    }

    /// What is known of the pair a–b: its measurement, or the bound D of
    /// an absent link ([`absent_lower`]); `None` when neither is available.
    /// A D below 0 (a node whose longest link is shorter than its error
    /// bound) says nothing, and is given as the always-true "at least 0".
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::provenance::JointUse;
    /// use afala_core::ThirdConstraint;
    /// let net = Network::new(3, 0.1, &[Edge { a: 0, b: 1, distance: 4.0 }])?;
    /// let measured = JointUse::pair_constraint(&net, |_| None, 0, 1);
    /// assert!(matches!(measured, Some(ThirdConstraint::Measured(_))));
    /// // 0–2 is absent: at least D = min(L_0, L_2) when both are known.
    /// let absent = JointUse::pair_constraint(&net, |_| Some(3.9), 0, 2);
    /// assert_eq!(absent, Some(ThirdConstraint::RangeLower(3.9)));
    /// assert_eq!(JointUse::pair_constraint(&net, |_| None, 0, 2), None);
    /// let vacuous = JointUse::pair_constraint(&net, |_| Some(-0.1), 0, 2);
    /// assert_eq!(vacuous, Some(ThirdConstraint::RangeLower(0.0)));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn pair_constraint(
        net: &Network,
        max_lower: impl Fn(NodeId) -> Option<f64>,
        a: NodeId,
        b: NodeId,
    ) -> Option<ThirdConstraint> {
        Some(match net.measurement(a, b) {
            Some(m) => ThirdConstraint::Measured(m),
            None => ThirdConstraint::RangeLower(absent_lower(net, &max_lower, a, b)?.max(0.0)),
        })
    }

    /// The interval of |a − w| that the measurements imply when a–w is not
    /// measured but b–w is (`[a, b, c]`: a, the other base end b, and q as
    /// c): by the triangle inequality through b, and through c when c–w is
    /// measured, every true distance within its interval puts |a − w| in
    /// `[max(lo_bw − hi_ab, lo_ab − hi_bw, D_aw), hi_ab + hi_bw]`, D_aw the
    /// bound of an absent link ([`absent_lower`], as Theorem 1 uses it).
    /// The ends are rounded outward. `None` when a–w is measured (its
    /// measurement is what is known, and D would not apply), when the
    /// interval is empty (the measurements contradict each other), when a
    /// needed pair is not measured, or when a node is not in `net`.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::provenance::JointUse;
    /// use afala_core::Measurement;
    /// // o = 0, p = 1, q = 2, w = 3: w is linked to p only (and to q).
    /// let edges = [
    ///     Edge { a: 0, b: 1, distance: 10.0 },
    ///     Edge { a: 1, b: 3, distance: 6.0 },
    ///     Edge { a: 0, b: 2, distance: 7.0 },
    ///     Edge { a: 2, b: 3, distance: 5.0 },
    /// ];
    /// let net = Network::new(4, 0.1, &edges)?;
    /// let band = JointUse::implied_band(&net, |_| None, [0, 1, 2], 3).unwrap();
    /// let Measurement::Interval([lo, hi]) = band else { panic!() };
    /// // Through p: [3.8, 16.2]; through q: [ -, 12.2].
    /// assert!((lo - 3.8).abs() < 1e-9 && (hi - 12.2).abs() < 1e-9);
    /// // p–w is measured: nothing to imply.
    /// assert!(JointUse::implied_band(&net, |_| None, [1, 0, 2], 3).is_none());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn implied_band(
        net: &Network,
        max_lower: impl Fn(NodeId) -> Option<f64>,
        [a, b, c]: [NodeId; 3],
        w: NodeId,
    ) -> Option<Measurement> {
        if [a, b, c, w].iter().any(|&v| v >= net.len()) || net.distance(a, w).is_some() {
            return None;
        }
        let (lo, hi) = through(net, a, b, w)?;
        let (mut lo, mut hi) = (lo.max(0.0), hi);
        if let Some((c_lo, c_hi)) = through(net, a, c, w) {
            (lo, hi) = (lo.max(c_lo), hi.min(c_hi));
        }
        at_least_d(net, max_lower, a, w, lo, hi)
    }

    /// The interval of |a − w| that the measurements imply when a–w is not
    /// measured, through every node u measured to both (the triangle
    /// inequality, as in [`JointUse::implied_band`], the tightest ends over
    /// all u), and at least D_aw. `None` when a–w is measured, no u is
    /// measured to both, the interval is empty, or a node is not in `net`.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::provenance::JointUse;
    /// use afala_core::Measurement;
    /// // 0 and 3 are not linked; 1 and 2 are linked to both.
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let net = Network::new(4, 0.1, &[e(0, 1, 4.0), e(1, 3, 5.0), e(0, 2, 6.0), e(2, 3, 3.0)])?;
    /// let band = JointUse::implied_through_any(&net, |_| None, 0, 3).unwrap();
    /// let Measurement::Interval([lo, hi]) = band else { panic!() };
    /// // Through 1: [0.8, 9.2]; through 2: [2.8, 9.2].
    /// assert!((lo - 2.8).abs() < 1e-9 && (hi - 9.2).abs() < 1e-9);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn implied_through_any(
        net: &Network,
        max_lower: impl Fn(NodeId) -> Option<f64>,
        a: NodeId,
        w: NodeId,
    ) -> Option<Measurement> {
        if a >= net.len() || w >= net.len() || a == w || net.distance(a, w).is_some() {
            return None;
        }
        let (mut lo, mut hi) = (0.0_f64, f64::INFINITY);
        for (u, _, _) in net.common_neighbors(a, w) {
            if let Some((u_lo, u_hi)) = through(net, a, u, w) {
                (lo, hi) = (lo.max(u_lo), hi.min(u_hi));
            }
        }
        at_least_d(net, max_lower, a, w, lo, hi)
    }
}

/// What the triangle inequality through u allows for |a − w| when a–u and
/// u–w are measured (each true distance in its interval):
/// `[max(lo_uw − hi_au, lo_au − hi_uw), hi_au + hi_uw]`, the ends rounded
/// outward (the lower one may be negative). `None` when a link is absent.
/// The one home of this bound ([`JointUse::implied_band`],
/// [`JointUse::implied_through_any`]).
fn through(net: &Network, a: NodeId, u: NodeId, w: NodeId) -> Option<(f64, f64)> {
    let band = |x: NodeId, y: NodeId| link_band(net, x, y).map(|m| (m.inner(), m.outer()));
    let (au, uw) = (band(a, u)?, band(u, w)?);
    Some((
        (uw.0 - au.1).max(au.0 - uw.1).next_down(),
        (au.1 + uw.1).next_up(),
    ))
}

/// `[lo, hi]` raised to D_aw (a–w not linked) as an interval; `None` when
/// it is empty or unbounded.
fn at_least_d(
    net: &Network,
    max_lower: impl Fn(NodeId) -> Option<f64>,
    a: NodeId,
    w: NodeId,
    mut lo: f64,
    hi: f64,
) -> Option<Measurement> {
    if let Some(d) = absent_lower(net, max_lower, a, w) {
        lo = lo.max(d);
    }
    (lo <= hi && hi.is_finite()).then_some(Measurement::Interval([lo, hi]))
}

impl Provenance {
    /// Runs the stored configuration through [`Exact`] again: true when it
    /// returns the same verdict.
    ///
    /// # Errors
    /// [`ConfigError`] when the stored configuration is invalid (e.g. edited
    /// by hand after deserializing).
    pub fn recheck(&self) -> Result<bool, ConfigError> {
        self.recheck_with(&Exact::default())
    }

    /// As [`Provenance::recheck`], with another criterion.
    ///
    /// # Errors
    /// See [`Provenance::recheck`].
    /// A [`Theorem::Three`] decision is re-checked by [`Joint`] (the
    /// criterion given is for the single theorems).
    /// A [`Theorem::Four`] decision is re-checked by [`Propagation`] on
    /// its stored patch (false when it has none).
    /// With [`Provenance::faults`], every case is decided again too and
    /// must give its stored verdict, and the cases must certify the
    /// verdict ([`FaultEvidence::certifies`]).
    /// A [`Theorem::Carried`] decision is re-checked by computing its
    /// margins again ([`CarriedSide::recheck`]).
    pub fn recheck_with(&self, criterion: &impl Criterion) -> Result<bool, ConfigError> {
        if self.theorem == Theorem::Carried || self.carried.is_some() {
            self.config.validate()?;
            return Ok(self.theorem == Theorem::Carried
                && self.carried.is_some_and(|c| c.recheck(&self.config)));
        }
        if let Some(ev) = &self.faults {
            for case in &ev.cases {
                if criterion.decide(&case.config)?.verdict != case.verdict {
                    return Ok(false);
                }
            }
            if !ev.certifies(self.verdict) {
                return Ok(false);
            }
        }
        if self.theorem == Theorem::Four {
            let Some(used) = &self.patch else {
                return Ok(false);
            };
            let verdict = Propagation::default().decide(&self.config, &used.patch)?;
            return Ok(verdict == self.verdict);
        }
        if self.theorem == Theorem::Three {
            let ws: Vec<JointNeighbor> = self
                .chain
                .iter()
                .chain(&self.joint)
                .map(|j| j.neighbor)
                .collect();
            let d = Joint::default().decide(&self.config, &ws)?;
            return Ok(d.verdict == self.verdict);
        }
        Ok(criterion.decide(&self.config)?.verdict == self.verdict)
    }

    /// The configuration node `i` with reference `reference` gets from the
    /// measured data of `net`: the five measured distances, and d̂_qi
    /// (Theorem 2) or Theorem 1's bound ([`absent_lower`]: min(r_q, r_i) with
    /// known ranges, else D_qi of the bi-boundary model); when q is
    /// measured to one base end only, its distance to the other is the
    /// interval [`JointUse::implied_through_any`] gives. `None`
    /// when a needed edge is missing, D_qi is unavailable, or the values do
    /// not form a valid [`LocalConfig`].
    pub fn config_from_network(
        net: &Network,
        bb: &BiBoundary,
        reference: [NodeId; 3],
        i: NodeId,
    ) -> Option<LocalConfig> {
        let [o, p, q] = reference;
        if [o, p, q, i].iter().any(|&v| v >= net.len()) {
            return None;
        }
        let third = match net.measurement(q, i) {
            Some(m) => ThirdConstraint::Measured(m),
            None => ThirdConstraint::RangeLower(absent_lower(net, |v| bb.max_lower(v), q, i)?),
        };
        // A q measured to one base end only (the patch's references): the
        // other distance is the interval the measurements imply.
        let implied = |a| JointUse::implied_through_any(net, |v| bb.max_lower(v), a, q);
        let (oq, pq) = match (net.measurement(o, q), net.measurement(p, q)) {
            (Some(oq), Some(pq)) => (oq, pq),
            (Some(oq), None) => (oq, implied(p)?),
            (None, Some(pq)) => (implied(o)?, pq),
            (None, None) => return None,
        };
        LocalConfig::from_measurements(
            Some(net.eps()),
            [
                net.measurement(o, p)?,
                oq,
                pq,
                net.measurement(o, i)?,
                net.measurement(p, i)?,
            ],
            third,
        )
        .ok()
    }

    /// True when `config` is exactly what node `i` gets from `net` for this
    /// reference (see [`Provenance::config_from_network`]): the decision used
    /// measured distances, not distances between estimates.
    ///
    /// `bb` must be [`BiBoundary::new`] of the same network (build it once
    /// when checking many nodes).
    /// For a [`Theorem::Three`] decision the joint neighbour's
    /// measurements must match too ([`JointUse::from_network`]), for a
    /// [`Theorem::Four`] one the patch ([`PatchUse::from_network`]), and
    /// a patch is there exactly with theorem 4. With
    /// [`Provenance::faults`], the cases must be those
    /// [`FaultEvidence::configs`] builds from `net`.
    /// A [`Theorem::Carried`] decision matches when its configuration is
    /// [`carried_config`] of `net` (no joint neighbour, patch or fault
    /// cases); the previous epoch's intervals it stores are checked
    /// against that epoch's network ([`Provenance::matches_previous`]).
    pub fn matches_network(&self, net: &Network, bb: &BiBoundary, i: NodeId) -> bool {
        if self.theorem == Theorem::Carried || self.carried.is_some() {
            return self.theorem == Theorem::Carried
                && self.carried.is_some()
                && self.joint.is_none()
                && self.chain.is_empty()
                && self.patch.is_none()
                && self.faults.is_none()
                && carried_config(net, self.reference, i) == Some(self.config);
        }
        let joint_matches = self.chain.iter().chain(&self.joint).all(|j| {
            JointUse::from_network(net, bb, self.reference, i, j.node) == Some(j.neighbor)
        });
        let patch_matches = self.patch.as_ref().is_none_or(|u| {
            PatchUse::from_network(net, bb, self.reference, i, &u.members).as_ref()
                == Some(&u.patch)
        });
        let faults_match = self.faults.as_ref().is_none_or(|ev| {
            FaultEvidence::configs(net, self.reference, i, ev.budget).is_some_and(|cases| {
                cases.len() == ev.cases.len()
                    && cases.iter().zip(&ev.cases).all(|((blamed, config), case)| {
                        *blamed == case.blamed && *config == case.config
                    })
            })
        });
        joint_matches
            && patch_matches
            && faults_match
            && (self.theorem == Theorem::Four) == self.patch.is_some()
            && Self::config_from_network(net, bb, self.reference, i) == Some(self.config)
    }
}

impl Provenance {
    /// For a [`Theorem::Carried`] decision of node `i`: whether the
    /// previous epoch's intervals it stores are those of `before`, the
    /// network that epoch was localized on. False for other decisions.
    pub fn matches_previous(&self, before: &Network, i: NodeId) -> bool {
        self.carried.is_some_and(|c| {
            crate::tracker::network_intervals(before, self.reference, i) == Some(c.previous)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn theorem_serializes_as_a_number() {
        assert_eq!(serde_json::to_string(&Theorem::Two).unwrap(), "2");
        assert_eq!(serde_json::from_str::<Theorem>("1").unwrap(), Theorem::One);
        assert_eq!(
            serde_json::from_str::<Theorem>("3").unwrap(),
            Theorem::Three
        );
        assert_eq!(serde_json::from_str::<Theorem>("4").unwrap(), Theorem::Four);
        assert_eq!(
            serde_json::from_str::<Theorem>("5").unwrap(),
            Theorem::Carried
        );
        assert!(serde_json::from_str::<Theorem>("6").is_err());
        let cfg = LocalConfig::new(
            0.1,
            10.0,
            9.0,
            8.0,
            7.0,
            6.0,
            ThirdConstraint::RangeLower(5.0),
        )
        .unwrap();
        assert_eq!(Theorem::of(&cfg), Theorem::One);
    }

    use crate::network::Edge;
    use proptest::prelude::*;

    proptest! {
        /// The implied interval of an unmeasured o–w holds the true
        /// distance whenever every reading is within ε of the truth and
        /// links are exactly the pairs closer than the range.
        #[test]
        fn the_implied_band_holds_the_true_distance(
            pts in proptest::collection::vec((0.0f64..40.0, 0.0f64..40.0), 4),
            errs in proptest::collection::vec(-1.0f64..=1.0, 6),
            eps in 0.0f64..2.0,
            range in 15.0f64..60.0,
        ) {
            let pts: Vec<[f64; 2]> = pts.into_iter().map(|(x, y)| [x, y]).collect();
            let mut edges = Vec::new();
            let mut k = 0;
            for a in 0..4 {
                for b in a + 1..4 {
                    let d = crate::point::dist(pts[a], pts[b]);
                    if d < range {
                        edges.push(Edge { a, b, distance: (d + eps * errs[k]).max(0.0) });
                    }
                    k += 1;
                }
            }
            let Ok(net) = Network::new(4, eps, &edges) else { return Ok(()) };
            let bb = BiBoundary::new(&net);
            // o = 0, p = 1, q = 2, w = 3; either base end unmeasured.
            for (a, b) in [(0, 1), (1, 0)] {
                if net.distance(a, 3).is_some() {
                    continue;
                }
                if let Some(Measurement::Interval([lo, hi])) =
                    JointUse::implied_band(&net, |v| bb.max_lower(v), [a, b, 2], 3)
                {
                    let truth = crate::point::dist(pts[a], pts[3]);
                    prop_assert!(lo <= truth && truth <= hi, "{lo} <= {truth} <= {hi}");
                }
            }
        }
    }
}

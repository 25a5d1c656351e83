//! [`Provenance`]: why a node was placed where it is, in enough detail to
//! re-check the decision independently.

use afala_geom::DistanceBounds;
use serde::{Deserialize, Serialize};

use crate::bi_boundary::{BiBoundary, range_lower};
use crate::criterion::{Criterion, Exact, Joint, JointNeighbor};
use crate::network::{Network, NodeId};
use crate::{ConfigError, LocalConfig, ThirdConstraint, Verdict};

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
        }
    }
}

/// A theorem number other than 1, 2 or 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("theorem must be 1, 2 or 3, got {0}")]
pub struct UnknownTheorem(pub u8);

impl TryFrom<u8> for Theorem {
    type Error = UnknownTheorem;
    fn try_from(v: u8) -> Result<Self, UnknownTheorem> {
        match v {
            1 => Ok(Theorem::One),
            2 => Ok(Theorem::Two),
            3 => Ok(Theorem::Three),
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
/// let result = Localizer::default().localize(&net, InitialTriangle::Given([0, 1, 2]))?;
/// let prov = result.provenance(3).expect("node 3 is localized");
/// assert_eq!(prov.reference, [0, 1, 2]);
/// assert!(prov.recheck()?);                 // Exact agrees again
/// let bb = BiBoundary::new(&net);
/// assert!(prov.matches_network(&net, &bb, 3)); // and its inputs are the measured ones
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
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
    /// the bound of [`range_lower`]). `None` when o–w or p–w is missing or
    /// a bound is unavailable.
    pub fn from_network(
        net: &Network,
        bb: &BiBoundary,
        reference: [NodeId; 3],
        i: NodeId,
        w: NodeId,
    ) -> Option<JointNeighbor> {
        let [o, p, q] = reference;
        if [o, p, q, i, w].iter().any(|&v| v >= net.len()) {
            return None;
        }
        let pair = |a: NodeId, b: NodeId| -> Option<ThirdConstraint> {
            Some(match net.measurement(a, b) {
                Some(m) => ThirdConstraint::Measured(m),
                None => ThirdConstraint::RangeLower(range_lower(
                    (net.range(a), net.range(b)),
                    (bb.max_lower(a), bb.max_lower(b)),
                )?),
            })
        };
        Some(JointNeighbor {
            ow: net.measurement(o, w)?,
            pw: net.measurement(p, w)?,
            qw: pair(q, w)?,
            wi: pair(w, i)?,
        })
    }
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
    pub fn recheck_with(&self, criterion: &impl Criterion) -> Result<bool, ConfigError> {
        if self.theorem == Theorem::Three {
            let ws: Vec<JointNeighbor> = self.joint.iter().map(|j| j.neighbor).collect();
            let d = Joint::default().decide(&self.config, &ws)?;
            return Ok(d.verdict == self.verdict);
        }
        Ok(criterion.decide(&self.config)?.verdict == self.verdict)
    }

    /// The configuration node `i` with reference `reference` gets from the
    /// measured data of `net`: the five measured distances, and d̂_qi
    /// (Theorem 2) or Theorem 1's bound ([`range_lower`]: min(r_q, r_i) with
    /// known ranges, else D_qi of the bi-boundary model). `None`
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
            None => ThirdConstraint::RangeLower(range_lower(
                (net.range(q), net.range(i)),
                (bb.max_lower(q), bb.max_lower(i)),
            )?),
        };
        LocalConfig::from_measurements(
            Some(net.eps()),
            [
                net.measurement(o, p)?,
                net.measurement(o, q)?,
                net.measurement(p, q)?,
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
    /// measurements must match too ([`JointUse::from_network`]).
    pub fn matches_network(&self, net: &Network, bb: &BiBoundary, i: NodeId) -> bool {
        let joint_matches = self.joint.is_none_or(|j| {
            JointUse::from_network(net, bb, self.reference, i, j.node) == Some(j.neighbor)
        });
        joint_matches && Self::config_from_network(net, bb, self.reference, i) == Some(self.config)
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
        assert!(serde_json::from_str::<Theorem>("4").is_err());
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
}

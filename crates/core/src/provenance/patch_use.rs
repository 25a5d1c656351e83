//! [`PatchUse`]: the patch of a [`Theorem::Four`](super::Theorem::Four)
//! decision, and the one home of how a patch is read off a network.

use serde::{Deserialize, Serialize};

use super::JointUse;
use crate::ThirdConstraint;
use crate::bi_boundary::BiBoundary;
use crate::criterion::{Patch, PatchLink, PatchNode};
use crate::network::{Network, NodeId};

/// The members of a [`Theorem::Four`](super::Theorem::Four) decision
/// besides q and i, and the patch as the criterion saw it
/// ([`Propagation`](crate::criterion::Propagation)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PatchUse {
    /// The nodes of `patch.nodes`, in order.
    pub members: Vec<NodeId>,
    /// Their measurements and the pairs among all members.
    pub patch: Patch,
}

impl PatchUse {
    /// What `members` give as the patch of `i` for `reference` in `net`
    /// ([`PatchUse::patch_with`] with the bounds of `bb`).
    pub fn from_network(
        net: &Network,
        bb: &BiBoundary,
        reference: [NodeId; 3],
        i: NodeId,
        members: &[NodeId],
    ) -> Option<Patch> {
        Self::patch_with(net, |v| bb.max_lower(v), reference, i, members)
    }

    /// The patch of `i` for `reference` with the given members, L (the
    /// largest lower end of a node's links) from `max_lower`: each
    /// member's measurements to o and p, the missing one implied
    /// ([`JointUse::implied_band`]) when it can be, and both implied
    /// through common neighbours ([`JointUse::implied_through_any`]) for a
    /// member measured to neither; every pair among q, i and the members
    /// but q–i, with its measurement or a positive bound D of an absent
    /// link, the pairs with neither left out. `None` when a node is not in
    /// `net`, is o, p, q or i, or repeats, or when a member measured to
    /// neither o nor p has no implied interval to one of them.
    ///
    /// ```
    /// use afala_core::network::{Edge, Network};
    /// use afala_core::provenance::PatchUse;
    /// // o = 0, p = 1, q = 2, i = 3, w = 4 linked to o and i only.
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let edges = [e(0, 1, 10.0), e(0, 2, 7.0), e(1, 2, 6.0), e(0, 3, 5.0),
    ///              e(1, 3, 8.0), e(0, 4, 6.0), e(3, 4, 3.0)];
    /// let net = Network::new(5, 0.1, &edges)?;
    /// let patch = PatchUse::patch_with(&net, |_| None, [0, 1, 2], 3, &[4]).unwrap();
    /// assert_eq!(patch.nodes[0].o, Some(6.0.into()));
    /// // w–i is measured; w–q is not, and without L there is no bound for it.
    /// assert_eq!(patch.links.len(), 1);
    /// assert!(PatchUse::patch_with(&net, |_| None, [0, 1, 2], 3, &[2]).is_none());
    /// // 5 is linked to i and w only: its distances to o and p are implied
    /// // through them, to p only through i (the one measured to both).
    /// let edges = [&edges[..], &[e(3, 5, 4.0), e(4, 5, 2.0)]].concat();
    /// let net = Network::new(6, 0.1, &edges)?;
    /// let patch = PatchUse::patch_with(&net, |_| None, [0, 1, 2], 3, &[4, 5]).unwrap();
    /// assert!(patch.nodes[1].o.is_some() && patch.nodes[1].p.is_some());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn patch_with(
        net: &Network,
        max_lower: impl Fn(NodeId) -> Option<f64>,
        [o, p, q]: [NodeId; 3],
        i: NodeId,
        members: &[NodeId],
    ) -> Option<Patch> {
        let all: Vec<NodeId> = [o, p, q, i]
            .into_iter()
            .chain(members.iter().copied())
            .collect();
        for (k, &v) in all.iter().enumerate() {
            if v >= net.len() || all[..k].contains(&v) {
                return None;
            }
        }
        let mut patch = Patch::default();
        for &v in members {
            let node = match (net.measurement(o, v), net.measurement(p, v)) {
                (None, None) => PatchNode {
                    o: Some(JointUse::implied_through_any(net, &max_lower, o, v)?),
                    p: Some(JointUse::implied_through_any(net, &max_lower, p, v)?),
                },
                (Some(a), None) => PatchNode {
                    o: Some(a),
                    p: JointUse::implied_band(net, &max_lower, [p, o, q], v),
                },
                (None, Some(b)) => PatchNode {
                    o: JointUse::implied_band(net, &max_lower, [o, p, q], v),
                    p: Some(b),
                },
                (a, b) => PatchNode { o: a, p: b },
            };
            patch.nodes.push(node);
        }
        let ends: Vec<NodeId> = [q, i].into_iter().chain(members.iter().copied()).collect();
        for a in 0..ends.len() {
            for b in (a + 1).max(2)..ends.len() {
                let reach = JointUse::pair_constraint(net, &max_lower, ends[a], ends[b]).filter(
                    |t| match t {
                        // D ≤ 0 (or NaN) excludes nothing.
                        ThirdConstraint::RangeLower(d) => *d > 0.0,
                        ThirdConstraint::Measured(_) => true,
                    },
                );
                if let Some(reach) = reach {
                    patch.links.push(PatchLink { a, b, reach });
                }
            }
        }
        Some(patch)
    }
}

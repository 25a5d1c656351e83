//! What a pair that was not measured means: [`AbsentReading`], the list
//! of pairs known to be out of range, and [`Network::grants_far`], the one
//! place every decision asks whether an absent pair may be read as
//! "farther than the range" (Theorem 1's premise).

use serde::{Deserialize, Serialize};

use super::{Network, NetworkError, NodeId};

/// How a network's absent pairs are read.
///
/// Theorem 1 and every bound built on it (D_qi, the joint criterion's and
/// the patch's absent links, the implied intervals raised to D) rest on
/// "not measured ⇒ farther than min(r_a, r_b)". That holds under the
/// paper's link model, [`AbsentReading::OutOfRange`], and fails when links
/// drop (packet loss, occlusion, duty cycling). Under
/// [`AbsentReading::Unknown`] an absent pair may be within range, and the
/// fact is granted only for the pairs listed as known to be out of range
/// ([`Network::with_absent`]).
///
/// ```
/// use afala_core::network::AbsentReading;
/// assert_eq!("unknown".parse::<AbsentReading>(), Ok(AbsentReading::Unknown));
/// assert_eq!(AbsentReading::default(), AbsentReading::OutOfRange);
/// assert_eq!(serde_json::to_string(&AbsentReading::OutOfRange).unwrap(), r#""out_of_range""#);
/// assert!(serde_json::from_str::<AbsentReading>(r#""maybe""#).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AbsentReading {
    /// Every pair not measured is out of range (the paper's link model).
    #[default]
    OutOfRange,
    /// A pair not measured may be within range; only the listed pairs are
    /// known to be out of range.
    Unknown,
}

crate::names::by_name!(AbsentReading, "absent reading", {
    OutOfRange => "out_of_range",
    Unknown => "unknown",
});

impl AbsentReading {
    /// True for the default, [`AbsentReading::OutOfRange`] (left out of
    /// JSON).
    pub fn is_default(&self) -> bool {
        *self == Self::default()
    }
}

impl Network {
    /// The same network with the reading of its absent pairs and the pairs
    /// known to be out of range (valid under both readings; each pair
    /// once, in either orientation, not measured).
    ///
    /// ```
    /// use afala_core::network::{AbsentReading, Edge, Network, NetworkError};
    /// let e = |a, b, distance| Edge { a, b, distance };
    /// let net = Network::new(3, 0.1, &[e(0, 1, 6.0), e(1, 2, 8.0)])?;
    /// let net = net.with_absent(AbsentReading::Unknown, &[])?;
    /// // 0–2 was not measured: it may be within range.
    /// assert!(!net.grants_far(0, 2));
    /// let net = net.with_absent(AbsentReading::Unknown, &[[2, 0]])?;
    /// assert!(net.grants_far(0, 2) && !net.grants_far(0, 1));
    /// // A measured pair cannot be known to be out of range.
    /// assert!(matches!(net.clone().with_absent(AbsentReading::Unknown, &[[0, 1]]),
    ///     Err(NetworkError::FarPairMeasured { index: 0, a: 0, b: 1 })));
    /// # Ok::<(), NetworkError>(())
    /// ```
    ///
    /// # Errors
    /// Naming the first offending pair in input order:
    /// [`NetworkError::FarPairUnknownNode`], [`NetworkError::FarPairSelf`],
    /// [`NetworkError::FarPairMeasured`], [`NetworkError::FarPairDuplicate`].
    pub fn with_absent(
        mut self,
        reading: AbsentReading,
        out_of_range: &[[NodeId; 2]],
    ) -> Result<Self, NetworkError> {
        let nodes = self.len();
        let mut pairs: Vec<([NodeId; 2], usize)> = Vec::with_capacity(out_of_range.len());
        for (index, &[a, b]) in out_of_range.iter().enumerate() {
            if let Some(&unknown) = [a, b].iter().find(|&&v| v >= nodes) {
                return Err(NetworkError::FarPairUnknownNode {
                    index,
                    a,
                    b,
                    unknown,
                    nodes,
                });
            }
            if a == b {
                return Err(NetworkError::FarPairSelf { index, node: a });
            }
            if self.adjacent(a, b) {
                return Err(NetworkError::FarPairMeasured { index, a, b });
            }
            pairs.push(([a.min(b), a.max(b)], index));
        }
        pairs.sort_unstable();
        let repeat = pairs
            .windows(2)
            .filter(|w| w[0].0 == w[1].0)
            .map(|w| (w[1].1, w[0].1))
            .min();
        if let Some((index, first)) = repeat {
            let [a, b] = out_of_range[index];
            return Err(NetworkError::FarPairDuplicate { index, first, a, b });
        }
        self.absent = reading;
        self.out_of_range = pairs.into_iter().map(|(p, _)| p).collect();
        Ok(self)
    }

    /// How the absent pairs are read.
    pub fn absent_reading(&self) -> AbsentReading {
        self.absent
    }

    /// The pairs known to be out of range, each once as `[a, b]` with
    /// `a < b`, sorted.
    pub fn out_of_range_pairs(&self) -> &[[NodeId; 2]] {
        &self.out_of_range
    }

    /// True when a decision may read the pair a–b as farther than
    /// min(r_a, r_b): it is not measured and either every absent pair is
    /// out of range ([`AbsentReading::OutOfRange`]) or the pair is listed
    /// as known to be. False for a measured pair, a node with itself or an
    /// id outside the network.
    pub fn grants_far(&self, a: NodeId, b: NodeId) -> bool {
        if a == b || a >= self.len() || b >= self.len() || self.adjacent(a, b) {
            return false;
        }
        match self.absent {
            AbsentReading::OutOfRange => true,
            AbsentReading::Unknown => self
                .out_of_range
                .binary_search(&[a.min(b), a.max(b)])
                .is_ok(),
        }
    }
}

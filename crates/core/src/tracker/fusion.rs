//! [`Fusion`]: every pair's certified interval carried from epoch to epoch
//! (docs/geometry.md §12).
//!
//! Between two epochs node a moves at most m_a, so a true distance moves
//! at most m_a + m_b: the interval `[lo, hi]` of epoch k − 1 holds the
//! truth of epoch k once widened to `[lo − m_a − m_b, hi + m_a + m_b]`,
//! and intersecting it with this epoch's reading interval keeps the truth
//! in. A link missing in one epoch keeps a (wider) interval; a hovering
//! swarm's intervals shrink to the intersection of all its readings.
//!
//! ```
//! use afala_core::network::{Edge, Network};
//! use afala_core::tracker::{Fusion, Motion};
//! let mut fusion = Fusion::new(3);
//! let e = |a, b, distance| Edge { a, b, distance };
//! let first = Network::new(3, 0.5, &[e(0, 1, 10.0), e(1, 2, 8.0)])?;
//! fusion.update(&first, &Motion::Global(0.0))?;
//! // Nobody moved; the second reading of 0–1 cuts the first interval.
//! let second = Network::new(3, 0.5, &[e(0, 1, 10.4)])?;
//! fusion.update(&second, &Motion::Global(0.0))?;
//! assert_eq!(fusion.interval(0, 1), Some([9.9, 10.5]));
//! assert_eq!(fusion.interval(2, 1), Some([7.5, 8.5])); // carried, not measured
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::collections::BTreeMap;

use thiserror::Error;

use crate::network::link_band;
use crate::network::{Edge, EdgeBound, EdgeSpec, ErrorBound, Network, NetworkError, NodeId};

/// How far each node may have moved since the previous epoch.
#[derive(Debug, Clone, PartialEq)]
pub enum Motion {
    /// One bound for every node (a speed limit times Δt).
    Global(f64),
    /// One bound per node, in node order.
    PerNode(Vec<f64>),
}

impl Motion {
    /// Checks the bounds against `nodes`: each finite, ≥ 0 and at most
    /// [`afala_geom::MAX_VALUE`], one per node.
    ///
    /// ```
    /// use afala_core::tracker::{Motion, TrackError};
    /// assert!(Motion::Global(0.2).validate(5).is_ok());
    /// assert!(matches!(Motion::Global(-1.0).validate(5), Err(TrackError::BadMotion { node: None, .. })));
    /// assert!(matches!(Motion::PerNode(vec![0.1; 4]).validate(5), Err(TrackError::MotionCount { given: 4, nodes: 5 })));
    /// ```
    ///
    /// # Errors
    /// [`TrackError::BadMotion`] naming the first bad value (and its node),
    /// [`TrackError::MotionCount`] for a list of another length.
    pub fn validate(&self, nodes: usize) -> Result<(), TrackError> {
        let ok = |v: f64| v.is_finite() && (0.0..=afala_geom::MAX_VALUE).contains(&v);
        match self {
            Motion::Global(m) if !ok(*m) => Err(TrackError::BadMotion {
                node: None,
                value: *m,
            }),
            Motion::Global(_) => Ok(()),
            Motion::PerNode(ms) => {
                if ms.len() != nodes {
                    return Err(TrackError::MotionCount {
                        given: ms.len(),
                        nodes,
                    });
                }
                match ms.iter().position(|&m| !ok(m)) {
                    Some(node) => Err(TrackError::BadMotion {
                        node: Some(node),
                        value: ms[node],
                    }),
                    None => Ok(()),
                }
            }
        }
    }

    /// The bound of `node` (validated input: in range).
    pub(super) fn of(&self, node: NodeId) -> f64 {
        match self {
            Motion::Global(m) => *m,
            Motion::PerNode(ms) => ms[node],
        }
    }
}

/// Why an epoch cannot be tracked.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum TrackError {
    /// The epoch's readings do not make a network (unknown node, bad
    /// distance, …).
    #[error("epoch {epoch}: {source}")]
    Network {
        /// The epoch (counted from 0).
        epoch: u64,
        /// What the network said.
        source: NetworkError,
    },
    /// A motion bound is negative, NaN, infinite or too large.
    #[error("motion bound{} must be a finite number ≥ 0 (at most 1e150), got {value}",
        node.map_or(String::new(), |n| format!(" of node {n}")))]
    BadMotion {
        /// The node, for per-node bounds.
        node: Option<NodeId>,
        /// The value given.
        value: f64,
    },
    /// Per-node motion bounds of another length than the node count.
    #[error("{given} per-node motion bounds given for {nodes} nodes")]
    MotionCount {
        /// How many were given.
        given: usize,
        /// The node count.
        nodes: usize,
    },
    /// An epoch numbered at or before the last one fused.
    #[error("epoch {epoch} after epoch {last}: epochs must increase")]
    EpochOrder {
        /// The epoch given.
        epoch: u64,
        /// The last epoch fused.
        last: u64,
    },
    /// A tracker built with another node count than the epoch's network.
    #[error("the epoch's network has {given} nodes, the tracker {nodes}")]
    NodeCount {
        /// The epoch's node count.
        given: usize,
        /// The tracker's.
        nodes: usize,
    },
    /// The carried interval of a pair and this epoch's reading interval do
    /// not meet: some reading of the pair (this one, or one since the
    /// epoch `since`) broke its bound, or a node moved more than its motion
    /// bound said.
    #[error(
        "pair ({a}, {b}): the reading of epoch {epoch}, [{}, {}], misses the interval [{}, {}] \
         carried from epoch {since}: a reading broke its bound or a node moved more than its \
         motion bound",
        afala_geom::ShortFloat(reading[0]), afala_geom::ShortFloat(reading[1]),
        afala_geom::ShortFloat(carried[0]), afala_geom::ShortFloat(carried[1])
    )]
    EmptyInterval {
        /// One end (a < b).
        a: NodeId,
        /// The other end.
        b: NodeId,
        /// The epoch whose reading missed.
        epoch: u64,
        /// The last epoch the pair was measured in before.
        since: u64,
        /// The carried interval, widened by the motion.
        carried: [f64; 2],
        /// This epoch's reading interval.
        reading: [f64; 2],
    },
}

/// What is known of one pair.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Fused {
    lo: f64,
    hi: f64,
    /// The last epoch the pair was measured in.
    measured: u64,
    /// The reading of that epoch (an estimate only, never a bound).
    reading: f64,
}

/// The certified interval of every pair ever measured, carried across
/// epochs (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Fusion {
    nodes: usize,
    /// Keyed by (a, b) with a < b.
    pairs: BTreeMap<(NodeId, NodeId), Fused>,
    /// Epochs fused so far.
    epochs: u64,
    /// The number of the last epoch fused.
    last: Option<u64>,
    /// A carried (unmeasured) interval wider than this is dropped.
    max_width: f64,
}

impl Fusion {
    /// Nothing known yet of `nodes` nodes; carried intervals are kept
    /// whatever their width ([`Fusion::with_max_width`] limits it).
    pub fn new(nodes: usize) -> Self {
        Self {
            nodes,
            pairs: BTreeMap::new(),
            epochs: 0,
            last: None,
            max_width: f64::INFINITY,
        }
    }

    /// Drops a pair's carried interval once it is wider than `width` in an
    /// epoch that does not measure the pair (forgetting is always sound;
    /// very wide intervals cost checks and help no decision).
    pub fn with_max_width(mut self, width: f64) -> Self {
        self.max_width = width;
        self
    }

    /// The number of nodes.
    pub fn nodes(&self) -> usize {
        self.nodes
    }

    /// The number of epochs fused so far.
    pub fn epochs(&self) -> u64 {
        self.epochs
    }

    /// The number of the last epoch fused.
    pub fn last_epoch(&self) -> Option<u64> {
        self.last
    }

    /// The number the next [`Fusion::update`] gives its epoch: one more
    /// than the last, 0 at first.
    pub fn next_epoch(&self) -> u64 {
        self.last.map_or(0, |k| k.saturating_add(1))
    }

    /// The number of pairs with an interval.
    pub fn pairs(&self) -> usize {
        self.pairs.len()
    }

    /// The fused interval `[lo, hi]` of pair a–b after the last epoch.
    pub fn interval(&self, a: NodeId, b: NodeId) -> Option<[f64; 2]> {
        self.pairs.get(&key(a, b)).map(|f| [f.lo, f.hi])
    }

    /// Whether pair a–b was measured in the last epoch fused.
    pub fn measured_last(&self, a: NodeId, b: NodeId) -> bool {
        self.pairs
            .get(&key(a, b))
            .is_some_and(|f| Some(f.measured) == self.last)
    }

    /// Fuses one epoch, numbered [`Fusion::next_epoch`]: every interval
    /// widened by `motion` (the bounds since the previous epoch; ignored
    /// at the first), then intersected with `net`'s link intervals
    /// ([`link_band`]). On error nothing changes.
    ///
    /// # Errors
    /// [`TrackError::NodeCount`], the motion's [`Motion::validate`], and
    /// [`TrackError::EmptyInterval`] for the first pair (by id) whose
    /// intervals do not meet.
    pub fn update(&mut self, net: &Network, motion: &Motion) -> Result<(), TrackError> {
        self.update_epoch(self.next_epoch(), net, motion)
    }

    /// [`Fusion::update`] for the epoch numbered `epoch` (the caller's
    /// numbers, increasing, gaps allowed: `motion` bounds the displacement
    /// since the last epoch fused, whatever its number).
    ///
    /// # Errors
    /// As [`Fusion::update`], and [`TrackError::EpochOrder`] when `epoch`
    /// does not come after the last one.
    pub fn update_epoch(
        &mut self,
        epoch: u64,
        net: &Network,
        motion: &Motion,
    ) -> Result<(), TrackError> {
        if let Some(last) = self.last
            && epoch <= last
        {
            return Err(TrackError::EpochOrder { epoch, last });
        }
        if net.len() != self.nodes {
            return Err(TrackError::NodeCount {
                given: net.len(),
                nodes: self.nodes,
            });
        }
        motion.validate(self.nodes)?;
        let mut next = BTreeMap::new();
        for (&(a, b), f) in &self.pairs {
            let [lo, hi] = widen([f.lo, f.hi], motion.of(a), motion.of(b));
            if hi - lo <= self.max_width || net.distance(a, b).is_some() {
                next.insert((a, b), Fused { lo, hi, ..*f });
            }
        }
        for e in net.edges() {
            let Some(band) = link_band(net, e.a, e.b) else {
                continue;
            };
            let reading = [band.inner(), band.outer()];
            let fused = match next.get(&key(e.a, e.b)) {
                None => reading,
                Some(f) => {
                    let (lo, hi) = (f.lo.max(reading[0]), f.hi.min(reading[1]));
                    if lo > hi {
                        return Err(TrackError::EmptyInterval {
                            a: e.a.min(e.b),
                            b: e.a.max(e.b),
                            epoch,
                            since: f.measured,
                            carried: [f.lo, f.hi],
                            reading,
                        });
                    }
                    [lo, hi]
                }
            };
            next.insert(
                key(e.a, e.b),
                Fused {
                    lo: fused[0],
                    hi: fused[1],
                    measured: epoch,
                    reading: e.distance,
                },
            );
        }
        self.pairs = next;
        self.epochs += 1;
        self.last = Some(epoch);
        Ok(())
    }

    /// The network of the fused intervals after the last epoch, each pair an
    /// edge with its interval as own bound, at error bound `eps`, for the
    /// localizer. `measured` is that epoch's network, whose links say which
    /// pairs are in range: a pair it does not measure is out of range this
    /// epoch, so its carried lower end is lowered to min(L_a, L_b) of
    /// `measured` (the largest lower ends of a's and b's measured links),
    /// which keeps every node's range bound L, and with it Theorem 1's
    /// D_qi, that of the measured links alone (docs/geometry.md §12).
    /// The edge's distance, an estimate only, is the last reading clamped
    /// into the interval (a pair measured now) or the interval's midpoint;
    /// a pair not measured now has weight 0
    /// ([`Network::neighbor_weights`]): its interval serves the decisions,
    /// its midpoint is no target of the estimation.
    ///
    /// # Errors
    /// [`NetworkError`] as [`Network::from_edges`] (none for intervals
    /// fused from valid networks).
    pub fn network(&self, measured: &Network, eps: f64) -> Result<Network, NetworkError> {
        let floor = |v: NodeId| measured.max_neighbor_lower(v).unwrap_or(0.0).max(0.0);
        let edges: Vec<EdgeSpec> = self
            .pairs
            .iter()
            .map(|(&(a, b), f)| {
                let now = Some(f.measured) == self.last;
                let (lo, distance) = if now {
                    (f.lo, f.reading.clamp(f.lo, f.hi))
                } else {
                    (f.lo.min(floor(a)).min(floor(b)), 0.5 * (f.lo + f.hi))
                };
                let mut e =
                    EdgeSpec::with_bound(Edge { a, b, distance }, EdgeBound::Interval([lo, f.hi]));
                // A carried interval is a fact for the decisions; its
                // midpoint is no reading for the estimation to fit.
                e.weight = (!now).then_some(0.0);
                e
            })
            .collect();
        let net = Network::from_edges(self.nodes, ErrorBound::Eps { eps }, &edges)?;
        let net = match (0..self.nodes).map(|v| measured.range(v)).collect() {
            Some(ranges) => net.with_ranges(ranges)?,
            None => net,
        };
        // The epoch's reading of absent pairs holds for the pairs never
        // measured; a listed far pair that was measured once is carried as
        // an interval instead.
        let far: Vec<[NodeId; 2]> = measured
            .out_of_range_pairs()
            .iter()
            .copied()
            .filter(|&[a, b]| !self.pairs.contains_key(&key(a, b)))
            .collect();
        net.with_absent(measured.absent_reading(), &far)
    }
}

/// The pair's key, smaller id first.
fn key(a: NodeId, b: NodeId) -> (NodeId, NodeId) {
    (a.min(b), a.max(b))
}

/// `[lo − m_a − m_b, hi + m_a + m_b]`, every operation rounded outward
/// (one ulp per operation, as the implied intervals of the joint
/// criterion round theirs), the lower end clamped at 0.
fn widen([lo, hi]: [f64; 2], m_a: f64, m_b: f64) -> [f64; 2] {
    let m = m_a + m_b;
    if m == 0.0 {
        return [lo, hi];
    }
    let m = m.next_up();
    [(lo - m).next_down().max(0.0), (hi + m).next_up()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn dist(p: [f64; 2], q: [f64; 2]) -> f64 {
        (p[0] - q[0]).hypot(p[1] - q[1])
    }

    #[test]
    fn the_fused_network_keeps_the_epochs_reading_of_absent_pairs() {
        use crate::network::AbsentReading;
        let e = |a, b, distance| Edge { a, b, distance };
        let mut f = Fusion::new(4);
        let first = Network::new(4, 0.1, &[e(0, 1, 10.0), e(1, 2, 8.0)])
            .unwrap()
            .with_absent(AbsentReading::Unknown, &[[0, 3], [1, 2]])
            .unwrap_err();
        assert!(matches!(first, NetworkError::FarPairMeasured { .. }));
        let first = Network::new(4, 0.1, &[e(0, 1, 10.0), e(1, 2, 8.0)])
            .unwrap()
            .with_absent(AbsentReading::Unknown, &[[0, 3]])
            .unwrap();
        f.update(&first, &Motion::Global(0.0)).unwrap();
        let fused = f.network(&first, 0.1).unwrap();
        assert_eq!(fused.absent_reading(), AbsentReading::Unknown);
        assert!(fused.grants_far(0, 3));
        assert!(!fused.grants_far(0, 2));
        // Listed far at the next epoch but carried from the first: the pair
        // 1–2 stays an interval edge, not a far fact.
        let second = Network::new(4, 0.1, &[e(0, 1, 10.0)])
            .unwrap()
            .with_absent(AbsentReading::Unknown, &[[1, 2]])
            .unwrap();
        f.update(&second, &Motion::Global(0.05)).unwrap();
        let fused = f.network(&second, 0.1).unwrap();
        assert!(fused.measurement(1, 2).is_some());
        assert!(!fused.grants_far(1, 2));
    }

    #[test]
    fn a_reading_that_misses_is_named_and_changes_nothing() {
        let mut f = Fusion::new(2);
        let e = |d| {
            Network::new(
                2,
                0.1,
                &[Edge {
                    a: 1,
                    b: 0,
                    distance: d,
                }],
            )
            .unwrap()
        };
        f.update(&e(10.0), &Motion::Global(0.0)).unwrap();
        f.update(&e(10.1), &Motion::Global(0.05)).unwrap();
        let before = f.clone();
        let err = f.update(&e(11.0), &Motion::Global(0.1)).unwrap_err();
        let TrackError::EmptyInterval {
            a, b, epoch, since, ..
        } = err.clone()
        else {
            panic!("{err:?}")
        };
        assert_eq!((a, b, epoch, since), (0, 1, 2, 1));
        assert!(
            err.to_string()
                .starts_with("pair (0, 1): the reading of epoch 2")
        );
        assert_eq!(f, before);
        assert!(f.update(&e(10.0), &Motion::Global(f64::NAN)).is_err());
        assert!(
            f.update(&Network::new(3, 0.1, &[]).unwrap(), &Motion::Global(0.0))
                .is_err()
        );
    }

    #[test]
    fn carried_lower_ends_never_raise_a_range_bound() {
        let e = |a, b, distance| Edge { a, b, distance };
        let mut f = Fusion::new(3);
        let first = Network::new(3, 0.1, &[e(0, 1, 20.0), e(1, 2, 5.0), e(0, 2, 18.0)]).unwrap();
        f.update(&first, &Motion::Global(0.0)).unwrap();
        // 0–1 drops out of range: only the short links are measured.
        let second = Network::new(3, 0.1, &[e(1, 2, 5.0), e(0, 2, 16.0)]).unwrap();
        f.update(&second, &Motion::Global(1.0)).unwrap();
        assert!(!f.measured_last(0, 1) && f.measured_last(0, 2));
        let net = f.network(&second, 0.1).unwrap();
        assert_eq!(net.max_neighbor_lower(1), second.max_neighbor_lower(1));
        let [lo, hi] = f.interval(0, 1).unwrap();
        assert!(lo > 17.0 && hi > 22.0);
        assert_eq!(
            net.measurement(0, 1).unwrap().band(None).unwrap().outer(),
            hi
        );
        // The pair stays an estimate target at the carried midpoint.
        assert_eq!(net.distance(0, 1), Some(0.5 * (lo + hi)));
        let narrow = Fusion::new(3).with_max_width(1.0);
        let mut narrow = narrow;
        narrow.update(&first, &Motion::Global(0.0)).unwrap();
        narrow.update(&second, &Motion::Global(1.0)).unwrap();
        assert_eq!(narrow.interval(0, 1), None);
        assert_eq!(narrow.pairs(), 2);
    }

    /// A random walk of `n` nodes, each step at most `step` per node.
    fn walk(n: usize, epochs: usize) -> impl Strategy<Value = (Vec<Vec<[f64; 2]>>, Vec<f64>)> {
        (
            proptest::collection::vec((0.0..30.0f64, 0.0..30.0f64), n),
            proptest::collection::vec(
                proptest::collection::vec((0.0..0.999f64, 0.0..std::f64::consts::TAU), n),
                epochs,
            ),
            // A quarter of the nodes hover (bound 0: their pairs' intervals
            // only shrink).
            proptest::collection::vec(prop_oneof![1 => Just(0.0), 3 => 0.0..2.0f64], n),
        )
            .prop_map(move |(start, steps, motion)| {
                let mut at: Vec<[f64; 2]> = start.into_iter().map(|(x, y)| [x, y]).collect();
                let mut path = vec![at.clone()];
                for step in steps {
                    for (v, (frac, angle)) in step.into_iter().enumerate() {
                        let r = frac * motion[v];
                        at[v] = [at[v][0] + r * angle.cos(), at[v][1] + r * angle.sin()];
                    }
                    path.push(at.clone());
                }
                (path, motion)
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        #[test]
        fn fused_intervals_hold_the_true_distance(
            (path, motion) in walk(6, 12),
            noise in proptest::collection::vec(-1.0..1.0f64, 6 * 6 * 13),
            keep in proptest::collection::vec(0.0..1.0f64, 6 * 6 * 13),
            eps in 0.01..1.0f64,
            pinned in any::<bool>(),
            global in any::<bool>(),
            max_width in prop_oneof![Just(f64::INFINITY), 0.5..5.0f64],
        ) {
            let n = 6;
            // Readings exactly ±ε (the tightest the bound allows) or within
            // it; one bound for every node (the largest) or one each; wide
            // carried intervals kept or forgotten.
            // Pinned a hair inside ±ε: d + ε computed in f64 may land an ulp past
            // the bound, which would be a reading outside it.
            let noise: Vec<f64> = if pinned { noise.iter().map(|x| x.signum() * (1.0 - 1e-9)).collect() } else { noise };
            let motion = if global {
                Motion::Global(motion.iter().copied().fold(0.0, f64::max))
            } else {
                Motion::PerNode(motion)
            };
            let mut fusion = Fusion::new(n).with_max_width(max_width);
            for (k, at) in path.iter().enumerate() {
                let mut edges = Vec::new();
                for a in 0..n {
                    for b in a + 1..n {
                        let ix = (k * n + a) * n + b;
                        if keep[ix] < 0.6 {
                            let d = (dist(at[a], at[b]) + eps * noise[ix]).max(0.0);
                            edges.push(Edge { a, b, distance: d });
                        }
                    }
                }
                let net = Network::new(n, eps, &edges).unwrap();
                fusion.update(&net, &motion).unwrap();
                for a in 0..n {
                    for b in a + 1..n {
                        if let Some([lo, hi]) = fusion.interval(a, b) {
                            let d = dist(at[a], at[b]);
                            prop_assert!(lo <= d && d <= hi, "epoch {k} pair {a}-{b}: {d} not in [{lo}, {hi}]");
                        }
                    }
                }
                let fused = fusion.network(&net, eps).unwrap();
                for e in fused.edges() {
                    let band = link_band(&fused, e.a, e.b).unwrap();
                    prop_assert!(band.admits(dist(at[e.a], at[e.b])));
                }
            }
        }
    }
}

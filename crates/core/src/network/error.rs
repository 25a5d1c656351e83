//! [`NetworkError`]: why a network was rejected.

use afala_geom::ShortFloat;
use thiserror::Error;

use super::NodeId;

/// Why a network was rejected. Every variant names the offending item.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NetworkError {
    /// ε (or e_max, d_max) is negative, NaN or infinite.
    #[error("error bound {name} = {value} must be a finite number >= 0")]
    BadBound {
        /// Which bound.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// An edge's own bound is malformed or invalid.
    #[error("edge {index} ({a}, {b}): {reason}")]
    BadEdgeBound {
        /// Position of the edge in the input.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// What is wrong.
        reason: String,
    },
    /// The network's error model has an invalid parameter.
    #[error("error_model: a parameter {0}")]
    BadErrorModel(String),
    /// A repeated edge with a bound other than its first occurrence's.
    #[error("edge {index} repeats edge {first} with another bound")]
    ConflictingBound {
        /// Position of the repeat.
        index: usize,
        /// Position of the first occurrence.
        first: usize,
    },
    /// The list of altitudes does not have one entry per node.
    #[error("altitudes has {given} entries, but the network has {nodes} nodes")]
    AltitudeCount {
        /// Entries given.
        given: usize,
        /// Nodes.
        nodes: usize,
    },
    /// A node's altitude or its bound is invalid.
    #[error("node {node}: {reason}")]
    BadAltitude {
        /// The node.
        node: NodeId,
        /// What is wrong.
        reason: crate::altitude::AltitudeError,
    },
    /// A 3-D reading that the altitudes make impossible (or otherwise
    /// unusable): the edge is reported, never dropped.
    #[error("edge {a}-{b}: {reason}")]
    InconsistentEdge {
        /// One end.
        a: NodeId,
        /// The other end.
        b: NodeId,
        /// Why.
        reason: crate::altitude::AltitudeError,
    },
    /// A network needs at least one node.
    #[error("the network has no nodes")]
    Empty,
    /// The list of ranges does not have one entry per node.
    #[error("ranges has {given} entries, but the network has {nodes} nodes")]
    RangeCount {
        /// Entries given.
        given: usize,
        /// Nodes.
        nodes: usize,
    },
    /// A node's range is not a positive finite number.
    #[error("node {node}: range must be a positive finite number, got {value}")]
    BadRange {
        /// The node.
        node: NodeId,
        /// The value given.
        value: f64,
    },
    /// An edge is longer than the shorter range of its ends allows even
    /// with its error: the link model (neighbours iff d ≤ min(r_a, r_b))
    /// and the data contradict each other.
    #[error(
        "edge {a}-{b}: measured {distance} exceeds min range {range} + eps {eps}, so these nodes cannot be neighbours"
    )]
    EdgeBeyondRange {
        /// One end.
        a: NodeId,
        /// The other end.
        b: NodeId,
        /// The measured distance.
        distance: f64,
        /// min(r_a, r_b).
        range: f64,
        /// The error bound.
        eps: f64,
    },
    /// More nodes than [`Network::MAX_NODES`](super::Network::MAX_NODES).
    #[error("the network has {nodes} nodes, more than the supported {max}")]
    TooManyNodes {
        /// The number given.
        nodes: usize,
        /// The limit.
        max: usize,
    },
    /// An edge refers to a node id outside `0..nodes`.
    #[error("edge {index} ({a}, {b}) refers to node {unknown}, but ids run 0..{nodes}")]
    UnknownNode {
        /// Position of the edge in the input.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The id out of range.
        unknown: NodeId,
        /// Number of nodes.
        nodes: usize,
    },
    /// An edge joins a node to itself.
    #[error("edge {index} joins node {node} to itself")]
    SelfEdge {
        /// Position of the edge in the input.
        index: usize,
        /// The node.
        node: NodeId,
    },
    /// A distance is NaN, infinite or negative.
    #[error(
        "edge {index} ({a}, {b}) has distance {}: it must be a finite number >= 0",
        ShortFloat(*.distance)
    )]
    BadDistance {
        /// Position of the edge in the input.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The value given.
        distance: f64,
    },
    /// A distance beyond [`afala_geom::MAX_VALUE`], the project's input
    /// limit: the geometry squares distances, so it would overflow (and
    /// no triangle could fix a frame) instead of failing here.
    #[error(
        "edge {index} ({a}, {b}) has distance {}: it must be at most {max:e}",
        ShortFloat(*.distance)
    )]
    DistanceTooLarge {
        /// Position of the edge in the input.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The value given.
        distance: f64,
        /// The limit, [`afala_geom::MAX_VALUE`].
        max: f64,
    },
    /// The same pair was given twice with different distances.
    #[error(
        "edge {index} ({a}, {b}) repeats edge {first} with a different distance ({distance} vs {previous})"
    )]
    ConflictingEdge {
        /// Position of the repeated edge.
        index: usize,
        /// Position of the first occurrence.
        first: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The repeated value.
        distance: f64,
        /// The first value.
        previous: f64,
    },
    /// A pair listed as out of range names a node outside `0..nodes`.
    #[error(
        "out_of_range pair {index} ({a}, {b}) refers to node {unknown}, but ids run 0..{nodes}"
    )]
    FarPairUnknownNode {
        /// Position of the pair in the list.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
        /// The id out of range.
        unknown: NodeId,
        /// Number of nodes.
        nodes: usize,
    },
    /// A pair listed as out of range joins a node to itself.
    #[error("out_of_range pair {index} joins node {node} to itself")]
    FarPairSelf {
        /// Position of the pair in the list.
        index: usize,
        /// The node.
        node: NodeId,
    },
    /// A pair listed as out of range was also measured: the two say
    /// opposite things of its distance.
    #[error(
        "out_of_range pair {index} ({a}, {b}) is also a measured edge: a measured pair is within range"
    )]
    FarPairMeasured {
        /// Position of the pair in the list.
        index: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
    },
    /// A pair listed twice as out of range (either orientation).
    #[error("out_of_range pair {index} ({a}, {b}) repeats pair {first}")]
    FarPairDuplicate {
        /// Position of the repeat.
        index: usize,
        /// Position of the first occurrence.
        first: usize,
        /// First end.
        a: NodeId,
        /// Second end.
        b: NodeId,
    },
}

//! [`MethodError`]: why a localization method could not run at all.

use thiserror::Error;

use crate::network::NodeId;
use crate::triangle::TriangleChoice;

/// Why a method could not run at all.
///
/// ```
/// use afala_core::{MethodError, TriangleChoice};
/// let e = MethodError::NoTriangle(TriangleChoice::Special);
/// assert_eq!(e.to_string(), "no initial triangle satisfies the special rule in this network");
/// ```
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MethodError {
    /// No triangle satisfies the requested rule.
    #[error("no initial triangle satisfies the {0} rule in this network")]
    NoTriangle(TriangleChoice),
    /// The given initial triangle is not mutually connected or repeats a node.
    #[error("nodes {0:?} do not form a mutually connected triangle of distinct nodes")]
    BadTriangle([NodeId; 3]),
    /// The given triangle names a node that does not exist.
    #[error("initial triangle names node {node}, but ids run 0..{nodes}")]
    UnknownNode {
        /// The id.
        node: NodeId,
        /// Number of nodes.
        nodes: usize,
    },
    /// The given triangle cannot fix a frame (d̂_op ≤ ε, or collinear).
    #[error("initial triangle {0:?} is degenerate: it cannot fix a frame")]
    DegenerateTriangle([NodeId; 3]),
}

//! [`Outcome`]: what every localization method returns.

use serde::{Deserialize, Serialize};

use crate::network::NodeId;
use crate::point::Point;

/// What every method returns: per-node estimates in the frame of the initial
/// triangle (o at the origin, p on +x, q above), and the reference triple
/// that decided each node's side.
///
/// ```
/// use afala_core::Outcome;
/// let out = Outcome {
///     initial: [0, 1, 2],
///     estimates: vec![Some([0.0, 0.0]), Some([5.0, 0.0]), Some([2.0, 3.0]), None],
///     references: vec![None; 4],
/// };
/// assert_eq!(out.localized(), 3);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outcome {
    /// The initial triangle (o, p, q).
    pub initial: [NodeId; 3],
    /// Estimate per node, `None` when not localized.
    pub estimates: Vec<Option<Point>>,
    /// Reference (o, p, q) whose line o–p and node q decided the node's side;
    /// `None` for the initial triangle, unlocalized nodes, and methods that do
    /// not decide sides.
    pub references: Vec<Option<[NodeId; 3]>>,
}

impl Outcome {
    /// Number of localized nodes (the initial triangle included).
    pub fn localized(&self) -> usize {
        self.estimates.iter().filter(|e| e.is_some()).count()
    }
}

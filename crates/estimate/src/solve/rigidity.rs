//! Which placed nodes are rigidly determined by the measured distances
//! among them.
//!
//! The test is the *bilateration closure*: start from a triangle whose three
//! sides were measured, and repeatedly add a placed node with at least two
//! measured links into the set. Each addition is a Henneberg type-I
//! extension, which keeps a generic framework (infinitesimally) rigid, so
//! every node of the closure is rigidly determined up to a rigid motion of
//! the whole set (its mirror image across the two links is excluded by the
//! certified side, not by rigidity). The test is sufficient, not necessary:
//! a node rigid only through longer cycles is left out and marked, and
//! keeps its certified placement. Every node the localizer places has two
//! localized neighbours o, p that are neighbours of each other, so all of
//! them are in the closure of the initial triangle.
//!
//! ```
//! use afala_core::network::{Edge, Network};
//! use afala_estimate::solve::rigidity::rigid_closure;
//! // Triangle 0-1-2, node 3 linked to 0 and 1, node 4 linked to 3 only.
//! let e = |a, b| Edge { a, b, distance: 1.0 };
//! let net = Network::new(5, 0.1, &[e(0, 1), e(1, 2), e(0, 2), e(0, 3), e(1, 3), e(3, 4)])?;
//! let rigid = rigid_closure(&net, &[true; 5], [0, 1, 2]);
//! assert_eq!(rigid, vec![true, true, true, true, false]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use afala_core::network::{Network, NodeId};

/// The bilateration closure of `seed` among the nodes with `placed[i]`
/// (see the module docs). All false when a seed node is not placed, is out
/// of range, or a side of the seed triangle was not measured.
pub fn rigid_closure(net: &Network, placed: &[bool], seed: [NodeId; 3]) -> Vec<bool> {
    let n = net.len();
    let mut rigid = vec![false; n];
    let is_placed = |i: NodeId| i < n && placed.get(i).copied().unwrap_or(false);
    let [a, b, c] = seed;
    let distinct = a != b && b != c && a != c;
    if !(distinct && is_placed(a) && is_placed(b) && is_placed(c)) {
        return rigid;
    }
    let measured = net.distance(a, b).is_some()
        && net.distance(b, c).is_some()
        && net.distance(a, c).is_some();
    if !measured {
        return rigid;
    }
    let mut links = vec![0u32; n];
    let mut queue: Vec<NodeId> = seed.to_vec();
    for v in seed {
        rigid[v] = true;
    }
    while let Some(v) = queue.pop() {
        for &(j, _) in net.neighbors(v) {
            if rigid[j] || !is_placed(j) {
                continue;
            }
            links[j] += 1;
            if links[j] >= 2 {
                rigid[j] = true;
                queue.push(j);
            }
        }
    }
    rigid
}

#[cfg(test)]
mod tests {
    use super::*;
    use afala_core::network::Edge;

    #[test]
    fn unplaced_or_unmeasured_seeds_give_nothing() {
        let e = |a, b| Edge {
            a,
            b,
            distance: 1.0,
        };
        let net = Network::new(4, 0.1, &[e(0, 1), e(1, 2), e(0, 3), e(1, 3)]).unwrap();
        // 0-2 not measured.
        assert_eq!(rigid_closure(&net, &[true; 4], [0, 1, 2]), vec![false; 4]);
        let net = Network::new(4, 0.1, &[e(0, 1), e(1, 2), e(0, 2), e(0, 3), e(1, 3)]).unwrap();
        assert_eq!(
            rigid_closure(&net, &[true, true, true, false], [0, 1, 2]),
            vec![true, true, true, false]
        );
        assert_eq!(rigid_closure(&net, &[true; 4], [0, 1, 9]), vec![false; 4]);
        assert_eq!(rigid_closure(&net, &[true; 4], [0, 1, 1]), vec![false; 4]);
    }
}

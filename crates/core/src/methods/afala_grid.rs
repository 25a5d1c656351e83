//! `afala-grid`: the paper's AFALA loop (Algorithm 1) deciding with the
//! sampled [`Grid`] criterion, reproduced on purpose as the baseline
//! (docs/design.md §1, "What the paper does differently"). **Not flip-free**:
//! use [`Afala`](crate::methods::afala) for that.
//!
//! # The loop
//!
//! - The initial triangle (o, p, q) comes from
//!   [`choose_triangle`] and is placed with
//!   [`frame`]: o = (0, 0), p on +x, q above. It is
//!   the first member of St, the list of localized triangles.
//! - Repeat until a whole sweep localizes nothing: for every unlocalized node
//!   i in id order, for every triangle of St in the order it was added, for
//!   each of the triangle's three edges as the base o–p (in the order
//!   (t₀,t₁; t₂), (t₀,t₂; t₁), (t₁,t₂; t₀)) with the third vertex as q: if i
//!   is adjacent to o and p, decide with [`Grid`] — Theorem 2 when i is
//!   adjacent to q, Theorem 1 otherwise. The first decided configuration
//!   places i, records the reference (o, p, q), and adds the triangle
//!   (o, p, i) to St; i is then done for this sweep. Algorithm 1 writes
//!   "connects to two nodes s_o and s_p" of a triangle without naming which
//!   two; trying every edge as the base is the reading under which the
//!   triangles (o, p, i) it adds can ever serve a node that does not see the
//!   initial o and p.
//! - Only triangles with a vertex adjacent to i are looked at (through a
//!   per-node index of St), which skips no triangle the sweep could use.
//!   A configuration that was checked and left undecided is not checked
//!   again until one of its inputs changes (the test is deterministic, so
//!   this changes no result).
//!
//! # The paper's code quirks, kept on purpose
//!
//! - D_qi = min(max D_q¹, max D_i¹), **without** the −ε of eq. (21).
//! - After each localization, the distance of every edge between the new
//!   node and an already localized node is **overwritten** with the distance
//!   between their estimates ("update the distances of the localized
//!   subgraph"). Later decisions read d̂_op, d̂_oq, d̂_pq and max D_q¹ from
//!   this overwritten table, so they use estimate distances, which need not
//!   be within ε of the truth. Distances from an unlocalized i (d̂_oi, d̂_pi,
//!   d̂_qi, max D_i¹) are still measured ones. Only edges are overwritten:
//!   two localized nodes that are not neighbours stay non-neighbours.
//!
//! # Estimate
//!
//! Bilateration in the frame of o and p: x = (d̂_oi² − d̂_pi² + d̂_op²)/(2 d̂_op),
//! y = √max(0, d̂_oi² − x²), with y on q's side of line ô–p̂ for
//! [`Verdict::Same`] and on the other for [`Verdict::Opposite`], mapped
//! through the estimates ô, p̂, q̂. No refinement.

use std::collections::HashMap;

use crate::criterion::{Criterion, Grid};
use crate::methods::{InitialTriangle, Method, MethodError, Outcome, Point};
use crate::network::{Network, NodeId};
use crate::point::dist;
use crate::triangle::{choose_triangle, frame};
use crate::{LocalConfig, ThirdConstraint, Verdict};

/// The paper's AFALA with its sampled criterion and code quirks (see the
/// module documentation). Deterministic.
///
/// ```
/// use afala_core::methods::{afala_grid::AfalaGrid, InitialTriangle, Method};
/// use afala_core::network::{Edge, Network};
/// // A unit square with both diagonals, 10 units a side.
/// let d = 10.0 * 2f64.sqrt();
/// let net = Network::new(4, 0.01, &[
///     Edge { a: 0, b: 1, distance: 10.0 },
///     Edge { a: 1, b: 2, distance: 10.0 },
///     Edge { a: 2, b: 3, distance: 10.0 },
///     Edge { a: 3, b: 0, distance: 10.0 },
///     Edge { a: 0, b: 2, distance: d },
///     Edge { a: 1, b: 3, distance: d },
/// ])?;
/// let out = AfalaGrid.localize(&net, InitialTriangle::Given([0, 1, 2]))?;
/// assert_eq!(out.localized(), 4);
/// let [x, y] = out.estimates[3].unwrap();
/// assert!((x - 0.0).abs() < 1e-6 && (y - 10.0).abs() < 1e-6);
/// assert_eq!(out.references[3], Some([0, 1, 2]));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct AfalaGrid;

impl AfalaGrid {
    /// The method.
    pub fn new() -> Self {
        Self
    }
}

impl Method for AfalaGrid {
    fn name(&self) -> &'static str {
        "afala-grid"
    }

    fn localize(
        &self,
        network: &Network,
        initial: InitialTriangle,
    ) -> Result<Outcome, MethodError> {
        let tri = choose_triangle(network, initial)?;
        let placed = frame(network, tri).ok_or(MethodError::DegenerateTriangle(tri))?;
        let n = network.len();
        let eps = network.eps();
        let mut est: Vec<Option<Point>> = vec![None; n];
        let mut refs: Vec<Option<[NodeId; 3]>> = vec![None; n];
        for (&v, &x) in tri.iter().zip(&placed) {
            est[v] = Some(x);
        }
        let mut table = Table::new(network);
        // The frame reproduces d̂_op, d̂_oq, d̂_pq (up to rounding): overwrite
        // them as the paper's code does for every localized pair.
        for (a, b) in [(0, 1), (0, 2), (1, 2)] {
            table.set(tri[a], tri[b], dist(placed[a], placed[b]));
        }
        let mut st: Vec<[NodeId; 3]> = vec![tri];
        let mut tris_of: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &v in &tri {
            tris_of[v].push(0);
        }
        // Last undecided configuration per (i, triangle, base).
        let mut undecided: HashMap<(NodeId, usize, u8), LocalConfig> = HashMap::new();
        let mut candidates: Vec<usize> = Vec::new();
        loop {
            let mut changed = false;
            for i in 0..n {
                if est[i].is_some() {
                    continue;
                }
                candidates.clear();
                for &(v, _) in network.neighbors(i) {
                    if est[v].is_some() {
                        candidates.extend_from_slice(&tris_of[v]);
                    }
                }
                candidates.sort_unstable();
                candidates.dedup();
                'triangles: for &t in &candidates {
                    let [a, b, c] = st[t];
                    for (base, (o, p, q)) in
                        [(a, b, c), (a, c, b), (b, c, a)].into_iter().enumerate()
                    {
                        let (Some(oi), Some(pi)) = (network.distance(i, o), network.distance(i, p))
                        else {
                            continue;
                        };
                        let Some(cfg) = config(network, &table, eps, [o, p, q, i], oi, pi) else {
                            continue;
                        };
                        let key = (i, t, base as u8);
                        if undecided.get(&key) == Some(&cfg) {
                            continue;
                        }
                        let placed = Grid
                            .decide(&cfg)
                            .ok()
                            .filter(|d| d.verdict.is_decided())
                            .and_then(|d| {
                                let (eo, ep, eq) = (est[o]?, est[p]?, est[q]?);
                                place(eo, ep, eq, &cfg, d.verdict)
                            });
                        let Some(x) = placed else {
                            undecided.insert(key, cfg);
                            continue;
                        };
                        est[i] = Some(x);
                        refs[i] = Some([o, p, q]);
                        for &(j, _) in network.neighbors(i) {
                            if let Some(xj) = est[j] {
                                table.set(i, j, dist(x, xj));
                            }
                        }
                        let id = st.len();
                        st.push([o, p, i]);
                        for v in [o, p, i] {
                            tris_of[v].push(id);
                        }
                        changed = true;
                        break 'triangles;
                    }
                }
            }
            if !changed {
                break;
            }
        }
        Ok(Outcome {
            initial: tri,
            estimates: est,
            references: refs,
        })
    }
}

/// The local configuration of node `i` against base o–p and q, read from
/// the (overwritten) table; `None` when it is invalid (e.g. d̂_op ≤ ε).
fn config(
    network: &Network,
    table: &Table,
    eps: f64,
    [o, p, q, i]: [NodeId; 4],
    oi: f64,
    pi: f64,
) -> Option<LocalConfig> {
    let op = table.get(o, p)?;
    let oq = table.get(o, q)?;
    let pq = table.get(p, q)?;
    let third = match network.distance(i, q) {
        Some(qi) => ThirdConstraint::qi(qi),
        // The paper's code: min(max D_q¹, max D_i¹), without eq. (21)'s −ε.
        None => ThirdConstraint::RangeLower(table.max_d1(q)?.min(table.max_d1(i)?)),
    };
    LocalConfig::new(eps, op, oq, pq, oi, pi, third).ok()
}

/// Bilateration of i in the frame of ô, p̂, on the side of q̂ that `verdict`
/// says; `None` when ô = p̂ or q̂ lies on line ô–p̂.
fn place(o: Point, p: Point, q: Point, cfg: &LocalConfig, verdict: Verdict) -> Option<Point> {
    let len = dist(o, p);
    if !len.is_finite() || len <= 0.0 {
        return None;
    }
    let u = [(p[0] - o[0]) / len, (p[1] - o[1]) / len];
    let v = [-u[1], u[0]];
    let side_q = u[0] * (q[1] - o[1]) - u[1] * (q[0] - o[0]);
    if !(side_q != 0.0 && side_q.is_finite()) {
        return None;
    }
    let sign = match verdict {
        Verdict::Same => side_q.signum(),
        Verdict::Opposite => -side_q.signum(),
        Verdict::Ambiguous | Verdict::Inconsistent => return None,
    };
    let (x, y) = crate::bilateration::local_coordinates(
        cfg.op.estimate(),
        cfg.oi.estimate(),
        cfg.pi.estimate(),
    );
    let y = sign * y;
    let out = [o[0] + x * u[0] + y * v[0], o[1] + x * u[1] + y * v[1]];
    (out[0].is_finite() && out[1].is_finite()).then_some(out)
}

/// The distance table the paper's code works on: measured distances, with
/// those between localized nodes overwritten by estimate distances.
struct Table {
    lists: Vec<Vec<(NodeId, f64)>>,
}

impl Table {
    fn new(network: &Network) -> Self {
        Self {
            lists: (0..network.len())
                .map(|v| network.neighbors(v).to_vec())
                .collect(),
        }
    }

    fn index(&self, a: NodeId, b: NodeId) -> Option<usize> {
        self.lists
            .get(a)?
            .binary_search_by_key(&b, |&(n, _)| n)
            .ok()
    }

    fn get(&self, a: NodeId, b: NodeId) -> Option<f64> {
        self.index(a, b).map(|k| self.lists[a][k].1)
    }

    fn set(&mut self, a: NodeId, b: NodeId, d: f64) {
        if let (Some(ka), Some(kb)) = (self.index(a, b), self.index(b, a)) {
            self.lists[a][ka].1 = d;
            self.lists[b][kb].1 = d;
        }
    }

    /// max D¹ of `v` over the current table.
    fn max_d1(&self, v: NodeId) -> Option<f64> {
        self.lists.get(v)?.iter().map(|&(_, d)| d).reduce(f64::max)
    }
}

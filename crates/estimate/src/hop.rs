//! Basin hops after the final solve: a node and the nodes placed from it
//! (its *tail*: every later node whose reference contains a member,
//! transitively) are taken out and placed again in localization order,
//! the node at each distinct local minimum of its placement on its
//! certified side, the others each at its best start ([`refine_best`]),
//! against the solved positions of the rest; the side-keeping global solve
//! runs from there, and the result is kept when its cost is lower.
//!
//! Why: a node placed late from an ill-conditioned base, or an arm of a few
//! nodes on a thin hinge, can end in a local minimum that no continuous
//! side-keeping step leaves (the nodes placed from it hold it there, and
//! each node alone is at its own best placement), while the same nodes
//! placed again against the *solved* rest, with the node in another of its
//! minima, are in the basin of a lower cost (docs/accuracy.md). Tried on
//! the nodes with the largest residual cost and the nodes of their
//! references ([`GlobalOptions::hop_nodes`]).
//!
//! **Sides.** Every placement is on its node's certified side against its
//! recorded reference ([`afala_core::localizer::place`]); a trial is solved only if every
//! certified side holds there, the solve keeps them, and the result is
//! kept only if they still hold ([`sides_hold`]). Decisions never read
//! estimates.

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use crate::solve::global::{GlobalOptions, GlobalStats, sides_hold, solve_bounded, solve_global};
use afala_core::Verdict;
use afala_core::bilateration::{local_coordinates, place};
use afala_core::estimate::{refine, side_holds};
use afala_core::localizer::Localization;
use afala_core::localizer::place::{Side, alternatives, anchors_of, local_cost, refine_best};
use afala_core::network::link_band;
use afala_core::network::{Network, NodeId};
use afala_core::point::{Point, dist, orient};
use afala_core::provenance::Provenance;

/// The side node `i` must be on at `est`: its verdict against its recorded
/// reference; `None` when a point of the reference is missing or q̂ is on
/// line ô–p̂.
fn certified_side(est: &[Option<Point>], prov: &Provenance) -> Option<Side> {
    let [o, p, q] = prov.reference;
    let (oh, ph, qh) = (est[o]?, est[p]?, est[q]?);
    let q_side = orient(oh, ph, qh);
    if !(q_side != 0.0) {
        return None;
    }
    let side = match prov.verdict {
        Verdict::Same => q_side.signum(),
        _ => -q_side.signum(),
    };
    Some(Side {
        reference: [oh, ph, qh],
        side,
    })
}

/// Which of the first `n` nodes a hop may move: all but those not rigidly
/// determined ([`GlobalStats::not_rigid`]), which keep their certified
/// placement.
fn movable(n: usize, not_rigid: &[NodeId]) -> Vec<bool> {
    let mut movable = vec![true; n];
    for &i in not_rigid.iter().filter(|&&i| i < n) {
        movable[i] = false;
    }
    movable
}

/// Node `i`'s share of the least-squares cost at `est`.
fn node_cost(net: &Network, est: &[Option<Point>], i: NodeId) -> f64 {
    let Some(z) = est[i] else { return 0.0 };
    net.neighbors(i)
        .iter()
        .filter_map(|&(j, d)| est[j].map(|c| (dist(z, c) - d).powi(2)))
        .sum()
}

/// The hops of the module docs on `out` (solved, with `stats` its final
/// solve; networks of at most [`GlobalOptions::hop_max_nodes`] nodes); `bases` and `iterations` as for placement
/// ([`LocalizerOptions::placement_bases`](afala_core::localizer::LocalizerOptions::placement_bases),
/// [`LocalizerOptions::refine_iterations`](afala_core::localizer::LocalizerOptions::refine_iterations)).
pub(super) fn hop(
    net: &Network,
    out: &mut Localization,
    stats: &mut GlobalStats,
    options: &GlobalOptions,
    bases: usize,
    iterations: usize,
) {
    let n = out.estimates.len().min(net.len());
    let hop_nodes = options.hop_nodes;
    if hop_nodes == 0 || options.hop_starts == 0 || net.len() > options.hop_max_nodes {
        return;
    }
    let prov: Vec<Option<Provenance>> = (0..n).map(|i| out.provenance(i).cloned()).collect();
    let checked: Vec<NodeId> = (0..n).filter(|&i| prov[i].is_some()).collect();
    let mut order = checked.clone();
    order.sort_by_key(|&i| prov[i].as_ref().map_or(0, |p| p.step));
    let movable = movable(n, &stats.not_rigid);
    let mut worst: Vec<(f64, NodeId)> = checked
        .iter()
        .filter(|&&i| movable[i])
        .map(|&i| (node_cost(net, &out.estimates, i), i))
        .collect();
    worst.sort_by(|a, b| b.0.total_cmp(&a.0).then(a.1.cmp(&b.1)));
    // The worst nodes, each followed by its reference (a node placed from
    // a misplaced one inherits its error and shows the larger residual).
    let mut tried = vec![false; n];
    let mut candidates = Vec::new();
    for &(_, v) in worst.iter().take(hop_nodes) {
        let refs = prov[v].as_ref().map_or([v; 3], |p| p.reference);
        for u in std::iter::once(v).chain(refs) {
            if !tried[u] && prov[u].is_some() && movable[u] {
                tried[u] = true;
                candidates.push(u);
            }
        }
    }
    for &v in &candidates {
        let Some((members, cleared)) = tail(&out.estimates, &prov, &order, v) else {
            continue;
        };
        for first in minima(
            net,
            &cleared,
            &prov,
            v,
            bases,
            iterations,
            options.hop_starts,
        ) {
            let Some(trial) = retail(net, &cleared, &prov, &members, first, bases, iterations)
            else {
                continue;
            };
            if !sides_hold(&trial, &prov, &checked, out.initial, 1.0) {
                continue;
            }
            let (est, solved) = solve_global(net, &trial, &prov, out.initial, options);
            if solved.final_cost < stats.final_cost
                && sides_hold(&est, &prov, &checked, out.initial, 1.0)
            {
                out.estimates = est;
                *stats = GlobalStats {
                    start: stats.start,
                    hops: stats.hops + 1,
                    ..solved
                };
                break;
            }
        }
    }
}

/// The sum of the squared half-widths of the intervals of node `i`'s links
/// to the placed nodes of `est`: its least-squares cost where every
/// measurement is at an end of its interval.
fn node_spread(net: &Network, est: &[Option<Point>], i: NodeId) -> f64 {
    net.neighbors(i)
        .iter()
        .filter(|&&(j, _)| est[j].is_some())
        .filter_map(|&(j, _)| link_band(net, i, j).map(|b| b.half_width().powi(2)))
        .sum()
}

/// Hops of single nodes after the localizer's bounded solve: each node
/// whose placement against all the other placed nodes of `out` has another
/// local minimum on its certified side is moved there alone, and
/// [`solve_bounded`] runs from there; the result is kept when its cost is
/// below `cost` (the bounded cost at `out`) and every certified side
/// holds. Returns the hops kept and the stats of the last solve kept.
///
/// Why: a node of few links can have two positions its own links fit
/// about equally well (seed 7226660658529640151 of Fig. 6: a corner node
/// of degree 7, 13 units apart, least-squares costs 2799.4 and 2800.3),
/// while the measured intervals tell them apart. Its least-squares
/// residual is small, so the ranked [`hop`] does not try it. A minimum
/// whose own least-squares cost is above twice [`node_spread`] (each link
/// beyond the end of its interval on average) is not tried: at r = 20–40
/// no such trial lowered the cost (docs/accuracy.md).
pub(super) fn hop_alone(
    net: &Network,
    out: &mut Localization,
    not_rigid: &[NodeId],
    mut cost: f64,
    options: &GlobalOptions,
    bases: usize,
    iterations: usize,
) -> (usize, Option<GlobalStats>) {
    let n = out.estimates.len().min(net.len());
    let mut kept = (0, None);
    if options.hop_starts == 0 || net.len() > options.hop_max_nodes {
        return kept;
    }
    let prov: Vec<Option<Provenance>> = (0..n).map(|i| out.provenance(i).cloned()).collect();
    let checked: Vec<NodeId> = (0..n).filter(|&i| prov[i].is_some()).collect();
    let movable = movable(n, not_rigid);
    for &v in checked.iter().filter(|&&v| movable[v]) {
        let Some(now) = out.estimates[v] else {
            continue;
        };
        let mut alone = out.estimates.clone();
        alone[v] = None;
        let Some((_, side, anchors)) = start_of(net, &alone, &prov, v) else {
            continue;
        };
        let [o, p, _] = side.reference;
        // The minimum of v's own cost in the basin it is in.
        let here = refine(now, &anchors, o, p, side.side, iterations);
        let reach = anchors.iter().fold(0.0f64, |m, &(_, d)| m.max(d));
        let plausible = 2.0 * node_spread(net, &alone, v);
        for z in minima(net, &alone, &prov, v, bases, iterations, options.hop_starts) {
            if !(dist(z, here) > 1e-2 * reach) {
                continue;
            }
            alone[v] = Some(z);
            if !(node_cost(net, &alone, v) <= plausible)
                || !sides_hold(&alone, &prov, &checked, out.initial, 1.0)
            {
                continue;
            }
            let (est, solved) = solve_bounded(net, &alone, &prov, out.initial, options);
            if solved.final_cost < cost && sides_hold(&est, &prov, &checked, out.initial, 1.0) {
                out.estimates = est;
                cost = solved.final_cost;
                kept = (kept.0 + 1, Some(solved));
                break;
            }
        }
    }
    kept
}

/// Node `v` and the nodes whose reference depends on it (transitively),
/// in localization order, and `est` with all of them unplaced; `None`
/// when a node of `order` has no provenance.
fn tail(
    est: &[Option<Point>],
    prov: &[Option<Provenance>],
    order: &[NodeId],
    v: NodeId,
) -> Option<(Vec<NodeId>, Vec<Option<Point>>)> {
    let step = prov[v].as_ref()?.step;
    let mut inside = vec![false; est.len()];
    inside[v] = true;
    let mut members = Vec::new();
    for &u in order {
        let pu = prov[u].as_ref()?;
        if u == v || (pu.step > step && pu.reference.iter().any(|&r| inside[r])) {
            inside[u] = true;
            members.push(u);
        }
    }
    let mut cleared = est.to_vec();
    for &u in &members {
        cleared[u] = None;
    }
    Some((members, cleared))
}

/// The distinct local minima of `v`'s placement on its certified side
/// against the placed nodes of `est` (from its certified base and the
/// [`alternatives`]), cheapest first, at most `count + 1`.
fn minima(
    net: &Network,
    est: &[Option<Point>],
    prov: &[Option<Provenance>],
    v: NodeId,
    bases: usize,
    iterations: usize,
    count: usize,
) -> Vec<Point> {
    let Some((start, side, anchors)) = start_of(net, est, prov, v) else {
        return Vec::new();
    };
    let [o, p, _] = side.reference;
    let first = refine(start, &anchors, o, p, side.side, iterations);
    let mut found = vec![(first, local_cost(first, &anchors))];
    let reach = anchors.iter().fold(0.0f64, |m, &(_, d)| m.max(d));
    // Starts that refine to within this of a minimum found are the same.
    let apart = 1e-2 * reach;
    for (z, c) in alternatives(&anchors, side, bases.max(1), iterations) {
        if found.iter().all(|&(w, _)| dist(z, w) > apart) {
            found.push((z, c));
        }
    }
    found.sort_by(|a, b| a.1.total_cmp(&b.1));
    found.into_iter().take(count + 1).map(|(z, _)| z).collect()
}

/// A node's placed neighbours and their measured distances to it.
type Anchors = Vec<(Point, f64)>;

/// The bilateration of `v` on its certified base at `est`, its side and
/// its placed neighbours.
fn start_of(
    net: &Network,
    est: &[Option<Point>],
    prov: &[Option<Provenance>],
    v: NodeId,
) -> Option<(Point, Side, Anchors)> {
    let pv = prov[v].as_ref()?;
    let side = certified_side(est, pv)?;
    let [o, p, _] = pv.reference;
    let [oh, ph, _] = side.reference;
    let (x, y) = local_coordinates(dist(oh, ph), net.distance(o, v)?, net.distance(p, v)?);
    let mut anchors = Vec::new();
    anchors_of(net, |j| est[j], v, &mut anchors);
    Some((place(oh, ph, side.side, x, y), side, anchors))
}

/// `est` (with `members` unplaced) with the first member at `first` and
/// the others placed again in order, each from its certified base and the
/// [`refine_best`] starts against the nodes placed so far; `None` when one
/// cannot be placed on its certified side.
fn retail(
    net: &Network,
    est: &[Option<Point>],
    prov: &[Option<Provenance>],
    members: &[NodeId],
    first: Point,
    bases: usize,
    iterations: usize,
) -> Option<Vec<Option<Point>>> {
    let mut trial = est.to_vec();
    let (&v, rest) = members.split_first()?;
    trial[v] = Some(first);
    if !side_holds(&trial, v, prov[v].as_ref()) {
        return None;
    }
    for &u in rest {
        let (start, side, anchors) = start_of(net, &trial, prov, u)?;
        trial[u] = Some(refine_best(start, &anchors, side, bases, iterations));
        if !side_holds(&trial, u, prov[u].as_ref()) {
            return None;
        }
    }
    Some(trial)
}

//! The global, side-keeping solve: all rigidly determined placed nodes are
//! refined jointly by nonlinear least squares over every measured distance
//! among them, `min Σ_links c_ab (|ẑ_a − ẑ_b| − d̂_ab)²` (c_ab the edge's
//! weight, [`Network::neighbor_weights`], 1 by default), by Levenberg–Marquardt
//! on the sparse normal equations (`faer` sparse Cholesky,
//! [`crate::solve::sparse`]; the pattern is analysed once).
//!
//! **Sides.** A step is accepted only if the cost decreases *and* every
//! placed node with a provenance still shows its certified side
//! ([`afala_core::estimate::side_holds`]); a step that lowers the cost but breaks
//! a side is halved (up to [`GlobalOptions::max_halvings`] times), one that
//! does not lower the cost raises the damping. So the result never costs
//! more than the start and keeps every certified side; decisions never read
//! it. Non-finite candidates are never accepted, so no NaN or infinity can
//! come out of finite input.
//!
//! **Rigidity.** Only the nodes of the bilateration closure of the initial
//! triangle ([`crate::solve::rigidity`]) move; other placed nodes keep their
//! certified placement and are reported in [`GlobalStats::not_rigid`].
//!
//! **Frame.** The result is moved back (a proper rigid motion, which keeps
//! every orientation product) to the localizer's frame: o at the origin,
//! p on +x.
//!
//! ```
//! use afala_core::localizer::{LocalizerOptions, Refinement};
//! use afala_core::methods::InitialTriangle;
//! use afala_core::network::{Edge, Network};
//! let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0], [25.0, 12.0], [3.0, 12.0]];
//! let mut edges = Vec::new();
//! for a in 0..pts.len() { for b in a + 1..pts.len() {
//!     let d = ((pts[a][0] - pts[b][0]) as f64).hypot(pts[a][1] - pts[b][1]);
//!     // ±0.05 of error, alternating.
//!     let e = if (a + b) % 2 == 0 { 0.05 } else { -0.05 };
//!     if d < 25.0 { edges.push(Edge { a, b, distance: d + e }); }
//! } }
//! let net = Network::new(pts.len(), 0.05, &edges)?;
//! let local = LocalizerOptions { refinement: Refinement::Local, ..Default::default() };
//! let a = afala_estimate::localizer(local).localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
//! let b = afala_estimate::localizer(LocalizerOptions::default()).localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
//! let stats = b.global.as_ref().expect("the default runs the global solve");
//! assert!(stats.final_cost <= stats.initial_cost);
//! assert!(stats.not_rigid.is_empty());
//! assert_eq!(a.localized(), b.localized());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

// Negated float comparisons are deliberate: they reject NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use afala_core::estimate::side_holds;
use afala_core::network::link_band;
use afala_core::network::{Network, NodeId};
use afala_core::point::Point;
use afala_core::point::orient;
use afala_core::provenance::Provenance;
pub use afala_core::solve::options::{Escalation, GlobalOptions, GlobalStats, Start};

use crate::solve::normal::NormalEquations;
use crate::solve::rigidity::rigid_closure;

/// Damping (relative to JᵀJ's diagonal) up to which an accepted full step
/// counts as a Gauss–Newton step for the stopping rule
/// ([`GlobalOptions::tolerance`]).
const NEWTON_DAMPING: f64 = 1e-3;

/// The global solve of `estimates` (see the module docs); `provenance[i]`
/// is node i's certified decision (`None` for the initial triangle and
/// unplaced nodes). Returns the new estimates (unplaced nodes stay `None`)
/// and what was done.
pub fn solve_global(
    net: &Network,
    estimates: &[Option<Point>],
    provenance: &[Option<Provenance>],
    initial: [NodeId; 3],
    options: &GlobalOptions,
) -> (Vec<Option<Point>>, GlobalStats) {
    solve(net, estimates, provenance, initial, options, 0.0)
}

/// [`solve_global`] with every link held within its measured interval:
/// the cost is Σ r² + w·Σ x², x = the excess of a link's length beyond its
/// interval (a reading ± ε, or the edge's own bounds) and w =
/// [`GlobalOptions::interval_weight`]; the reported costs are this one.
/// The same side-keeping steps, so every certified side holds.
///
/// ```
/// use afala_core::network::{Edge, Network};
/// use afala_estimate::solve::global::{GlobalOptions, solve_bounded, solve_global};
/// // A 10 × 10 square whose one diagonal reads 0.3 long, ε = 0.05.
/// let (s, d) = (10.0, 200f64.sqrt());
/// let edges = [
///     Edge { a: 0, b: 1, distance: s }, Edge { a: 1, b: 2, distance: s },
///     Edge { a: 2, b: 3, distance: s }, Edge { a: 0, b: 3, distance: s },
///     Edge { a: 0, b: 2, distance: d + 0.3 }, Edge { a: 1, b: 3, distance: d },
/// ];
/// let net = Network::new(4, 0.05, &edges)?;
/// let start = [Some([0.0, 0.0]), Some([s, 0.0]), Some([s, s]), Some([0.0, s])];
/// let none: [Option<afala_core::provenance::Provenance>; 4] = Default::default();
/// let (plain, _) = solve_global(&net, &start, &none, [0, 1, 2], &GlobalOptions::default());
/// let (held, stats) = solve_bounded(&net, &start, &none, [0, 1, 2], &GlobalOptions::default());
/// // The largest excess of a link beyond its ± 0.05.
/// let worst = |est: &[Option<[f64; 2]>]| {
///     net.edges()
///         .map(|e| {
///             let (a, b) = (est[e.a].unwrap(), est[e.b].unwrap());
///             ((a[0] - b[0]).hypot(a[1] - b[1]) - e.distance).abs() - 0.05
///         })
///         .fold(f64::MIN, f64::max)
/// };
/// // Least squares leaves the diagonal 0.026 beyond; no layout fits all
/// // six intervals, and the bounded solve spreads the excess (0.015).
/// assert!(worst(&plain) > 0.025 && worst(&held) < 0.016);
/// assert!(stats.final_cost <= stats.initial_cost);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn solve_bounded(
    net: &Network,
    estimates: &[Option<Point>],
    provenance: &[Option<Provenance>],
    initial: [NodeId; 3],
    options: &GlobalOptions,
) -> (Vec<Option<Point>>, GlobalStats) {
    let w = options.interval_weight;
    // NaN and ≤ 0 give plain least squares; a huge weight is capped so
    // that the damped matrix stays finite.
    let w = if w > 0.0 { w.min(1e12) } else { 0.0 };
    solve(net, estimates, provenance, initial, options, w)
}

/// The solve of [`solve_global`] and [`solve_bounded`], with interval
/// weight `w` (0: plain least squares).
fn solve(
    net: &Network,
    estimates: &[Option<Point>],
    provenance: &[Option<Provenance>],
    initial: [NodeId; 3],
    options: &GlobalOptions,
    w: f64,
) -> (Vec<Option<Point>>, GlobalStats) {
    let n = net.len().min(estimates.len());
    let mut est: Vec<Option<Point>> = estimates.to_vec();
    let placed: Vec<bool> = (0..net.len())
        .map(|i| {
            estimates
                .get(i)
                .copied()
                .flatten()
                .is_some_and(|z| z[0].is_finite() && z[1].is_finite())
        })
        .collect();
    let rigid = rigid_closure(net, &placed, initial);
    let mut stats = GlobalStats {
        not_rigid: (0..n).filter(|&i| placed[i] && !rigid[i]).collect(),
        ..GlobalStats::default()
    };
    let ids: Vec<NodeId> = (0..n).filter(|&i| rigid[i]).collect();
    let mut index = vec![usize::MAX; n];
    for (k, &i) in ids.iter().enumerate() {
        index[i] = k;
    }
    // The links among the rigid nodes, in `Network::edges` order, read from
    // their own rows: an incremental re-solve of the first placed nodes of
    // a large network then costs their links, not the network's.
    let links: Vec<(usize, usize, f64)> = ids
        .iter()
        .flat_map(|&a| {
            let index = &index;
            net.neighbors(a)
                .iter()
                .filter(move |&&(b, _)| a < b && b < n && index[b] != usize::MAX)
                .map(move |&(b, d)| (index[a], index[b], d))
        })
        .collect();
    // Each reading's weight as a target (`Network::neighbor_weights`; an
    // edge of weight 0 is held by the bounded solve's interval term only).
    let weights: Vec<f64> = if net.has_weights() {
        ids.iter()
            .flat_map(|&a| {
                let index = &index;
                let row = net.neighbor_weights(a).unwrap_or(&[]);
                net.neighbors(a)
                    .iter()
                    .zip(row)
                    .filter(move |&(&(b, _), _)| a < b && b < n && index[b] != usize::MAX)
                    .map(|(_, &w)| w)
            })
            .collect()
    } else {
        Vec::new()
    };
    let weight = |k: usize| weights.get(k).copied().unwrap_or(1.0);
    // Only the bounded solve reads the intervals (a link without one is
    // not held).
    let bands: Vec<(f64, f64)> = if w > 0.0 {
        links
            .iter()
            .map(|&(a, b, _)| {
                link_band(net, ids[a], ids[b]).map_or((f64::NEG_INFINITY, f64::INFINITY), |band| {
                    (band.inner(), band.outer())
                })
            })
            .collect()
    } else {
        Vec::new()
    };
    let excess = |k: usize, len: f64| -> f64 {
        let (lo, hi) = bands[k];
        if len > hi {
            len - hi
        } else if len < lo {
            len - lo
        } else {
            0.0
        }
    };
    let m = ids.len();
    stats.nodes = m;
    stats.links = links.len();
    if m < 3 || links.is_empty() {
        return (est, stats);
    }
    let mut z: Vec<f64> = ids
        .iter()
        .flat_map(|&i| est[i].map_or([0.0; 2], |p| p))
        .collect();
    let checked: Vec<NodeId> = (0..n)
        .filter(|&i| provenance.get(i).is_some_and(|p| p.is_some()))
        .collect();
    let [o, p, q] = initial;
    let frame_side = match (est[o], est[p], est[q]) {
        (Some(a), Some(b), Some(c)) => orient(a, b, c).signum(),
        _ => 0.0,
    };
    let sides_ok =
        |est: &[Option<Point>]| sides_hold(est, provenance, &checked, initial, frame_side);
    let cost = |z: &[f64]| -> f64 {
        links
            .iter()
            .enumerate()
            .map(|(k, &(a, b, d))| {
                let (dx, dy) = (z[2 * a] - z[2 * b], z[2 * a + 1] - z[2 * b + 1]);
                let len = (dx * dx + dy * dy).sqrt();
                let r = len - d;
                let e = if w > 0.0 { excess(k, len) } else { 0.0 };
                weight(k) * r * r + w * e * e
            })
            .sum()
    };
    let mut normal = match NormalEquations::new(m, &links, options) {
        Ok(normal) => normal,
        Err(_) => return (est, stats),
    };
    stats.matrix_len = normal.len();
    let mut f = cost(&z);
    stats.initial_cost = f;
    stats.final_cost = f;
    if !f.is_finite() {
        return (est, stats);
    }
    let mut lambda = 1e-6;
    let mut last_newton_gain: Option<f64> = None;
    let mut grad = vec![0.0; 2 * m];
    let mut diag = vec![0.0; 2 * m];
    let mut dirs = vec![[0.0; 2]; links.len()];
    let mut trial = est.clone();
    'outer: while stats.iterations < options.max_iterations {
        // The link directions (J) and Jᵀ r at z; JᵀJ is built from the
        // directions by the solver.
        grad.iter_mut().for_each(|v| *v = 0.0);
        diag.iter_mut().for_each(|v| *v = 0.0);
        for (k, &(a, b, d)) in links.iter().enumerate() {
            let (dx, dy) = (z[2 * a] - z[2 * b], z[2 * a + 1] - z[2 * b + 1]);
            let len = (dx * dx + dy * dy).sqrt();
            if !(len > 0.0) {
                dirs[k] = [0.0; 2]; // coincident estimates: no direction to move
                continue;
            }
            let u = [dx / len, dy / len];
            let e = if w > 0.0 { excess(k, len) } else { 0.0 };
            let target = weight(k);
            let r = target * (len - d) + w * e;
            let root = if e != 0.0 {
                (target + w).sqrt()
            } else {
                target.sqrt()
            };
            dirs[k] = [root * u[0], root * u[1]];
            for c in 0..2 {
                grad[2 * a + c] += u[c] * r;
                grad[2 * b + c] -= u[c] * r;
            }
            let u = dirs[k];
            let (xx, yy) = (u[0] * u[0], u[1] * u[1]);
            for (v, w) in [(2 * a, xx), (2 * a + 1, yy), (2 * b, xx), (2 * b + 1, yy)] {
                diag[v] += w;
            }
        }
        let scale = diag.iter().sum::<f64>() / (2 * m) as f64;
        loop {
            stats.iterations += 1;
            if stats.iterations > options.max_iterations {
                break 'outer;
            }
            // Marquardt's scaling plus a floor, so that the damped matrix
            // is positive definite even with the gauge free.
            let damping: Vec<f64> = diag
                .iter()
                .map(|&g| lambda * (g + 1e-9 * scale) + 1e-12 * scale)
                .collect();
            let mut step: Vec<f64> = grad.iter().map(|g| -g).collect();
            if normal.solve(&links, &dirs, &damping, &mut step).is_err() {
                lambda *= 10.0;
                if lambda > 1e12 {
                    break 'outer;
                }
                continue;
            }
            let mut t = 1.0;
            let mut halvings = 0;
            let accepted = loop {
                let cand: Vec<f64> = z.iter().zip(&step).map(|(a, s)| a + t * s).collect();
                let fc = cost(&cand);
                if !(fc < f) || cand.iter().any(|c| !c.is_finite()) {
                    break None;
                }
                for (k, &i) in ids.iter().enumerate() {
                    trial[i] = Some([cand[2 * k], cand[2 * k + 1]]);
                }
                if sides_ok(&trial) {
                    break Some((cand, fc));
                }
                stats.side_halvings += 1;
                halvings += 1;
                if halvings > options.max_halvings {
                    break None;
                }
                t *= 0.5;
            };
            match accepted {
                Some((cand, fc)) => {
                    stats.accepted += 1;
                    let gain = f - fc;
                    let newton = t == 1.0 && lambda <= NEWTON_DAMPING;
                    z = cand;
                    f = fc;
                    lambda = (lambda / 3.0).max(1e-12);
                    // Two Gauss–Newton steps in a row whose gains fall
                    // predict the next gain geometrically: exactly under
                    // linear convergence, from above under the faster
                    // convergence near a minimum. A step of 10⁵ nodes costs
                    // seconds; the one this skips would gain ≈ 10⁻¹¹ of the
                    // cost there (docs/performance.md).
                    let next = match last_newton_gain {
                        Some(last) if newton && gain < last => gain * (gain / last),
                        _ => f64::INFINITY,
                    };
                    last_newton_gain = newton.then_some(gain);
                    let small = options.tolerance * f.max(f64::MIN_POSITIVE);
                    if gain <= small || next <= small {
                        break 'outer;
                    }
                    continue 'outer;
                }
                None => {
                    last_newton_gain = None;
                    for (k, &i) in ids.iter().enumerate() {
                        trial[i] = Some([z[2 * k], z[2 * k + 1]]);
                    }
                    lambda *= 10.0;
                    if lambda > 1e12 {
                        break 'outer;
                    }
                }
            }
        }
    }
    stats.final_cost = f;
    for (k, &i) in ids.iter().enumerate() {
        est[i] = Some([z[2 * k], z[2 * k + 1]]);
    }
    let reframed = reframe(&est, o, p);
    if sides_ok(&reframed) {
        est = reframed;
    }
    (est, stats)
}

/// Whether `est` keeps every certified side: each node of `checked` shows
/// its verdict against its recorded reference ([`side_holds`]), and the
/// initial triangle (o, p, q) has the orientation sign `frame_side` (+1 in
/// the localizer's frame: q above o→p). One home for what the solve, its
/// starts and the localizer accept.
pub fn sides_hold(
    est: &[Option<Point>],
    provenance: &[Option<Provenance>],
    checked: &[NodeId],
    initial: [NodeId; 3],
    frame_side: f64,
) -> bool {
    let [o, p, q] = initial;
    let frame = match (est[o], est[p], est[q]) {
        (Some(a), Some(b), Some(c)) => orient(a, b, c).signum() == frame_side,
        _ => true,
    };
    frame
        && checked
            .iter()
            .all(|&j| side_holds(est, j, provenance[j].as_ref()))
}

/// The estimates moved by the proper rigid motion that takes ô to the
/// origin and p̂ onto +x (unchanged when o or p is missing or they meet).
fn reframe(est: &[Option<Point>], o: NodeId, p: NodeId) -> Vec<Option<Point>> {
    let (Some(a), Some(b)) = (est[o], est[p]) else {
        return est.to_vec();
    };
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = dx.hypot(dy);
    if !(len > 0.0) {
        return est.to_vec();
    }
    let (c, s) = (dx / len, dy / len);
    est.iter()
        .map(|e| {
            e.map(|z| {
                let (x, y) = (z[0] - a[0], z[1] - a[1]);
                [c * x + s * y, -s * x + c * y]
            })
        })
        .collect()
}

//! [`Global`]: the full estimation of a localization, the side-keeping
//! global solve ([`crate::solve::global`]) with its incremental re-solves
//! while a run grows, the search past it where
//! [`GlobalOptions::escalation`](crate::solve::global::GlobalOptions::escalation)
//! asks (a second start, the MDS start, basin hops), the bounded solve,
//! and the Cramér–Rao dilution ([`crate::crlb::dilution`]) that chooses
//! among runs. Every step keeps each certified side.

use crate::crlb;
use crate::hop;
use crate::solve::consistency::links_beyond;
use crate::solve::global::{GlobalStats, Start, sides_hold, solve_bounded, solve_global};
use crate::solve::mds::mds_start;
use afala_core::localizer::{Estimator, Localization, LocalizerOptions};
use afala_core::network::{Network, NodeId};
use afala_core::point::Point;
use afala_core::provenance::Provenance;

/// The signature of [`solve_global`] and [`solve_bounded`].
type Solver = fn(
    &Network,
    &[Option<Point>],
    &[Option<afala_core::provenance::Provenance>],
    [NodeId; 3],
    &crate::solve::global::GlobalOptions,
) -> (Vec<Option<Point>>, GlobalStats);

/// The full estimation (see the module documentation): what the CLI, the
/// simulator and Python run, and the default of
/// [`Localizer`](crate::Localizer).
///
/// ```
/// use afala_core::localizer::{Localizer, LocalizerOptions};
/// use afala_estimate::Global;
/// use afala_core::network::Network;
/// use afala_core::InitialTriangle;
/// let pts = [[0.0, 0.0], [20.0, 0.0], [9.0, 16.0], [11.0, -9.0]];
/// let net = Network::from_positions(&pts, 30.0, 0.05)?;
/// let loc = Localizer::new(LocalizerOptions::default()).with_estimator(Global);
/// let out = loc.localize_from(&net, InitialTriangle::Given([0, 1, 2]))?;
/// assert!(out.global.is_some()); // the global solve ran
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Global;

impl Estimator for Global {
    fn resolve(
        &self,
        net: &Network,
        estimates: &[Option<Point>],
        provenance: &[Option<Provenance>],
        initial: [NodeId; 3],
        options: &LocalizerOptions,
    ) -> Option<Vec<Option<Point>>> {
        let (est, _) = solve_global(net, estimates, provenance, initial, &options.global);
        Some(est)
    }

    fn dilution(&self, net: &Network, estimates: &[Option<Point>]) -> Option<f64> {
        // A run whose bound fails is never within the limit.
        Some(crlb::dilution(net, estimates).unwrap_or(f64::INFINITY))
    }

    fn finish(
        &self,
        net: &Network,
        out: &mut Localization,
        options: &LocalizerOptions,
        rerun: &mut dyn FnMut() -> Localization,
    ) {
        let g = &options.global;
        // Placement as in the run, for the hops' re-placements.
        let (bases, iterations) = (options.placement_bases, options.refine_iterations);
        // One solve from the decisions refined locally, and the costlier
        // search only where the network is sparse or that solve shows a
        // layout the measurements exclude (docs/accuracy.md measures
        // both). On large networks the search is the second start alone:
        // the MDS start and the hops stop at their own sizes.
        let mut stats = GlobalStats {
            start: Start::Local,
            ..solve(options, net, out, solve_global)
        };
        if g.escalation.wanted(net, &out.estimates) {
            if g.second_start {
                // The incremental re-solves often undo a fold early, but
                // can also lock one in (docs/accuracy.md). Over the same
                // placed nodes the two costs sum the same links.
                let mut alt = rerun();
                let same_nodes = out
                    .estimates
                    .iter()
                    .zip(&alt.estimates)
                    .all(|(a, b)| a.is_some() == b.is_some());
                if same_nodes {
                    let alt_stats = solve(options, net, &mut alt, solve_global);
                    if alt_stats.final_cost < stats.final_cost {
                        alt.stats.further_triangles = out.stats.further_triangles;
                        *out = alt;
                        stats = GlobalStats {
                            start: Start::Incremental,
                            ..alt_stats
                        };
                    }
                }
            }
            if g.mds_start {
                solve_from_mds(options, net, out, &mut stats);
            }
            hop::hop(net, out, &mut stats, g, bases, iterations);
        }
        // The search compares least-squares costs; the result is then held
        // within the measured intervals (docs/accuracy.md). Where no link
        // is outside its interval the least-squares optimum is already the
        // bounded one (the excess and its gradient vanish there).
        if g.interval_weight > 0.0
            && stats.nodes <= g.hop_max_nodes
            && links_beyond(net, &out.estimates, 0.0).beyond > 0
        {
            let bounded = solve(options, net, out, solve_bounded);
            // A node alone in another minimum of its own placement can be
            // a basin of lower bounded cost that least squares cannot tell
            // from the one it is in (docs/accuracy.md).
            let (hops, held) = hop::hop_alone(
                net,
                out,
                &stats.not_rigid,
                bounded.final_cost,
                g,
                bases,
                iterations,
            );
            stats.bounded_hops = hops;
            let last = held.map_or(bounded.final_cost, |h| h.final_cost);
            stats.bounded = Some([bounded.initial_cost, last]);
        }
        out.global = Some(stats);
    }
}

/// A global solve of a localization, in place: `solver` is
/// [`solve_global`] or [`solve_bounded`].
fn solve(
    options: &LocalizerOptions,
    net: &Network,
    out: &mut Localization,
    solver: Solver,
) -> GlobalStats {
    let provenance: Vec<_> = (0..out.status.len())
        .map(|i| out.provenance(i).cloned())
        .collect();
    let (est, stats) = solver(
        net,
        &out.estimates,
        &provenance,
        out.initial,
        &options.global,
    );
    out.estimates = est;
    stats
}

/// The MDS start ([`crate::solve::mds`]): solved without the sides, kept
/// (after a side-keeping solve from there) only if every certified side
/// holds and the cost is lower than `stats`'. Nodes that are not rigidly
/// determined keep their certified placement.
fn solve_from_mds(
    options: &LocalizerOptions,
    net: &Network,
    out: &mut Localization,
    stats: &mut GlobalStats,
) {
    let g = &options.global;
    let Some(mut start) = mds_start(net, &out.estimates, g.resolve_max_nodes, g.stress_sweeps)
    else {
        return;
    };
    for &i in &stats.not_rigid {
        start[i] = out.estimates[i];
    }
    let provenance: Vec<_> = (0..out.status.len())
        .map(|i| out.provenance(i).cloned())
        .collect();
    let checked: Vec<NodeId> = (0..provenance.len())
        .filter(|&i| provenance[i].is_some())
        .collect();
    let free = vec![None; provenance.len()];
    let (start, _) = solve_global(net, &start, &free, out.initial, g);
    // The layout was fitted to the current estimates with reflection
    // allowed; where they are folded the fit can pick the mirror image,
    // which breaks every side at once. Its reflection has the same cost.
    let mirrored: Vec<Option<Point>> = start.iter().map(|z| z.map(|[x, y]| [x, -y])).collect();
    let start = [start, mirrored]
        .into_iter()
        .find(|s| sides_hold(s, &provenance, &checked, out.initial, 1.0));
    let Some(start) = start else {
        return;
    };
    let (est, mds) = solve_global(net, &start, &provenance, out.initial, g);
    if mds.final_cost < stats.final_cost
        && sides_hold(&est, &provenance, &checked, out.initial, 1.0)
    {
        out.estimates = est;
        *stats = GlobalStats {
            start: Start::Mds,
            ..mds
        };
    }
}

//! Coverage of the `afala` search on the paper's Fig. 6 networks (n = 100,
//! r = 20, 30, 40, every δ, the sweep's instances and seeds): localized
//! fraction, flips, criterion calls, the search audit and the time per
//! network, for several variants of the localizer side by side (each
//! instance runs every variant in turn, so load affects all alike).
//!
//! ```text
//! cargo run --release -p afala-experiments --bin coverage -- INSTANCES THREADS VARIANT...
//! ```
//!
//! A variant is the default changed by `+`-separated parts: `default`
//! (nothing); `bases-N` (bases from N localized neighbours); `budget-N`
//! (N criterion calls per node); `ranked` (every reference ranked before
//! any check, `early_score = ∞`); `unranked` (references checked in
//! enumeration order, `early_score = −∞`); `slice-N` (S bisected up to N
//! times, [`Exact::sliced`]); `fine` (no coarse first pass); `tol-N`
//! (tolerance ε/N); `noaudit` (without the audit, for timing;
//! every other variant runs it, [`LocalizerOptions::audit`]); `joint` /
//! `nojoint` (the joint criterion on every run / on none; the default is
//! the kept run, [`LocalizerOptions::joint`]), `jbudget-N` (N joint checks
//! per node), `jw-N` (N joint neighbours per reference), `jlocal` (joint
//! neighbours localized ones only), `jnohalf` (no joint neighbour
//! linked to one of o and p only), `jnochain` (the joint criterion
//! without its chain of cuts, [`JointOptions::chain`](afala_core::localizer::JointOptions::chain)); `nopatch` (no propagation on stalled nodes), `pmembers-N` (N patch members), `phops-N` (N tiers of members measured to neither base end), `pnohalfq` (no q measured to one base end only), `pbudget-N` (N patch checks per node), `psin-N` (bases of sine at least N/100) ([`JointOptions::patch`](afala_core::localizer::JointOptions::patch)); `tri-N` (up to N
//! initial triangles, [`LocalizerOptions::initial_triangles`]); `iw-W`
//! (the bounded last solve's weight W, 0: none,
//! [`GlobalOptions::interval_weight`](afala_estimate::solve::global::GlobalOptions::interval_weight)); the estimation:
//! `local` / `none` ([`Refinement`]), `nosecond`, `nomds`, `nostress`, `stress-N` (N passes of stress majorization), `nohop`,
//! `noresolve` (the global solve's extra starts, hops and incremental
//! re-solves off, [`GlobalOptions`](afala_estimate::solve::global::GlobalOptions)),
//! `always` / `never` (they run on every network / none), `gate-L-X-S-F`
//! (they run when the placed nodes have fewer than L links each, more
//! than a share S of the links is more than X half-widths outside its
//! interval, or one is more than F, [`Escalation`]). For example
//! `default slice-3+budget-1024 joint+noaudit`. `AFALA_PANELS=20,30`
//! restricts the run to the panels r = 20 and r = 30, `AFALA_DELTAS=1,2` to those δ; `AFALA_SEED=S` takes
//! the instances of sweep seed S (default 1, the sweep's); `AFALA_WORST=1`
//! names the seed of each point's worst network on stderr; `AFALA_FIGURE=5`
//! runs Fig. 5's instances instead (`AFALA_PANELS` then names n). Results:
//! docs/coverage.md.

use std::time::Instant;

use afala_core::criterion::Exact;
use afala_core::localizer::UnlocalizedReason;
use afala_core::localizer::{JointMode, LocalizerOptions, Refinement};
use afala_core::methods::TriangleChoice;
use afala_estimate::solve::global::Escalation;
use afala_geom::Tolerance;
use afala_sim::accuracy::accuracy_with;
use afala_sim::flip::flips;
use afala_sim::instance::Instance;
use afala_sim::seed::instance_seed;
use afala_sim::sweep::{Figure, SweepSpec, on_threads};
use rayon::prelude::*;

/// One variant: its name's `+`-separated parts applied to the default
/// (with the audit).
fn variant(name: &str) -> (Exact, LocalizerOptions) {
    let mut e = Exact::default();
    let mut o = LocalizerOptions {
        audit: true,
        ..LocalizerOptions::default()
    };
    for part in name.split('+') {
        let (key, value) = part.split_once('-').unwrap_or((part, ""));
        let count = || value.parse::<usize>().expect("a count after '-'");
        match key {
            "default" => {}
            "noaudit" => o.audit = false,
            "bases" => o.max_base_neighbors = count(),
            "budget" => o.max_checks_per_node = count(),
            "ranked" => o.early_score = f64::INFINITY,
            "unranked" => o.early_score = f64::NEG_INFINITY,
            "slice" => e = e.sliced(count() as u32),
            "fine" => e.coarse = None,
            "tol" => e.tolerance = Tolerance::RelativeToEps(1.0 / count() as f64),
            "joint" => o.joint.mode = JointMode::Every,
            "nojoint" => o.joint.mode = JointMode::Off,
            "tri" => o.initial_triangles = count(),
            "iw" => o.global.interval_weight = value.parse().expect("iw-WEIGHT"),
            "jbudget" => o.joint.max_checks_per_node = count(),
            "jw" => o.joint.max_neighbors = count(),
            "jlocal" => o.joint.unlocalized_neighbors = false,
            "jnochain" => o.joint.chain = false,
            "nopatch" => o.joint.patch = false,
            "pmembers" => o.joint.patch_members = count(),
            "phops" => o.joint.patch_hops = count(),
            "pnohalfq" => o.joint.patch_half_linked_q = false,
            "pbudget" => o.joint.patch_checks_per_node = count(),
            "psin" => o.joint.patch_min_sin = count() as f64 / 100.0,
            "jnohalf" => o.joint.half_linked_neighbors = false,
            "local" => o.refinement = Refinement::Local,
            "none" => o.refinement = Refinement::None,
            "nosecond" => o.global.second_start = false,
            "nomds" => o.global.mds_start = false,
            "nostress" => o.global.stress_sweeps = 0,
            "stress" => o.global.stress_sweeps = count(),
            "nohop" => o.global.hop_nodes = 0,
            "noresolve" => o.global.resolve_max_nodes = 0,
            "always" => o.global.escalation = Escalation::ALWAYS,
            "never" => o.global.escalation = Escalation::NEVER,
            "gate" => {
                let v: Vec<f64> = value
                    .split('-')
                    .map(|x| x.parse().expect("gate-SPARSE-SLACK-SHARE-FAR"))
                    .collect();
                o.global.escalation = Escalation {
                    sparse: v[0],
                    slack: v[1],
                    share: v[2],
                    far: v[3],
                };
            }
            _ => panic!("unknown variant part {part}"),
        }
    }
    (e, o)
}

/// Sums over the instances of one point, per variant.
#[derive(Debug, Clone, Default)]
struct Sums {
    /// RMS/CRLB after the rigid fit, per network where the bound exists,
    /// with the network's seed.
    ratios: Vec<(f64, u64)>,
    localized: usize,
    nodes: usize,
    flips: usize,
    checks: u64,
    joint_checks: u64,
    patch_checks: u64,
    patch_decided: u64,
    skipped: u64,
    over_budget: u64,
    /// Unlocalized for too few localized neighbours, and ambiguous or
    /// inconsistent.
    too_few: usize,
    ambiguous: usize,
    seconds: f64,
    runs: usize,
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let instances: usize = args.first().map_or(100, |a| a.parse().expect("INSTANCES"));
    let threads: usize = args.get(1).map_or(2, |a| a.parse().expect("THREADS"));
    let names: Vec<&str> = if args.len() > 2 {
        args[2..].iter().map(String::as_str).collect()
    } else {
        vec!["default"]
    };
    let variants: Vec<_> = names.iter().map(|n| variant(n)).collect();
    let figure = match std::env::var("AFALA_FIGURE").as_deref() {
        Ok("5") => Figure::Fig5,
        _ => Figure::Fig6,
    };
    let mut spec = SweepSpec::paper(figure);
    if let Ok(panels) = std::env::var("AFALA_PANELS") {
        let keep: Vec<String> = panels
            .split(',')
            .map(|r| match figure {
                Figure::Fig5 => format!("n = {}", r.trim()),
                _ => format!("r = {}", r.trim()),
            })
            .collect();
        spec.points.retain(|p| keep.contains(&p.panel));
    }
    if let Ok(deltas) = std::env::var("AFALA_DELTAS") {
        let keep: Vec<String> = deltas.split(',').map(|d| d.trim().to_string()).collect();
        spec.points.retain(|p| keep.contains(&format!("{}", p.x)));
    }
    let base: u64 = std::env::var("AFALA_SEED").map_or(1, |s| s.parse().expect("AFALA_SEED"));
    let start = Instant::now();
    let rows: Vec<Vec<Sums>> = on_threads(Some(threads), || {
        spec.points
            .par_iter()
            .map(|point| {
                (0..instances)
                    .into_par_iter()
                    .map(|k| {
                        let seed = instance_seed(base, point.index as u64, k as u64);
                        let inst = Instance::generate(&point.config, seed).expect("instance");
                        let initial = inst.initial(TriangleChoice::Special, seed);
                        variants
                            .iter()
                            .map(|(criterion, opts)| {
                                let t0 = Instant::now();
                                let loc = afala_estimate::with_criterion(*criterion, *opts);
                                let Ok(res) = loc.localize_from(&inst.network, initial) else {
                                    return Sums::default();
                                };
                                let seconds = t0.elapsed().as_secs_f64();
                                let outcome = res.to_outcome();
                                let acc = accuracy_with(
                                    &inst.scenario.positions,
                                    &inst.network,
                                    &outcome,
                                    &inst.noise(),
                                    point.config.radius() / 2.0,
                                    usize::MAX,
                                );
                                let too_few = res
                                    .unlocalized()
                                    .filter(|(_, r)| {
                                        *r == UnlocalizedReason::TooFewLocalizedNeighbors
                                    })
                                    .count();
                                Sums {
                                    ratios: acc.ratio.into_iter().map(|r| (r, seed)).collect(),
                                    localized: res.localized(),
                                    nodes: res.estimates.len(),
                                    flips: flips(&inst.scenario.positions, &outcome).len(),
                                    checks: res.stats.checks,
                                    joint_checks: res.stats.joint_checks,
                                    patch_checks: res.stats.patch_checks,
                                    patch_decided: res.stats.patch_decided,
                                    skipped: res.stats.skipped_decidable.unwrap_or(0),
                                    over_budget: res.stats.over_budget,
                                    too_few,
                                    ambiguous: res.unlocalized().count() - too_few,
                                    seconds,
                                    runs: 1,
                                }
                            })
                            .collect::<Vec<_>>()
                    })
                    .reduce(
                        || vec![Sums::default(); variants.len()],
                        |a, b| a.into_iter().zip(b).map(|(x, y)| add(x, y)).collect(),
                    )
            })
            .collect()
    })
    .expect("thread pool");
    println!(
        "# {instances} instances per point, {threads} threads, {:.1} s wall",
        start.elapsed().as_secs_f64()
    );
    println!(
        "| panel | δ | variant | localized | flips | checks/net | joint/net | patch/net (decided) | skipped decidable | over budget | too few / ambiguous | RMS/CRLB median / worst | ms/net |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (point, sums) in spec.points.iter().zip(&rows) {
        for (name, s) in names.iter().zip(sums) {
            let runs = s.runs.max(1) as f64;
            let mut r = s.ratios.clone();
            r.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (median, worst) = match r.len() {
                0 => (f64::NAN, f64::NAN),
                k => (r[k / 2].0, r[k - 1].0),
            };
            if std::env::var("AFALA_WORST").is_ok()
                && let Some((ratio, seed)) = r.last()
            {
                eprintln!(
                    "{} δ {} {name}: worst {ratio:.3} at seed {seed}",
                    point.panel, point.x
                );
            }
            println!(
                "| {} | {} | {name} | {:.4} | {} | {:.1} | {:.1} | {:.1} ({:.2}) | {} | {} | {} / {} | {median:.3} / {worst:.3} | {:.2} |",
                point.panel,
                point.x,
                s.localized as f64 / s.nodes.max(1) as f64,
                s.flips,
                s.checks as f64 / runs,
                s.joint_checks as f64 / runs,
                s.patch_checks as f64 / runs,
                s.patch_decided as f64 / runs,
                s.skipped,
                s.over_budget,
                s.too_few,
                s.ambiguous,
                1e3 * s.seconds / runs,
            );
        }
    }
}

fn add(a: Sums, b: Sums) -> Sums {
    Sums {
        ratios: [a.ratios, b.ratios].concat(),
        localized: a.localized + b.localized,
        nodes: a.nodes + b.nodes,
        flips: a.flips + b.flips,
        checks: a.checks + b.checks,
        joint_checks: a.joint_checks + b.joint_checks,
        patch_checks: a.patch_checks + b.patch_checks,
        patch_decided: a.patch_decided + b.patch_decided,
        skipped: a.skipped + b.skipped,
        over_budget: a.over_budget + b.over_budget,
        too_few: a.too_few + b.too_few,
        ambiguous: a.ambiguous + b.ambiguous,
        seconds: a.seconds + b.seconds,
        runs: a.runs + b.runs,
    }
}

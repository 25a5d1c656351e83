//! Running a sweep: every (point, instance) task in parallel, each giving
//! one [`Cell`] per triangle rule × method, then [`aggregate`] folds the
//! cells of each point into [`Row`]s in instance order.
//!
//! A single run, a shard ([`super::shard`]) and a merge of shards all go
//! through [`run_tasks`] and [`aggregate`]: the rows of a merge are the rows
//! of a single run because they are computed by the same fold over the same
//! per-instance values in the same order.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use afala_core::methods::TriangleChoice;

use crate::SimError;
use crate::instance::Instance;
use crate::methods::MethodKind;
use crate::metrics::Metrics;
use crate::seed::instance_seed;

use super::row::Row;
use super::spec::SweepSpec;

/// One method run on one instance: its metrics (`None` when the method
/// could not start), the wall time it took and the instance seed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cell {
    /// Metrics of the run, `None` when the method could not start.
    pub metrics: Option<Metrics>,
    /// Wall time of the method, seconds.
    pub seconds: f64,
    /// The instance seed (the CSV's `worst_seed` candidates).
    pub seed: u64,
}

/// The triangle rule × method × fault budget combinations of a sweep, in
/// row order: `afala` once per budget of [`SweepSpec::budgets`] (once with
/// its settings' budget when there are none), every other method once
/// (budget 0: only `afala` has one).
///
/// ```
/// use afala_sim::methods::MethodKind;
/// use afala_sim::sweep::{Figure, SweepSpec, combos};
/// let methods = [MethodKind::Afala, MethodKind::Tla];
/// assert_eq!(combos(&SweepSpec::paper(Figure::Fig6), &methods).len(), 2);
/// let faults = combos(&SweepSpec::paper(Figure::Faults), &methods);
/// let budgets: Vec<u32> = faults.iter().map(|c| c.2).collect();
/// assert_eq!(budgets, [0, 1, 2, 0]);
/// ```
pub fn combos(spec: &SweepSpec, methods: &[MethodKind]) -> Vec<(TriangleChoice, MethodKind, u32)> {
    let budgets = if spec.budgets.is_empty() {
        vec![spec.afala.faults]
    } else {
        spec.budgets.clone()
    };
    let mut out = Vec::new();
    for &t in &spec.triangles {
        for &m in methods {
            if m == MethodKind::Afala {
                out.extend(budgets.iter().map(|&k| (t, m, k)));
            } else {
                out.push((t, m, 0));
            }
        }
    }
    out
}

/// Runs task `t` of the sweep (point `t / instances`, instance
/// `t % instances`) for every combination: one [`Cell`] per
/// [`combos`] entry.
///
/// # Errors
/// [`SimError::BadParameter`] for a configuration out of range.
pub fn run_task(
    spec: &SweepSpec,
    methods: &[MethodKind],
    instances: usize,
    base_seed: u64,
    task: usize,
) -> Result<Vec<Cell>, SimError> {
    let (p, k) = (task / instances, task % instances);
    let point = &spec.points[p];
    let seed = instance_seed(base_seed, point.index as u64, k as u64);
    let mut inst = Instance::generate(&point.config, seed)?;
    inst.afala = spec.afala;
    Ok(combos(spec, methods)
        .iter()
        .map(|&(t, m, budget)| {
            inst.afala.faults = if m == MethodKind::Afala {
                budget
            } else {
                spec.afala.faults
            };
            // The method's own time, without the metrics (the Cramér–Rao
            // bound is not part of the method).
            let (metrics, seconds) = match inst.run(m, t, seed) {
                Ok(r) => (Some(r.metrics), r.seconds),
                Err(_) => (None, 0.0),
            };
            Cell {
                metrics,
                seconds,
                seed,
            }
        })
        .collect())
}

/// Runs the given tasks in parallel (rayon) and returns their cells in the
/// order of `tasks`, whatever the number of threads. `progress` is called
/// once per finished task (from worker threads).
///
/// # Errors
/// The first task error, in task order.
pub fn run_tasks(
    spec: &SweepSpec,
    methods: &[MethodKind],
    instances: usize,
    base_seed: u64,
    tasks: &[usize],
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Vec<Cell>>, SimError> {
    // One task per job: a task's cost varies 100-fold across a sweep's
    // points, and rayon's adaptive split otherwise left one worker a run
    // of heavy tasks no other could steal (docs/performance.md).
    let results: Vec<Result<Vec<Cell>, SimError>> = tasks
        .par_iter()
        .with_max_len(1)
        .map(|&t| {
            let cells = run_task(spec, methods, instances, base_seed, t);
            progress();
            cells
        })
        .collect();
    results.into_iter().collect()
}

/// Folds the cells of every task (`per_task[p * instances + k]`, all
/// `points × instances` of them, in task order) into one [`Row`] per
/// point × combination.
///
/// # Panics
/// If `per_task` does not hold `points × instances` tasks of
/// `combos.len()` cells each.
pub fn aggregate(
    spec: &SweepSpec,
    methods: &[MethodKind],
    instances: usize,
    per_task: &[Vec<Cell>],
) -> Vec<Row> {
    let combos = combos(spec, methods);
    assert_eq!(per_task.len(), spec.points.len() * instances);
    let mut rows = Vec::new();
    for (p, point) in spec.points.iter().enumerate() {
        for (c, &(triangle, method, faults)) in combos.iter().enumerate() {
            let cells: Vec<&Cell> = (0..instances)
                .map(|k| &per_task[p * instances + k][c])
                .collect();
            let ok: Vec<&Metrics> = cells.iter().filter_map(|c| c.metrics.as_ref()).collect();
            let evaluated: usize = ok.iter().map(|m| m.evaluated).sum();
            let error_sum: f64 = ok.iter().map(|m| m.error_sum).sum();
            let flips: usize = ok.iter().map(|m| m.flips).sum();
            let cfg = &point.config;
            rows.push(Row {
                figure: spec.figure.number(),
                panel: point.panel.clone(),
                point: point.index,
                x: point.x,
                nodes: cfg.nodes,
                radius: cfg.radius(),
                delta: cfg.delta,
                epsilon: cfg.eps(),
                d_max: cfg.d_max,
                triangle,
                method,
                faults,
                instances,
                failed: instances - ok.len(),
                fraction: if instances == 0 {
                    0.0
                } else {
                    ok.iter().map(|m| m.fraction).sum::<f64>() / instances as f64
                },
                mean_error: (evaluated > 0).then(|| error_sum / evaluated as f64),
                flips,
                flips_per_instance: if instances == 0 {
                    0.0
                } else {
                    flips as f64 / instances as f64
                },
                gross: ok.iter().map(|m| m.gross).sum(),
                evaluated,
                max_error: ok.iter().map(|m| m.max_error).fold(0.0, f64::max),
                worst_seed: cells
                    .iter()
                    .filter_map(|c| {
                        c.metrics
                            .as_ref()
                            .filter(|m| m.evaluated > 0)
                            .map(|m| (m.max_error, c.seed))
                    })
                    .max_by(|a, b| a.0.total_cmp(&b.0))
                    .map(|(_, s)| s),
                method_seconds: cells.iter().map(|c| c.seconds).sum(),
                ..pooled_accuracy(&ok)
            });
        }
    }
    rows
}

/// The accuracy columns of a row (the other fields are placeholders that
/// the caller overwrites).
fn pooled_accuracy(ok: &[&Metrics]) -> Row {
    let acc: Vec<_> = ok.iter().map(|m| m.accuracy).collect();
    let fitted: usize = acc.iter().map(|a| a.fitted).sum();
    let sq: f64 = acc.iter().map(|a| a.sq_sum).sum();
    let (mut bound_sq, mut bound_n) = (0.0, 0usize);
    for a in &acc {
        if let Some(b) = a.crlb {
            bound_sq += b * b * a.rigid as f64;
            bound_n += a.rigid;
        }
    }
    let mut ratios: Vec<f64> = acc.iter().filter_map(|a| a.ratio).collect();
    ratios.sort_by(f64::total_cmp);
    let median = (!ratios.is_empty()).then(|| {
        let k = ratios.len();
        if k % 2 == 1 {
            ratios[k / 2]
        } else {
            0.5 * (ratios[k / 2 - 1] + ratios[k / 2])
        }
    });
    Row {
        figure: 0,
        panel: String::new(),
        point: 0,
        x: 0.0,
        nodes: 0,
        radius: 0.0,
        delta: 0.0,
        epsilon: 0.0,
        d_max: 0.0,
        triangle: TriangleChoice::Special,
        method: MethodKind::Afala,
        faults: 0,
        instances: 0,
        failed: 0,
        fraction: 0.0,
        mean_error: None,
        flips: 0,
        flips_per_instance: 0.0,
        gross: 0,
        evaluated: 0,
        max_error: 0.0,
        worst_seed: None,
        method_seconds: 0.0,
        rms_fit: (fitted > 0).then(|| (sq / fitted as f64).sqrt()),
        crlb: (bound_n > 0).then(|| (bound_sq / bound_n as f64).sqrt()),
        ratio_median: median,
        ratio_worst: ratios.last().copied(),
        ratio_instances: ratios.len(),
        gross_fit: acc.iter().map(|a| a.gross_fit).sum(),
    }
}

/// Runs `spec` for `methods` with `instances` per point. `progress` is called
/// once per finished instance (from worker threads).
///
/// # Errors
/// [`SimError::BadParameter`] for a configuration out of range.
pub fn run(
    spec: &SweepSpec,
    methods: &[MethodKind],
    instances: usize,
    base_seed: u64,
    progress: &(dyn Fn() + Sync),
) -> Result<Vec<Row>, SimError> {
    let tasks: Vec<usize> = (0..spec.points.len() * instances).collect();
    let per_task = run_tasks(spec, methods, instances, base_seed, &tasks, progress)?;
    Ok(aggregate(spec, methods, instances, &per_task))
}

/// Runs `f` on a rayon pool of `threads` workers (`None`: the global pool,
/// one per core). Results do not depend on the count: instances have their
/// own seeds.
///
/// ```
/// let sum = afala_sim::sweep::on_threads(Some(2), || 1 + 1)?;
/// assert_eq!(sum, 2);
/// # Ok::<(), afala_sim::SimError>(())
/// ```
///
/// # Errors
/// [`SimError::BadParameter`] when rayon cannot build the pool.
pub fn on_threads<T: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> T + Send,
) -> Result<T, SimError> {
    match threads {
        Some(t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map_err(|_| crate::bad("threads", t, "must be a positive count"))
            .map(|pool| pool.install(f)),
        None => Ok(f()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::Figure;

    #[test]
    fn small_sweep_is_deterministic() {
        let mut spec = SweepSpec::paper(Figure::Fig5);
        spec.points.retain(|p| p.config.nodes == 50 && p.x <= 0.2);
        let methods = [MethodKind::Tla, MethodKind::Sela, MethodKind::RobustQuad];
        let a = run(&spec, &methods, 3, 1, &|| {}).unwrap();
        let b = run(&spec, &methods, 3, 1, &|| {}).unwrap();
        assert_eq!(a.len(), 3 * 2 * 3);
        let strip = |v: &[Row]| {
            v.iter()
                .map(|r| Row {
                    method_seconds: 0.0,
                    ..r.clone()
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(strip(&a), strip(&b));
        assert!(
            a.iter()
                .all(|r| r.fraction > 0.0 || r.failed == r.instances)
        );
    }

    #[test]
    fn the_fault_figure_runs_afala_once_per_budget() {
        let mut spec = SweepSpec::paper(Figure::Faults);
        spec.points
            .retain(|p| p.panel == "r = 30 | outliers-long" && p.x == 0.1);
        let methods = [MethodKind::Afala, MethodKind::Tla];
        let rows = run(&spec, &methods, 2, 1, &|| {}).unwrap();
        let series: Vec<(MethodKind, u32)> = rows.iter().map(|r| (r.method, r.faults)).collect();
        assert_eq!(
            series,
            [
                (MethodKind::Afala, 0),
                (MethodKind::Afala, 1),
                (MethodKind::Afala, 2),
                (MethodKind::Tla, 0)
            ]
        );
        // A budget refuses decisions the default takes on these networks
        // (a tenth of the readings long): the rows are not copies.
        assert!(rows[2].fraction < rows[0].fraction, "{rows:?}");
        let csv = crate::sweep::csv_text(&rows);
        assert!(csv.lines().next().unwrap().ends_with(",faults"));
    }
}

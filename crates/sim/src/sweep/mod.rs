//! The paper's parameter sweeps (§V, Figs. 5–8), run for every method in
//! parallel and deterministically.
//!
//! | figure | varies | fixed | series |
//! |---|---|---|---|
//! | 5 | δ ∈ {0, 0.02, 0.2, 0.5, 1, 1.5, 2, 2.5, 3}, panels n ∈ {50, 100, 150} | r = 30, d_max = 0 | method × {random, special} triangle |
//! | 6 | δ (same grid), panels r ∈ {20, 30, 40} | n = 100, special, d_max = 0 | method |
//! | 7 | n ∈ {50, 75, …, 200} | r = 30, δ = 0.5, special, d_max = 0 | method |
//! | 8 | d_max ∈ {0, 0.2, …, 2} | n = 150, r = 20, δ = 0.2, special | method |
//! | faults | fault rate ∈ {0, 0.02, …, 0.1}, panels r ∈ {20, 30} × {link loss read as out of range, as unknown, long outliers} | n = 100, δ = 1, special, d_max = 0 | method, `afala` × budget {0, 1, 2} |
//!
//! The paper does not state n for Fig. 5 (its text discusses n = 100 and
//! "every network density"), nor δ for Figs. 7 and 8: the choices above are
//! ours. Everywhere ε = e_max + d_max with e_max = δ.
//!
//! Determinism: instance k of point j uses the seed
//! [`instance_seed`](crate::seed::instance_seed)`(base, j, k)`, for the network and (the same value) for
//! the initial-triangle draw; every method and both triangle rules run on the
//! same instance. Results are gathered in index order, so they do not depend
//! on the number of threads. `afala simulate` builds its instance and draws
//! its triangle from `--seed` the same way, so the CSV's `worst_seed` of a
//! row can be re-run (and drawn) alone with the row's parameters.
//!
//! The module is split along its seams: [`spec`] (the grids), [`mod@run`]
//! (tasks, cells and their fold into rows), [`row`] (the row type and its
//! CSV, header and cells from one table), [`chart`] (the charts) and
//! [`shard`] (slices of a sweep for other machines, and their merge).

#[cfg(feature = "plot")]
pub mod chart;
pub mod row;
pub mod run;
pub mod shard;
pub mod spec;

#[cfg(feature = "plot")]
pub use chart::{Quantity, plot};
pub use row::{COLUMNS, Column, FAULTS_COLUMN, Row, columns, csv_header, csv_text, write_csv};
pub use run::{Cell, aggregate, combos, on_threads, run, run_task, run_tasks};
pub use shard::{Merged, PARTIAL_FORMAT, Partial, Shard, ShardError, TaskCells, merge, run_shard};
pub use spec::{DELTAS, FAULT_BUDGETS, FAULT_RATES, Figure, SweepPoint, SweepSpec};

#[cfg(feature = "plot")]
use std::path::{Path, PathBuf};

#[cfg(feature = "plot")]
use crate::SimError;

/// Writes what a sweep run writes into `dir`: `fig{N}.csv` (`faults.csv`)
/// and one chart per quantity as `fig{N}_{quantity}.{ext}`; returns the CSV path and the
/// charts. A single run and a merge of shards both write through here.
///
/// # Errors
/// [`SimError::Io`] or [`SimError::Plot`].
#[cfg(feature = "plot")]
pub fn write_outputs(
    spec: &SweepSpec,
    rows: &[Row],
    dir: &Path,
    ext: &str,
) -> Result<(PathBuf, Vec<PathBuf>), SimError> {
    let csv = dir.join(format!("{}.csv", spec.figure.stem()));
    write_csv(rows, &csv)?;
    let charts = plot(spec, rows, dir, ext)?;
    Ok((csv, charts))
}

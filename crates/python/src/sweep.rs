//! Sweep shards from Python: `afala.sweep_shard` runs one shard of a
//! paper figure and writes its partial file, `afala.sweep_merge` merges the
//! partials into the CSV and charts, exactly as `afala sweep --shard` and
//! `afala sweep merge` do (same library calls, same file names). A Dask or
//! Ray pool calls them on its workers; see `examples/dask_sweep.py`.

use std::path::PathBuf;

use pyo3::prelude::*;

use afala_sim::methods::MethodKind;
use afala_sim::sweep::{self, Figure, Partial, Shard, SweepSpec};

use crate::errors::value_error;
use crate::options::SettingsKwargs;

/// Runs shard `shard` (from 0) of `count` of the paper's figure `figure`
/// (5–8) and writes its partial file into `out`
/// (`fig{N}.shard-K-of-N.json`); returns the file's path. Arguments as
/// `afala sweep --figure N --shard K/N` (`methods`: names, default all;
/// `threads`: worker threads, default all cores; `refine` as `--refine`;
/// `joint` as `--joint`, `patch=False` as `--no-patch`,
/// `initial_triangles` as `--initial-triangles`, `faults` as `--faults`).
/// The GIL is released while it runs.
///
/// >>> import afala, tempfile
/// >>> d = tempfile.mkdtemp()
/// >>> parts = [afala.sweep_shard(7, k, 2, instances=1, methods=["tla"], out=d) for k in range(2)]
/// >>> afala.sweep_merge(parts, out=d).endswith("fig7.csv")
/// True
#[pyfunction]
#[pyo3(signature = (figure, shard, count, *, instances=100, seed=1, methods=None, out=PathBuf::from("."), threads=None, refine=None, joint=None, patch=true, initial_triangles=None, faults=None))]
#[allow(clippy::too_many_arguments)] // mirrors `afala sweep`'s options
pub fn sweep_shard(
    py: Python<'_>,
    figure: u32,
    shard: usize,
    count: usize,
    instances: usize,
    seed: u64,
    methods: Option<Vec<String>>,
    out: PathBuf,
    threads: Option<usize>,
    refine: Option<&Bound<'_, PyAny>>,
    joint: Option<&Bound<'_, PyAny>>,
    patch: bool,
    initial_triangles: Option<usize>,
    faults: Option<i64>,
) -> PyResult<String> {
    let figure = Figure::from_number(figure)
        .ok_or_else(|| value_error(format!("figure {figure}: must be 5, 6, 7 or 8")))?;
    let shard = Shard::new(shard, count).map_err(value_error)?;
    let methods: Vec<MethodKind> = match methods {
        None => MethodKind::ALL.to_vec(),
        Some(names) => names
            .iter()
            .map(|m| m.parse())
            .collect::<Result<_, _>>()
            .map_err(value_error)?,
    };
    let mut spec = SweepSpec::paper(figure);
    spec.afala = SettingsKwargs {
        refine,
        joint,
        patch,
        initial_triangles,
        faults,
    }
    .parse()?;
    py.detach(|| {
        std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        let go = || sweep::run_shard(&spec, &methods, instances, seed, shard, &|| {});
        let part = sweep::on_threads(threads, go)
            .and_then(|r| r)
            .map_err(|e| e.to_string())?;
        let path = out.join(part.file_name());
        part.write(&path).map_err(|e| e.to_string())?;
        Ok::<_, String>(path.display().to_string())
    })
    .map_err(value_error)
}

/// Merges the partial files of every shard of one sweep (any order) and
/// writes `fig{N}.csv` and the charts (`format` "svg" or "png") into
/// `out`, exactly what a single `afala sweep` run writes; returns the CSV
/// path. Raises ValueError for a missing, doubled or foreign shard.
#[pyfunction]
#[pyo3(signature = (parts, *, out=PathBuf::from("."), format="svg"))]
pub fn sweep_merge(
    py: Python<'_>,
    parts: Vec<PathBuf>,
    out: PathBuf,
    format: &str,
) -> PyResult<String> {
    if format != "svg" && format != "png" {
        return Err(value_error(format!(
            "format {format:?}: expected \"svg\" or \"png\""
        )));
    }
    py.detach(|| {
        let parts: Vec<Partial> = parts
            .iter()
            .map(|p| Partial::read(p))
            .collect::<Result<_, _>>()
            .map_err(|e| e.to_string())?;
        let merged = sweep::merge(&parts).map_err(|e| e.to_string())?;
        std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
        let (csv, _) = sweep::write_outputs(&merged.spec, &merged.rows, &out, format)
            .map_err(|e| e.to_string())?;
        Ok::<_, String>(csv.display().to_string())
    })
    .map_err(value_error)
}

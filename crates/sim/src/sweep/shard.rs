//! Sweeps across machines: a [`Shard`] runs a deterministic slice of a
//! sweep's tasks and keeps every per-instance [`Cell`] in a [`Partial`];
//! [`merge`] puts the partials of all shards back in task order and folds
//! them with the same [`aggregate`] a single run uses, so the merged rows
//! are the single run's rows.
//!
//! Task `t` (point `t / instances`, instance `t % instances`) belongs to
//! shard `t % count`: round-robin, so every shard gets a share of the
//! large and the small networks. Shards are numbered from 0, like a Slurm
//! job array `--array=0-(N-1)` or Python's `range(N)`.
//!
//! ```
//! use afala_sim::methods::MethodKind;
//! use afala_sim::sweep::{self, Figure, Shard, ShardError, SweepSpec};
//! let mut spec = SweepSpec::paper(Figure::Fig7);
//! spec.points.truncate(1); // n = 50 only, to keep the example quick
//! let methods = [MethodKind::Tla];
//! let parts: Vec<_> = (0..2)
//!     .map(|k| Ok::<_, ShardError>(sweep::run_shard(&spec, &methods, 3, 1, Shard::new(k, 2)?, &|| {})?))
//!     .collect::<Result<_, _>>()?;
//! let merged = sweep::merge(&parts)?;
//! let single = sweep::run(&spec, &methods, 3, 1, &|| {})?;
//! let no_time = |r: &sweep::Row| sweep::Row { method_seconds: 0.0, ..r.clone() };
//! assert_eq!(merged.rows.iter().map(no_time).collect::<Vec<_>>(),
//!            single.iter().map(no_time).collect::<Vec<_>>());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use std::fmt;
use std::path::Path;
use std::str::FromStr;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::SimError;
use crate::methods::MethodKind;

use super::row::Row;
use super::run::{Cell, aggregate, combos, run_tasks};
use super::spec::SweepSpec;

/// The `format` tag of a partial file; a file with another tag is refused.
pub const PARTIAL_FORMAT: &str = "afala-sweep-partial/1";

/// Shard `index` of `count` (0 ≤ index < count).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// Which shard, from 0.
    pub index: usize,
    /// How many shards in all.
    pub count: usize,
}

/// Why shards could not be run, read or merged. Each variant names the
/// shard or file concerned.
#[derive(Debug, Error)]
pub enum ShardError {
    /// A shard written `K/N` that is not one.
    #[error("shard {text:?}: {why}")]
    BadShard {
        /// The text given.
        text: String,
        /// What is required.
        why: &'static str,
    },
    /// A partial file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// A partial file is not valid JSON of a partial.
    #[error("{path}: not an afala sweep partial: {message}")]
    Parse {
        /// The file.
        path: String,
        /// The parser's message.
        message: String,
    },
    /// Partials from different sweeps (figure, methods, instances, seed or
    /// shard count differ).
    #[error(
        "shard {shard} differs from shard {first} in its {what}: they are not parts of one sweep"
    )]
    Mismatch {
        /// The shard that differs, as `K/N`.
        shard: Shard,
        /// The first shard, as `K/N`.
        first: Shard,
        /// Which setting differs.
        what: &'static str,
    },
    /// The same shard was given twice.
    #[error("shard {0} is given twice")]
    Duplicate(Shard),
    /// Some shards are missing.
    #[error("missing shard(s) {missing:?} of {count}")]
    Missing {
        /// Indices of the missing shards.
        missing: Vec<usize>,
        /// Shard count.
        count: usize,
    },
    /// A partial's content is not what its shard should hold (edited or
    /// truncated file).
    #[error("shard {shard}: {why}")]
    Corrupt {
        /// The shard.
        shard: Shard,
        /// What is wrong.
        why: String,
    },
    /// Nothing to merge.
    #[error("no partial files to merge")]
    Empty,
    /// Running the shard failed.
    #[error(transparent)]
    Sim(#[from] SimError),
}

impl Shard {
    /// Shard `index` of `count`.
    ///
    /// # Errors
    /// [`ShardError::BadShard`] unless `index < count`.
    pub fn new(index: usize, count: usize) -> Result<Self, ShardError> {
        if count == 0 || index >= count {
            return Err(ShardError::BadShard {
                text: format!("{index}/{count}"),
                why: "need K/N with 0 <= K < N (shards are numbered from 0)",
            });
        }
        Ok(Self { index, count })
    }

    /// The tasks of a sweep with `total` tasks that belong to this shard,
    /// in task order.
    ///
    /// ```
    /// use afala_sim::sweep::Shard;
    /// assert_eq!(Shard::new(1, 3)?.tasks(8), vec![1, 4, 7]);
    /// # Ok::<(), afala_sim::sweep::ShardError>(())
    /// ```
    pub fn tasks(&self, total: usize) -> Vec<usize> {
        (self.index..total).step_by(self.count).collect()
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ShardError;

    /// Parses `K/N`.
    fn from_str(s: &str) -> Result<Self, ShardError> {
        let bad = |why| ShardError::BadShard {
            text: s.to_string(),
            why,
        };
        let (k, n) = s
            .split_once('/')
            .ok_or_else(|| bad("write it K/N, e.g. 0/4"))?;
        let k = k.trim().parse().map_err(|_| bad("K is not a number"))?;
        let n = n.trim().parse().map_err(|_| bad("N is not a number"))?;
        Shard::new(k, n).map_err(|_| bad("need 0 <= K < N (shards are numbered from 0)"))
    }
}

/// The cells of one task, as kept in a partial.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TaskCells {
    /// The task index (point × instances + instance).
    pub task: usize,
    /// One cell per triangle rule × method, in row order.
    pub cells: Vec<Cell>,
}

/// What one shard computed: the sweep's settings and the exact cells of
/// its tasks. Floats are kept exactly (shortest round-trip decimal), so a
/// merge reproduces the single run's sums bit for bit.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Partial {
    /// [`PARTIAL_FORMAT`].
    pub format: String,
    /// The sweep.
    pub spec: SweepSpec,
    /// Methods run, in order.
    pub methods: Vec<MethodKind>,
    /// Instances per point.
    pub instances: usize,
    /// Base seed.
    pub seed: u64,
    /// Which shard this is.
    pub shard: Shard,
    /// The shard's tasks, in task order.
    pub tasks: Vec<TaskCells>,
}

/// The result of [`merge`]: the sweep and its rows, as [`super::run()`]
/// would have returned them.
#[derive(Debug, Clone, PartialEq)]
pub struct Merged {
    /// The sweep.
    pub spec: SweepSpec,
    /// Methods run, in order.
    pub methods: Vec<MethodKind>,
    /// Instances per point.
    pub instances: usize,
    /// Base seed.
    pub seed: u64,
    /// The rows.
    pub rows: Vec<Row>,
}

/// Runs the tasks of `shard` (in parallel on rayon's pool). `progress` is
/// called once per finished task.
///
/// # Errors
/// [`SimError::BadParameter`] for a configuration out of range.
pub fn run_shard(
    spec: &SweepSpec,
    methods: &[MethodKind],
    instances: usize,
    base_seed: u64,
    shard: Shard,
    progress: &(dyn Fn() + Sync),
) -> Result<Partial, SimError> {
    let tasks = shard.tasks(spec.points.len() * instances);
    let cells = run_tasks(spec, methods, instances, base_seed, &tasks, progress)?;
    Ok(Partial {
        format: PARTIAL_FORMAT.to_string(),
        spec: spec.clone(),
        methods: methods.to_vec(),
        instances,
        seed: base_seed,
        shard,
        tasks: tasks
            .into_iter()
            .zip(cells)
            .map(|(task, cells)| TaskCells { task, cells })
            .collect(),
    })
}

impl Partial {
    /// The file name `afala sweep --shard` gives this partial:
    /// `fig{N}.shard-{K}-of-{count}.json` (`faults.shard-…` for
    /// [`super::Figure::Faults`]).
    pub fn file_name(&self) -> String {
        format!(
            "{}.shard-{}-of-{}.json",
            self.spec.figure.stem(),
            self.shard.index,
            self.shard.count
        )
    }

    /// Writes the partial as JSON.
    ///
    /// # Errors
    /// [`ShardError::Io`].
    pub fn write(&self, path: &Path) -> Result<(), ShardError> {
        let text = serde_json::to_string(self).map_err(|e| ShardError::Parse {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        std::fs::write(path, text + "\n").map_err(|source| ShardError::Io {
            path: path.display().to_string(),
            source,
        })
    }

    /// Reads a partial written by [`Partial::write`].
    ///
    /// # Errors
    /// [`ShardError::Io`], or [`ShardError::Parse`] for a file that is not a
    /// partial of this format.
    pub fn read(path: &Path) -> Result<Self, ShardError> {
        let name = || path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ShardError::Io {
            path: name(),
            source,
        })?;
        let p: Partial = serde_json::from_str(&text).map_err(|e| ShardError::Parse {
            path: name(),
            message: e.to_string(),
        })?;
        if p.format != PARTIAL_FORMAT {
            return Err(ShardError::Parse {
                path: name(),
                message: format!("format {:?}, expected {PARTIAL_FORMAT:?}", p.format),
            });
        }
        Ok(p)
    }
}

/// Merges the partials of every shard of one sweep (in any order) into the
/// rows a single run writes.
///
/// # Errors
/// [`ShardError::Empty`], [`ShardError::Mismatch`] for partials of
/// different sweeps, [`ShardError::Duplicate`], [`ShardError::Missing`], or
/// [`ShardError::Corrupt`] when a partial does not hold exactly its
/// shard's tasks.
pub fn merge(parts: &[Partial]) -> Result<Merged, ShardError> {
    let first = parts.first().ok_or(ShardError::Empty)?;
    let count = first.shard.count;
    let mut seen = vec![false; count];
    for p in parts {
        let differs = |what| ShardError::Mismatch {
            shard: p.shard,
            first: first.shard,
            what,
        };
        if p.spec != first.spec {
            return Err(differs("figure (parameter grid)"));
        }
        if p.methods != first.methods {
            return Err(differs("methods"));
        }
        if p.instances != first.instances {
            return Err(differs("instances per point"));
        }
        if p.seed != first.seed {
            return Err(differs("seed"));
        }
        if p.shard.count != count {
            return Err(differs("shard count"));
        }
        if p.shard.index >= count {
            return Err(ShardError::Corrupt {
                shard: p.shard,
                why: "index out of range".into(),
            });
        }
        if std::mem::replace(&mut seen[p.shard.index], true) {
            return Err(ShardError::Duplicate(p.shard));
        }
    }
    let missing: Vec<usize> = (0..count).filter(|&k| !seen[k]).collect();
    if !missing.is_empty() {
        return Err(ShardError::Missing { missing, count });
    }
    let total = first.spec.points.len() * first.instances;
    let width = combos(&first.spec, &first.methods).len();
    let mut per_task: Vec<Option<Vec<Cell>>> = vec![None; total];
    for p in parts {
        let expected = p.shard.tasks(total);
        let got: Vec<usize> = p.tasks.iter().map(|t| t.task).collect();
        if got != expected {
            return Err(ShardError::Corrupt {
                shard: p.shard,
                why: format!(
                    "holds {} tasks, not the {} of this shard in order",
                    got.len(),
                    expected.len()
                ),
            });
        }
        for t in &p.tasks {
            if t.cells.len() != width {
                return Err(ShardError::Corrupt {
                    shard: p.shard,
                    why: format!(
                        "task {} has {} cells, expected {width}",
                        t.task,
                        t.cells.len()
                    ),
                });
            }
            per_task[t.task] = Some(t.cells.clone());
        }
    }
    // Every task is present: the shards partition 0..total and each one
    // held exactly its own tasks.
    let per_task: Vec<Vec<Cell>> = per_task.into_iter().flatten().collect();
    let rows = aggregate(&first.spec, &first.methods, first.instances, &per_task);
    Ok(Merged {
        spec: first.spec.clone(),
        methods: first.methods.clone(),
        instances: first.instances,
        seed: first.seed,
        rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::{Figure, csv_text, run};

    fn small() -> SweepSpec {
        let mut spec = SweepSpec::paper(Figure::Fig5);
        spec.points.retain(|p| p.config.nodes == 50 && p.x <= 0.02);
        spec
    }

    const METHODS: [MethodKind; 2] = [MethodKind::Afala, MethodKind::Tla];

    #[test]
    fn shards_partition_the_tasks() {
        let total = 23;
        let mut all: Vec<usize> = (0..4)
            .flat_map(|k| Shard::new(k, 4).unwrap().tasks(total))
            .collect();
        all.sort_unstable();
        assert_eq!(all, (0..total).collect::<Vec<_>>());
        assert!("4/4".parse::<Shard>().is_err());
        assert!("1-4".parse::<Shard>().is_err());
        assert_eq!("3/4".parse::<Shard>().unwrap(), Shard::new(3, 4).unwrap());
    }

    /// The cells of a single run, cut into shards, written, read back and
    /// merged, give exactly the single run's CSV, timing column included:
    /// partial files keep every float exactly and merge folds in order.
    #[test]
    fn merged_partials_reproduce_the_single_run_csv_exactly() {
        let spec = small();
        let instances = 5;
        let total = spec.points.len() * instances;
        let tasks: Vec<usize> = (0..total).collect();
        let cells = run_tasks(&spec, &METHODS, instances, 9, &tasks, &|| {}).unwrap();
        let single = aggregate(&spec, &METHODS, instances, &cells);
        let dir = std::env::temp_dir().join(format!("afala-shard-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut parts = Vec::new();
        for k in (0..3).rev() {
            let shard = Shard::new(k, 3).unwrap();
            let p = Partial {
                format: PARTIAL_FORMAT.into(),
                spec: spec.clone(),
                methods: METHODS.to_vec(),
                instances,
                seed: 9,
                shard,
                tasks: shard
                    .tasks(total)
                    .into_iter()
                    .map(|t| TaskCells {
                        task: t,
                        cells: cells[t].clone(),
                    })
                    .collect(),
            };
            let path = dir.join(format!("p{k}.json"));
            p.write(&path).unwrap();
            parts.push(Partial::read(&path).unwrap());
        }
        std::fs::remove_dir_all(&dir).unwrap();
        let merged = merge(&parts).unwrap();
        assert_eq!(csv_text(&merged.rows), csv_text(&single));
        assert_eq!(merged.rows, single);
    }

    /// Running shards gives the same per-instance results as a single run
    /// (all but the wall times).
    #[test]
    fn sharded_run_equals_single_run() {
        let spec = small();
        let parts: Vec<Partial> = (0..2)
            .map(|k| run_shard(&spec, &METHODS, 4, 3, Shard::new(k, 2).unwrap(), &|| {}).unwrap())
            .collect();
        let merged = merge(&parts).unwrap();
        let single = run(&spec, &METHODS, 4, 3, &|| {}).unwrap();
        let untimed = |rows: &[Row]| {
            rows.iter()
                .map(|r| Row {
                    method_seconds: 0.0,
                    ..r.clone()
                })
                .collect::<Vec<_>>()
        };
        assert_eq!(untimed(&merged.rows), untimed(&single));
    }

    #[test]
    fn bad_sets_of_partials_are_refused() {
        let spec = small();
        let p0 = run_shard(&spec, &METHODS, 2, 3, Shard::new(0, 2).unwrap(), &|| {}).unwrap();
        let p1 = run_shard(&spec, &METHODS, 2, 3, Shard::new(1, 2).unwrap(), &|| {}).unwrap();
        assert!(matches!(merge(&[]), Err(ShardError::Empty)));
        assert!(matches!(
            merge(std::slice::from_ref(&p0)),
            Err(ShardError::Missing { ref missing, count: 2 }) if missing == &[1]
        ));
        assert!(matches!(
            merge(&[p0.clone(), p0.clone()]),
            Err(ShardError::Duplicate(_))
        ));
        let other_seed = Partial {
            seed: 4,
            ..p1.clone()
        };
        assert!(matches!(
            merge(&[p0.clone(), other_seed]),
            Err(ShardError::Mismatch { what: "seed", .. })
        ));
        let mut truncated = p1.clone();
        truncated.tasks.pop();
        assert!(matches!(
            merge(&[p0.clone(), truncated]),
            Err(ShardError::Corrupt { .. })
        ));
        assert!(merge(&[p1, p0]).is_ok());
    }
}

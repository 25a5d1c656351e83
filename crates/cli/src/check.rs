//! `afala check`: decide local configurations read as JSON Lines on stdin
//! (docs/design.md §6). Lines are answered in order, in parallel batches.

use std::io::{BufRead, BufWriter, Write};
use std::process::ExitCode;

use afala_core::check::answer_line_cached;
use afala_core::criterion::{Criterion, Exact, Grid};
use afala_geom::Tolerance;
use rayon::prelude::*;

/// Which criterion answers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum CheckMethod {
    /// Certified region bounds (the default).
    Exact,
    /// The paper's sampled test (end rings, ε/3 grid, 0.01-rad circles); not certified.
    Grid,
}

/// Arguments of `afala check`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Criterion to apply.
    #[arg(long, value_enum, default_value_t = CheckMethod::Exact)]
    method: CheckMethod,
    /// Polygonization tolerance of the exact method, as a fraction of ε
    /// (the sagitta bound τ = FRACTION·ε).
    #[arg(long, value_name = "FRACTION", default_value_t = 1.0 / 400.0)]
    tolerance: f64,
    /// Lines decided per parallel batch.
    #[arg(long, default_value_t = 4096, hide = true)]
    batch: usize,
}

/// Lines decided in order by one thread, sharing a region cache.
const CHUNK: usize = 64;

/// Runs `afala check`: exit status 0 when every line was answered, 1 when
/// any line was an error (its output line says why).
pub fn run(args: Args) -> Result<ExitCode, String> {
    if !(args.tolerance.is_finite() && args.tolerance > 0.0) {
        return Err(format!(
            "--tolerance must be a positive number, got {}",
            args.tolerance
        ));
    }
    match args.method {
        CheckMethod::Exact => answer_all(
            &Exact::with_tolerance(Tolerance::RelativeToEps(args.tolerance)),
            args.batch,
        ),
        CheckMethod::Grid => answer_all(&Grid, args.batch),
    }
}

/// Answers every line of standard input with `criterion`, in batches of
/// `batch_size` lines. Generic rather than `dyn`, so each chunk can keep the
/// criterion's own cache.
fn answer_all<C: Criterion + Sync>(criterion: &C, batch_size: usize) -> Result<ExitCode, String> {
    let stdin = std::io::stdin().lock();
    let mut out = BufWriter::new(std::io::stdout().lock());
    let mut failed = false;
    let mut batch: Vec<String> = Vec::with_capacity(batch_size.max(1));
    let mut lines = stdin.lines();
    loop {
        batch.clear();
        for line in lines.by_ref() {
            let line = line.map_err(|e| format!("cannot read standard input: {e}"))?;
            // Blank lines are not inputs (a trailing newline is common).
            if line.trim().is_empty() {
                continue;
            }
            batch.push(line);
            if batch.len() >= batch_size.max(1) {
                break;
            }
        }
        if batch.is_empty() {
            break;
        }
        // Consecutive lines often share a reference (o, p, q): each chunk
        // keeps its own region cache, and chunks run in parallel.
        let answers: Vec<Vec<_>> = batch
            .par_chunks(CHUNK)
            .map(|chunk| {
                let mut cache = C::Cache::default();
                chunk
                    .iter()
                    .map(|l| answer_line_cached(l, criterion, &mut cache))
                    .collect()
            })
            .collect();
        for a in answers.into_iter().flatten() {
            failed |= !a.ok;
            writeln!(out, "{}", a.json)
                .map_err(|e| format!("cannot write standard output: {e}"))?;
        }
    }
    out.flush()
        .map_err(|e| format!("cannot write standard output: {e}"))?;
    Ok(if failed {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

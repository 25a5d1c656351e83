//! [`NormalEquations`]: the damped Gauss–Newton system of the global solve,
//! `(JᵀJ + diag(damping)) s = −Jᵀr`, for the distance residuals
//! `r_ab = |z_a − z_b| − d̂_ab`.
//!
//! Row `ab` of J is `(u, −u)` in the columns of a and b, u the unit
//! direction from b to a, so JᵀJ is a sum of 2×2 blocks `±u uᵀ` per link.
//! Two ways to solve it, by size (docs/accuracy.md measures both):
//! - **direct**: the whole matrix factored by a supernodal Cholesky
//!   ([`crate::solve::sparse`]) at every step. Exact, but on a dense 2-D
//!   graph of 10⁵ nodes the pattern analysis and each factorization take
//!   seconds each;
//! - **iterative**: conjugate gradients ([`crate::solve::pcg`]) with the
//!   operator applied link by link (no matrix), preconditioned by the
//!   factor of the same system over a sparse subgraph: each node's
//!   [`GlobalOptions::preconditioner_links`] shortest links. That subgraph
//!   is a rigid framework over the same space, so it carries the
//!   long-wavelength modes the start is wrong in, and its factor is cheap.
//!
//! ```
//! use afala_estimate::solve::global::GlobalOptions;
//! use afala_estimate::solve::normal::NormalEquations;
//! // A unit right triangle, its three links, both ways of solving.
//! let links = [(0, 1, 1.0), (1, 2, 1.0), (0, 2, 2f64.sqrt())];
//! let dirs = [[-1.0, 0.0], [0.0, -1.0], [-0.5f64.sqrt(), -0.5f64.sqrt()]];
//! let damping = [1e-3; 6];
//! let rhs = [0.1, 0.0, -0.1, 0.05, 0.0, -0.05];
//! let mut direct = rhs;
//! NormalEquations::new(3, &links, &GlobalOptions::default())?.solve(&links, &dirs, &damping, &mut direct)?;
//! let iterative_options = GlobalOptions { direct_max_nodes: 0, ..GlobalOptions::default() };
//! let mut iterative = rhs;
//! NormalEquations::new(3, &links, &iterative_options)?.solve(&links, &dirs, &damping, &mut iterative)?;
//! for (a, b) in direct.iter().zip(&iterative) {
//!     assert!((a - b).abs() < 1e-6 * (1.0 + a.abs()));
//! }
//! # Ok::<(), afala_estimate::solve::sparse::SparseError>(())
//! ```

use std::cell::RefCell;
use std::sync::Arc;

use crate::solve::global::GlobalOptions;
use crate::solve::pcg::pcg;
use crate::solve::sparse::{SparseError, SpdPattern, SupernodalFactor};

/// The normal equations of one global solve (see the module docs).
#[derive(Debug)]
pub struct NormalEquations {
    pattern: Arc<SpdPattern>,
    /// The links whose blocks are in `pattern`: all of them (direct) or the
    /// preconditioner's subgraph (iterative).
    kept: Vec<usize>,
    /// Whether `pattern` is the whole matrix.
    direct: bool,
    tolerance: f64,
    max_iterations: usize,
    /// The iterative solve's factor, kept between calls.
    preconditioner: Option<SupernodalFactor>,
}

/// Patterns of at most this many entries are kept for reuse ([`analysed`]).
const KEPT_ENTRIES: usize = 1 << 16;

/// An analysed pattern with its order and entries.
type Analysed = (usize, Vec<(usize, usize)>, Arc<SpdPattern>);

thread_local! {
    /// The small patterns this thread analysed last.
    static RECENT: RefCell<Vec<Analysed>> = const { RefCell::new(Vec::new()) };
}

/// The analysed pattern of `entries` (2 × 2 blocks of an `n` × `n`
/// matrix). A localization solves the same system many times (each basin
/// hop, the second start, the MDS start: the same placed nodes and
/// links), and the analysis (ordering, elimination tree, supernodes) is a
/// deterministic function of the entries, so a pattern analysed a moment
/// ago on this thread is taken again instead: the same factor, bit for
/// bit. Large patterns (the 10⁵-node networks) are not kept.
fn analysed(n: usize, entries: Vec<(usize, usize)>) -> Result<Arc<SpdPattern>, SparseError> {
    let small = entries.len() <= KEPT_ENTRIES;
    if small
        && let Some(pattern) = RECENT.with(|r| {
            r.borrow()
                .iter()
                .find(|(m, e, _)| *m == n && *e == entries)
                .map(|(_, _, p)| Arc::clone(p))
        })
    {
        return Ok(pattern);
    }
    let pattern = Arc::new(SpdPattern::new_blocked(n, 2, &entries)?);
    if small {
        RECENT.with(|r| {
            let mut r = r.borrow_mut();
            if r.len() == 4 {
                r.remove(0);
            }
            r.push((n, entries, Arc::clone(&pattern)));
        });
    }
    Ok(pattern)
}

/// The upper-triangle entries of one link's three 2×2 blocks (aa, bb, ab),
/// in the order [`NormalEquations`] writes their values.
fn block_entries(a: usize, b: usize) -> [(usize, usize); 10] {
    let (lo, hi) = (a.min(b), a.max(b));
    [
        (2 * lo, 2 * lo),
        (2 * lo, 2 * lo + 1),
        (2 * lo + 1, 2 * lo + 1),
        (2 * hi, 2 * hi),
        (2 * hi, 2 * hi + 1),
        (2 * hi + 1, 2 * hi + 1),
        (2 * lo, 2 * hi),
        (2 * lo, 2 * hi + 1),
        (2 * lo + 1, 2 * hi),
        (2 * lo + 1, 2 * hi + 1),
    ]
}

impl NormalEquations {
    /// Analyses the system of `nodes` nodes (2 unknowns each) and `links`
    /// `(a, b, d̂)`: direct when `nodes ≤ options.direct_max_nodes`, else
    /// iterative.
    ///
    /// # Errors
    /// [`SparseError`] when the pattern cannot be analysed (a link to a node
    /// ≥ `nodes`, allocation).
    pub fn new(
        nodes: usize,
        links: &[(usize, usize, f64)],
        options: &GlobalOptions,
    ) -> Result<Self, SparseError> {
        let direct = nodes <= options.direct_max_nodes;
        let kept = if direct {
            (0..links.len()).collect()
        } else {
            shortest_links(nodes, links, options.preconditioner_links)
        };
        let mut entries = Vec::with_capacity(10 * kept.len() + 2 * nodes);
        for &k in &kept {
            entries.extend(block_entries(links[k].0, links[k].1));
        }
        entries.extend((0..2 * nodes).map(|v| (v, v)));
        Ok(Self {
            pattern: analysed(2 * nodes, entries)?,
            kept,
            direct,
            tolerance: options.pcg_tolerance,
            preconditioner: None,
            max_iterations: options.pcg_max_iterations,
        })
    }

    /// Entries of the upper triangle of the factored matrix (the whole one,
    /// or the preconditioner's).
    pub fn len(&self) -> usize {
        self.pattern.len()
    }

    /// True when there are no unknowns.
    pub fn is_empty(&self) -> bool {
        self.pattern.is_empty()
    }

    /// Solves `(JᵀJ + diag(damping)) s = rhs` in place, J given by the unit
    /// direction of each link (`[0, 0]` for a link without one).
    ///
    /// The iterative solve keeps its preconditioner's factor from one call
    /// to the next (J changes little between Levenberg–Marquardt steps) and
    /// refactors only when conjugate gradients do not converge with it. If
    /// they still do not, the result is the last iterate, still a descent
    /// direction, which the caller's step acceptance judges like any other.
    ///
    /// # Errors
    /// [`SparseError`] when the factor fails (not positive definite,
    /// non-finite values).
    pub fn solve(
        &mut self,
        links: &[(usize, usize, f64)],
        dirs: &[[f64; 2]],
        damping: &[f64],
        rhs: &mut [f64],
    ) -> Result<(), SparseError> {
        if self.direct {
            return self.pattern.solve(&self.values(dirs, damping), rhs);
        }
        let b = rhs.to_vec();
        let fresh = self.preconditioner.is_none();
        if fresh {
            self.preconditioner = Some(
                self.pattern
                    .supernodal_factor(&self.values(dirs, damping))?,
            );
        }
        if self.iterate(links, dirs, damping, &b, rhs)? || fresh {
            return Ok(());
        }
        self.preconditioner = Some(
            self.pattern
                .supernodal_factor(&self.values(dirs, damping))?,
        );
        self.iterate(links, dirs, damping, &b, rhs).map(|_| ())
    }

    /// The values of the factored pattern for these directions and damping.
    fn values(&self, dirs: &[[f64; 2]], damping: &[f64]) -> Vec<f64> {
        let mut values = Vec::with_capacity(10 * self.kept.len() + damping.len());
        for &k in &self.kept {
            let u = dirs[k];
            let (xx, xy, yy) = (u[0] * u[0], u[0] * u[1], u[1] * u[1]);
            // Off-diagonal block −u uᵀ (symmetric, so the order of a, b
            // does not matter).
            values.extend([xx, xy, yy, xx, xy, yy, -xx, -xy, -xy, -yy]);
        }
        values.extend_from_slice(damping);
        values
    }

    /// One preconditioned conjugate-gradient run into `x`, the operator
    /// applied link by link; whether it converged.
    fn iterate(
        &self,
        links: &[(usize, usize, f64)],
        dirs: &[[f64; 2]],
        damping: &[f64],
        b: &[f64],
        x: &mut [f64],
    ) -> Result<bool, SparseError> {
        let Some(factor) = &self.preconditioner else {
            return Ok(false);
        };
        let apply = |x: &[f64], y: &mut [f64]| {
            for ((yv, xv), d) in y.iter_mut().zip(x).zip(damping) {
                *yv = d * xv;
            }
            for (&(a, b, _), u) in links.iter().zip(dirs) {
                let w = u[0] * (x[2 * a] - x[2 * b]) + u[1] * (x[2 * a + 1] - x[2 * b + 1]);
                for c in 0..2 {
                    y[2 * a + c] += u[c] * w;
                    y[2 * b + c] -= u[c] * w;
                }
            }
        };
        let mut failed = false;
        let precondition = |r: &[f64], z: &mut [f64]| {
            z.copy_from_slice(r);
            if factor.solve_in_place(z).is_err() {
                failed = true;
                z.copy_from_slice(r);
            }
        };
        let out = pcg(
            apply,
            precondition,
            b,
            x,
            self.tolerance,
            self.max_iterations,
        );
        if failed || x.iter().any(|v| !v.is_finite()) {
            return Err(SparseError::NonFinite);
        }
        Ok(out.converged)
    }
}

/// Each node's `per_node` shortest links (by measured distance, ties by
/// index), as indices into `links`, without repeats, in index order.
fn shortest_links(nodes: usize, links: &[(usize, usize, f64)], per_node: usize) -> Vec<usize> {
    // Incident links of each node, compressed: (distance, link) pairs.
    let mut start = vec![0usize; nodes + 1];
    for &(a, b, _) in links {
        start[a + 1] += 1;
        start[b + 1] += 1;
    }
    for v in 0..nodes {
        start[v + 1] += start[v];
    }
    let mut next = start.clone();
    let mut incident = vec![(0.0, 0usize); start[nodes]];
    for (k, &(a, b, d)) in links.iter().enumerate() {
        for v in [a, b] {
            incident[next[v]] = (d, k);
            next[v] += 1;
        }
    }
    let mut keep = vec![false; links.len()];
    let by_length = |x: &(f64, usize), y: &(f64, usize)| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1));
    for v in 0..nodes {
        let row = &mut incident[start[v]..start[v + 1]];
        let take = per_node.min(row.len());
        if take == 0 {
            continue;
        }
        if take < row.len() {
            row.select_nth_unstable_by(take - 1, by_length);
        }
        for &(_, k) in &row[..take] {
            keep[k] = true;
        }
    }
    (0..links.len()).filter(|&k| keep[k]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A system analysed again on the same thread takes the pattern
    /// analysed before and solves the same, bit for bit; another system
    /// gets its own.
    #[test]
    fn a_repeated_system_reuses_its_pattern() {
        let links = [
            (0, 1, 1.0),
            (1, 2, 1.0),
            (0, 2, 2f64.sqrt()),
            (2, 3, 1.0),
            (1, 3, 1.5),
        ];
        let dirs = [
            [-1.0, 0.0],
            [0.0, -1.0],
            [-0.5f64.sqrt(), -0.5f64.sqrt()],
            [0.6, 0.8],
            [0.8, -0.6],
        ];
        let damping = [1e-3; 8];
        let rhs = [0.1, 0.0, -0.1, 0.05, 0.0, -0.05, 0.02, 0.01];
        let opts = GlobalOptions::default();
        let mut a = NormalEquations::new(4, &links, &opts).unwrap();
        let mut b = NormalEquations::new(4, &links, &opts).unwrap();
        assert!(Arc::ptr_eq(&a.pattern, &b.pattern));
        let (mut x, mut y) = (rhs, rhs);
        a.solve(&links, &dirs, &damping, &mut x).unwrap();
        b.solve(&links, &dirs, &damping, &mut y).unwrap();
        assert_eq!(x, y);
        let fewer = NormalEquations::new(4, &links[..4], &opts).unwrap();
        assert!(!Arc::ptr_eq(&a.pattern, &fewer.pattern));
    }
}

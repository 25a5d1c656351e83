//! Sparse symmetric positive definite systems: a fill-reducing (AMD)
//! ordering and a simplicial Cholesky factor `P A Pᵀ = L Lᵀ` from `faer`,
//! with triangular solves and the selected inverse (Takahashi) kept here
//! because both the global solve ([`crate::solve::global`]) and the
//! Cramér–Rao bound ([`crate::crlb`]) need them.
//!
//! The pattern is analysed once ([`SpdPattern::new`]); every factorization
//! with the same pattern ([`SpdPattern::factor`]) reuses the ordering and
//! the symbolic factor, which is what Levenberg–Marquardt iterations need.
//!
//! ```
//! use afala_estimate::solve::sparse::SpdPattern;
//! // [[4, 1], [1, 3]] given by its upper triangle.
//! let pattern = SpdPattern::new(2, &[(0, 0), (0, 1), (1, 1)]).unwrap();
//! let factor = pattern.factor(&[4.0, 1.0, 3.0]).unwrap();
//! let mut x = vec![1.0, 2.0];
//! factor.solve_in_place(&mut x);
//! assert!((4.0 * x[0] + x[1] - 1.0).abs() < 1e-12);
//! assert!((x[0] + 3.0 * x[1] - 2.0).abs() < 1e-12);
//! // The inverse's diagonal: [3, 4] / 11.
//! let z = factor.selected_inverse();
//! assert!((z.get(0, 0).unwrap() - 3.0 / 11.0).abs() < 1e-12);
//! assert!((z.get(1, 0).unwrap() + 1.0 / 11.0).abs() < 1e-12);
//! ```

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::amd;
use faer::sparse::linalg::cholesky::simplicial;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use thiserror::Error;

/// Why a sparse system could not be set up or factored.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SparseError {
    /// An entry is outside the matrix or below the diagonal.
    #[error("entry ({0}, {1}) is not in the upper triangle of a {2} x {2} matrix")]
    BadEntry(usize, usize, usize),
    /// Values and pattern differ in length.
    #[error("{0} values for a pattern of {1} entries")]
    Length(usize, usize),
    /// A value is NaN or infinite.
    #[error("non-finite value")]
    NonFinite,
    /// The matrix is not (numerically) positive definite: pivot `0` of the
    /// permuted matrix was not positive or lost all its digits.
    #[error("not positive definite (pivot {0})")]
    NotPositiveDefinite(usize),
    /// The block size is 0 or does not divide the matrix's size.
    #[error("a {0} x {0} matrix cannot be split into blocks of {1}")]
    Blocks(usize, usize),
    /// `faer` could not allocate or analyse the pattern.
    #[error("sparse analysis failed: {0}")]
    Faer(String),
}

/// The analysed pattern of a symmetric matrix given by upper-triangle
/// entries `(row, col)`, `row ≤ col` (repeated entries are summed).
#[derive(Debug)]
pub struct SpdPattern {
    n: usize,
    /// `perm_inv[old] = new`.
    perm_inv: Vec<usize>,
    perm: Vec<usize>,
    /// Upper triangle of P A Pᵀ, compressed columns.
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    /// Position in the permuted values of each input entry.
    slot: Vec<usize>,
    /// faer's supernodal analysis of the same (permuted) pattern, for
    /// [`SpdPattern::solve`]: much faster on large factors than the
    /// simplicial one, which is kept for the selected inverse.
    supernodal: faer::sparse::linalg::solvers::SymbolicLlt<usize>,
}

/// A Cholesky factor `P A Pᵀ = L Lᵀ` of an [`SpdPattern`].
#[derive(Debug, Clone)]
pub struct SpdFactor {
    n: usize,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    /// Columns of L with sorted row indices, the diagonal first.
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    values: Vec<f64>,
}

/// Entries of `(P A Pᵀ)⁻¹ = Z` on the pattern of L (Takahashi), addressed in
/// the original numbering.
#[derive(Debug, Clone)]
pub struct SelectedInverse<'a> {
    factor: &'a SpdFactor,
    z: Vec<f64>,
}

/// A supernodal Cholesky factor of an [`SpdPattern`]'s matrix
/// ([`SpdPattern::supernodal_factor`]): solves only.
#[derive(Debug)]
pub struct SupernodalFactor {
    perm: Vec<usize>,
    llt: faer::sparse::linalg::solvers::Llt<usize, f64>,
}

impl SupernodalFactor {
    /// Solves `A x = b` for `b`, in place.
    ///
    /// # Errors
    /// [`SparseError::Length`] for a `b` of the wrong length,
    /// [`SparseError::NonFinite`] for non-finite input or output.
    pub fn solve_in_place(&self, b: &mut [f64]) -> Result<(), SparseError> {
        use faer::linalg::solvers::Solve;
        let n = self.perm.len();
        if b.len() != n {
            return Err(SparseError::Length(b.len(), n));
        }
        if b.iter().any(|v| !v.is_finite()) {
            return Err(SparseError::NonFinite);
        }
        let perm = &self.perm;
        let mut y = faer::Mat::<f64>::from_fn(n, 1, |k, _| b[perm[k]]);
        self.llt.solve_in_place(y.as_mut());
        for k in 0..n {
            b[perm[k]] = y[(k, 0)];
        }
        if b.iter().any(|v| !v.is_finite()) {
            return Err(SparseError::NonFinite);
        }
        Ok(())
    }
}

fn faer_err(e: impl std::fmt::Debug) -> SparseError {
    SparseError::Faer(format!("{e:?}"))
}

impl SpdPattern {
    /// Analyses the pattern: AMD ordering and symbolic factor.
    ///
    /// # Errors
    /// [`SparseError::BadEntry`] for an entry outside the upper triangle;
    /// [`SparseError::Faer`] when the analysis fails (allocation).
    pub fn new(n: usize, entries: &[(usize, usize)]) -> Result<Self, SparseError> {
        Self::new_blocked(n, 1, entries)
    }

    /// As [`SpdPattern::new`] for a matrix of `block` × `block` blocks
    /// (unknowns `block·k .. block·k + block` belong to block k): the AMD
    /// ordering is computed on the pattern of the blocks and each block's
    /// unknowns stay together. The global solve's unknowns are the two
    /// coordinates of each node, so its ordering analyses a pattern a
    /// quarter the size (docs/performance.md).
    ///
    /// ```
    /// use afala_estimate::solve::sparse::SpdPattern;
    /// // Two 2 × 2 blocks: [[4, 1, 1, 0], [1, 3, 0, 1], [1, 0, 5, 0], [0, 1, 0, 6]].
    /// let entries = [(0, 0), (0, 1), (1, 1), (0, 2), (1, 3), (2, 2), (3, 3)];
    /// let values = [4.0, 1.0, 3.0, 1.0, 1.0, 5.0, 6.0];
    /// let factor = SpdPattern::new_blocked(4, 2, &entries)?.factor(&values)?;
    /// let mut x = vec![1.0, 0.0, 0.0, 0.0];
    /// factor.solve_in_place(&mut x);
    /// assert!((4.0 * x[0] + x[1] + x[2] - 1.0).abs() < 1e-12);
    /// assert!((x[0] + 5.0 * x[2]).abs() < 1e-12);
    /// assert!(SpdPattern::new_blocked(3, 2, &[]).is_err());
    /// # Ok::<(), afala_estimate::solve::sparse::SparseError>(())
    /// ```
    ///
    /// # Errors
    /// As [`SpdPattern::new`]; [`SparseError::Blocks`] when `block` is 0
    /// or does not divide `n`.
    pub fn new_blocked(
        n: usize,
        block: usize,
        entries: &[(usize, usize)],
    ) -> Result<Self, SparseError> {
        if block == 0 || !n.is_multiple_of(block) {
            return Err(SparseError::Blocks(n, block));
        }
        if let Some(&(r, c)) = entries.iter().find(|&&(r, c)| r > c || c >= n) {
            return Err(SparseError::BadEntry(r, c, n));
        }
        let blocks = n / block;
        // Every diagonal entry is present (the factor needs it).
        let (cp, ri) = compress(
            blocks,
            entries
                .iter()
                .map(|&(r, c)| (r / block, c / block))
                .chain((0..blocks).map(|k| (k, k))),
        );
        let nnz = ri.len();
        let mut block_perm = vec![0usize; blocks];
        let mut block_perm_inv = vec![0usize; blocks];
        {
            let sym = SymbolicSparseColMatRef::new_checked(blocks, blocks, &cp, None, &ri);
            let mut mem =
                MemBuffer::try_new(amd::order_scratch::<usize>(blocks, nnz)).map_err(faer_err)?;
            amd::order(
                &mut block_perm,
                &mut block_perm_inv,
                sym,
                amd::Control::default(),
                MemStack::new(&mut mem),
            )
            .map_err(faer_err)?;
        }
        let perm: Vec<usize> = (0..n)
            .map(|v| block * block_perm[v / block] + v % block)
            .collect();
        let perm_inv: Vec<usize> = (0..n)
            .map(|v| block * block_perm_inv[v / block] + v % block)
            .collect();
        let up = |r: usize, c: usize| {
            let (a, b) = (perm_inv[r], perm_inv[c]);
            (a.min(b), a.max(b))
        };
        let (col_ptr, row_idx) = compress(
            n,
            entries
                .iter()
                .map(|&(r, c)| up(r, c))
                .chain((0..n).map(|i| (i, i))),
        );
        let slot = entries
            .iter()
            .map(|&(r, c)| {
                let (a, b) = up(r, c);
                col_ptr[b] + row_idx[col_ptr[b]..col_ptr[b + 1]].partition_point(|&x| x < a)
            })
            .collect();
        let supernodal = faer::sparse::linalg::solvers::SymbolicLlt::try_new(
            SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx),
            faer::Side::Upper,
        )
        .map_err(faer_err)?;
        Ok(Self {
            n,
            perm_inv,
            perm,
            col_ptr,
            row_idx,
            slot,
            supernodal,
        })
    }

    /// Solves `A x = b` for `b` (in place) with the matrix of `values` (as
    /// in [`SpdPattern::factor`]) by faer's supernodal Cholesky factor.
    ///
    /// # Errors
    /// As [`SpdPattern::factor`] (a non-positive pivot, non-finite input or
    /// output).
    pub fn solve(&self, values: &[f64], b: &mut [f64]) -> Result<(), SparseError> {
        self.supernodal_factor(values)?.solve_in_place(b)
    }

    /// faer's supernodal Cholesky factor of the matrix of `values` (as in
    /// [`SpdPattern::factor`]), for many solves with one matrix.
    ///
    /// ```
    /// use afala_estimate::solve::sparse::SpdPattern;
    /// let pattern = SpdPattern::new(2, &[(0, 0), (0, 1), (1, 1)]).unwrap();
    /// let factor = pattern.supernodal_factor(&[4.0, 1.0, 3.0]).unwrap();
    /// let mut x = vec![1.0, 2.0];
    /// factor.solve_in_place(&mut x).unwrap();
    /// assert!((4.0 * x[0] + x[1] - 1.0).abs() < 1e-12);
    /// ```
    ///
    /// # Errors
    /// As [`SpdPattern::factor`].
    pub fn supernodal_factor(&self, values: &[f64]) -> Result<SupernodalFactor, SparseError> {
        if values.len() != self.slot.len() {
            return Err(SparseError::Length(values.len(), self.slot.len()));
        }
        if values.iter().any(|v| !v.is_finite()) {
            return Err(SparseError::NonFinite);
        }
        let n = self.n;
        let mut a = vec![0.0; self.row_idx.len()];
        for (&s, &v) in self.slot.iter().zip(values) {
            a[s] += v;
        }
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx);
        let mat = SparseColMatRef::new(sym, &a);
        let llt = faer::sparse::linalg::solvers::Llt::try_new_with_symbolic(
            self.supernodal.clone(),
            mat,
            faer::Side::Upper,
        )
        .map_err(|_| SparseError::NotPositiveDefinite(0))?;
        Ok(SupernodalFactor {
            perm: self.perm.clone(),
            llt,
        })
    }

    /// Entries of the upper triangle of the (permuted) matrix.
    pub fn len(&self) -> usize {
        self.row_idx.len()
    }

    /// True for a 0 × 0 matrix.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The simplicial analysis, made only when [`SpdPattern::factor`] needs
    /// it (its row indices would double the memory of a solve-only use).
    fn simplicial(&self) -> Result<simplicial::SymbolicSimplicialCholesky<usize>, SparseError> {
        let n = self.n;
        let nnz = self.row_idx.len();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx);
        let mut mem = MemBuffer::try_new(StackReq::any_of(&[
            simplicial::prefactorize_symbolic_cholesky_scratch::<usize>(n, nnz),
            simplicial::factorize_simplicial_symbolic_cholesky_scratch::<usize>(n),
        ]))
        .map_err(faer_err)?;
        let stack = MemStack::new(&mut mem);
        let mut etree = vec![0isize; n];
        let mut counts = vec![0usize; n];
        let tree = simplicial::prefactorize_symbolic_cholesky(&mut etree, &mut counts, sym, stack);
        simplicial::factorize_simplicial_symbolic_cholesky(sym, tree, &counts, stack)
            .map_err(faer_err)
    }

    /// Factors the matrix with `values[k]` at the `k`-th entry given to
    /// [`SpdPattern::new`] (diagonal entries not given are 0).
    ///
    /// # Errors
    /// [`SparseError::Length`], [`SparseError::NonFinite`], or
    /// [`SparseError::NotPositiveDefinite`] when a pivot is not positive or
    /// below `1e-13` of its diagonal entry (the matrix is then singular to
    /// working precision; a factor would give meaningless solutions).
    pub fn factor(&self, values: &[f64]) -> Result<SpdFactor, SparseError> {
        if values.len() != self.slot.len() {
            return Err(SparseError::Length(values.len(), self.slot.len()));
        }
        if values.iter().any(|v| !v.is_finite()) {
            return Err(SparseError::NonFinite);
        }
        let n = self.n;
        let symbolic = self.simplicial()?;
        let mut a = vec![0.0; self.row_idx.len()];
        for (&s, &v) in self.slot.iter().zip(values) {
            a[s] += v;
        }
        let diag: Vec<f64> = (0..n).map(|j| a[self.col_ptr[j + 1] - 1]).collect();
        let sym = SymbolicSparseColMatRef::new_checked(n, n, &self.col_ptr, None, &self.row_idx);
        let mat = SparseColMatRef::new(sym, &a);
        let mut lv = vec![0.0; symbolic.len_val()];
        let mut mem = MemBuffer::try_new(simplicial::factorize_simplicial_numeric_llt_scratch::<
            usize,
            f64,
        >(n))
        .map_err(faer_err)?;
        simplicial::factorize_simplicial_numeric_llt(
            &mut lv,
            mat,
            LltRegularization::default(),
            &symbolic,
            MemStack::new(&mut mem),
        )
        .map_err(|e| match e {
            faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index } => {
                SparseError::NotPositiveDefinite(index)
            }
        })?;
        // Sort each column (diagonal first) for the solves and lookups.
        let (lcp, lri) = (symbolic.col_ptr(), symbolic.row_idx());
        let mut row_idx = Vec::with_capacity(lri.len());
        let mut vals = Vec::with_capacity(lri.len());
        let mut col: Vec<(usize, f64)> = Vec::new();
        for j in 0..n {
            col.clear();
            col.extend((lcp[j]..lcp[j + 1]).map(|k| (lri[k], lv[k])));
            col.sort_unstable_by_key(|&(r, _)| r);
            let d = col.first().map(|&(r, v)| (r, v));
            match d {
                Some((r, v)) if r == j && v > 0.0 && v * v > 1e-13 * diag[j] => {}
                _ => return Err(SparseError::NotPositiveDefinite(j)),
            }
            for &(r, v) in &col {
                row_idx.push(r);
                vals.push(v);
            }
        }
        if vals.iter().any(|v| !v.is_finite()) {
            return Err(SparseError::NonFinite);
        }
        Ok(SpdFactor {
            n,
            perm: self.perm.clone(),
            perm_inv: self.perm_inv.clone(),
            col_ptr: lcp.to_vec(),
            row_idx,
            values: vals,
        })
    }
}

impl SpdFactor {
    /// Solves `A x = b` in place (`b` in the original numbering).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.n;
        let mut y: Vec<f64> = (0..n).map(|k| b[self.perm[k]]).collect();
        // L y' = y.
        for j in 0..n {
            let (s, e) = (self.col_ptr[j], self.col_ptr[j + 1]);
            let yj = y[j] / self.values[s];
            y[j] = yj;
            for k in s + 1..e {
                y[self.row_idx[k]] -= self.values[k] * yj;
            }
        }
        // Lᵀ x = y'.
        for j in (0..n).rev() {
            let (s, e) = (self.col_ptr[j], self.col_ptr[j + 1]);
            let mut acc = y[j];
            for k in s + 1..e {
                acc -= self.values[k] * y[self.row_idx[k]];
            }
            y[j] = acc / self.values[s];
        }
        for k in 0..n {
            b[self.perm[k]] = y[k];
        }
    }

    /// The entries of A⁻¹ on the pattern of L, by the Takahashi recurrence
    /// `Z = L⁻ᵀ L⁻¹`: for columns j from last to first,
    /// `Z_ij = −(1/L_jj) Σ_{k>j} L_kj Z_ik` (i > j in the pattern of column j)
    /// and `Z_jj = 1/L_jj² − (1/L_jj) Σ_{k>j} L_kj Z_kj`. The pattern of L is
    /// closed under this recurrence, so it is exact (no estimate): the cost is
    /// `Σ_j |L_:j|²` lookups.
    pub fn selected_inverse(&self) -> SelectedInverse<'_> {
        let n = self.n;
        let mut z = vec![0.0; self.values.len()];
        let mut rows: Vec<usize> = Vec::new();
        let mut lv: Vec<f64> = Vec::new();
        let mut zc: Vec<f64> = Vec::new();
        for j in (0..n).rev() {
            let (s, e) = (self.col_ptr[j], self.col_ptr[j + 1]);
            let ljj = self.values[s];
            rows.clear();
            rows.extend_from_slice(&self.row_idx[s + 1..e]);
            lv.clear();
            lv.extend_from_slice(&self.values[s + 1..e]);
            zc.clear();
            zc.resize(rows.len(), 0.0);
            // Z_ij for i in rows: Σ_k L_kj Z_{ik}, Z symmetric, stored in
            // column min(i, k) at row max(i, k).
            for (a, &i) in rows.iter().enumerate() {
                let mut acc = 0.0;
                for (b, &k) in rows.iter().enumerate() {
                    let (lo, hi) = if i < k { (i, k) } else { (k, i) };
                    acc += lv[b] * z[self.find(lo, hi)];
                }
                zc[a] = -acc / ljj;
            }
            let mut dsum = 0.0;
            for (a, &v) in lv.iter().enumerate() {
                dsum += v * zc[a];
            }
            z[s] = 1.0 / (ljj * ljj) - dsum / ljj;
            z[s + 1..e].copy_from_slice(&zc);
        }
        SelectedInverse { factor: self, z }
    }

    /// Position of L_{row, col} (row ≥ col in the pattern).
    fn find(&self, col: usize, row: usize) -> usize {
        let (s, e) = (self.col_ptr[col], self.col_ptr[col + 1]);
        // The pattern of L is closed under the recurrence: always found.
        s + self.row_idx[s..e].partition_point(|&r| r < row)
    }
}

impl SelectedInverse<'_> {
    /// (A⁻¹)_{ij} in the original numbering, when (i, j) is on the pattern
    /// of L after the ordering (always for i = j and for entries of A).
    pub fn get(&self, i: usize, j: usize) -> Option<f64> {
        let f = self.factor;
        if i >= f.n || j >= f.n {
            return None;
        }
        let (a, b) = (f.perm_inv[i], f.perm_inv[j]);
        let (col, row) = (a.min(b), a.max(b));
        let (s, e) = (f.col_ptr[col], f.col_ptr[col + 1]);
        let k = s + f.row_idx[s..e].partition_point(|&r| r < row);
        (k < e && f.row_idx[k] == row).then(|| self.z[k])
    }
}

/// Compressed columns of a set of (row, col) pairs, `col < n`: rows sorted
/// and deduplicated within each column. Bucketed by column first, so only
/// each column's few rows are sorted.
fn compress(n: usize, pairs: impl Iterator<Item = (usize, usize)>) -> (Vec<usize>, Vec<usize>) {
    let pairs: Vec<(usize, usize)> = pairs.collect();
    let mut col_ptr = vec![0usize; n + 1];
    for &(_, c) in &pairs {
        col_ptr[c + 1] += 1;
    }
    for c in 0..n {
        col_ptr[c + 1] += col_ptr[c];
    }
    let mut next = col_ptr.clone();
    let mut rows = vec![0usize; pairs.len()];
    for &(r, c) in &pairs {
        rows[next[c]] = r;
        next[c] += 1;
    }
    // Sort and deduplicate each column, compacting in place.
    let mut out = 0;
    let mut start = 0;
    for c in 0..n {
        let end = col_ptr[c + 1];
        rows[start..end].sort_unstable();
        let first = out;
        for k in start..end {
            if out == first || rows[out - 1] != rows[k] {
                rows[out] = rows[k];
                out += 1;
            }
        }
        start = end;
        col_ptr[c + 1] = out;
    }
    rows.truncate(out);
    (col_ptr, rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// A random sparse SPD matrix: a path plus random couplings, diagonally
    /// dominant.
    fn random_spd(n: usize, seed: u64) -> (Vec<(usize, usize)>, Vec<f64>, DMatrix<f64>) {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 33) as f64 / (1u64 << 31) as f64
        };
        let mut dense = DMatrix::zeros(n, n);
        let mut entries = Vec::new();
        let mut values = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                if j == i + 1 || next() < 0.15 {
                    let v = next() - 0.5;
                    entries.push((i, j));
                    values.push(v);
                    dense[(i, j)] += v;
                    dense[(j, i)] += v;
                }
            }
        }
        for i in 0..n {
            let d = 3.0 + next();
            entries.push((i, i));
            values.push(d);
            dense[(i, i)] += d;
        }
        (entries, values, dense)
    }

    #[test]
    fn solves_and_selected_inverse_match_dense() {
        for seed in 0..8 {
            let n = 5 + 4 * seed as usize;
            let (e, v, dense) = random_spd(n, seed);
            let f = SpdPattern::new(n, &e).unwrap().factor(&v).unwrap();
            let inv = dense.clone().try_inverse().unwrap();
            let z = f.selected_inverse();
            for i in 0..n {
                let zi = z.get(i, i).unwrap();
                assert!(
                    (zi - inv[(i, i)]).abs() <= 1e-12 * inv[(i, i)].abs(),
                    "{zi}"
                );
            }
            for &(i, j) in &e {
                assert!((z.get(i, j).unwrap() - inv[(i, j)]).abs() < 1e-12);
            }
            let b: Vec<f64> = (0..n).map(|k| k as f64 - 2.0).collect();
            let mut x2 = b.clone();
            SpdPattern::new(n, &e).unwrap().solve(&v, &mut x2).unwrap();
            let mut x = b.clone();
            f.solve_in_place(&mut x);
            for (p, q) in x.iter().zip(&x2) {
                assert!((p - q).abs() < 1e-10, "{p} {q}");
            }
            // The same matrix ordered by blocks: n = 5 + 4·seed is odd, so
            // blocks of 1, and of 3 or 5 where they divide it.
            for block in [1, 3, 5].into_iter().filter(|&k| n.is_multiple_of(k)) {
                let mut x3 = b.clone();
                let blocked = SpdPattern::new_blocked(n, block, &e).unwrap();
                blocked.solve(&v, &mut x3).unwrap();
                let fb = blocked.factor(&v).unwrap();
                let zb = fb.selected_inverse();
                for (p, q) in x.iter().zip(&x3) {
                    assert!((p - q).abs() < 1e-10, "block {block}: {p} {q}");
                }
                for &(i, j) in &e {
                    assert!((zb.get(i, j).unwrap() - inv[(i, j)]).abs() < 1e-12);
                }
            }
            let r = &dense * nalgebra::DVector::from_vec(x) - nalgebra::DVector::from_vec(b);
            assert!(r.norm() < 1e-10);
        }
    }

    #[test]
    fn singular_and_bad_input_are_errors() {
        assert_eq!(
            SpdPattern::new_blocked(4, 3, &[]).unwrap_err(),
            SparseError::Blocks(4, 3)
        );
        assert!(SpdPattern::new_blocked(4, 0, &[]).is_err());
        // [[1, 1], [1, 1]] is singular.
        let p = SpdPattern::new(2, &[(0, 0), (0, 1), (1, 1)]).unwrap();
        assert!(matches!(
            p.factor(&[1.0, 1.0, 1.0]),
            Err(SparseError::NotPositiveDefinite(_))
        ));
        assert!(matches!(
            p.factor(&[1.0, f64::NAN, 1.0]),
            Err(SparseError::NonFinite)
        ));
        assert!(matches!(p.factor(&[1.0]), Err(SparseError::Length(1, 3))));
        assert!(SpdPattern::new(2, &[(1, 0)]).is_err());
        assert!(SpdPattern::new(2, &[(0, 2)]).is_err());
    }
}

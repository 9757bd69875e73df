//! The system matrix in its fill-reducing order, so that faer factorises and solves it with
//! the identity ordering.
//!
//! With a permutation in its symbolic factorisation, faer copies the matrix into the
//! permuted order at every numeric factorisation (`permute_self_adjoint_to_unsorted`: a
//! scattered copy of every entry into a new compressed column structure) and the right-hand
//! side into and out of that order at every solve. Here the lower triangle of `P K Pᵀ` and the
//! place of every entry of the pattern in it are found once per pattern; the values are
//! scattered there while they are rounded to single precision (a pass that is needed anyway),
//! and a right-hand side is permuted while it is rounded.

use crate::assembly::bucket::bucket;
use crate::assembly::Pattern;
use faer::sparse::{SymbolicSparseColMat, SymbolicSparseColMatRef};

/// The permuted pattern of a lower-triangle matrix.
#[derive(Debug, Clone)]
pub struct PermutedPattern {
    /// `fwd[new] = old`.
    fwd: Vec<usize>,
    /// `inv[old] = new`.
    inv: Vec<usize>,
    /// The lower triangle of `P K Pᵀ`, rows sorted within each column.
    pub lower: SymbolicSparseColMat<usize>,
    /// Its upper triangle (faer's symbolic analysis without ordering reads the upper
    /// triangle).
    pub upper: SymbolicSparseColMat<usize>,
    /// `position[k]`: the place in `lower`'s values of the `k`-th value of the pattern.
    position: Vec<usize>,
}

/// `(row, column)` in the lower triangle of `P A Pᵀ` of every stored entry of the
/// lower-triangle pattern `a`, column by column, with `inv[old] = new`.
pub fn permuted_entries(
    a: SymbolicSparseColMatRef<'_, usize>,
    inv: &[usize],
) -> Vec<(usize, usize)> {
    (0..a.ncols())
        .flat_map(|c| {
            a.row_idx_of_col_raw(c).iter().map(move |&r| {
                let (i, j) = (inv[r], inv[c]);
                (i.max(j), i.min(j))
            })
        })
        .collect()
}

impl PermutedPattern {
    /// The pattern permuted by `(fwd, inv)` (`fwd[new] = old`, `inv[old] = new`).
    pub fn new(pattern: &Pattern, fwd: Vec<usize>, inv: Vec<usize>) -> Self {
        let n = pattern.n;
        // (row, column) of every value in the permuted lower triangle
        let structure = SymbolicSparseColMatRef::new_unsorted_checked(
            n,
            n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        );
        let at = permuted_entries(structure, &inv);
        let (_, by_row) = bucket(n, at.len(), |k| at[k].0, |k| k);
        // by column in row order: the rows of every column sorted
        let (lower_ptr, by_col) = bucket(n, by_row.len(), |p| at[by_row[p]].1, |p| by_row[p]);
        let mut position = vec![0usize; at.len()];
        for (p, &k) in by_col.iter().enumerate() {
            position[k] = p;
        }
        let lower_rows = by_col.iter().map(|&k| at[k].0).collect();
        // the upper triangle by the lower one's rows, in column order: rows sorted
        let (upper_ptr, by_upper) = bucket(n, by_col.len(), |p| at[by_col[p]].0, |p| by_col[p]);
        let upper_rows = by_upper.iter().map(|&k| at[k].1).collect();
        let lower = SymbolicSparseColMat::new_checked(n, n, lower_ptr, None, lower_rows);
        let upper = SymbolicSparseColMat::new_checked(n, n, upper_ptr, None, upper_rows);
        Self {
            fwd,
            inv,
            lower,
            upper,
            position,
        }
    }

    /// The pattern's `values` in the permuted order, converted by `f`, into `out`.
    pub fn values<T: Copy + Default>(
        &self,
        values: &[f64],
        out: &mut Vec<T>,
        f: impl Fn(f64) -> T,
    ) {
        out.clear();
        out.resize(values.len(), T::default());
        for (&p, &v) in self.position.iter().zip(values) {
            out[p] = f(v);
        }
    }

    /// `out[new] = f(x[old])`: a vector in the permuted order.
    pub fn forward<T>(&self, x: &[f64], out: &mut Vec<T>, f: impl Fn(f64) -> T) {
        out.clear();
        out.extend(self.fwd.iter().map(|&old| f(x[old])));
    }

    /// `x[old] = f(y[new])`: a vector back in the original order.
    pub fn back<T: Copy>(&self, y: &[T], x: &mut [f64], f: impl Fn(T) -> f64) {
        for (xi, &new) in x.iter_mut().zip(&self.inv) {
            *xi = f(y[new]);
        }
    }
}

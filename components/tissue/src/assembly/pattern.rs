//! Lower-triangle compressed sparse column pattern of the system matrix.

use super::bucket::bucket;

/// CSC pattern of the lower triangle (row ≥ column), rows sorted within each column.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pattern {
    /// Matrix dimension.
    pub n: usize,
    /// Column pointers (length n + 1).
    pub col_ptr: Vec<usize>,
    /// Row indices.
    pub row_idx: Vec<usize>,
}

impl Pattern {
    /// Builds the pattern from (row, col) pairs with row ≥ col, plus the whole diagonal (so
    /// that every column exists); returns it and, for each pair, its position in the value
    /// array.
    ///
    /// The pairs are bucketed by column (counting sort); within a column the distinct rows
    /// are found with a marker array, sorted (a few dozen per column), and every pair gets
    /// its position by a look-up, so the cost is linear in the number of pairs.
    pub fn from_pairs(n: usize, pairs: &[(usize, usize)]) -> (Self, Vec<usize>) {
        assert!(
            pairs.len() < u32::MAX as usize && n < u32::MAX as usize,
            "pattern too large"
        );
        // (row, pair index) bucketed by column, as u32 (sequential reads of `pairs`).
        let (bucket_ptr, bucketed) = bucket(
            n,
            pairs.len(),
            |i| pairs[i].1,
            |i| (pairs[i].0 as u32, i as u32),
        );
        // `seen[r] == c + 1` marks row r as met in column c; `slot[r]` is then its position.
        let mut seen = vec![0usize; n];
        let mut slot = vec![0usize; n];
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::new();
        let mut position = vec![0usize; pairs.len()];
        for c in 0..n {
            let start = row_idx.len();
            seen[c] = c + 1;
            row_idx.push(c);
            let run = bucket_ptr[c]..bucket_ptr[c + 1];
            for &(r, _) in &bucketed[run.clone()] {
                let r = r as usize;
                if seen[r] != c + 1 {
                    seen[r] = c + 1;
                    row_idx.push(r);
                }
            }
            row_idx[start..].sort_unstable();
            for (k, &r) in row_idx[start..].iter().enumerate() {
                slot[r] = start + k;
            }
            for &(r, i) in &bucketed[run] {
                position[i as usize] = slot[r as usize];
            }
            col_ptr[c + 1] = row_idx.len();
        }
        (
            Self {
                n,
                col_ptr,
                row_idx,
            },
            position,
        )
    }

    /// Position of entry (row, col) (row ≥ col) in the value array.
    pub fn find(&self, row: usize, col: usize) -> Option<usize> {
        let start = self.col_ptr[col];
        let end = self.col_ptr[col + 1];
        self.row_idx[start..end]
            .binary_search(&row)
            .ok()
            .map(|k| start + k)
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }
}

impl Pattern {
    /// Builds the pattern of dense cliques (each a list of equations coupled to each other,
    /// e.g. those of one element: `clique_eqs[clique_ptr[k]..clique_ptr[k + 1]]`) plus single
    /// (row, col) pairs with row ≥ col, plus the whole diagonal.
    ///
    /// Column by column, the rows are gathered from the cliques that contain the column (an
    /// equation-to-clique incidence list) with a marker array, so no pair list of the cliques'
    /// m² entries is ever formed.
    pub fn from_cliques(
        n: usize,
        clique_ptr: &[usize],
        clique_eqs: &[usize],
        pairs: &[(usize, usize)],
    ) -> Self {
        let cliques = clique_ptr.len().saturating_sub(1);
        let incidence = Incidence::new(
            n,
            (0..cliques).flat_map(|k| {
                clique_eqs[clique_ptr[k]..clique_ptr[k + 1]]
                    .iter()
                    .map(move |&e| (e, k))
            }),
        );
        let extra = Incidence::new(n, pairs.iter().map(|&(r, c)| (c, r)));
        let mut seen = vec![usize::MAX; n];
        let mut col_ptr = vec![0usize; n + 1];
        let mut row_idx = Vec::new();
        for c in 0..n {
            let start = row_idx.len();
            seen[c] = c;
            row_idx.push(c);
            let mut add = |r: usize| {
                if r > c && seen[r] != c {
                    seen[r] = c;
                    row_idx.push(r);
                }
            };
            for &k in incidence.of(c) {
                for &r in &clique_eqs[clique_ptr[k]..clique_ptr[k + 1]] {
                    add(r);
                }
            }
            for &r in extra.of(c) {
                add(r);
            }
            row_idx[start..].sort_unstable();
            col_ptr[c + 1] = row_idx.len();
        }
        Self {
            n,
            col_ptr,
            row_idx,
        }
    }
}

/// For each of `n` keys, the values paired with it (compressed rows, counting sort).
struct Incidence {
    ptr: Vec<usize>,
    values: Vec<usize>,
}

impl Incidence {
    fn new(n: usize, items: impl Iterator<Item = (usize, usize)> + Clone) -> Self {
        let mut ptr = vec![0usize; n + 1];
        for (key, _) in items.clone() {
            ptr[key + 1] += 1;
        }
        for k in 0..n {
            ptr[k + 1] += ptr[k];
        }
        let mut fill = ptr.clone();
        let mut values = vec![0usize; ptr[n]];
        for (key, v) in items {
            values[fill[key]] = v;
            fill[key] += 1;
        }
        Self { ptr, values }
    }

    fn of(&self, key: usize) -> &[usize] {
        &self.values[self.ptr[key]..self.ptr[key + 1]]
    }
}

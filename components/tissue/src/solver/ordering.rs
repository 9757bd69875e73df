//! Fill-reducing orderings of the symmetric system matrix for the LDLᵀ factorisation.
//!
//! Both orderings first set the *dense* equations apart (an equation with more than
//! [`DENSE_FACTOR`] times the median number of couplings: the rigid-body translations, coupled
//! to every node next to an endplate, and the cavity pressures, coupled to every node of the
//! nucleus wall) and number them last, so that they form one small dense block at the end of
//! the factor instead of steering the ordering of the rest. The remaining graph is compressed
//! to supervariables (consecutive equations with the same couplings: the three displacement
//! components of a node) and ordered by
//! - [`OrderingKind::Amd`]: faer's approximate minimum degree, or
//! - [`OrderingKind::NestedDissection`]: nested dissection by level structures (George and
//!   Liu, *Computer Solution of Large Sparse Positive Definite Systems*, 1981, ch. 8): per
//!   connected component (the four discs are coupled only through the body translations) a
//!   breadth-first level structure from a pseudo-peripheral vertex, whose middle level is the
//!   separator (numbered after both halves); each annulus ring is cut into sectors this way.
//!   Parts of at most [`LEAF`] supervariables are ordered by approximate minimum degree.
//!   Which level separates is a choice: the middle one by count, or the smallest one that
//!   leaves at least a fraction `b` of the part on either side. The dissection is run for
//!   every choice of [`SEPARATOR_BALANCES`] and the ordering with the fewest factorisation
//!   flops `Σ c_j²` (column counts of L from the elimination tree) is kept: on a lumbar
//!   level's tangent (9 412 equations) the middle level gives 0.985 G, the best of the
//!   others 0.689 G (nnz(L) 3.38 M → 2.72 M); a thin cross-section of the ring separates
//!   better than the middle of the breadth-first order.
//!
//! The result depends on the pattern only (deterministic, no threads).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::amd;
use faer::sparse::linalg::cholesky::simplicial::{
    prefactorize_symbolic_cholesky, prefactorize_symbolic_cholesky_scratch,
};
use faer::sparse::SymbolicSparseColMatRef;

use super::permuted::permuted_entries;
use crate::assembly::bucket::bucket;

/// Equations with more couplings than this factor times the median are numbered last.
pub const DENSE_FACTOR: usize = 4;

/// Nested dissection stops at parts of at most this many supervariables.
pub const LEAF: usize = 16;

/// The separator choices of the nested dissection tried (see the module documentation):
/// `None` the middle level by count, `Some(b)` the smallest level with at least the fraction
/// `b` of the part on either side (ties: the one nearest the middle).
pub const SEPARATOR_BALANCES: [Option<f64>; 4] = [None, Some(0.05), Some(0.08), Some(0.12)];

/// Which fill-reducing ordering.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OrderingKind {
    /// Approximate minimum degree of the sparse part, dense equations last.
    Amd,
    /// Nested dissection of the sparse part, dense equations last.
    NestedDissection,
}

/// Symmetric adjacency (no self loops), compressed rows.
struct Graph {
    ptr: Vec<usize>,
    adj: Vec<usize>,
}

impl Graph {
    fn len(&self) -> usize {
        self.ptr.len() - 1
    }

    fn of(&self, v: usize) -> &[usize] {
        &self.adj[self.ptr[v]..self.ptr[v + 1]]
    }

    /// The full symmetric graph of a lower (or upper) triangle pattern.
    fn from_triangle(a: SymbolicSparseColMatRef<'_, usize>) -> Self {
        let n = a.ncols();
        let mut count = vec![0usize; n + 1];
        for c in 0..n {
            for &r in a.row_idx_of_col_raw(c) {
                if r != c {
                    count[r + 1] += 1;
                    count[c + 1] += 1;
                }
            }
        }
        for v in 0..n {
            count[v + 1] += count[v];
        }
        let mut fill = count.clone();
        let mut adj = vec![0usize; count[n]];
        for c in 0..n {
            for &r in a.row_idx_of_col_raw(c) {
                if r != c {
                    adj[fill[r]] = c;
                    fill[r] += 1;
                    adj[fill[c]] = r;
                    fill[c] += 1;
                }
            }
        }
        let mut g = Self { ptr: count, adj };
        for v in 0..n {
            let range = g.ptr[v]..g.ptr[v + 1];
            g.adj[range].sort_unstable();
        }
        g
    }

    /// The subgraph of the vertices with `keep[v] = Some(new index)`, merged per new index.
    fn quotient(&self, map: &[Option<usize>], m: usize) -> Self {
        let mut lists: Vec<Vec<usize>> = vec![Vec::new(); m];
        for v in 0..self.len() {
            let Some(a) = map[v] else { continue };
            lists[a].extend(
                self.of(v)
                    .iter()
                    .filter_map(|&w| map[w])
                    .filter(|&b| b != a),
            );
        }
        let mut ptr = vec![0usize; m + 1];
        let mut adj = Vec::new();
        for (a, list) in lists.iter_mut().enumerate() {
            list.sort_unstable();
            list.dedup();
            adj.extend_from_slice(list);
            ptr[a + 1] = adj.len();
        }
        Self { ptr, adj }
    }
}

/// Fill-reducing permutation of the symmetric matrix with lower-triangle pattern `a`:
/// `(fwd, inv)` with `fwd[new] = old` and `inv[old] = new` (faer's convention).
pub fn fill_ordering(
    a: SymbolicSparseColMatRef<'_, usize>,
    kind: OrderingKind,
) -> (Vec<usize>, Vec<usize>) {
    let n = a.ncols();
    let g = Graph::from_triangle(a);
    let mut degrees: Vec<usize> = (0..n).map(|v| g.of(v).len()).collect();
    degrees.sort_unstable();
    let limit = DENSE_FACTOR * degrees.get(n / 2).copied().unwrap_or(0).max(1);
    let dense: Vec<bool> = (0..n).map(|v| g.of(v).len() > limit).collect();
    // Supervariables: runs of consecutive sparse equations with the same closed neighbourhood.
    let mut map = vec![None; n];
    let mut members: Vec<Vec<usize>> = Vec::new();
    for v in 0..n {
        if dense[v] {
            continue;
        }
        let same = v > 0 && !dense[v - 1] && closed_equal(&g, v - 1, v);
        if !same {
            members.push(Vec::new());
        }
        map[v] = Some(members.len() - 1);
        members.last_mut().expect("a supervariable").push(v);
    }
    let q = g.quotient(&map, members.len());
    let order = match kind {
        OrderingKind::Amd => amd_order(&q, &(0..q.len()).collect::<Vec<_>>()),
        OrderingKind::NestedDissection => {
            let mut best: Option<(f64, Permutation)> = None;
            for balance in SEPARATOR_BALANCES {
                let mut work = Work {
                    mark: vec![0; q.len()],
                    level: vec![0; q.len()],
                    stamp: 0,
                    balance,
                };
                let mut out = Vec::with_capacity(q.len());
                dissect(&q, (0..q.len()).collect(), &mut work, &mut out);
                let perm = permutation(&out, &members, &dense);
                let flops = factor_flops(a, &perm.1);
                if best.as_ref().is_none_or(|(f, _)| flops < *f) {
                    best = Some((flops, perm));
                }
            }
            return best.expect("a separator choice").1;
        }
    };
    permutation(&order, &members, &dense)
}

/// `(fwd, inv)`: `fwd[new] = old`, `inv[old] = new`.
type Permutation = (Vec<usize>, Vec<usize>);

/// The permutation of the supervariables in `order`, then the dense equations.
fn permutation(order: &[usize], members: &[Vec<usize>], dense: &[bool]) -> Permutation {
    let n = dense.len();
    let mut fwd: Vec<usize> = order
        .iter()
        .flat_map(|&s| members[s].iter().copied())
        .collect();
    fwd.extend((0..n).filter(|&v| dense[v]));
    let mut inv = vec![0; n];
    for (new, &old) in fwd.iter().enumerate() {
        inv[old] = new;
    }
    (fwd, inv)
}

/// Factorisation flops `Σ c_j²` over the column counts `c_j` of L (diagonal included) of the
/// lower-triangle pattern `a` permuted by `inv` (`inv[old] = new`), from the elimination
/// tree (no pattern of L is formed).
pub fn factor_flops(a: SymbolicSparseColMatRef<'_, usize>, inv: &[usize]) -> f64 {
    let n = a.ncols();
    // the permuted upper triangle by columns (the lower one's rows), rows unsorted
    let at = permuted_entries(a, inv);
    let (ptr, rows) = bucket(n, at.len(), |k| at[k].0, |k| at[k].1);
    let upper = SymbolicSparseColMatRef::new_unsorted_checked(n, n, &ptr, None, &rows);
    let mut etree = vec![0isize; n];
    let mut counts = vec![0usize; n];
    let mut mem = MemBuffer::new(prefactorize_symbolic_cholesky_scratch::<usize>(
        n,
        rows.len(),
    ));
    prefactorize_symbolic_cholesky(&mut etree, &mut counts, upper, MemStack::new(&mut mem));
    counts.iter().map(|&c| (c as f64).powi(2)).sum()
}

/// Whether `u` and `v` (adjacent or not) have the same neighbours apart from each other.
fn closed_equal(g: &Graph, u: usize, v: usize) -> bool {
    let (a, b) = (g.of(u), g.of(v));
    a.len() == b.len()
        && a.binary_search(&v).is_ok()
        && a.iter()
            .filter(|&&w| w != v)
            .eq(b.iter().filter(|&&w| w != u))
}

/// Approximate minimum degree of the subgraph on `verts` (returned in elimination order).
fn amd_order(g: &Graph, verts: &[usize]) -> Vec<usize> {
    let m = verts.len();
    if m <= 2 {
        return verts.to_vec();
    }
    let mut local = std::collections::BTreeMap::new();
    for (i, &v) in verts.iter().enumerate() {
        local.insert(v, i);
    }
    let mut col_ptr = vec![0usize; m + 1];
    let mut row_idx = Vec::new();
    for (i, &v) in verts.iter().enumerate() {
        let start = row_idx.len();
        row_idx.push(i);
        row_idx.extend(g.of(v).iter().filter_map(|w| local.get(w).copied()));
        row_idx[start..].sort_unstable();
        col_ptr[i + 1] = row_idx.len();
    }
    let pattern = SymbolicSparseColMatRef::new_checked(m, m, &col_ptr, None, &row_idx);
    let (mut perm, mut perm_inv) = (vec![0usize; m], vec![0usize; m]);
    let mut mem = MemBuffer::new(amd::order_scratch::<usize>(m, row_idx.len()));
    match amd::order(
        &mut perm,
        &mut perm_inv,
        pattern,
        amd::Control::default(),
        MemStack::new(&mut mem),
    ) {
        Ok(_) => perm.iter().map(|&i| verts[i]).collect(),
        Err(_) => verts.to_vec(),
    }
}

/// Marker arrays of the dissection.
struct Work {
    mark: Vec<usize>,
    level: Vec<usize>,
    stamp: usize,
    /// The separator choice (an entry of [`SEPARATOR_BALANCES`]).
    balance: Option<f64>,
}

impl Work {
    /// Breadth-first level structure of the vertices marked with the current stamp reachable
    /// from `root`: the vertices level by level and the start of each level.
    fn levels(&mut self, g: &Graph, root: usize) -> (Vec<usize>, Vec<usize>) {
        let stamp = self.stamp;
        let mut order = vec![root];
        let mut starts = vec![0];
        self.level[root] = stamp;
        let mut head = 0;
        while head < order.len() {
            let end = order.len();
            starts.push(end);
            for i in head..end {
                for &w in g.of(order[i]) {
                    if self.mark[w] == stamp && self.level[w] != stamp {
                        self.level[w] = stamp;
                        order.push(w);
                    }
                }
            }
            head = end;
        }
        starts.pop();
        // Clear the visited marks for the next structure in this part.
        for &v in &order {
            self.level[v] = 0;
        }
        (order, starts)
    }
}

/// Nested dissection of the part `verts`, appended to `out` in elimination order.
fn dissect(g: &Graph, verts: Vec<usize>, work: &mut Work, out: &mut Vec<usize>) {
    if verts.len() <= LEAF {
        out.extend(amd_order(g, &verts));
        return;
    }
    work.stamp += 1;
    for &v in &verts {
        work.mark[v] = work.stamp;
    }
    // Pseudo-peripheral root: restart from a vertex of smallest degree in the last level
    // while the eccentricity grows.
    let (mut order, mut starts) = work.levels(g, verts[0]);
    for _ in 0..8 {
        let last = &order[*starts.last().expect("a level")..];
        let candidate = *last
            .iter()
            .min_by_key(|&&v| (g.of(v).len(), v))
            .expect("a vertex");
        let (o, s) = work.levels(g, candidate);
        if s.len() <= starts.len() {
            break;
        }
        (order, starts) = (o, s);
    }
    if order.len() < verts.len() {
        // More than one component: no separator needed.
        let reached: std::collections::BTreeSet<usize> = order.iter().copied().collect();
        let rest: Vec<usize> = verts.into_iter().filter(|v| !reached.contains(v)).collect();
        dissect(g, order, work, out);
        dissect(g, rest, work, out);
        return;
    }
    let h = starts.len();
    if h < 3 {
        out.extend(amd_order(g, &verts));
        return;
    }
    // Middle level by count, strictly inside the structure, or the smallest level with the
    // balance's share on either side.
    let total = order.len();
    let size = |k: usize| starts.get(k + 1).copied().unwrap_or(total) - starts[k];
    let middle = (1..h - 1)
        .find(|&k| starts[k + 1] > total / 2)
        .unwrap_or(h - 2);
    let k = work.balance.map_or(middle, |b| {
        let least = (b * total as f64).ceil() as usize;
        (1..h - 1)
            .filter(|&k| starts[k] >= least && total - starts[k] - size(k) >= least)
            .min_by_key(|&k| (size(k), k.abs_diff(middle)))
            .unwrap_or(middle)
    });
    let (a, rest) = order.split_at(starts[k]);
    let (sep, b) = rest.split_at(size(k));
    // Separator vertices without a neighbour in the far half go to the near half.
    work.stamp += 1;
    for &v in b {
        work.mark[v] = work.stamp;
    }
    let stamp = work.stamp;
    let (thin, moved): (Vec<usize>, Vec<usize>) = sep
        .iter()
        .partition(|&&v| g.of(v).iter().any(|&w| work.mark[w] == stamp));
    let mut a = a.to_vec();
    a.extend(moved);
    let b = b.to_vec();
    dissect(g, a, work, out);
    dissect(g, b, work, out);
    out.extend(thin);
}

//! Sparse symmetric LDLᵀ solves with faer, with a nested-dissection fill-reducing ordering
//! ([`super::ordering`]) and the symbolic factorisation kept as long as the pattern is
//! unchanged; the factor values and the workspace are kept too (no allocation per iteration).
//!
//! The solves with the kept factor (modified Newton) can sweep a single-precision copy of it
//! ([`KeptPrecision::Single`], the default): half the memory traffic of the two triangular
//! sweeps, which are memory-bound, for a relative solution error of about 1e-7 on the lumbar
//! tangent, far below the error of the kept factor itself as an approximation of the current
//! tangent (one modified Newton iteration contracts the residual by 0.1–0.15). The
//! factorisation and the solve right after it stay in double precision.
//!
//! LDLᵀ (not LLᵀ) because the bordered cavity system `[K, −g; −gᵀ, −V/K_f]` is symmetric
//! quasi-definite, not positive definite. For the positive definite systems without cavity,
//! faer's supernodal LLᵀ is no faster (46 ms against 45 ms for the disc benchmark tangent,
//! 3.2 M entries in L), so one factorisation serves both. Should the unpivoted LDLᵀ meet a
//! zero pivot (e.g. a DOF whose only stiffness comes through the cavity border), the system
//! is solved again with faer's sparse LU with partial pivoting.

use super::ordering::{fill_ordering, OrderingKind};
use super::SolveError;
use crate::assembly::Pattern;
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::linalg::solvers::Solve;
use faer::perm::PermRef;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, LdltRef, SymbolicCholesky, SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::{SparseColMat, SparseColMatRef, SymbolicSparseColMatRef, Triplet};
use faer::{Conj, MatMut, Par, Side};

/// Precision of the triangular sweeps with the kept factor ([`LinearSolver::solve_kept`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum KeptPrecision {
    /// The double-precision factor.
    Double,
    /// A single-precision copy of the factor (made at the first kept solve after a
    /// factorisation); the right-hand side is rounded to single precision and the solution
    /// returned in double.
    #[default]
    Single,
}

/// Factorises and solves `K x = b` for the lower-triangle pattern of the assembler.
#[derive(Default)]
pub struct LinearSolver {
    symbolic: Option<(Pattern, SymbolicCholesky<usize>)>,
    l_values: Vec<f64>,
    /// Single-precision copy of `l_values` (valid when `single_valid`).
    l_single: Vec<f32>,
    /// Single-precision right-hand side of the kept solves.
    rhs_single: Vec<f32>,
    single_valid: bool,
    workspace: Option<MemBuffer>,
    /// Precision of the solves with the kept factor.
    pub kept_precision: KeptPrecision,
    /// Numeric factorisations done.
    pub numeric_count: usize,
    /// Symbolic factorisations done.
    pub symbolic_count: usize,
    /// Solves that fell back to LU.
    pub lu_fallbacks: usize,
    /// Whether `l_values` hold the LDLᵀ factor of the last factorised matrix (for
    /// [`LinearSolver::solve_kept`]).
    factor_valid: bool,
}

impl std::fmt::Debug for LinearSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LinearSolver")
            .field("numeric_count", &self.numeric_count)
            .field("symbolic_count", &self.symbolic_count)
            .finish()
    }
}

impl LinearSolver {
    /// A solver without symbolic factorisation.
    pub fn new() -> Self {
        Self::default()
    }

    /// Solves in place: `rhs` becomes the solution. Reuses the symbolic factorisation when
    /// `pattern` equals the previous one.
    pub fn solve(
        &mut self,
        pattern: &Pattern,
        values: &[f64],
        rhs: &mut [f64],
    ) -> Result<(), SolveError> {
        let original = rhs.to_vec();
        match self.solve_ldlt(pattern, values, rhs) {
            Ok(()) => Ok(()),
            Err(ldlt) => {
                rhs.copy_from_slice(&original);
                self.lu_fallbacks += 1;
                let detail = match ldlt {
                    SolveError::Factorization(m) => m,
                    other => other.to_string(),
                };
                solve_lu(pattern, values, rhs)
                    .map_err(|lu| SolveError::Factorization(format!("{detail}; LU fallback: {lu}")))
            }
        }
    }

    /// Whether a factor is kept from the last successful LDLᵀ factorisation.
    pub fn has_factor(&self) -> bool {
        self.factor_valid
    }

    /// Number of negative entries of `D` in the kept factor `K = L D Lᵀ` (by Sylvester's law
    /// of inertia, the number of negative eigenvalues of `K`): the number of cavities when
    /// the stiffness block is positive definite (the bordered system is then quasi-definite).
    pub fn negative_pivots(&self) -> Option<usize> {
        let (true, Some((_, symbolic))) = (self.factor_valid, &self.symbolic) else {
            return None;
        };
        Some(negative_pivots(symbolic, &self.l_values))
    }

    /// Forgets the kept factor (the next solve factorises).
    pub fn forget_factor(&mut self) {
        self.factor_valid = false;
    }

    /// Solves in place with the kept factor of the last factorised matrix (a modified Newton
    /// step: no assembly of the current tangent, no factorisation, two triangular solves).
    pub fn solve_kept(&mut self, rhs: &mut [f64]) -> Result<(), SolveError> {
        let (true, Some((pattern, symbolic)), Some(mem)) =
            (self.factor_valid, &self.symbolic, self.workspace.as_mut())
        else {
            return Err(SolveError::Factorization("no kept factorisation".into()));
        };
        if rhs.len() != pattern.n {
            return Err(SolveError::Factorization(format!(
                "kept factorisation has {} equations, the system {}",
                pattern.n,
                rhs.len()
            )));
        }
        let n = pattern.n;
        match self.kept_precision {
            KeptPrecision::Double => {
                let ldlt = LdltRef::new(symbolic, &self.l_values);
                let rhs_mat = MatMut::from_column_major_slice_mut(rhs, n, 1);
                ldlt.solve_in_place_with_conj(Conj::No, rhs_mat, Par::Seq, MemStack::new(mem));
            }
            KeptPrecision::Single => {
                if !self.single_valid {
                    self.l_single.clear();
                    self.l_single
                        .extend(self.l_values.iter().map(|&v| v as f32));
                    self.single_valid = true;
                }
                self.rhs_single.clear();
                self.rhs_single.extend(rhs.iter().map(|&v| v as f32));
                let ldlt = LdltRef::new(symbolic, &self.l_single);
                let rhs_mat = MatMut::from_column_major_slice_mut(&mut self.rhs_single, n, 1);
                ldlt.solve_in_place_with_conj(Conj::No, rhs_mat, Par::Seq, MemStack::new(mem));
                for (x, &y) in rhs.iter_mut().zip(&self.rhs_single) {
                    *x = f64::from(y);
                }
            }
        }
        if rhs.iter().any(|v| !v.is_finite()) {
            return Err(SolveError::Factorization(
                "solution with the kept factorisation is not finite".into(),
            ));
        }
        Ok(())
    }

    /// Symbolic factorisation (when the pattern changed) and workspace.
    fn prepare(&mut self, pattern: &Pattern) -> Result<(), SolveError> {
        let reuse = matches!(&self.symbolic, Some((p, _)) if p == pattern);
        if reuse {
            return Ok(());
        }
        let n = pattern.n;
        let structure =
            SymbolicSparseColMatRef::new_checked(n, n, &pattern.col_ptr, None, &pattern.row_idx);
        let (fwd, inv) = fill_ordering(structure, OrderingKind::NestedDissection);
        let perm = PermRef::new_checked(&fwd, &inv, n);
        let symbolic = factorize_symbolic_cholesky(
            structure,
            Side::Lower,
            SymmetricOrdering::Custom(perm),
            Default::default(),
        )
        .map_err(|e| SolveError::Factorization(format!("symbolic: {e:?}")))?;
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
            symbolic.solve_in_place_scratch::<f32>(1, Par::Seq),
        ]);
        self.workspace = Some(
            MemBuffer::try_new(req)
                .map_err(|e| SolveError::Factorization(format!("workspace: {e:?}")))?,
        );
        self.l_values = vec![0.0; symbolic.len_val()];
        self.symbolic = Some((pattern.clone(), symbolic));
        self.factor_valid = false;
        self.single_valid = false;
        self.symbolic_count += 1;
        Ok(())
    }

    fn solve_ldlt(
        &mut self,
        pattern: &Pattern,
        values: &[f64],
        rhs: &mut [f64],
    ) -> Result<(), SolveError> {
        self.prepare(pattern)?;
        let n = pattern.n;
        let structure =
            SymbolicSparseColMatRef::new_checked(n, n, &pattern.col_ptr, None, &pattern.row_idx);
        let (Some((_, symbolic)), Some(mem)) = (&self.symbolic, self.workspace.as_mut()) else {
            return Err(SolveError::Factorization(
                "no symbolic factorisation".into(),
            ));
        };
        let matrix = SparseColMatRef::new(structure, values);
        let rhs_mat = MatMut::from_column_major_slice_mut(rhs, n, 1);
        self.factor_valid = false;
        self.single_valid = false;
        symbolic
            .factorize_numeric_ldlt(
                &mut self.l_values,
                matrix,
                Side::Lower,
                LdltRegularization::default(),
                Par::Seq,
                MemStack::new(mem),
                Default::default(),
            )
            .map_err(|e| SolveError::Factorization(format!("{e:?}")))?;
        let ldlt = LdltRef::new(symbolic, &self.l_values);
        ldlt.solve_in_place_with_conj(Conj::No, rhs_mat, Par::Seq, MemStack::new(mem));
        self.numeric_count += 1;
        self.factor_valid = true;
        if rhs.iter().any(|v| !v.is_finite()) {
            self.factor_valid = false;
            return Err(SolveError::Factorization(
                "solution is not finite (singular system: is every body and node supported?)"
                    .into(),
            ));
        }
        Ok(())
    }
}

/// Number of negative entries of `D` in the LDLᵀ factor with structure `symbolic` and values
/// `l` (faer's layout: `D` on the diagonal of `L`).
pub fn negative_pivots(symbolic: &SymbolicCholesky<usize>, l: &[f64]) -> usize {
    match symbolic.raw() {
        SymbolicCholeskyRaw::Supernodal(s) => (0..s.n_supernodes())
            .map(|k| {
                let (begin, end) = (s.supernode_begin()[k], s.supernode_end()[k]);
                let start = s.col_ptr_for_val()[k];
                let rows = (s.col_ptr_for_val()[k + 1] - start) / (end - begin);
                (0..end - begin)
                    .filter(|&j| l[start + j * rows + j] < 0.0)
                    .count()
            })
            .sum(),
        SymbolicCholeskyRaw::Simplicial(s) => s.col_ptr()[..s.nrows()]
            .iter()
            .filter(|&&p| l[p] < 0.0)
            .count(),
    }
}

/// Sparse LU with partial pivoting of the full symmetric matrix given by its lower triangle.
fn solve_lu(pattern: &Pattern, values: &[f64], rhs: &mut [f64]) -> Result<(), String> {
    let n = pattern.n;
    let mut triplets = Vec::with_capacity(2 * values.len());
    for c in 0..n {
        let range = pattern.col_ptr[c]..pattern.col_ptr[c + 1];
        for (&r, &v) in pattern.row_idx[range.clone()].iter().zip(&values[range]) {
            triplets.push(Triplet::new(r, c, v));
            if r != c {
                triplets.push(Triplet::new(c, r, v));
            }
        }
    }
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, &triplets)
        .map_err(|e| format!("{e:?}"))?;
    let lu = a.sp_lu().map_err(|e| format!("{e:?}"))?;
    lu.solve_in_place(MatMut::from_column_major_slice_mut(rhs, n, 1));
    if rhs.iter().any(|v| !v.is_finite()) {
        return Err("solution is not finite (singular system)".into());
    }
    Ok(())
}

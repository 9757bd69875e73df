//! Iteration reports.

use std::time::Duration;

/// One load increment.
#[derive(Debug, Clone, PartialEq)]
pub struct IncrementReport {
    /// Load fraction at the start of the increment.
    pub lambda_start: f64,
    /// Load fraction at its end.
    pub lambda_end: f64,
    /// Newton iterations used.
    pub iterations: usize,
    /// Force residual norm after each iteration (N), starting with the residual before the
    /// first correction.
    pub force_residuals: Vec<f64>,
    /// Moment residual norm (N·mm) at the same points (spin equations of free rotations).
    pub moment_residuals: Vec<f64>,
    /// Displacement correction norm of each iteration (mm).
    pub corrections: Vec<f64>,
    /// Whether it converged (failed increments are kept in the report).
    pub converged: bool,
    /// Failure reason for a failed increment.
    pub failure: Option<String>,
}

/// One load step.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct StepReport {
    /// All increments tried, failed ones included.
    pub increments: Vec<IncrementReport>,
    /// Number of cutbacks.
    pub cutbacks: usize,
    /// Total Newton iterations (all increments).
    pub iterations: usize,
    /// Number of numeric factorisations.
    pub factorizations: usize,
    /// Number of symbolic factorisations (pattern builds).
    pub symbolic_factorizations: usize,
    /// Solves where LDLᵀ met a zero pivot and LU was used instead.
    pub lu_fallbacks: usize,
    /// Residual-only assemblies.
    pub residual_assemblies: usize,
    /// Assemblies of the residual and the tangent.
    pub tangent_assemblies: usize,
    /// Solves with the kept factorisation (no factorisation).
    pub kept_solves: usize,
    /// Wall time of the step.
    pub wall_time: Duration,
    /// Time spent assembling residuals and tangents.
    pub assembly_time: Duration,
    /// Time spent in sparse factorisations and solves (symbolic included).
    pub linear_time: Duration,
}

impl StepReport {
    /// Converged increments only.
    pub fn converged(&self) -> impl Iterator<Item = &IncrementReport> {
        self.increments.iter().filter(|i| i.converged)
    }
}

//! Global assembly of residual and tangent into a sparse symmetric (lower-triangle) matrix.
//!
//! Every physics (elements, cavities, ligaments, contact, loads) produces local contributions
//! over *points* (nodes, points of rigid bodies, ground) and scalar unknowns (cavity
//! pressures); [`sink::Sink`] maps them to generalised DOFs (a point on a body moves as
//! `δx = δt + δθ × r`, with the exact second-order term) and then to equations.
//! The residual is `∂Π/∂q − f_ext` (internal minus external), in N, N·mm and mm³.

pub mod bucket;
pub mod cavities;
pub mod contacts;
pub mod elements;
pub mod ligaments;
pub mod loads;
pub mod pattern;
pub mod reference;
pub mod scatter;
pub mod sink;
pub mod structure;
pub mod transform;

pub use pattern::Pattern;
pub use sink::{Kin, Sink};

use crate::element::{ElementError, ElementResponse};
use crate::model::{DofMap, Model, State};
use elements::Tables;
use reference::ReferenceTable;
use scatter::ElementScatter;

/// Errors raised during assembly.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssemblyError {
    /// An element could not be evaluated (typically inverted).
    #[error(transparent)]
    Element(#[from] ElementError),
    /// A worker thread panicked (a bug).
    #[error("{0} panicked")]
    Panicked(String),
    /// A cavity became degenerate.
    #[error("cavity {cavity}: volume {volume} mm^3 <= 0")]
    CavityCollapsed {
        /// Cavity index.
        cavity: usize,
        /// Volume found.
        volume: f64,
    },
}

/// What to compute.
#[derive(Debug, Clone, Copy)]
pub struct Request<'a> {
    /// Assemble the tangent as well as the residual.
    pub tangent: bool,
    /// Known increments of generalised DOFs (prescribed motions over a step); their effect
    /// `−K·Δq_p` is gathered in `Assembly::predictor`.
    pub shifts: Option<&'a [f64]>,
}

/// Assembled quantities.
#[derive(Debug, Clone, Default)]
pub struct Assembly {
    /// Residual per equation.
    pub residual: Vec<f64>,
    /// Residual per generalised DOF (including prescribed ones: minus their reactions).
    pub generalised: Vec<f64>,
    /// Lower-triangle matrix values in the order of the pattern.
    pub values: Vec<f64>,
    /// `−K_fp Δq_p` for the shifts of the request.
    pub predictor: Vec<f64>,
    /// Total potential energy (N·mm) of the conservative parts; the strain energy of the
    /// elements is included only in an assembly with the tangent.
    pub energy: f64,
}

/// Assembler: keeps the sparsity pattern, the element scatter positions for it, the
/// elements' reference gradients and the element response buffers across calls.
#[derive(Debug, Clone)]
pub struct Assembler {
    pattern: Option<Pattern>,
    scatter: Option<ElementScatter>,
    reference: ReferenceTable,
    buffers: Vec<ElementResponse>,
    /// A matrix value array handed back by [`Assembler::recycle`].
    spare_values: Vec<f64>,
    threads: usize,
}

impl Default for Assembler {
    fn default() -> Self {
        Self::new()
    }
}

impl Assembler {
    /// A new assembler without pattern, evaluating elements on all available cores (the
    /// result does not depend on the number of threads).
    pub fn new() -> Self {
        let threads = std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1);
        Self::with_threads(threads)
    }

    /// A new assembler evaluating elements on `threads` threads (at least 1).
    pub fn with_threads(threads: usize) -> Self {
        Self {
            pattern: None,
            scatter: None,
            reference: ReferenceTable::default(),
            buffers: Vec::new(),
            spare_values: Vec::new(),
            threads: threads.max(1),
        }
    }

    /// The current pattern, if one was built.
    pub fn pattern(&self) -> Option<&Pattern> {
        self.pattern.as_ref()
    }

    /// Hands back an assembly that is no longer needed, so that the next tangent assembly
    /// reuses its value array instead of allocating (and page-faulting) a new one.
    pub fn recycle(&mut self, assembly: Assembly) {
        if assembly.values.capacity() > self.spare_values.capacity() {
            self.spare_values = assembly.values;
        }
    }

    /// Forgets the pattern (after a change of the model's DOFs).
    pub fn reset(&mut self) {
        self.pattern = None;
        self.scatter = None;
    }

    /// Assembles at `state` with the loads and prescribed values of `state.applied`.
    /// Returns the assembly and whether the pattern was (re)built.
    ///
    /// The first tangent assembly builds the pattern from the connectivity ([`structure`])
    /// and the element scatter table for it. An entry outside the pattern (a coupling that
    /// appeared since) makes a triplet assembly that rebuilds both.
    pub fn assemble(
        &mut self,
        model: &Model,
        dofs: &DofMap,
        state: &State,
        request: Request<'_>,
    ) -> Result<(Assembly, bool), AssemblyError> {
        let threads = self.threads;
        let reference = self.reference.update(model)?;
        let mut rebuilt = false;
        if request.tangent && self.pattern.is_none() {
            // First tangent: the pattern from the connectivity, then the fast path below.
            let pattern = structure::build(model, dofs, state)?;
            self.scatter = ElementScatter::build(model, dofs, &pattern);
            self.pattern = Some(pattern);
            rebuilt = true;
        }
        if request.tangent {
            if let Some(pattern) = &self.pattern {
                let buffer = std::mem::take(&mut self.spare_values);
                let mut sink = Sink::with_buffer(dofs, Some(pattern), request, buffer);
                let tables = Tables {
                    reference,
                    scatter: self.scatter.as_ref(),
                };
                run(
                    model,
                    dofs,
                    state,
                    &mut sink,
                    tables,
                    threads,
                    &mut self.buffers,
                )?;
                if !sink.missed() {
                    return Ok((sink.finish(), rebuilt));
                }
            }
            let mut sink = Sink::new(dofs, None, request);
            // The lower triangle of a free 24 × 24 element block, per element.
            sink.reserve_entries(model.elements.len() * 300);
            let tables = Tables {
                reference,
                scatter: None,
            };
            run(
                model,
                dofs,
                state,
                &mut sink,
                tables,
                threads,
                &mut self.buffers,
            )?;
            let (assembly, pattern) = sink.finish_with_pattern();
            self.scatter = ElementScatter::build(model, dofs, &pattern);
            self.pattern = Some(pattern);
            Ok((assembly, true))
        } else {
            let mut sink = Sink::new(dofs, self.pattern.as_ref(), request);
            let tables = Tables {
                reference,
                scatter: None,
            };
            run(
                model,
                dofs,
                state,
                &mut sink,
                tables,
                threads,
                &mut self.buffers,
            )?;
            Ok((sink.finish(), false))
        }
    }
}

fn run(
    model: &Model,
    dofs: &DofMap,
    state: &State,
    sink: &mut Sink<'_>,
    tables: Tables<'_>,
    threads: usize,
    buffers: &mut Vec<ElementResponse>,
) -> Result<(), AssemblyError> {
    elements::assemble(model, state, tables, sink, threads, buffers)?;
    run_others(model, dofs, state, sink)
}

/// Everything but the elements.
fn run_others(
    model: &Model,
    dofs: &DofMap,
    state: &State,
    sink: &mut Sink<'_>,
) -> Result<(), AssemblyError> {
    cavities::assemble(model, dofs, state, sink)?;
    ligaments::assemble(model, state, sink);
    contacts::assemble(model, dofs, state, sink);
    loads::assemble(model, dofs, state, sink);
    Ok(())
}

//! Hexahedral elements into the sink.
//!
//! Elements are taken batch by batch: the threads of the assembler (scoped threads taking
//! small chunks in order) evaluate a batch into reused response buffers, then the batch is
//! scattered sequentially in element order, so the result does not depend on the number of
//! threads. With an [`ElementScatter`] for the current pattern the tangent entries (N/mm) go
//! straight to their precomputed value positions.

use super::scatter::ElementScatter;
use super::sink::{Kin, Sink};
use super::AssemblyError;
use crate::element::mean_dilatation::{
    evaluate_into, ElementInput, ElementResponse, Outputs, ReferenceGradients,
};
use crate::model::{Model, State};
use nalgebra::Vector3;
use std::sync::Mutex;

fn evaluate_range(
    model: &Model,
    state: &State,
    reference: &[ReferenceGradients],
    first: usize,
    out: &mut [ElementResponse],
    outputs: Outputs,
) -> Result<(), AssemblyError> {
    for (k, response) in out.iter_mut().enumerate() {
        let e = first + k;
        let el = &model.elements[e];
        let mut x = [Vector3::zeros(); 8];
        for (xa, &a) in x.iter_mut().zip(&el.nodes) {
            *xa = state.position(model, a);
        }
        let input = ElementInput {
            element: e,
            reference: &reference[e],
            x: &x,
            material: model.materials[el.material].as_ref(),
            fibres: &el.fibres,
            treatment: model.volumetric,
        };
        evaluate_into(&input, outputs, response)?;
    }
    Ok(())
}

/// Elements per evaluation batch on one thread: the responses of a batch (4.8 kB each) are
/// scattered while still in cache.
const BATCH_SEQUENTIAL: usize = 32;
/// Elements per evaluation batch and thread on several threads (fewer thread start-ups).
const BATCH_PER_THREAD: usize = 384;

/// What the assembler keeps for the elements of the current mesh and pattern.
#[derive(Debug, Clone, Copy)]
pub struct Tables<'a> {
    /// Reference gradients of every element (in element order).
    pub reference: &'a [ReferenceGradients],
    /// Value-array positions of the element tangents for the current pattern, if built.
    pub scatter: Option<&'a ElementScatter>,
}

/// Adds every element's internal force, and with the tangent its tangent and energy,
/// evaluating on `threads` threads into `buffers` (kept for the next call). Elements are
/// taken in batches: the threads evaluate one batch in parallel, then it is scattered in
/// element order.
pub fn assemble(
    model: &Model,
    state: &State,
    tables: Tables<'_>,
    sink: &mut Sink<'_>,
    threads: usize,
    buffers: &mut Vec<ElementResponse>,
) -> Result<(), AssemblyError> {
    let Tables { reference, scatter } = tables;
    let tangent = sink.wants_tangent();
    // A residual-only assembly (most of a Newton solve) needs neither ℂ nor the energy.
    let outputs = Outputs {
        tangent,
        energy: tangent,
    };
    let n = model.elements.len();
    let threads = threads.clamp(1, 16).min(n.max(1));
    let batch = match threads {
        1 => BATCH_SEQUENTIAL,
        t => BATCH_PER_THREAD * t,
    }
    .min(n.max(1));
    buffers.resize_with(batch, ElementResponse::zeros);
    let scatter = scatter.filter(|s| tangent && sink.has_pattern() && s.matches(model));
    let mut kins = [Kin::Ground; 8];
    for first in (0..n).step_by(batch) {
        let out = &mut buffers[..batch.min(n - first)];
        evaluate_batch(model, state, reference, first, out, outputs, threads)?;
        for (k, r) in out.iter().enumerate() {
            let e = first + k;
            for (i, &a) in model.elements[e].nodes.iter().enumerate() {
                kins[i] = Kin::of_node(model, state, a);
            }
            if tangent {
                sink.add_energy(r.energy);
            }
            // The stiffness is exactly symmetric, so its column-major storage is also row-major.
            let k = tangent.then(|| r.stiffness.as_slice());
            let positions = scatter.map(|s| s.element(e));
            sink.add_with_positions(&kins, &[], r.force.as_slice(), k, positions);
        }
    }
    Ok(())
}

/// Elements handed to a thread at a time within a batch.
const CHUNK: usize = 16;

/// Evaluates elements `first..first + out.len()` into `out` on `threads` threads (the calling
/// one and `threads − 1` scoped workers). The threads take chunks of [`CHUNK`] elements in
/// order from a shared iterator, so a thread that is descheduled (shared machine) does not
/// hold up the batch. Each response depends only on its element, so the result does not
/// depend on which thread computed it.
fn evaluate_batch(
    model: &Model,
    state: &State,
    reference: &[ReferenceGradients],
    first: usize,
    out: &mut [ElementResponse],
    outputs: Outputs,
    threads: usize,
) -> Result<(), AssemblyError> {
    if threads <= 1 {
        return evaluate_range(model, state, reference, first, out, outputs);
    }
    let work = Mutex::new(out.chunks_mut(CHUNK).enumerate());
    // Returns the first error met, with the first element of its chunk.
    let worker = || -> Result<(), (usize, AssemblyError)> {
        loop {
            let next = match work.lock() {
                Ok(mut chunks) => chunks.next(),
                Err(_) => return Err((first, AssemblyError::Panicked("element worker".into()))),
            };
            let Some((c, part)) = next else {
                return Ok(());
            };
            let start = first + c * CHUNK;
            evaluate_range(model, state, reference, start, part, outputs)
                .map_err(|e| (start, e))?;
        }
    };
    let results: Vec<Result<(), (usize, AssemblyError)>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (1..threads).map(|_| scope.spawn(worker)).collect();
        let mut results = vec![worker()];
        results.extend(handles.into_iter().map(|h| {
            h.join().unwrap_or_else(|_| {
                Err((
                    first,
                    AssemblyError::Panicked("element evaluation thread".into()),
                ))
            })
        }));
        results
    });
    // Chunks are handed out in order, so the error of the lowest chunk is the first error in
    // element order, as with one thread.
    match results
        .into_iter()
        .filter_map(Result::err)
        .min_by_key(|(start, _)| *start)
    {
        Some((_, e)) => Err(e),
        None => Ok(()),
    }
}

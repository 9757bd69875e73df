//! Benchmark of the sparse linear algebra on the full-resolution lumbar tangent (12 288
//! hexahedra, 37 648 equations): for each fill-reducing ordering (and faer's supernode
//! relaxation or none), the symbolic analysis, the numeric LDLᵀ factorisation in double and
//! in single precision, the solves (double factor; double factor rounded to single; single
//! factor, refined once in double), with nnz(L), the factorisation flops and the relative
//! residual `‖K x − b‖ / ‖b‖` of each solve; and the inertia of `D` (negative pivots).
//!
//! The tangent is assembled (one thread) at the state of the coupled component after
//! `POINTS` points of a `OF`-point trunk flexion (`spine_tissue::benchmark::trunk_flexion_inputs`,
//! the sequence of `lumbar_coupled_bench`); `--matrix PATH` keeps it in a file (written when
//! missing, read when present) so that repeated runs skip the model.
//!
//! `cargo run --release -p spine-tissue --example linear_bench [-- [POINTS [OF [REPS]]] [coarse] [--matrix PATH]]`
//! (defaults 5 points of 20, 7 repetitions; medians are printed).

use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::sparse::linalg::cholesky::{
    factorize_symbolic_cholesky, CholeskySymbolicParams, LdltRef, SymbolicCholesky,
    SymbolicCholeskyRaw, SymmetricOrdering,
};
use faer::sparse::linalg::SupernodalThreshold;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::traits::{ComplexField, RealField};
use faer::{Conj, MatMut, Par, Side};
use spine_tissue::assembly::{Assembler, Request};
use spine_tissue::benchmark::{median, trunk_flexion_inputs};
use spine_tissue::lumbar::component::{CoupledLumbar, CoupledSettings};
use spine_tissue::lumbar::MeshResolution;
use spine_tissue::model::DofMap;
use spine_tissue::solver::linear::negative_pivots;
use spine_tissue::solver::ordering::{fill_ordering, OrderingKind};
use std::time::Instant;

/// Lower-triangle CSC matrix.
struct Matrix {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    values: Vec<f64>,
}

impl Matrix {
    fn write(&self, path: &str) -> std::io::Result<()> {
        let mut b = Vec::new();
        for v in [self.n, self.row_idx.len()] {
            b.extend((v as u64).to_le_bytes());
        }
        for &v in self.col_ptr.iter().chain(&self.row_idx) {
            b.extend((v as u64).to_le_bytes());
        }
        for &v in &self.values {
            b.extend(v.to_le_bytes());
        }
        std::fs::write(path, b)
    }

    fn read(path: &str) -> std::io::Result<Self> {
        let b = std::fs::read(path)?;
        let word = |i: usize| u64::from_le_bytes(b[8 * i..8 * i + 8].try_into().unwrap());
        let (n, nnz) = (word(0) as usize, word(1) as usize);
        let col_ptr = (0..=n).map(|i| word(2 + i) as usize).collect();
        let row_idx = (0..nnz).map(|i| word(3 + n + i) as usize).collect();
        let values = (0..nnz)
            .map(|i| f64::from_bits(word(3 + n + nnz + i)))
            .collect();
        Ok(Self {
            n,
            col_ptr,
            row_idx,
            values,
        })
    }

    fn structure(&self) -> SymbolicSparseColMatRef<'_, usize> {
        SymbolicSparseColMatRef::new_checked(self.n, self.n, &self.col_ptr, None, &self.row_idx)
    }

    /// `y = K x` from the lower triangle.
    fn mul(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n];
        for c in 0..self.n {
            for k in self.col_ptr[c]..self.col_ptr[c + 1] {
                let (r, v) = (self.row_idx[k], self.values[k]);
                y[r] += v * x[c];
                if r != c {
                    y[c] += v * x[r];
                }
            }
        }
        y
    }
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

fn build(
    points: usize,
    of: usize,
    mesh: MeshResolution,
) -> Result<Matrix, Box<dyn std::error::Error>> {
    let t0 = Instant::now();
    let mut fe = CoupledLumbar::new(&CoupledSettings {
        mesh,
        ..Default::default()
    })?;
    for k in 0..points {
        let t = k as f64 / (of.max(2) - 1) as f64;
        let theta = 40f64.to_radians() * (std::f64::consts::PI * t).sin().powi(2);
        fe.solve_point(t, &trunk_flexion_inputs(theta))?;
    }
    let model = &fe.lumbar.model;
    let dofs = DofMap::new(model)?;
    let mut assembler = Assembler::with_threads(1);
    let request = Request {
        tangent: true,
        shifts: None,
    };
    let (assembly, _) = assembler.assemble(model, &dofs, &fe.state, request)?;
    let pattern = assembler.pattern().ok_or("no pattern")?;
    println!(
        "model {} hexahedra, tangent after {points} of {of} points ({:.1} s)",
        model.elements.len(),
        t0.elapsed().as_secs_f64()
    );
    Ok(Matrix {
        n: pattern.n,
        col_ptr: pattern.col_ptr.clone(),
        row_idx: pattern.row_idx.clone(),
        values: assembly.values,
    })
}

/// Entries of L (strictly lower plus diagonal) and the factorisation flops `Σ c_j²` of the
/// column counts, from a simplicial analysis with the same permutation.
fn fill(a: &Matrix, ordering: SymmetricOrdering<'_, usize>) -> (usize, f64) {
    let symbolic = factorize_symbolic_cholesky(
        a.structure(),
        Side::Lower,
        ordering,
        CholeskySymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        },
    )
    .expect("symbolic");
    let SymbolicCholeskyRaw::Simplicial(s) = symbolic.raw() else {
        unreachable!()
    };
    let col_ptr = s.col_ptr();
    let flops = col_ptr
        .windows(2)
        .map(|w| ((w[1] - w[0]) as f64).powi(2))
        .sum();
    (col_ptr[a.n], flops)
}

/// A custom permutation `(fwd, inv)`, or faer's AMD for `None`.
fn ordering<'a>(
    perm: Option<(&'a [usize], &'a [usize])>,
    n: usize,
) -> SymmetricOrdering<'a, usize> {
    match perm {
        Some((fwd, inv)) => {
            SymmetricOrdering::Custom(faer::perm::PermRef::new_checked(fwd, inv, n))
        }
        None => SymmetricOrdering::Amd,
    }
}

/// Numeric LDLᵀ factorisation of `a` into `l` (the precision of `T`), timed (s).
fn factorize<T: RealField>(
    symbolic: &SymbolicCholesky<usize>,
    l: &mut [T],
    a: SparseColMatRef<'_, usize, T>,
    mem: &mut MemBuffer,
) -> f64 {
    let t = Instant::now();
    symbolic
        .factorize_numeric_ldlt(
            l,
            a,
            Side::Lower,
            LdltRegularization::default(),
            Par::Seq,
            MemStack::new(mem),
            Default::default(),
        )
        .expect("numeric");
    t.elapsed().as_secs_f64()
}

/// Solves `K x = rhs` with the factor `l` in the precision of `T`; the solution in double
/// and the time (s).
fn solve<T: ComplexField>(
    symbolic: &SymbolicCholesky<usize>,
    l: &[T],
    rhs: &[f64],
    mem: &mut MemBuffer,
    from: impl Fn(f64) -> T,
    to: impl Fn(&T) -> f64,
) -> (Vec<f64>, f64) {
    let t = Instant::now();
    let mut x: Vec<T> = rhs.iter().map(|&v| from(v)).collect();
    let n = x.len();
    LdltRef::new(symbolic, l).solve_in_place_with_conj(
        Conj::No,
        MatMut::from_column_major_slice_mut(&mut x, n, 1),
        Par::Seq,
        MemStack::new(mem),
    );
    let x: Vec<f64> = x.iter().map(to).collect();
    (x, t.elapsed().as_secs_f64())
}

/// One ordering's factor and timings.
struct Variant {
    name: String,
    symbolic: SymbolicCholesky<usize>,
    symbolic_time: f64,
    mem: MemBuffer,
    l: Vec<f64>,
    l32: Vec<f32>,
    numeric: Vec<f64>,
    solve64: Vec<f64>,
    solve32: Vec<f64>,
    x64: Vec<f64>,
    x32: Vec<f64>,
    /// Factor computed in single precision, its timings and solutions (plain, refined once).
    f32_factor: Vec<f32>,
    numeric32: Vec<f64>,
    refined: Vec<f64>,
    x32f: Vec<f64>,
    x32r: Vec<f64>,
}

impl Variant {
    fn new(
        a: &Matrix,
        name: String,
        perm: Option<(&[usize], &[usize])>,
        params: CholeskySymbolicParams<'_>,
    ) -> Self {
        let ordering = ordering(perm, a.n);
        let t = Instant::now();
        let symbolic: SymbolicCholesky<usize> =
            factorize_symbolic_cholesky(a.structure(), Side::Lower, ordering, params)
                .expect("symbolic");
        let symbolic_time = t.elapsed().as_secs_f64();
        let req = StackReq::any_of(&[
            symbolic.factorize_numeric_ldlt_scratch::<f64>(Par::Seq, Default::default()),
            symbolic.solve_in_place_scratch::<f64>(1, Par::Seq),
            symbolic.solve_in_place_scratch::<f32>(1, Par::Seq),
            symbolic.factorize_numeric_ldlt_scratch::<f32>(Par::Seq, Default::default()),
        ]);
        let len = symbolic.len_val();
        Self {
            name,
            symbolic,
            symbolic_time,
            mem: MemBuffer::new(req),
            l: vec![0.0; len],
            l32: vec![0.0; len],
            numeric: Vec::new(),
            solve64: Vec::new(),
            solve32: Vec::new(),
            x64: Vec::new(),
            x32: Vec::new(),
            f32_factor: vec![0.0; len],
            numeric32: Vec::new(),
            refined: Vec::new(),
            x32f: Vec::new(),
            x32r: Vec::new(),
        }
    }

    /// One timed factorisation and one timed solve in each precision of `K x = b`.
    fn run(&mut self, a: &Matrix, b: &[f64]) {
        let matrix = SparseColMatRef::new(a.structure(), &a.values);
        let mem = &mut self.mem;
        self.numeric
            .push(factorize(&self.symbolic, &mut self.l, matrix, mem));
        for (s, d) in self.l32.iter_mut().zip(&self.l) {
            *s = *d as f32;
        }
        let (x, t) = solve(&self.symbolic, &self.l, b, mem, |v| v, |v| *v);
        self.x64 = x;
        self.solve64.push(t);
        let (single, double) = (|v: f64| v as f32, |v: &f32| f64::from(*v));
        let (x, t) = solve(&self.symbolic, &self.l32, b, mem, single, double);
        self.x32 = x;
        self.solve32.push(t);
        // Factorisation in single precision, then a solve refined once in double.
        let values32: Vec<f32> = a.values.iter().map(|&v| v as f32).collect();
        let matrix32 = SparseColMatRef::new(a.structure(), &values32);
        self.numeric32.push(factorize(
            &self.symbolic,
            &mut self.f32_factor,
            matrix32,
            mem,
        ));
        let (x, t0) = solve(&self.symbolic, &self.f32_factor, b, mem, single, double);
        let t = Instant::now();
        let kx = a.mul(&x);
        let r: Vec<f64> = b.iter().zip(&kx).map(|(p, q)| p - q).collect();
        let t1 = t.elapsed().as_secs_f64();
        let (dx, t2) = solve(&self.symbolic, &self.f32_factor, &r, mem, single, double);
        self.x32r = x.iter().zip(&dx).map(|(p, q)| p + q).collect();
        self.refined.push(t0 + t1 + t2);
        self.x32f = x;
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let all: Vec<String> = std::env::args().skip(1).collect();
    let path = all
        .iter()
        .position(|a| a == "--matrix")
        .and_then(|i| all.get(i + 1).cloned());
    let mesh = if all.iter().any(|a| a == "coarse") {
        MeshResolution::COARSE
    } else {
        MeshResolution::FULL
    };
    let nums: Vec<usize> = all.iter().filter_map(|a| a.parse().ok()).collect();
    let points = nums.first().copied().unwrap_or(5);
    let of = nums.get(1).copied().unwrap_or(20);
    let reps = nums.get(2).copied().unwrap_or(7);
    let a = match &path {
        Some(p) if std::path::Path::new(p).exists() => Matrix::read(p)?,
        _ => {
            let a = build(points, of, mesh)?;
            if let Some(p) = &path {
                a.write(p)?;
            }
            a
        }
    };
    println!(
        "{} equations, {} entries in the lower triangle; {reps} repetitions, one thread",
        a.n,
        a.row_idx.len()
    );
    // A right-hand side with a known solution.
    let x_true: Vec<f64> = (0..a.n)
        .map(|j| (1.0 + (j % 7) as f64) / (1.0 + j as f64).sqrt())
        .collect();
    let b = a.mul(&x_true);
    let residual = |x: &[f64]| {
        let kx = a.mul(x);
        norm(&kx.iter().zip(&b).map(|(p, q)| p - q).collect::<Vec<_>>()) / norm(&b)
    };
    let mut variants = Vec::new();
    let mut fills = Vec::new();
    // The last variant: nested dissection with the fundamental supernodes only (faer
    // relaxes supernodes by default, storing explicit zeros for denser blocks).
    for (kind, relax) in [
        (None, true),
        (Some(OrderingKind::Amd), true),
        (Some(OrderingKind::NestedDissection), true),
        (Some(OrderingKind::NestedDissection), false),
    ] {
        let t = Instant::now();
        let perm = kind.map(|k| fill_ordering(a.structure(), k));
        let order_time = t.elapsed().as_secs_f64();
        let p = perm.as_ref().map(|(f, i)| (f.as_slice(), i.as_slice()));
        let ordering = ordering(p, a.n);
        fills.push(fill(&a, ordering));
        let mut name = kind.map_or("faer AMD".into(), |k| {
            format!("{k:?}, dense last ({:.0} ms)", 1e3 * order_time)
        });
        let mut params = CholeskySymbolicParams::default();
        if !relax {
            params.supernodal_params.relax = None;
            name += ", fundamental supernodes";
        }
        variants.push(Variant::new(&a, name, p, params));
    }
    // Interleaved repetitions: every variant once per round.
    for _ in 0..reps {
        for v in &mut variants {
            v.run(&a, &b);
        }
    }
    println!("| ordering | nnz(L) | flops Σc² | stored (supernodal) | symbolic | numeric LDLᵀ | solve f64 | solve f32 factor | residual f64 | residual f32 | negative pivots | numeric LDLᵀ in f32 | its solve + 1 refinement | residual f32 factor, refined |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (mut v, (nnz, flops)) in variants.into_iter().zip(fills) {
        println!(
            "| {} | {:.2} M | {:.2} G | {:.2} M | {:.0} ms | {:.0} ms | {:.1} ms | {:.1} ms | {:.1e} | {:.1e} | {} | {:.0} ms | {:.1} ms | {:.1e}, {:.1e} |",
            v.name,
            nnz as f64 * 1e-6,
            flops * 1e-9,
            v.l.len() as f64 * 1e-6,
            1e3 * v.symbolic_time,
            1e3 * median(&mut v.numeric),
            1e3 * median(&mut v.solve64),
            1e3 * median(&mut v.solve32),
            residual(&v.x64),
            residual(&v.x32),
            negative_pivots(&v.symbolic, &v.l),
            1e3 * median(&mut v.numeric32),
            1e3 * median(&mut v.refined),
            residual(&v.x32f),
            residual(&v.x32r),
        );
    }
    Ok(())
}

//! Maps local contributions over points and scalars to generalised DOFs and equations.

use super::pattern::Pattern;
use super::scatter::Entries;
use super::transform::LocalMap;
use super::{Assembly, Request};
use crate::model::{DofMap, Model, State};
use nalgebra::Vector3;

/// How a point of a local contribution moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kin {
    /// A node with its own displacement DOFs.
    Node(usize),
    /// A point of rigid body `body` at the current arm `arm = x − c` (mm).
    Body {
        /// Body index.
        body: usize,
        /// Current arm from the body centre (mm, global frame).
        arm: Vector3<f64>,
    },
    /// A fixed point (no DOFs).
    Ground,
}

impl Kin {
    /// The kinematics of node `n`: its own DOFs, or those of the body it is tied to.
    pub fn of_node(model: &Model, state: &State, n: usize) -> Self {
        match model.tied[n] {
            Some(b) => Kin::Body {
                body: b,
                arm: state.position(model, n) - state.body_centre(model, b),
            },
            None => Kin::Node(n),
        }
    }
}

/// Accumulates contributions.
pub struct Sink<'a> {
    dofs: &'a DofMap,
    pattern: Option<&'a Pattern>,
    request: Request<'a>,
    missed: bool,
    pairs: Vec<(usize, usize)>,
    triplet_values: Vec<f64>,
    out: Assembly,
    map: LocalMap,
    f_gen: Vec<f64>,
    k_gen: Vec<f64>,
}

impl<'a> Sink<'a> {
    /// A sink writing into `pattern` (or collecting triplets when `None`).
    pub fn new(dofs: &'a DofMap, pattern: Option<&'a Pattern>, request: Request<'a>) -> Self {
        Self::with_buffer(dofs, pattern, request, Vec::new())
    }

    /// As [`Sink::new`], reusing `buffer` (any content) for the matrix values.
    pub fn with_buffer(
        dofs: &'a DofMap,
        pattern: Option<&'a Pattern>,
        request: Request<'a>,
        mut buffer: Vec<f64>,
    ) -> Self {
        let ng = dofs.n_generalised();
        let ne = dofs.n_equations();
        buffer.clear();
        if let (true, Some(p)) = (request.tangent, pattern) {
            buffer.resize(p.nnz(), 0.0);
        }
        let values = buffer;
        Self {
            dofs,
            pattern,
            request,
            missed: false,
            pairs: Vec::new(),
            triplet_values: Vec::new(),
            out: Assembly {
                residual: vec![0.0; ne],
                generalised: vec![0.0; ng],
                values,
                predictor: vec![0.0; ne],
                energy: 0.0,
            },
            map: LocalMap::default(),
            f_gen: Vec::with_capacity(32),
            k_gen: Vec::with_capacity(32 * 32),
        }
    }

    /// Reserves room for `additional` matrix entries of a triplet assembly (no pattern).
    pub fn reserve_entries(&mut self, additional: usize) {
        if self.pattern.is_none() && self.request.tangent {
            self.pairs.reserve(additional);
            self.triplet_values.reserve(additional);
        }
    }

    /// Whether the tangent is requested.
    pub fn wants_tangent(&self) -> bool {
        self.request.tangent
    }

    /// Whether the sink writes into a pattern (so that precomputed positions apply).
    pub fn has_pattern(&self) -> bool {
        self.pattern.is_some()
    }

    /// Whether an entry fell outside the pattern.
    pub fn missed(&self) -> bool {
        self.missed
    }

    /// Adds energy (N·mm).
    pub fn add_energy(&mut self, e: f64) {
        self.out.energy += e;
    }

    /// Adds a residual directly at a generalised DOF (e.g. a pure moment).
    pub fn add_generalised(&mut self, g: usize, value: f64) {
        self.out.generalised[g] += value;
    }

    /// Adds a symmetric matrix (row-major, `gdofs.len()²`) directly over generalised DOFs,
    /// without residual (second-order terms that are not of the point-force form).
    pub fn add_generalised_matrix(&mut self, gdofs: &[usize], k: &[f64]) {
        if !self.request.tangent {
            return;
        }
        let mut map = std::mem::take(&mut self.map);
        map.gdofs.clear();
        map.gdofs.extend_from_slice(gdofs);
        let zeros = vec![0.0; gdofs.len()];
        self.emit(&map.gdofs, &zeros, Some(k), None);
        self.map = map;
    }

    /// Adds a local contribution: `points` (3 components each) followed by `scalars`
    /// (generalised indices of scalar DOFs); `f` is `∂Π/∂(x, s)` (length 3n + s) and `k`
    /// the symmetric Hessian (row-major, (3n + s)²) when the tangent is requested.
    pub fn add(&mut self, points: &[Kin], scalars: &[usize], f: &[f64], k: Option<&[f64]>) {
        self.add_with_positions(points, scalars, f, k, None);
    }

    /// As [`Sink::add`], with the stored entries of the generalised tangent and their
    /// value-array positions (from [`super::scatter::ElementScatter`] for the current pattern).
    pub fn add_with_positions(
        &mut self,
        points: &[Kin],
        scalars: &[usize],
        f: &[f64],
        k: Option<&[f64]>,
        positions: Option<Entries<'_>>,
    ) {
        debug_assert_eq!(f.len(), 3 * points.len() + scalars.len());
        let mut map = std::mem::take(&mut self.map);
        map.build(self.dofs, points, scalars);
        let k = k.filter(|_| self.request.tangent);
        if map.identity {
            self.emit(&map.gdofs, f, k, positions);
        } else {
            let mut f_gen = std::mem::take(&mut self.f_gen);
            let mut k_gen = std::mem::take(&mut self.k_gen);
            map.apply(points, f, k, &mut f_gen, &mut k_gen);
            self.emit(&map.gdofs, &f_gen, k.map(|_| &k_gen[..]), positions);
            self.f_gen = f_gen;
            self.k_gen = k_gen;
        }
        self.map = map;
    }

    /// Scatters a generalised local vector/matrix (row-major m × m) over `gdofs`.
    fn emit(
        &mut self,
        gdofs: &[usize],
        f: &[f64],
        k: Option<&[f64]>,
        positions: Option<Entries<'_>>,
    ) {
        let m = gdofs.len();
        for (g, v) in gdofs.iter().zip(&f[..m]) {
            self.out.generalised[*g] += v;
        }
        let (Some(k), true) = (k, self.request.tangent) else {
            return;
        };
        if let Some(shifts) = self.request.shifts {
            for (a, &ga) in gdofs.iter().enumerate() {
                let Some(ea) = self.dofs.eq[ga] else { continue };
                for (b, &gb) in gdofs.iter().enumerate() {
                    let s = shifts[gb];
                    if s != 0.0 {
                        self.out.predictor[ea] -= k[a * m + b] * s;
                    }
                }
            }
        }
        if let (Some(entries), Some(_)) = (positions, self.pattern) {
            if entries.m == m {
                let values = &mut self.out.values;
                let k = &k[..m * m];
                for (&l, &p) in entries.local.iter().zip(entries.positions) {
                    values[p as usize] += k[usize::from(l)];
                }
                return;
            }
        }
        for (a, &ga) in gdofs.iter().enumerate() {
            let Some(ea) = self.dofs.eq[ga] else {
                continue;
            };
            for (b, &gb) in gdofs.iter().enumerate() {
                let Some(eb) = self.dofs.eq[gb] else {
                    continue;
                };
                if ea < eb {
                    continue;
                }
                let kab = k[a * m + b];
                match self.pattern {
                    Some(p) => match p.find(ea, eb) {
                        Some(pos) => self.out.values[pos] += kab,
                        None => self.missed = true,
                    },
                    None => {
                        self.pairs.push((ea, eb));
                        self.triplet_values.push(kab);
                    }
                }
            }
        }
    }

    fn finalize_residual(&mut self) {
        for (g, &v) in self.out.generalised.iter().enumerate() {
            if let Some(e) = self.dofs.eq[g] {
                self.out.residual[e] += v;
            }
        }
    }

    /// Finishes an assembly into an existing pattern.
    pub fn finish(mut self) -> Assembly {
        self.finalize_residual();
        self.out
    }

    /// The (row, col) pairs of a triplet assembly, without values.
    pub fn into_pairs(self) -> Vec<(usize, usize)> {
        self.pairs
    }

    /// Finishes a triplet assembly: builds the pattern and sums the values.
    pub fn finish_with_pattern(mut self) -> (Assembly, Pattern) {
        self.finalize_residual();
        let ne = self.dofs.n_equations();
        let (pattern, position) = Pattern::from_pairs(ne, &self.pairs);
        let mut values = vec![0.0; pattern.nnz()];
        for (i, &v) in self.triplet_values.iter().enumerate() {
            values[position[i]] += v;
        }
        self.out.values = values;
        (self.out, pattern)
    }
}

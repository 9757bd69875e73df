//! Precomputed scatter positions of the element tangents.
//!
//! For every element the generalised local DOFs are fixed by the model (its nodes and the
//! bodies they are tied to), so the position in the CSC value array of each entry of its
//! generalised m × m tangent is computed once per pattern, replacing a binary search per entry
//! and per assembly by a table look-up. Only the entries the pattern stores are listed (the
//! lower triangle in equation order, free DOFs), about half of the m², so the scatter walks
//! no skipped entries.

use super::pattern::Pattern;
use super::sink::Kin;
use super::transform::LocalMap;
use crate::model::{DofMap, Model};
use nalgebra::Vector3;

/// Marks a row not present in the column being looked at while building the table.
const SKIP: u32 = u32::MAX;

/// The stored entries of one element's generalised tangent: entry `local[n]` (`a · m + b`,
/// row-major m × m) goes to the value-array position `positions[n]`.
#[derive(Debug, Clone, Copy)]
pub struct Entries<'a> {
    /// Number m of generalised local DOFs the table was built for.
    pub m: usize,
    /// Local row-major indices.
    pub local: &'a [u16],
    /// Value-array positions.
    pub positions: &'a [u32],
}

/// Per element, the stored entries of its generalised tangent and their value-array positions.
#[derive(Debug, Clone, Default)]
pub struct ElementScatter {
    /// Connectivity and ties the table was built for (checked before use).
    nodes: Vec<[usize; 8]>,
    tied: Vec<Option<usize>>,
    start: Vec<usize>,
    dims: Vec<u16>,
    local: Vec<u16>,
    positions: Vec<u32>,
}

impl ElementScatter {
    /// Builds the table for `pattern`, or `None` if an element entry is missing from it (the
    /// pattern was not built from these elements) or the pattern is too large for `u32`.
    pub fn build(model: &Model, dofs: &DofMap, pattern: &Pattern) -> Option<Self> {
        if pattern.nnz() >= SKIP as usize {
            return None;
        }
        let mut map = LocalMap::default();
        let mut start = Vec::with_capacity(model.elements.len() + 1);
        let mut dims = Vec::with_capacity(model.elements.len());
        let mut local = Vec::new();
        let mut positions = Vec::new();
        // `slot[r]` is the position of row r in the column being looked at, or SKIP.
        let mut slot = vec![SKIP; pattern.n];
        let mut eqs = Vec::with_capacity(32);
        start.push(0);
        for el in &model.elements {
            let kins = el.nodes.map(|a| match model.tied[a] {
                Some(body) => Kin::Body {
                    body,
                    arm: Vector3::zeros(),
                },
                None => Kin::Node(a),
            });
            map.build(dofs, &kins, &[]);
            eqs.clear();
            eqs.extend(map.gdofs.iter().map(|&g| dofs.eq[g]));
            let m = eqs.len();
            if m * m > usize::from(u16::MAX) {
                return None;
            }
            dims.push(m as u16);
            for (b, eb) in eqs.iter().enumerate() {
                let Some(eb) = *eb else { continue };
                let column = pattern.col_ptr[eb]..pattern.col_ptr[eb + 1];
                for (k, &r) in pattern.row_idx[column.clone()].iter().enumerate() {
                    slot[r] = (column.start + k) as u32;
                }
                for (a, ea) in eqs.iter().enumerate() {
                    match *ea {
                        Some(ea) if ea >= eb => {
                            let p = slot[ea];
                            if p == SKIP {
                                return None;
                            }
                            local.push((a * m + b) as u16);
                            positions.push(p);
                        }
                        _ => {}
                    }
                }
                for &r in &pattern.row_idx[column] {
                    slot[r] = SKIP;
                }
            }
            start.push(positions.len());
        }
        Some(Self {
            nodes: model.elements.iter().map(|el| el.nodes).collect(),
            tied: model.tied.clone(),
            start,
            dims,
            local,
            positions,
        })
    }

    /// Whether the table was built for the elements and ties of `model`.
    pub fn matches(&self, model: &Model) -> bool {
        self.tied == model.tied
            && self.nodes.len() == model.elements.len()
            && self
                .nodes
                .iter()
                .zip(&model.elements)
                .all(|(n, el)| *n == el.nodes)
    }

    /// The stored entries of element `e`.
    pub fn element(&self, e: usize) -> Entries<'_> {
        let range = self.start[e]..self.start[e + 1];
        Entries {
            m: usize::from(self.dims[e]),
            local: &self.local[range.clone()],
            positions: &self.positions[range],
        }
    }
}

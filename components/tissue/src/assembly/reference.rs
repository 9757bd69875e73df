//! The reference gradients of every element, computed once per reference mesh.
//!
//! `∇₀N_a` and `dV` at the Gauss points depend only on the reference coordinates, so the
//! assembler keeps them (1.6 kB per hexahedron) instead of inverting eight reference
//! Jacobians per element and assembly. The table is checked against the model's nodes and
//! connectivity at every assembly and rebuilt when they changed.

use crate::element::mean_dilatation::{reference_gradients, ReferenceGradients};
use crate::element::ElementError;
use crate::model::Model;
use nalgebra::Point3;

/// Reference gradients per element, with the mesh they were computed for.
#[derive(Debug, Clone, Default)]
pub struct ReferenceTable {
    nodes: Vec<Point3<f64>>,
    connectivity: Vec<[usize; 8]>,
    gradients: Vec<ReferenceGradients>,
}

impl ReferenceTable {
    /// The gradients of the elements of `model` (in element order), rebuilt first if its
    /// reference nodes or connectivity differ from those of the last call.
    pub fn update(&mut self, model: &Model) -> Result<&[ReferenceGradients], ElementError> {
        let same = self.nodes == model.nodes
            && self.connectivity.len() == model.elements.len()
            && self
                .connectivity
                .iter()
                .zip(&model.elements)
                .all(|(n, el)| *n == el.nodes);
        if !same {
            self.nodes.clear();
            self.connectivity.clear();
            self.gradients.clear();
            let mut gradients = Vec::with_capacity(model.elements.len());
            for (e, el) in model.elements.iter().enumerate() {
                let x0 = el.nodes.map(|a| model.nodes[a].coords);
                gradients.push(reference_gradients(e, &x0)?);
            }
            self.gradients = gradients;
            self.nodes.clone_from(&model.nodes);
            self.connectivity = model.elements.iter().map(|el| el.nodes).collect();
        }
        Ok(&self.gradients)
    }
}

//! Trilinear 8-node hexahedron: connectivity, shape functions, faces.
//!
//! Node numbering follows Abaqus C3D8 / VTK_HEXAHEDRON: nodes 0–3 on the face ζ = −1
//! counter-clockwise seen from +ζ, nodes 4–7 above them on ζ = +1.

use super::gauss::CUBE_2X2X2;
use nalgebra::Vector3;

/// Reference coordinates (ξ, η, ζ) of the eight nodes.
pub const CORNERS: [[f64; 3]; 8] = [
    [-1.0, -1.0, -1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, -1.0],
    [-1.0, -1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, 1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// The six faces as local node indices, ordered so that the right-hand normal points out of
/// the element (Abaqus face order S1…S6: ζ−, ζ+, η−, ξ+, η+, ξ−).
pub const HEX8_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

/// One hexahedral element: its nodes (indices into the model's node list), its material
/// (index into the model's material list) and the unit fibre directions `a0` in the reference
/// (global) frame, possibly empty.
#[derive(Debug, Clone, PartialEq)]
pub struct Hex8 {
    /// Global node indices in C3D8 order.
    pub nodes: [usize; 8],
    /// Index into `Model::materials`.
    pub material: usize,
    /// Fibre directions in the reference configuration, global frame (unit vectors).
    pub fibres: Vec<Vector3<f64>>,
}

/// Shape function derivatives `∂N_a/∂(ξ, η, ζ)` at a reference point.
pub fn shape_derivatives(p: &[f64; 3]) -> [Vector3<f64>; 8] {
    derivatives_at(p).map(Vector3::from)
}

/// As [`shape_derivatives`], as arrays and at compile time.
const fn derivatives_at(p: &[f64; 3]) -> [[f64; 3]; 8] {
    let mut d = [[0.0; 3]; 8];
    let mut a = 0;
    while a < 8 {
        let c = CORNERS[a];
        let fx = 1.0 + c[0] * p[0];
        let fy = 1.0 + c[1] * p[1];
        let fz = 1.0 + c[2] * p[2];
        d[a] = [
            c[0] * fy * fz * 0.125,
            c[1] * fx * fz * 0.125,
            c[2] * fx * fy * 0.125,
        ];
        a += 1;
    }
    d
}

/// `∂N_a/∂(ξ, η, ζ)` at the eight points of [`CUBE_2X2X2`], `[point][node]`.
pub const CUBE_2X2X2_DERIVATIVES: [[[f64; 3]; 8]; 8] = {
    let mut d = [[[0.0; 3]; 8]; 8];
    let mut g = 0;
    while g < 8 {
        d[g] = derivatives_at(&CUBE_2X2X2[g]);
        g += 1;
    }
    d
};

/// Shape function values `N_a` at a reference point.
pub fn shape(p: &[f64; 3]) -> [f64; 8] {
    let mut n = [0.0; 8];
    for (a, c) in CORNERS.iter().enumerate() {
        n[a] = 0.125 * (1.0 + c[0] * p[0]) * (1.0 + c[1] * p[1]) * (1.0 + c[2] * p[2]);
    }
    n
}

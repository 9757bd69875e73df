//! The residual-only path (material stress without ℂ, internal force without the tangent, no
//! energy) against the full evaluation: bit-identical element forces and assembled residuals,
//! and equal to 1e-14 to the force of the spatial-gradient formula the element used before
//! (`f_a = Σ F S_iso ∇₀N_a dV + U'(J̄) Σ J F⁻ᵀ ∇₀N_a dV`, with nalgebra's inverse).

mod common;

use common::{block, distorted_hexahedron, fibres_30, set_fibres};
use nalgebra::{Matrix3, Point3, UnitQuaternion, Vector3};
use spine_tissue::assembly::{Assembler, Request};
use spine_tissue::element::gauss::CUBE_2X2X2;
use spine_tissue::element::hex8::shape_derivatives;
use spine_tissue::element::mean_dilatation::{
    evaluate_into, reference_gradients, ElementInput, ElementResponse, Outputs,
};
use spine_tissue::element::VolumetricTreatment;
use spine_tissue::material::{Hgo, HgoParams, Hyperelastic, NeoHookean};
use spine_tissue::model::{DofMap, Model, State};
use spine_tissue::rigid::RigidBody;
use std::sync::Arc;

/// A distorted hexahedron and a large deformation of it that stretches both fibre families.
fn element() -> ([Vector3<f64>; 8], [Vector3<f64>; 8]) {
    let x0 = distorted_hexahedron();
    let stretch = Matrix3::new(1.15, 0.1, 0.0, -0.05, 0.95, 0.08, 0.02, 0.0, 1.08);
    let x = std::array::from_fn(|a| {
        let s = a as f64;
        stretch * x0[a] + Vector3::new(0.03 * s.sin(), 0.02 * s.cos(), -0.04 * (0.5 * s).sin())
    });
    (x0, x)
}

/// The element force by the formula of the element before the residual-only path.
fn spatial_gradient_force(
    x0: &[Vector3<f64>; 8],
    x: &[Vector3<f64>; 8],
    material: &dyn Hyperelastic,
    fibres: &[Vector3<f64>],
) -> [f64; 24] {
    let mut force = [0.0; 24];
    let (mut volume, mut current) = (0.0, 0.0);
    let mut g_vec = [Vector3::zeros(); 8];
    for p in &CUBE_2X2X2 {
        let dn = shape_derivatives(p);
        let jac: Matrix3<f64> = (0..8).map(|a| x0[a] * dn[a].transpose()).sum();
        let dv = jac.determinant();
        let inv_t = jac.try_inverse().unwrap().transpose();
        let grads = dn.map(|d| inv_t * d);
        let f: Matrix3<f64> = (0..8).map(|a| x[a] * grads[a].transpose()).sum();
        let j = f.determinant();
        let f_inv_t = f.try_inverse().unwrap().transpose();
        let (s, _) = material.isochoric(&(f.transpose() * f), fibres);
        for a in 0..8 {
            let fa = f * s * dv * grads[a];
            for i in 0..3 {
                force[3 * a + i] += fa[i];
            }
            g_vec[a] += f_inv_t * grads[a] * (j * dv);
        }
        volume += dv;
        current += j * dv;
    }
    let du = material.volumetric(current / volume).1;
    for a in 0..8 {
        for i in 0..3 {
            force[3 * a + i] += g_vec[a][i] * du;
        }
    }
    force
}

#[test]
fn residual_only_element_force_is_bitwise_the_full_one_and_the_old_formula() {
    let (x0, x) = element();
    let fib = fibres_30();
    let hgo = Hgo::new(HgoParams::seed_annulus_anterior()).unwrap();
    let nh = NeoHookean::new(0.25, 0.3).unwrap();
    let cases: [(&dyn Hyperelastic, &[Vector3<f64>]); 2] = [(&hgo, &fib), (&nh, &[])];
    for (material, fibres) in cases {
        for treatment in [
            VolumetricTreatment::MeanDilatation,
            VolumetricTreatment::FullIntegration,
        ] {
            let input = ElementInput {
                element: 0,
                reference: &reference_gradients(0, &x0).unwrap(),
                x: &x,
                material,
                fibres,
                treatment,
            };
            let mut full = ElementResponse::zeros();
            let all = Outputs {
                tangent: true,
                energy: true,
            };
            evaluate_into(&input, all, &mut full).unwrap();
            let mut residual = ElementResponse::zeros();
            evaluate_into(&input, Outputs::default(), &mut residual).unwrap();
            assert_eq!(residual.force, full.force, "{treatment:?}");
            assert_eq!(residual.j_bar, full.j_bar);
            assert_eq!(residual.energy, 0.0, "energy not asked for");
            if treatment == VolumetricTreatment::MeanDilatation {
                let old = spatial_gradient_force(&x0, &x, material, fibres);
                let scale = full.force.abs().max();
                let err = full
                    .force
                    .iter()
                    .zip(&old)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                println!("max |f − f_old| = {err:.2e} (max |f| = {scale:.3e})");
                assert!(err <= 1e-14 * scale, "{err:e} vs {scale:e}");
            }
        }
    }
}

#[test]
fn residual_only_assembly_is_bitwise_the_residual_of_the_tangent_assembly() {
    let mut model = Model::new();
    let hgo = Hgo::new(HgoParams::seed_annulus(2.0, 20.0)).unwrap();
    let m = model.add_material(Arc::new(hgo));
    let grid = block(&mut model, [0.0; 3], [4.0, 3.0, 5.0], [3, 2, 4], m);
    set_fibres(&mut model, &fibres_30());
    let top = model.add_body(RigidBody::new("top", Point3::new(2.0, 1.5, 5.0)));
    for n in grid.layer(2, 4) {
        model.tie(n, top).unwrap();
    }
    let dofs = DofMap::new(&model).unwrap();
    let mut state = State::new(&model).unwrap();
    for (n, u) in state.displacement.iter_mut().enumerate() {
        let p = model.nodes[n].coords;
        *u = Vector3::new(0.04 * p.z, -0.02 * p.x * p.z / 5.0, 0.06 * p.z + 0.01 * p.y);
    }
    state.body_translation[top] = Vector3::new(0.2, -0.1, 0.3);
    state.body_rotation[top] = UnitQuaternion::from_euler_angles(0.05, -0.03, 0.02);
    state.update_tied(&model);
    let mut assembler = Assembler::with_threads(1);
    let with = |tangent| Request {
        tangent,
        shifts: None,
    };
    let (full, _) = assembler
        .assemble(&model, &dofs, &state, with(true))
        .unwrap();
    let (residual, _) = assembler
        .assemble(&model, &dofs, &state, with(false))
        .unwrap();
    assert!(full.residual.iter().any(|r| r.abs() > 1e-3), "not deformed");
    assert_eq!(residual.residual, full.residual);
    assert_eq!(residual.generalised, full.generalised);
}

//! Element tests: patch test, homogeneous uniaxial stretch against the closed-form solution,
//! tangent against finite differences, and volumetric locking with mesh convergence on the
//! Lamé thick-walled cylinder.

mod common;

use common::{block, block_mapped, distorted_hexahedron, fibres_30, neo_hookean_uniaxial};
use nalgebra::{Matrix3, Point3, Vector3};
use spine_tissue::element::mean_dilatation::{evaluate, gauss_point_states};
use spine_tissue::element::VolumetricTreatment;
use spine_tissue::material::{cauchy_stress, Hgo, HgoParams, Hyperelastic, NeoHookean};
use spine_tissue::model::{Model, State};
use spine_tissue::results::{Results, Stresses};
use spine_tissue::solver::{NewtonSettings, Solver};
use std::sync::Arc;

/// 2×2×2 patch with a displaced interior node; an affine deformation on the boundary must
/// be reproduced exactly inside, with the exact homogeneous Cauchy stress everywhere.
#[test]
fn patch_test_reproduces_homogeneous_deformation() {
    let mat = NeoHookean::new(0.25, 0.3).unwrap();
    let mut model = Model::new();
    let m = model.add_material(Arc::new(mat));
    let grid = block(&mut model, [0.0; 3], [2.0, 2.0, 2.0], [2, 2, 2], m);
    let centre = grid.at(1, 1, 1);
    model.nodes[centre] = Point3::new(1.13, 0.91, 1.07); // irregular patch
    let f = Matrix3::new(1.10, 0.05, -0.02, 0.03, 0.95, 0.04, -0.01, 0.02, 1.02);
    for n in 0..model.nodes.len() {
        if n == centre {
            continue;
        }
        let x0 = model.nodes[n].coords;
        let u = f * x0 - x0;
        for k in 0..3 {
            model.prescribe(n, k, u[k]);
        }
    }
    let mut state = State::new(&model).unwrap();
    let mut solver = Solver::new(NewtonSettings::default());
    solver.solve_step(&model, &mut state).unwrap();
    let x = state.position(&model, centre);
    let exact = f * model.nodes[centre].coords;
    assert!((x - exact).norm() < 1e-9, "interior node {x} vs {exact}");
    let sigma = cauchy_stress(&mat, &f, &[]).unwrap();
    let results = Results::evaluate(&model, &state).unwrap();
    for e in &results.elements {
        assert!((e.cauchy_mean - sigma).norm() < 1e-9 * sigma.norm().max(1.0));
    }
    // A selection of elements gets exactly the same stresses, in its own order.
    let some = Results::evaluate_with(&model, &state, Stresses::Of(&[5, 2])).unwrap();
    assert_eq!(some.elements, [results.elements[5], results.elements[2]]);
    assert_eq!(some.connector_moments, results.connector_moments);
}

fn uniaxial(n: usize, lambda: f64) {
    let (c10, d1) = (0.25, 0.3);
    let mut model = Model::new();
    let m = model.add_material(Arc::new(NeoHookean::new(c10, d1).unwrap()));
    let l = 10.0;
    let grid = block(&mut model, [0.0; 3], [l, l, l], [n, n, n], m);
    for a in grid.layer(0, 0) {
        model.prescribe(a, 0, 0.0);
    }
    for a in grid.layer(1, 0) {
        model.prescribe(a, 1, 0.0);
    }
    for a in grid.layer(2, 0) {
        model.prescribe(a, 2, 0.0);
    }
    let top = grid.layer(0, n);
    for &a in &top {
        model.prescribe(a, 0, (lambda - 1.0) * l);
    }
    let mut state = State::new(&model).unwrap();
    let mut solver = Solver::new(NewtonSettings::default());
    let report = solver.solve_step(&model, &mut state).unwrap();
    let (lt, sxx) = neo_hookean_uniaxial(c10, d1, lambda);
    let corner = grid.at(n, n, n);
    let x = state.position(&model, corner);
    assert!(
        (x.y - lt * l).abs() < 1e-8 * l,
        "lateral {} vs {}",
        x.y,
        lt * l
    );
    assert!((x.z - lt * l).abs() < 1e-8 * l);
    let results = Results::evaluate(&model, &state).unwrap();
    let force: f64 = top.iter().map(|&a| results.node_reactions[a].x).sum();
    let exact = sxx * (lt * l) * (lt * l);
    assert!(
        (force - exact).abs() < 1e-7 * exact.abs(),
        "axial force {force} vs {exact}"
    );
    println!(
        "n = {n}, λ = {lambda}: λt = {lt:.6}, F = {force:.6} N (exact {exact:.6}), {} iterations",
        report.iterations
    );
}

#[test]
fn single_element_uniaxial_stretch_matches_closed_form() {
    uniaxial(1, 1.5);
    uniaxial(1, 0.7);
}

#[test]
fn cube_mesh_uniaxial_stretch_matches_closed_form() {
    uniaxial(3, 1.4);
}

/// Consistent tangent of a distorted element with HGO and neo-Hookean materials against
/// central differences of the internal force.
#[test]
fn element_tangent_matches_finite_differences() {
    let x0 = distorted_hexahedron();
    let mut x = x0;
    for (a, p) in x.iter_mut().enumerate() {
        let s = a as f64;
        *p += Vector3::new(
            0.1 * (s * 0.7).sin(),
            0.08 * (s * 1.3).cos(),
            -0.12 * (s * 0.4).sin(),
        );
    }
    let fib = fibres_30();
    let hgo = Hgo::new(HgoParams::seed_annulus(2.0, 20.0)).unwrap();
    let nh = NeoHookean::new(0.25, 0.3).unwrap();
    let cases: [(&dyn Hyperelastic, &[Vector3<f64>]); 2] = [(&hgo, &fib), (&nh, &[])];
    for (mat, fibres) in cases {
        for treatment in [
            VolumetricTreatment::MeanDilatation,
            VolumetricTreatment::FullIntegration,
        ] {
            let r = evaluate(0, &x0, &x, mat, fibres, treatment, true).unwrap();
            let h = 1e-6;
            let mut max_err: f64 = 0.0;
            let scale = r.stiffness.abs().max();
            for col in 0..24 {
                let mut xp = x;
                let mut xm = x;
                xp[col / 3][col % 3] += h;
                xm[col / 3][col % 3] -= h;
                let fp = evaluate(0, &x0, &xp, mat, fibres, treatment, false)
                    .unwrap()
                    .force;
                let fm = evaluate(0, &x0, &xm, mat, fibres, treatment, false)
                    .unwrap()
                    .force;
                let fd = (fp - fm) / (2.0 * h);
                for row in 0..24 {
                    max_err = max_err.max((fd[row] - r.stiffness[(row, col)]).abs());
                }
                // Force is the energy gradient.
                let ep = evaluate(0, &x0, &xp, mat, fibres, treatment, false)
                    .unwrap()
                    .energy;
                let em = evaluate(0, &x0, &xm, mat, fibres, treatment, false)
                    .unwrap()
                    .energy;
                let g = (ep - em) / (2.0 * h);
                assert!((g - r.force[col]).abs() < 1e-6 * r.force.abs().max().max(1e-3));
            }
            assert!(
                max_err < 1e-6 * scale,
                "{treatment:?}: tangent error {max_err:e} (scale {scale:e})"
            );
            let k = r.stiffness;
            assert!(
                (k - k.transpose()).abs().max() < 1e-10 * scale,
                "tangent not symmetric"
            );
        }
    }
    let _ = gauss_point_states;
}

/// Quarter of a thick-walled cylinder (a = 10, b = 20 mm) in plane strain under a small inner
/// pressure; inner radial displacement vs Lamé's solution
/// `u(a) = (1+ν) p a² / (E (b² − a²)) [(1 − 2ν) a + b²/a]`.
fn lame(n_r: usize, nu: f64, treatment: VolumetricTreatment) -> f64 {
    let (a, b, p, e) = (10.0, 20.0, 1e-4, 3.0);
    let mut model = Model::new();
    model.volumetric = treatment;
    let mat = NeoHookean::from_young_poisson(e, nu).unwrap();
    let m = model.add_material(Arc::new(mat));
    let n_t = 2 * n_r;
    let grid = block_mapped(&mut model, [n_r, n_t, 1], m, |u, v, w| {
        let r = a + (b - a) * u;
        let t = std::f64::consts::FRAC_PI_2 * v;
        Point3::new(r * t.cos(), r * t.sin(), w)
    });
    for n in 0..model.nodes.len() {
        model.prescribe(n, 2, 0.0);
    }
    for n in grid.layer(1, 0) {
        model.prescribe(n, 1, 0.0);
    }
    for n in grid.layer(1, n_t) {
        model.prescribe(n, 0, 0.0);
    }
    // Consistent dead nodal loads of the pressure on the flat inner faces.
    for j in 0..n_t {
        for k in 0..1 {
            let face = [
                grid.at(0, j, k),
                grid.at(0, j + 1, k),
                grid.at(0, j + 1, k + 1),
                grid.at(0, j, k + 1),
            ];
            let xs: Vec<Vector3<f64>> = face.iter().map(|&n| model.nodes[n].coords).collect();
            let chord = xs[1] - xs[0];
            let height = xs[3] - xs[0];
            // Outward normal of the solid on the inner face points to the axis: load p along −n.
            let normal = height.cross(&chord).normalize();
            let area = chord.cross(&height).norm();
            let radial = (xs[0] + xs[1]) * 0.5;
            let into_solid = if normal.dot(&radial) > 0.0 {
                normal
            } else {
                -normal
            };
            for &n in &face {
                model.add_load(spine_tissue::rigid::Load::NodeForce {
                    node: n,
                    force: into_solid * (p * area / 4.0),
                });
            }
        }
    }
    let mut state = State::new(&model).unwrap();
    let mut solver = Solver::new(NewtonSettings::default());
    solver.solve_step(&model, &mut state).unwrap();
    let mut sum = 0.0;
    let mut count = 0.0;
    for j in 0..=n_t {
        let n = grid.at(0, j, 0);
        let x0 = model.nodes[n].coords;
        let u = state.displacement[n];
        sum += u.dot(&(x0 / x0.norm()));
        count += 1.0;
    }
    let exact = (1.0 + nu) * p * a * a / (e * (b * b - a * a)) * ((1.0 - 2.0 * nu) * a + b * b / a);
    let numerical = sum / count;
    (numerical - exact).abs() / exact
}

#[test]
fn mean_dilatation_does_not_lock_and_converges_on_lame_cylinder() {
    let nu = 0.4995;
    let errors: Vec<f64> = [2, 4, 8]
        .iter()
        .map(|&n| lame(n, nu, VolumetricTreatment::MeanDilatation))
        .collect();
    let locked = lame(4, nu, VolumetricTreatment::FullIntegration);
    println!("Q1/P0 relative errors of u(a) for n_r = 2, 4, 8: {errors:?}; full integration n_r = 4: {locked:.4}");
    let rates: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    println!("observed convergence orders: {rates:?}");
    assert!(errors[2] < 0.01, "Q1/P0 error at n_r = 8: {}", errors[2]);
    assert!(rates.iter().all(|&r| r > 1.5), "orders {rates:?}");
    assert!(
        locked > 10.0 * errors[1],
        "full integration should lock: {locked} vs {}",
        errors[1]
    );
}

//! The assembled consistent tangent (solid, tied nodes on a free rigid body, ligaments, dead
//! point loads) against central differences of the assembled residual at an equilibrium state,
//! and independence of the result from the number of assembly threads.

mod common;

use common::{block, fibres_30, set_fibres};
use nalgebra::{DMatrix, Point3, Vector3};
use spine_tissue::assembly::{Assembler, Request};
use spine_tissue::contact::{ContactPair, ContactPoint, TriangleSurface};
use spine_tissue::material::{Hgo, HgoParams};
use spine_tissue::model::{DofMap, Model, State};
use spine_tissue::rigid::{Load, RigidBody};
use spine_tissue::solver::{NewtonSettings, Solver};
use spine_tissue::spring::{Attachment, ForceElongation, Ligament};
use std::sync::Arc;

/// `contact`: 0 none, 1 slave points on the free top plate, 2 master surface on it.
fn model(contact: u8) -> Model {
    let mut model = Model::new();
    let hgo = Hgo::new(HgoParams::seed_annulus(1.0, 5.0)).unwrap();
    let m = model.add_material(Arc::new(hgo));
    let grid = block(&mut model, [0.0; 3], [4.0, 4.0, 4.0], [2, 2, 2], m);
    set_fibres(&mut model, &fibres_30());
    let base = model.add_body(RigidBody::new("base", Point3::new(2.0, 2.0, 0.0)).fixed());
    let top = model.add_body(RigidBody::new("top", Point3::new(2.0, 2.0, 4.0)));
    for n in grid.layer(2, 0) {
        model.tie(n, base).unwrap();
    }
    for n in grid.layer(2, 2) {
        model.tie(n, top).unwrap();
    }
    for (i, corner) in [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]]
        .iter()
        .enumerate()
    {
        let p = Point3::new(corner[0], corner[1], 4.0);
        let g = Point3::new(
            2.0 + 2.0 * (corner[0] - 2.0),
            2.0 + 1.5 * (corner[1] - 2.0),
            9.0 + i as f64,
        );
        model.add_ligament(Ligament {
            name: format!("l{i}"),
            a: Attachment::Ground(g),
            b: Attachment::Body {
                body: top,
                point: p,
            },
            reference_length: 0.9 * (g - p).norm(),
            curve: ForceElongation::new(&[(0.5, 2.0), (2.0, 20.0)]).unwrap(),
        });
    }
    model.add_load(Load::BodyForce {
        body: top,
        point: Point3::new(3.5, 1.0, 4.5),
        force: Vector3::new(1.5, -0.5, -3.0),
    });
    if contact > 0 {
        // A fixed roof just above part of the top plate.
        let roof = model.add_body(RigidBody::new("roof", Point3::new(2.0, 2.0, 5.0)).fixed());
        let (master_z, slave_z, v) = if contact == 1 {
            (4.02, 4.0, Vector3::new(0.0, -8.0, 0.0))
        } else {
            (4.0, 4.02, Vector3::new(0.0, 8.0, 0.0))
        };
        let master = TriangleSurface::rectangle(
            Point3::new(2.5, 2.0, master_z),
            Vector3::new(8.0, 0.0, 0.0),
            v,
            3,
        )
        .unwrap();
        let mut slave = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                slave.push(ContactPoint {
                    point: Point3::new(0.5 + i as f64, 0.5 + j as f64, slave_z),
                    area: 1.0,
                });
            }
        }
        let (master_body, slave_body) = if contact == 1 {
            (roof, top)
        } else {
            (top, roof)
        };
        model.add_contact(ContactPair {
            name: "roof".into(),
            master_body,
            master,
            slave_body,
            slave,
            stiffness: 200.0,
            search_distance: 1.0,
        });
    }
    model
}

fn dense(
    asm: &spine_tissue::assembly::Assembly,
    pattern: &spine_tissue::assembly::Pattern,
) -> DMatrix<f64> {
    let n = pattern.n;
    let mut k = DMatrix::zeros(n, n);
    for c in 0..n {
        for p in pattern.col_ptr[c]..pattern.col_ptr[c + 1] {
            let r = pattern.row_idx[p];
            k[(r, c)] = asm.values[p];
            k[(c, r)] = asm.values[p];
        }
    }
    k
}

#[test]
fn assembled_tangent_matches_finite_differences_at_equilibrium() {
    tangent_check(0);
}

#[test]
fn assembled_tangent_with_rigid_contact_matches_finite_differences() {
    tangent_check(1);
    tangent_check(2);
}

fn tangent_check(contact: u8) {
    let model = model(contact);
    let mut state = State::new(&model).unwrap();
    Solver::new(NewtonSettings::default())
        .solve_step(&model, &mut state)
        .unwrap();
    let dofs = DofMap::new(&model).unwrap();
    let mut assembler = Assembler::with_threads(1);
    let (asm, _) = assembler
        .assemble(
            &model,
            &dofs,
            &state,
            Request {
                tangent: true,
                shifts: None,
            },
        )
        .unwrap();
    let k = dense(&asm, assembler.pattern().unwrap());
    let n = dofs.n_equations();
    let h = 1e-6;
    let mut max_err: f64 = 0.0;
    let scale = k.abs().max();
    for col in 0..n {
        let mut d = vec![0.0; n];
        d[col] = 1.0;
        let sp = state.advanced(&model, &dofs, &d, h, &state.applied);
        let sm = state.advanced(&model, &dofs, &d, -h, &state.applied);
        let rp = assembler
            .assemble(
                &model,
                &dofs,
                &sp,
                Request {
                    tangent: false,
                    shifts: None,
                },
            )
            .unwrap()
            .0
            .residual;
        let rm = assembler
            .assemble(
                &model,
                &dofs,
                &sm,
                Request {
                    tangent: false,
                    shifts: None,
                },
            )
            .unwrap()
            .0
            .residual;
        for row in 0..n {
            let fd = (rp[row] - rm[row]) / (2.0 * h);
            max_err = max_err.max((fd - k[(row, col)]).abs());
        }
    }
    if contact > 0 {
        let r = spine_tissue::results::Results::evaluate(&model, &state).unwrap();
        println!("contact: {:?}", r.contacts[0]);
        assert!(r.contacts[0].active_points > 0);
    }
    println!("{n} equations, max |K − K_fd| = {max_err:.3e} (max |K| = {scale:.3e})");
    assert!(max_err < 1e-5 * scale);
}

#[test]
fn assembly_does_not_depend_on_thread_count() {
    let model = model(2);
    let state = State::new(&model).unwrap();
    let dofs = DofMap::new(&model).unwrap();
    let request = Request {
        tangent: true,
        shifts: None,
    };
    let (a1, _) = Assembler::with_threads(1)
        .assemble(&model, &dofs, &state, request)
        .unwrap();
    let (a3, _) = Assembler::with_threads(3)
        .assemble(&model, &dofs, &state, request)
        .unwrap();
    assert_eq!(a1.values, a3.values);
    assert_eq!(a1.residual, a3.residual);
}

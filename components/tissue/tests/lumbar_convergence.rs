//! Accuracy of the coupled component's default convergence tests: the 100-point trunk flexion
//! (coarse mesh) solved with the component's defaults (kept tangent with BFGS updates,
//! extrapolated start, the solver's default tolerances) against a reference converged to
//! near round-off (full Newton, force and correction tolerances 1e-10, pressure 1e-10 MPa).
//! Every output is compared with the reference relative to its range over the sequence.

mod common;

use common::lumbar::{differences, flexion, run, KINDS};
use spine_tissue::lumbar::component::CoupledSettings;
use spine_tissue::lumbar::MeshResolution;
use spine_tissue::solver::{NewtonSettings, TangentReuse};

/// Largest difference from the reference per kind (pressure, von Mises, facet force, moment,
/// translation), as a fraction of the kind's range over the sequence at its level. Achieved
/// (2026-12-20, levels solved each on its own, a fresh tangent only for a slow residual above
/// its tolerance at ratio 0.95, the Table 1 calibration with the Panjabi facet size, whose
/// facet points have twice the contact area and stiffness): 2.8e-7 (L4_L5 at point 67),
/// 1.1e-7, 1.25e-5 (the L4_L5 facet force of 72 N at point 26, 3.3e-4 N off, within the force
/// tolerance of 1e-6 of the level's reactions), 5.0e-8, 4.9e-8. Before the facet size change:
/// 3.5e-7, 9.1e-8, 7.2e-7 (60 N at point 78, 3.6e-5 N off), 2.3e-8, 4.9e-8.
const BOUNDS: [f64; 5] = [5e-7, 1.4e-7, 2e-5, 7.5e-8, 7.5e-8];

#[test]
fn the_default_tests_stop_within_a_stated_fraction_of_the_converged_outputs() {
    let inputs = flexion();
    let coarse = CoupledSettings {
        mesh: MeshResolution::COARSE,
        ..Default::default()
    };
    let reference = CoupledSettings {
        newton: NewtonSettings {
            tangent: TangentReuse::Never,
            force_tolerance: 1e-10,
            displacement_tolerance: 1e-10,
            pressure_tolerance: 1e-10,
            estimate_correction: false,
            max_iterations: 30,
            ..coarse.newton
        },
        ..coarse.clone()
    };
    let (exact, exact_reports) = run(&reference, &inputs);
    let (default, reports) = run(&coarse, &inputs);
    let iterations =
        |r: &[spine_tissue::solver::StepReport]| -> usize { r.iter().map(|r| r.iterations).sum() };
    eprintln!(
        "reference {} iterations, defaults {} iterations ({} residual-only assemblies, {} factorisations)",
        iterations(&exact_reports),
        iterations(&reports),
        reports.iter().map(|r| r.residual_assemblies).sum::<usize>(),
        reports.iter().map(|r| r.factorizations).sum::<usize>()
    );
    let worst = differences(&exact, &default);
    for (kind, (d, at)) in worst.iter().enumerate() {
        eprintln!("{:12} {d:.2e} of range ({at})", KINDS[kind]);
    }
    for (kind, (d, at)) in worst.iter().enumerate() {
        assert!(
            *d < BOUNDS[kind],
            "{}: {d:.3e} of range > {:.1e} ({at})",
            KINDS[kind],
            BOUNDS[kind]
        );
    }
}

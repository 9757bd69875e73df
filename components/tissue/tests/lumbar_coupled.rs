//! The coupled lumbar component: a trunk flexion of 40° and back in 100 communication points
//! with muscle forces and the T12–L1 load, each point a warm-started Newton solve per level.

use spine_api::InstantiateArgs;
use spine_tissue::benchmark::trunk_flexion_inputs;
use spine_tissue::lumbar::component::{CoupledLumbar, CoupledSettings, LUMBAR_FE};
use spine_tissue::lumbar::MeshResolution;

#[test]
fn flexion_40_degrees_and_back_in_100_points() {
    let mut fe = CoupledLumbar::new(&CoupledSettings {
        mesh: MeshResolution::COARSE,
        ..Default::default()
    })
    .expect("model");
    let n = 100;
    let mut peak_pressure: f64 = 0.0;
    let mut peak_von_mises: f64 = 0.0;
    let mut first = None;
    let mut iterations = [0; 4];
    for k in 0..n {
        let t = k as f64 / (n - 1) as f64;
        let theta = 40f64.to_radians() * (std::f64::consts::PI * t).sin().powi(2);
        let (out, report) = fe
            .solve_point(t, &trunk_flexion_inputs(theta))
            .unwrap_or_else(|e| panic!("point {k} (t = {t}): {e}"));
        for (sum, level) in iterations.iter_mut().zip(fe.level_reports()) {
            *sum += level.iterations;
        }
        assert_eq!(report.cutbacks, 0, "point {k}: cutbacks");
        for (i, o) in out.iter().enumerate() {
            assert!(o.intradiscal_pressure.is_finite() && o.intradiscal_pressure > 0.0);
            assert!(o.annulus_von_mises_posterior_peak > 0.0);
            // Symmetric loading: left and right facets carry the same force.
            let [l, r] = o.facet_force;
            assert!(
                (l - r).abs() <= 1e-6 * (l + r).max(1.0),
                "level {i}: facets {l} {r}"
            );
            // No lateral translation, no lateral bending or axial moment.
            assert!(o.translation.z.abs() < 1e-9, "{:?}", o.translation);
            assert!(o.reaction_moment.x.abs() < 1e-6 && o.reaction_moment.y.abs() < 1e-6);
        }
        peak_pressure = peak_pressure.max(out[3].intradiscal_pressure);
        peak_von_mises = peak_von_mises.max(out[3].annulus_von_mises_posterior_peak);
        if k == 0 {
            first = Some(out);
        }
        if k == n - 1 {
            // Back upright with the same loads as at the start: the same answer (path
            // independence of the elastic model), to the solver tolerance.
            let f = first.expect("first point");
            for (a, b) in f.iter().zip(&out) {
                let rel = (a.intradiscal_pressure - b.intradiscal_pressure).abs()
                    / a.intradiscal_pressure;
                // Achieved: about 1e-7.
                assert!(
                    rel < 1e-5,
                    "pressure {} vs {}",
                    a.intradiscal_pressure,
                    b.intradiscal_pressure
                );
            }
        }
    }
    // Flexion with growing muscle and T12–L1 loads raises the L4–L5 pressure well above the
    // upright value (achieved with the Table 1 calibration and the Panjabi facet size: 1.40x,
    // 0.53 -> 0.74 MPa).
    let upright = first.expect("first")[3];
    eprintln!(
        "L4_L5 pressure {:.4e} -> {peak_pressure:.4e} Pa, posterior annulus von Mises {:.4e} -> {peak_von_mises:.4e} Pa",
        upright.intradiscal_pressure, upright.annulus_von_mises_posterior_peak
    );
    assert!(
        peak_pressure > 1.35 * upright.intradiscal_pressure,
        "{peak_pressure} vs {}",
        upright.intradiscal_pressure
    );
    eprintln!("Newton iterations per level: {iterations:?}");
    assert!(
        // Achieved 466 to 532 (the Table 1 calibration with the Panjabi facet size; 477 to
        // 513 before it).
        iterations.iter().all(|&i| i < 100 * 6),
        "{iterations:?} Newton iterations"
    );
}

#[test]
fn the_component_maps_contract_variables() {
    let md = (LUMBAR_FE.model_description)();
    md.validate().expect("valid model description");
    let mut c = (LUMBAR_FE.instantiate)(&InstantiateArgs::new("tissue")).expect("instance");
    let vr = |name: &str| md.variable(name).expect(name).value_reference;
    c.setup_experiment(None, 0.0, Some(1.0)).expect("setup");
    c.enter_initialization_mode().expect("init");
    c.set_string(&[vr("mesh")], &["coarse".to_string()])
        .expect("mesh");
    c.set_real(&[vr("L2_L3.flexion_extension")], &[-0.05])
        .expect("rotation");
    c.exit_initialization_mode().expect("exit init");
    let mut m = [0.0; 2];
    c.get_real(
        &[vr("L2_L3.reaction_moment.z"), vr("L1_L2.reaction_moment.z")],
        &mut m,
    )
    .expect("outputs");
    // L2 held in 0.05 rad of flexion: the connector holds it against the disc and ligaments
    // with a flexion moment (negative about Z) of K · 0.05 rad, K about 50 N·m/rad (achieved
    // −2.08 N·m); the unrotated level above carries only the moment of its ligament
    // pre-strains (achieved 0.25 N·m).
    assert!(m[0] < -1.0 && m[0] > -5.0, "{m:?}");
    assert!(m[1].abs() < 0.5, "{m:?}");
    c.set_real(&[vr("T12_L1.force.y")], &[-500.0])
        .expect("load");
    c.do_step(0.0, 0.01, true).expect("step");
    let mut p = [0.0; 2];
    c.get_real(
        &[
            vr("L2_L3.intradiscal_pressure"),
            vr("L4_L5.intradiscal_pressure"),
        ],
        &mut p,
    )
    .expect("outputs");
    // 500 N along the spine: pressures of the order of 1.5 F / A (0.3-0.8 MPa).
    assert!(p[0] > 2e5 && p[0] < 1.5e6, "{p:?}");
    assert!(p[1] > 2e5 && p[1] < 1.5e6, "{p:?}");
    let state = c.get_fmu_state().expect("state");
    c.set_fmu_state(&state).expect("restore");
}

/// A point the model cannot reach (1.2 rad of flexion at one level) fails after its
/// cutbacks with the time and the solver's reason, and leaves the last converged state, from
/// which the next point solves.
#[test]
fn a_failed_point_reports_its_time_and_keeps_the_last_state() {
    let mut fe = CoupledLumbar::new(&CoupledSettings {
        mesh: MeshResolution::COARSE,
        newton: spine_tissue::solver::NewtonSettings {
            max_cutbacks: 2,
            ..Default::default()
        },
        ..Default::default()
    })
    .expect("model");
    let ok = trunk_flexion_inputs(0.1);
    let (before, _) = fe.solve_point(0.0, &ok).expect("first point");
    let mut bad = ok.clone();
    bad.rotations[3][0] = -1.2;
    let e = fe.solve_point(0.5, &bad).expect_err("unreachable point");
    let msg = e.to_string();
    assert!(
        msg.contains("t = 0.5 s") && msg.contains("load fraction"),
        "{msg}"
    );
    let (after, report) = fe.solve_point(0.6, &ok).expect("after the failure");
    // The same inputs from the kept state: the residual starts at round-off (achieved
    // 4.7e-9 N), two confirming iterations, the same outputs.
    assert!(report.iterations <= 2 && report.cutbacks == 0, "{report:?}");
    assert!(report.increments[0].force_residuals[0] < 1e-6, "{report:?}");
    let rel = (before[3].intradiscal_pressure - after[3].intradiscal_pressure).abs()
        / before[3].intradiscal_pressure;
    assert!(rel < 1e-9, "{rel}");
}

/// On request, every point writes the annulus grid (VTU) and the PVD collection lists them.
#[test]
fn vtu_frames_on_request() {
    let dir = std::env::temp_dir().join(format!("spine-lumbar-vtu-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut fe = CoupledLumbar::new(&CoupledSettings {
        mesh: MeshResolution::COARSE,
        vtu: Some(dir.clone()),
        ..Default::default()
    })
    .expect("model");
    for (k, theta) in [0.0, 0.1].into_iter().enumerate() {
        fe.solve_point(k as f64 * 0.01, &trunk_flexion_inputs(theta))
            .expect("point");
    }
    let pvd = std::fs::read_to_string(dir.join("lumbar_annulus.pvd")).expect("pvd");
    assert_eq!(pvd.matches("<DataSet").count(), 2, "{pvd}");
    for k in 0..2 {
        let vtu =
            std::fs::read_to_string(dir.join(format!("lumbar_annulus_{k:05}.vtu"))).expect("vtu");
        assert!(vtu.contains("NumberOfCells=\"864\""), "frame {k}");
        assert!(vtu.contains("von_mises_max") && vtu.contains("displacement"));
    }
    std::fs::remove_dir_all(&dir).expect("clean up");
}

/// The geometry scales with the study parameter participant.height (as the musculoskeletal
/// side scales its generic model of 1.70 m); a positive `scale` overrides it.
#[test]
fn the_geometry_scale_comes_from_the_participant_height() {
    use spine_tissue::lumbar::component::{geometry_scale, GENERIC_HEIGHT};
    let md = (LUMBAR_FE.model_description)();
    let h = md
        .variable(spine_api::study::PARTICIPANT_HEIGHT)
        .expect("participant.height declared");
    let expected = spine_api::study::study_parameters(0)
        .into_iter()
        .find(|v| v.name == spine_api::study::PARTICIPANT_HEIGHT)
        .expect("study definition");
    assert_eq!(h.unit(), expected.unit());
    assert_eq!(h.unit(), Some("m"));
    assert_eq!(GENERIC_HEIGHT, 1.70);
    assert_eq!(geometry_scale(1.87, 0.0), Ok(1.87 / 1.70));
    assert_eq!(geometry_scale(1.87, 0.9), Ok(0.9));
    let e = geometry_scale(f64::NAN, 0.0).expect_err("no height");
    assert!(e.contains("participant.height"), "{e}");
    let e = geometry_scale(1.7, -1.0).expect_err("negative scale");
    assert!(e.contains("scale = -1"), "{e}");
}

/// The reaction moments (each level's from its solver's last residual, with the moments of
/// the vertebrae above added by statics) equal those of a fresh residual assembly of the whole
/// model at the state placed from the levels.
#[test]
fn reactions_from_the_solver_residual_equal_a_fresh_assembly() {
    let mut fe = CoupledLumbar::new(&CoupledSettings {
        mesh: MeshResolution::COARSE,
        ..Default::default()
    })
    .expect("model");
    for theta in [0.1, 0.3] {
        let (out, _) = fe
            .solve_point(0.0, &trunk_flexion_inputs(theta))
            .expect("point");
        let fresh =
            spine_tissue::results::Results::evaluate(&fe.lumbar.model, &fe.state).expect("results");
        for level in &fe.lumbar.levels {
            let c = level.connector.expect("connector");
            let m = fresh.connector_moments_local[c] / 1000.0;
            let d = (m - out[level.index].reaction_moment).norm();
            // Achieved 3.4e-8 relative (the levels' residuals are within the solver's
            // tolerance of zero, not the whole model's at the placed state).
            assert!(
                d <= 1e-7 * m.norm().max(1.0),
                "level {}: {m} vs {}",
                level.index,
                out[level.index].reaction_moment
            );
        }
    }
}

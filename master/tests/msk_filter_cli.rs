//! `spine msk id` coordinate-filter options on a real motion-capture trial (OpenSim's
//! subject01 walk mapped onto the default model; references from
//! tools/opensim_filter_reference.py): `--lowpass 6` equals OpenSim's InverseDynamicsTool at
//! 6 Hz, `--no-filter` equals it without filtering, `--filter butterworth4` is the other filter.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use spine_api::storage::Table;

fn spine(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spine"))
        .args(args)
        .output()
        .expect("spine runs")
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("workspace")
        .to_path_buf()
}

/// Runs `spine msk id` on the walk with `options`; returns the written table.
fn msk_id(options: &[&str]) -> Table {
    let walk = workspace().join("components/musculoskeletal/tests/reference/walk/motion.mot");
    msk_id_of(&walk, options)
}

/// Runs `spine msk id` on the default model with `motion` and `options`; returns the written
/// table.
fn msk_id_of(motion: &Path, options: &[&str]) -> Table {
    let dir = tempfile::tempdir().expect("tempdir");
    let model = workspace().join("scenarios/models/lumbar-full-body.osim");
    let mut args = vec![
        "msk",
        "id",
        model.to_str().expect("path"),
        motion.to_str().expect("path"),
        "--out",
        dir.path().to_str().expect("path"),
    ];
    args.extend_from_slice(options);
    let out = spine(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    Table::read(dir.path().join("motion_InverseDynamics.sto")).expect("written")
}

fn reference(file: &str) -> Table {
    Table::read(
        workspace()
            .join("components/musculoskeletal/tests/reference/walk")
            .join(file),
    )
    .expect("reference (tools/opensim_filter_reference.py)")
}

/// Largest |ours − OpenSim| as a share of each column's peak.
fn worst_share(ours: &Table, theirs: &Table) -> f64 {
    assert_eq!(ours.labels, theirs.labels);
    assert_eq!(ours.n_rows(), theirs.n_rows());
    (0..theirs.labels.len())
        .map(|j| {
            let peak = theirs.rows.iter().map(|r| r[j].abs()).fold(0.0, f64::max);
            let err = ours
                .rows
                .iter()
                .zip(&theirs.rows)
                .map(|(a, b)| (a[j] - b[j]).abs())
                .fold(0.0, f64::max);
            err / peak.max(1e-12)
        })
        .fold(0.0, f64::max)
}

#[test]
fn lowpass_6_equals_opensim_at_6_hz_and_no_filter_equals_it_unfiltered() {
    // achieved 9.2e-12 of peak; the .sto files carry 16 digits
    let share = worst_share(
        &msk_id(&["--lowpass", "6"]),
        &reference("inverse_dynamics_6hz.sto"),
    );
    assert!(share < 1e-10, "--lowpass 6: {share:.2e} of peak");
    // achieved 2.2e-12
    let share = worst_share(
        &msk_id(&["--no-filter"]),
        &reference("inverse_dynamics.sto"),
    );
    assert!(share < 1e-10, "--no-filter: {share:.2e} of peak");
    // the default is --lowpass 6 --filter opensim
    let share = worst_share(&msk_id(&[]), &reference("inverse_dynamics_6hz.sto"));
    assert!(share < 1e-10, "default: {share:.2e} of peak");
}

#[test]
fn butterworth4_is_a_different_filter() {
    let b4 = msk_id(&["--lowpass", "6", "--filter", "butterworth4"]);
    let b2 = msk_id(&[
        "--lowpass",
        "6",
        "--filter",
        "butterworth4",
        "--filter-order",
        "2",
    ]);
    let opensim = reference("inverse_dynamics_6hz.sto");
    // achieved 0.40 and 0.36 of peak, mostly near the ends of the trial
    assert!(worst_share(&b4, &opensim) > 1e-2);
    assert!(worst_share(&b2, &b4) > 1e-3);
}

#[test]
fn filter_order_needs_the_butterworth_filter() {
    let out = spine(&[
        "msk",
        "id",
        "model.osim",
        "motion.mot",
        "--filter-order",
        "4",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--filter-order 4") && err.contains("butterworth4"),
        "{err}"
    );
    let help = spine(&["msk", "id", "--help"]);
    let text = String::from_utf8_lossy(&help.stdout);
    assert!(
        text.contains("opensim") && text.contains("butterworth4"),
        "{text}"
    );
}

/// With external loads, the defaults (`--lowpass 6`, OpenSim's filter, force-plate data used
/// as they are) equal OpenSim's InverseDynamicsTool at 6 Hz on the lumbar reference motion
/// (tools/opensim_reference.py); `--grf-lowpass 10` filters the plate data too.
#[test]
fn defaults_with_external_loads_equal_opensim_at_6_hz() {
    let root = workspace();
    let reference = root.join("components/musculoskeletal/tests/reference/lumbar-full-body");
    let motion = reference.join("motion.mot");
    let loads = reference.join("external_loads.xml");
    let run = |extra: &[&str]| {
        let mut options = vec!["--external-loads", loads.to_str().expect("path")];
        options.extend_from_slice(extra);
        msk_id_of(&motion, &options)
    };
    let opensim = Table::read(reference.join("inverse_dynamics_6hz.sto")).expect("reference");
    // achieved 6.9e-9 of peak (8-digit reference file)
    let share = worst_share(&run(&[]), &opensim);
    assert!(share < 5e-8, "defaults: {share:.2e} of peak");
    // achieved 1.1e-3 of peak: the smooth synthetic plate data barely change
    let share = worst_share(&run(&["--grf-lowpass", "10"]), &opensim);
    assert!(share > 1e-4, "--grf-lowpass 10: {share:.2e} of peak");
}

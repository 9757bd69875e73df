//! `spine fe validate --mesh coarse`: the lumbar FE validation suite end to end, as CI runs it.

use std::process::Command;

fn spine() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spine"))
}

/// The checked rows of `spine fe validate --mesh coarse [extra]`: (exit code, (row, passed)),
/// the output folder, and stdout.
fn checked_rows(extra: &[&str]) -> (Option<i32>, Vec<(String, bool)>, tempfile::TempDir, String) {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = spine()
        .args(["fe", "validate", "--mesh", "coarse", "--quiet", "--out"])
        .arg(dir.path())
        .args(extra)
        .output()
        .expect("run spine");
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let rows = stdout
        .lines()
        .filter(|l| l.ends_with(" pass") || l.ends_with(" FAIL"))
        .map(|l| {
            let quantity = l.split(" (").next().unwrap_or(l).to_string();
            (quantity, l.ends_with(" pass"))
        })
        .collect();
    (out.status.code(), rows, dir, stdout)
}

/// Asserts the 17 checked rows (12 stiffness, the pressure, 4 ranges of motion) and that
/// exactly the rows of `failing` fail (exit code 1 then).
fn assert_rows(extra: &[&str], failing: &[&str]) -> tempfile::TempDir {
    let (code, rows, dir, stdout) = checked_rows(extra);
    assert_eq!(code, Some(i32::from(!failing.is_empty())), "{stdout}");
    assert_eq!(rows.len(), 17, "{stdout}");
    for direction in ["flexion", "extension", "lateral_bending", "axial_rotation"] {
        let row = format!("L1_L5 range of motion {direction} at 7.5 N*m");
        assert!(rows.iter().any(|(q, _)| *q == row), "{row}\n{stdout}");
    }
    for (quantity, passed) in &rows {
        let known = failing.contains(&quantity.as_str());
        assert_eq!(!passed, known, "{quantity}\n{stdout}");
    }
    dir
}

/// The default parameter file, calibrated to Table 1 as `spine fe validate` reads it: the
/// lateral bending stiffness of L2-L3 to L4-L5 (61-67 % of Table 1) and the axial rotation
/// stiffness of L3-L4 and L4-L5 (68 %) are below its -25 % bound; every other checked row,
/// the four ranges of motion included, passes (docs/tissue-lumbar-model.md, *Calibration*).
#[test]
fn fe_validate_coarse_default_table_and_every_file() {
    let failing = [
        "L2_L3 stiffness lateral_bending",
        "L3_L4 stiffness lateral_bending",
        "L4_L5 stiffness lateral_bending",
        "L3_L4 stiffness axial_rotation",
        "L4_L5 stiffness axial_rotation",
    ];
    let dir = assert_rows(&[], &failing);
    for name in [
        "lumbar-joints.xml",
        "validation.csv",
        "moment_rotation.csv",
        "levels.csv",
        "compression_L2_L3.csv",
        "pressure_L4_L5.csv",
        "moment_rotation_L1_L5.svg",
        "rhythm.svg",
        "compression_L2_L3.svg",
        "pressure_L4_L5.svg",
    ] {
        let p = dir.path().join(name);
        assert!(p.is_file(), "{name} missing");
    }
    // lumbar-joints.xml: four levels (no L5_S1), the rhythm of each DOF sums to 1.
    let xml = std::fs::read_to_string(dir.path().join("lumbar-joints.xml")).expect("xml");
    assert!(xml.contains("<LumbarJoints source=\"spine fe validate, mesh=coarse, "));
    assert!(!xml.contains("L5_S1"));
    let mut sums = [0.0; 3];
    let mut levels = 0;
    for line in xml
        .lines()
        .filter(|l| l.trim_start().starts_with("<Rhythm"))
    {
        levels += 1;
        for (k, dof) in ["flexion_extension", "lateral_bending", "axial_rotation"]
            .iter()
            .enumerate()
        {
            let key = format!("{dof}=\"");
            let a = line.find(&key).expect("attribute") + key.len();
            let b = line[a..].find('"').expect("quote") + a;
            let v: f64 = line[a..b].parse().expect("number");
            assert!(v > 0.0 && v < 1.0, "{line}");
            sums[k] += v;
        }
    }
    assert_eq!(levels, 4);
    for s in sums {
        assert!((s - 1.0).abs() < 1e-5, "rhythm sums {sums:?}");
    }
    // The SVGs are well-formed enough to start and end as SVG documents.
    let svg = std::fs::read_to_string(dir.path().join("moment_rotation_L1_L5.svg")).expect("svg");
    assert!(svg.starts_with("<svg ") && svg.trim_end().ends_with("</svg>"));
}

/// The alternative parameter file with the nearly incompressible annulus (κ 0.26, D 0.025
/// MPa⁻¹, facet angles and tip gaps retuned; docs/tissue-lumbar-model.md, *An alternative
/// calibration*): every checked row passes at the coarse mesh, exit code 0.
#[test]
fn fe_validate_coarse_nearly_incompressible_file_passes_every_row() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/tissue/lumbar-fe-parameters-nearly-incompressible.xml"
    );
    assert!(std::path::Path::new(file).is_file(), "{file}");
    assert_rows(&["--parameters", file], &[]);
}

#[test]
fn fe_validate_bad_parameter_file_is_bad_input_with_its_position() {
    let dir = tempfile::tempdir().expect("temp dir");
    let bad = dir.path().join("p.xml");
    let text = spine_tissue::lumbar::DEFAULT_PARAMETERS_XML.replace("kappa=\"", "kappa=\"x");
    std::fs::write(&bad, text).expect("write");
    let out = spine()
        .args(["fe", "validate", "--mesh", "coarse", "--parameters"])
        .arg(&bad)
        .arg("--out")
        .arg(dir.path())
        .output()
        .expect("run spine");
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("p.xml:") && stderr.contains("kappa"),
        "{stderr}"
    );
}

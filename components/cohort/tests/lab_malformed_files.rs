//! The catalogue of lab files as labs export them, each read as documented (docs/cohort.md,
//! "Malformed lab files") or refused with a message naming the file and the line/column,
//! the sample or the column.

use std::path::Path;

use spine_api::storage::Table;
use spine_cohort::lab::coordinate_map::CoordinateMap;
use spine_musculoskeletal::io::{
    AppliedLoads, CoordinateMotion, CoordinateMotionSettings, CoordinateSpec, ExternalLoads,
    ExternalLoadsSettings,
};
use spine_musculoskeletal::reader::read_osim;

const HEADER: &str =
    "lab\nversion=1\nnRows=6\nnColumns=2\ninDegrees=no\nendheader\ntime\tknee_angle_r\n";

fn body(rows: &[(&str, &str)]) -> String {
    let mut s = HEADER.to_string();
    for (t, v) in rows {
        s.push_str(&format!("{t}\t{v}\n"));
    }
    s
}

fn parse_err(text: &str) -> String {
    Table::parse(text, Path::new("lab.mot"))
        .expect_err("must be refused")
        .to_string()
}

fn motion_err(text: &str) -> String {
    let t = Table::parse(text, Path::new("lab.mot")).expect("table reads");
    let specs = [CoordinateSpec {
        name: "knee_angle_r".into(),
        rotational: true,
        default_value: 0.0,
    }];
    CoordinateMotion::from_table(
        &t,
        Path::new("lab.mot"),
        &specs,
        &CoordinateMotionSettings::default(),
    )
    .expect_err("must be refused")
    .to_string()
}

#[test]
fn malformed_lab_files_are_handled_or_refused_clearly() {
    let ok = [
        ("0", "0.1"),
        ("0.01", "0.2"),
        ("0.02", "0.3"),
        ("0.03", "0.3"),
        ("0.04", "0.3"),
        ("0.05", "0.3"),
    ];
    // 1. old-style (SIMM / OpenSim 1) .mot header without version= and inDegrees=: read,
    //    angles taken as degrees as OpenSim does for legacy .mot files
    let old = Table::parse(
        "lab\nnRows=2\nnColumns=2\nendheader\ntime\tx\n0\t1\n0.01\t2\n",
        Path::new("lab.mot"),
    )
    .expect("old header");
    assert!(old.in_degrees && old.rows.len() == 2);
    // 2. no endheader line: refused naming the line
    assert_eq!(
        parse_err("lab\nversion=1\nnRows=1\nnColumns=2\ntime\tx\n0\t1\n"),
        "lab.mot:7: missing end of header block: no line 'endheader' found"
    );
    // 3. NaN gap: refused naming line, column and time (gaps must be filled by the lab);
    // 4. an empty cell (a gap exported as nothing): refused naming the line;
    // 5. text in a number cell
    for (row, value, message) in [
        (1, "NaN", "lab.mot:9:6: column 'knee_angle_r' at time 0.01: expected a finite number, found 'NaN'"),
        (1, "", "lab.mot:9: expected 2 values (one per column label, including time), found 1"),
        (2, "n/a", "lab.mot:10:6: column 'knee_angle_r' at time 0.02: expected a finite number, found 'n/a'"),
    ] {
        let mut rows = ok;
        rows[row].1 = value;
        assert_eq!(parse_err(&body(&rows)), message, "value {value:?}");
    }
    // 6. the same column label twice
    assert_eq!(
        parse_err(
            "lab\nversion=1\nnRows=1\nnColumns=3\ninDegrees=no\nendheader\ntime\tx\tx\n0\t1\t2\n"
        ),
        "lab.mot:7:6: column label 'x' appears more than once"
    );
    // 7. duplicate time stamps: the table reads, the coordinate pipeline refuses (sample, time);
    // 8. non-monotonic time stamps
    let with_times = |times: &[(usize, &'static str)]| {
        let mut rows = ok;
        for (k, t) in times {
            rows[*k].0 = t;
        }
        body(&rows)
    };
    assert_eq!(
        motion_err(&with_times(&[(1, "0")])),
        "lab.mot: signal 'knee_angle_r': time is not strictly increasing at sample 1 (0 s)"
    );
    assert!(
        motion_err(&with_times(&[(1, "0.02"), (2, "0.01")])).starts_with(
            "lab.mot: signal 'knee_angle_r': sample 1 at time 0.02 s breaks the sampling grid"
        )
    );
}

#[test]
fn units_and_several_plates_are_handled() {
    let model = read_osim(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/models/lumbar-full-body.osim"),
    )
    .expect("model")
    .model;
    // 9. millimetres vs metres, 10. degrees vs radians: a coordinate map states the unit
    let map = CoordinateMap::parse(
        "<CoordinateMap>\n  <map from=\"PelvisY\" to=\"pelvis_ty\" unit=\"mm\"/>\n  <map from=\"Knee\" to=\"knee_angle_r\" unit=\"deg\"/>\n</CoordinateMap>",
        Path::new("map.xml"),
        Some(&model),
    )
    .expect("map");
    let mut t = Table::new("lab", vec!["PelvisY".into(), "Knee".into()]);
    t.push_row(0.0, vec![940.0, 90.0]).expect("row");
    let m = map.apply(&t, Path::new("lab.mot"), &model).expect("mapped");
    assert_eq!(m.labels, ["pelvis_ty", "knee_angle_r"]);
    assert!(
        (m.rows[0][0] - 0.94).abs() < 1e-15
            && (m.rows[0][1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15
    );
    // 11. several force plates with their own prefixes: each ExternalForce takes the three
    //     columns starting with its identifier (the committed cohort's `1_`/`2_` plates)
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/sit-to-stand/cohort/AB1");
    let loads = ExternalLoads::read(dir.join("AB1_T1_loads.xml")).expect("loads");
    let names: Vec<&str> = model.bodies.iter().map(|b| b.name.as_str()).collect();
    let applied =
        AppliedLoads::read(&loads, &names, &ExternalLoadsSettings::default()).expect("two plates");
    assert_eq!(applied.len(), 2);
    // 12. an identifier that matches no plate's columns: refused naming the force and the
    //     columns it found
    let text = std::fs::read_to_string(dir.join("AB1_T1_loads.xml")).expect("xml");
    let bad = ExternalLoads::parse(
        &text.replace("2_ground_force_v<", "3_ground_force_v<"),
        &dir.join("bad.xml"),
    )
    .expect("xml parses");
    let e = AppliedLoads::read(&bad, &names, &ExternalLoadsSettings::default())
        .expect_err("no plate 3");
    assert!(e.to_string().contains("3_ground_force_v"), "{e}");
}

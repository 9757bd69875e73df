//! A lab trial in a study: a gait2392-style export (one lumbar joint, every angle in degrees,
//! extra foot coordinates), recorded from 0.5 s before lift-off while seated, made here from
//! the committed AB1 trial; with a coordinate map and `events="detect"` the study runner
//! prepares it (levels by the rhythm, cut to lift-off → upright standing), the component gets
//! the prepared files and the grid spans the cut trial. Bad lab input fails its trial naming
//! the scenario line and the data file.

mod common;

use spine_api::storage::Table;
use spine_api::study::{TRIAL_EXTERNAL_LOADS, TRIAL_GRF, TRIAL_MOTION};
use spine_api::{
    ComponentType, Fmi2Result, Instance, InstantiateArgs, ModelDescription, Simulator, Status,
    Variables,
};
use spine_master::registry::Registry;
use spine_master::study::{run_study, StudySettings, TrialStatus};
use spine_master::{Scenario, System};
use std::path::{Path, PathBuf};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `test.lab`: outputs the trial motion's `lumbar_extension` (rad) at the current time
/// (linear interpolation) and 1 if the GRF and ExternalLoads files it was given exist.
const LAB: ComponentType = ComponentType {
    name: "test.lab",
    model_description: description,
    instantiate: |args: &InstantiateArgs| {
        Ok(Box::new(Instance::new(
            description(),
            args.clone(),
            |_| Ok(Echo::default()),
        )?))
    },
};

fn description() -> ModelDescription {
    common::study_description(
        "test.lab",
        "lab study test",
        &[("lumbar", "rad"), ("loads", "")],
        Vec::new(),
    )
}

#[derive(Default)]
struct Echo {
    lumbar: common::MotionColumn,
}

impl Simulator for Echo {
    fn initialize(&mut self, t: f64, v: &mut Variables) -> Fmi2Result {
        self.lumbar = common::MotionColumn::read(v.string(TRIAL_MOTION), Some("lumbar_extension"))?;
        let files = [v.string(TRIAL_GRF), v.string(TRIAL_EXTERNAL_LOADS)];
        let loads = files.iter().all(|f| Path::new(f).is_file());
        v.set("lumbar", self.lumbar.at(t));
        v.set("loads", f64::from(u8::from(loads)));
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, v: &mut Variables) -> Fmi2Result<Status> {
        v.set("lumbar", self.lumbar.at(t + h));
        Ok(Status::Ok)
    }
    fn save_state(&self, _out: &mut Vec<u8>) {}
    fn restore_state(&mut self, _bytes: &[u8]) -> Fmi2Result {
        Ok(())
    }
}

/// Samples of quiet sitting before lift-off (0.5 s at 120 Hz, and at 1 200 Hz for the plates).
const SEATED: usize = 60;

/// The committed AB1 trial as a gait2392-style lab export with a seated prefix: angles in
/// degrees (the single lumbar joint's `lumbar_extension/bending/rotation` too), pelvis
/// translations in m, `subtalar_angle_*` and `mtp_angle_*` columns the default model lacks;
/// the participant sits still holding the lift-off posture, then rises. The plates carry
/// 0.3 → 0.95 BW while seated, then the committed ground reactions.
fn lab_files(dir: &Path) -> (PathBuf, PathBuf, PathBuf) {
    let cohort = repo().join("scenarios/sit-to-stand/cohort/AB1");
    let t = Table::read(cohort.join("AB1_T1.mot")).unwrap();
    let mut labels = t.labels.clone();
    labels.extend(
        [
            "subtalar_angle_r",
            "mtp_angle_r",
            "subtalar_angle_l",
            "mtp_angle_l",
        ]
        .map(String::from),
    );
    let mut lab = Table::new("AB1_T1_gait2392", labels);
    lab.in_degrees = true;
    let degrees = |row: &[f64]| -> Vec<f64> {
        let mut r: Vec<f64> = row
            .iter()
            .zip(&t.labels)
            .map(|(v, l)| {
                if ["pelvis_tx", "pelvis_ty", "pelvis_tz"].contains(&l.as_str()) {
                    *v
                } else {
                    v.to_degrees()
                }
            })
            .collect();
        r.extend([0.0; 4]);
        r
    };
    for k in (1..=SEATED).rev() {
        lab.push_row(-(k as f64) / 120.0, degrees(&t.rows[0]))
            .unwrap();
    }
    for (time, row) in t.time.iter().zip(&t.rows) {
        lab.push_row(*time, degrees(row)).unwrap();
    }
    let motion = dir.join("AB1_T1_lab.mot");
    lab.write(&motion).unwrap();

    let grf = Table::read(cohort.join("AB1_T1_grf.mot")).unwrap();
    let bw = 70.0 * 9.80665;
    let mut seated = Table::new("AB1_T1_lab_grf", grf.labels.clone());
    for k in (1..=10 * SEATED).rev() {
        let time = -(k as f64) / 1200.0;
        let share = 0.95 - 0.65 * (-time / 0.5);
        let row: Vec<f64> = grf
            .labels
            .iter()
            .zip(&grf.rows[0])
            .map(|(l, v)| match l.as_str() {
                "1_ground_force_vy" | "2_ground_force_vy" => 0.5 * share * bw,
                l if l.contains("force_v") || l.contains("torque") => 0.0,
                _ => *v,
            })
            .collect();
        seated.push_row(time, row).unwrap();
    }
    for (time, row) in grf.time.iter().zip(&grf.rows) {
        seated.push_row(*time, row.clone()).unwrap();
    }
    let grf_file = dir.join("AB1_T1_lab_grf.mot");
    seated.write(&grf_file).unwrap();
    let loads = std::fs::read_to_string(cohort.join("AB1_T1_loads.xml"))
        .unwrap()
        .replace("AB1_T1_grf.mot", "AB1_T1_lab_grf.mot");
    let loads_file = dir.join("AB1_T1_lab_loads.xml");
    std::fs::write(&loads_file, loads).unwrap();
    (motion, grf_file, loads_file)
}

/// The single lumbar joint onto the default model's total trunk–pelvis coordinates (typed
/// Coupled, so OpenSim would not convert their degrees; the map does).
const MAP: &str = r#"<CoordinateMap>
  <map from="lumbar_extension" to="lumbar_extension"/>
  <map from="lumbar_bending" to="lumbar_bending"/>
  <map from="lumbar_rotation" to="lumbar_rotation"/>
</CoordinateMap>
"#;

fn scenario(dir: &Path, trials: &str) -> Scenario {
    let xml = format!(
        r#"<scenario name="lab-study" version="1">
  <components><component id="c" type="test.lab"/></components>
  <connections/>
  <study normalize="50" model="{model}">
    <participant id="AB1" group="AB" height="1.75" mass="70" amputation="none">
{trials}
    </participant>
  </study>
  <outputs dir="out" timeseries="csv">
    <record variable="c.lumbar"/><record variable="c.loads"/>
  </outputs>
</scenario>"#,
        model = repo()
            .join("scenarios/models/lumbar-full-body.osim")
            .display()
    );
    let file = dir.join("study.xml");
    std::fs::write(&file, xml).unwrap();
    Scenario::from_file(&file).unwrap()
}

fn run(scenario: &Scenario, dir: &Path) -> Vec<TrialStatus> {
    let registry = Registry::builtin().with(LAB);
    let system = System::resolve_with(scenario, &registry).unwrap();
    spine_master::study::check_study_parameters(&system).unwrap();
    let settings = StudySettings {
        jobs: 2,
        force: true,
    };
    run_study(scenario, &system, &dir.join("out"), &settings, &|_| {})
        .into_iter()
        .map(|o| o.status)
        .collect()
}

/// Rhythm shares per level from `scenarios/models/lumbar-joints.xml`: (level, [flexion–
/// extension, lateral bending, axial rotation]).
fn rhythm() -> Vec<(String, [f64; 3])> {
    let text = std::fs::read_to_string(repo().join("scenarios/models/lumbar-joints.xml")).unwrap();
    let attr = |s: &str, name: &str| -> f64 {
        let a = s.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
        s[a..a + s[a..].find('"').unwrap()].parse().unwrap()
    };
    text.split("<Level joint=\"")
        .skip(1)
        .map(|l| {
            let level = l[..l.find('"').unwrap()].to_string();
            let r = &l[l.find("<Rhythm").unwrap()..];
            let shares =
                ["flexion_extension", "lateral_bending", "axial_rotation"].map(|n| attr(r, n));
            (level, shares)
        })
        .collect()
}

/// A sacral marker `S2` on the pelvis origin (pelvis_tx, pelvis_ty, pelvis_tz of the lab
/// motion), written as a lab's `.trc` in millimetres, Y up.
fn sacral_marker(motion: &Path, trc: &Path) {
    let t = Table::read(motion).unwrap();
    let c = ["pelvis_tx", "pelvis_ty", "pelvis_tz"].map(|n| t.column(n).unwrap());
    let n = t.time.len();
    let mut text = format!(
        "PathFileType\t4\t(X/Y/Z)\tAB1_T1.trc\nDataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n120\t120\t{n}\t1\tmm\nFrame#\tTime\tS2\t\t\n\t\tX1\tY1\tZ1\n"
    );
    for (k, time) in t.time.iter().enumerate() {
        text += &format!(
            "{}\t{time}\t{}\t{}\t{}\n",
            k + 1,
            1000.0 * c[0][k],
            1000.0 * c[1][k],
            1000.0 * c[2][k]
        );
    }
    std::fs::write(trc, text).unwrap();
}

#[test]
fn a_lab_trial_is_mapped_cut_to_its_events_and_run() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (motion, grf, loads) = lab_files(dir);
    std::fs::write(dir.join("map.xml"), MAP).unwrap();
    let trial = |id: &str, lift_off: &str| {
        format!(
            r#"      <trial id="{id}" motion="{}" grf="{}" external_loads="{}" coordinate_map="map.xml" events="detect"{lift_off}/>"#,
            motion.display(),
            grf.display(),
            loads.display()
        )
    };
    sacral_marker(&motion, &dir.join("AB1_T1.trc"));
    let trials = [
        trial("pelvis", r#" lift_off="pelvis""#),
        trial("plates", ""),
        trial("marker", r#" markers="AB1_T1.trc" lift_off="marker:S2""#),
    ]
    .join("\n");
    let scenario = scenario(dir, &trials);
    let status = run(&scenario, dir);
    assert_eq!(
        status,
        [TrialStatus::Done, TrialStatus::Done, TrialStatus::Done]
    );

    let out = dir.join("out/AB1");
    let original =
        Table::read(repo().join("scenarios/sit-to-stand/cohort/AB1/AB1_T1.mot")).unwrap();
    let rhythm = rhythm();
    for id in ["pelvis", "plates", "marker"] {
        let prepared = Table::read(out.join(format!("{id}.prepared.mot"))).unwrap();
        assert!(!prepared.in_degrees);
        // the cut starts at the known lift-off (the committed trial's first sample, t = 0):
        // achieved exactly for the pelvis and the plates, one sample early for the 6 Hz
        // filtered marker (the filter spreads the start of the rise); bound one sample
        let start = prepared.time[0];
        assert!(
            start.abs() < 1.0 / 120.0 + 1e-9,
            "{id}: the cut starts at {start} s"
        );
        // and ends at upright standing, inside the committed trial (achieved 0.20 s before
        // its end, where the trunk speed falls below 0.05 m/s)
        let stop = *prepared.time.last().unwrap();
        let end = *original.time.last().unwrap();
        assert!(
            stop <= end + 1e-9 && stop > end - 0.3,
            "{id}: ends at {stop} s, motion at {end} s"
        );

        // the mapped totals are the committed radians (the lab's degrees written to 16
        // digits: achieved ~1e-15 rad; bound 1e-12)
        // the original row at each prepared time (the seated samples hold row 0)
        let row_of = |t: f64| {
            original
                .time
                .iter()
                .position(|to| (to - t).abs() < 1e-9)
                .unwrap_or_else(|| {
                    assert!(t < 0.0, "{id}: no original sample at {t} s");
                    0
                })
        };
        for name in [
            "lumbar_extension",
            "lumbar_bending",
            "lumbar_rotation",
            "pelvis_tilt",
            "pelvis_ty",
            "knee_angle_r",
        ] {
            let (a, b) = (
                prepared.column(name).unwrap(),
                original.column(name).unwrap(),
            );
            for (k, x) in a.iter().enumerate() {
                let want = b[row_of(prepared.time[k])];
                assert!(
                    (x - want).abs() < 1e-12,
                    "{id} {name} row {k}: {x} vs {want}"
                );
            }
        }
        // every level L1/L2 … L4/L5 is its rhythm share × the lumbar angle (L5/S1 is the
        // joint's own TransformAxis, not a coordinate); achieved to round-off, bound 1e-12 rad
        let totals = ["lumbar_extension", "lumbar_bending", "lumbar_rotation"]
            .map(|n| prepared.column(n).unwrap());
        let mut levels = 0;
        for (level, shares) in &rhythm {
            for (dof, (suffix, share)) in ["Flex_Ext", "Lat_Bending", "axial_rotation"]
                .iter()
                .zip(shares)
                .enumerate()
            {
                let Some(c) = prepared.column(&format!("{level}_{suffix}")) else {
                    assert_eq!(level, "L5_S1", "{level}_{suffix} missing");
                    continue;
                };
                levels += 1;
                for (k, x) in c.iter().enumerate() {
                    let want = share * totals[dof][k];
                    assert!(
                        (x - want).abs() < 1e-12,
                        "{id} {level}_{suffix} row {k}: {x} vs {want}"
                    );
                }
            }
        }
        assert_eq!(levels, 12);
        // the foot coordinates of the other model are not the default model's
        assert!(prepared.column("subtalar_angle_r").is_none());

        // the ground reactions span the cut motion; the ExternalLoads name them
        let g = Table::read(out.join(format!("{id}.prepared_grf.mot"))).unwrap();
        assert!(g.time[0] <= start + 1e-9 && *g.time.last().unwrap() >= stop - 1e-9);
        assert!(
            g.time[0] > start - 1.5 / 1200.0,
            "{id}: GRF from {} s",
            g.time[0]
        );
        let xml = std::fs::read_to_string(out.join(format!("{id}.prepared_loads.xml"))).unwrap();
        assert!(
            xml.contains(&format!("<datafile>{id}.prepared_grf.mot</datafile>")),
            "{xml}"
        );

        // the grid: 50 points from lift-off to upright standing, the component read the
        // prepared motion (its lumbar_extension at the grid's samples) and had the loads
        let csv = std::fs::read_to_string(out.join(format!("{id}.csv"))).unwrap();
        let rows: Vec<Vec<f64>> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 50);
        assert!((rows[0][0] - start).abs() < 1e-12 && (rows[49][0] - stop).abs() < 1e-9);
        assert!((rows[0][1] - totals[0][0]).abs() < 1e-12);
        assert!(
            rows.iter().all(|r| r[2] == 1.0),
            "GRF and ExternalLoads given"
        );
    }
}

#[test]
fn bad_lab_input_fails_its_trial_naming_the_scenario_line_and_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (motion, grf, loads) = lab_files(dir);
    // a recording that starts after lift-off: the pelvis is already rising
    let t = Table::read(&motion).unwrap();
    let late = Table {
        time: t.time[SEATED + 10..].to_vec(),
        rows: t.rows[SEATED + 10..].to_vec(),
        ..t.clone()
    };
    late.write(dir.join("late.mot")).unwrap();
    std::fs::write(dir.join("map.xml"), MAP).unwrap();
    std::fs::write(
        dir.join("bad_map.xml"),
        "<CoordinateMap>\n  <map from=\"lumbar_extension\" to=\"back_flexion\"/>\n</CoordinateMap>\n",
    )
    .unwrap();
    let trials = format!(
        r#"      <trial id="late" motion="late.mot" coordinate_map="map.xml" events="detect" lift_off="pelvis"/>
      <trial id="map" motion="{}" grf="{}" external_loads="{}" coordinate_map="bad_map.xml" events="detect"/>"#,
        motion.display(),
        grf.display(),
        loads.display()
    );
    let scenario = scenario(dir, &trials);
    let status = run(&scenario, dir);
    let xml = dir.join("study.xml");
    let TrialStatus::Failed(late) = &status[0] else {
        panic!("{:?}", status[0])
    };
    assert!(
        late.starts_with(&format!("{}:6:7: trial late: ", xml.display()))
            && late.contains("late.mot: lift-off from the pelvis: the pelvis is already rising at the first sample"),
        "{late}"
    );
    let TrialStatus::Failed(map) = &status[1] else {
        panic!("{:?}", status[1])
    };
    assert!(
        map.contains("bad_map.xml:2:3: the model has no coordinate back_flexion"),
        "{map}"
    );

    // at reading: a lab trial needs the study's model; unknown event modes are refused
    let no_model = std::fs::read_to_string(&xml).unwrap().replace(
        &format!(
            " model=\"{}\"",
            repo()
                .join("scenarios/models/lumbar-full-body.osim")
                .display()
        ),
        "",
    );
    let e = Scenario::from_str(&no_model, &xml).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!("{}:6:7: ", xml.display())) && e.contains("needs <study model="),
        "{e}"
    );
    let bad = std::fs::read_to_string(&xml)
        .unwrap()
        .replace("events=\"detect\" lift_off=\"pelvis\"", "events=\"guess\"");
    let e = Scenario::from_str(&bad, &xml).unwrap_err().to_string();
    assert!(
        e.contains("events=\"guess\" is not one of detect, given"),
        "{e}"
    );
}

#[test]
fn the_lab_trial_runs_through_spine_run_with_the_msk_component() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (motion, grf, loads) = lab_files(dir);
    std::fs::write(dir.join("map.xml"), MAP).unwrap();
    let xml = format!(
        r#"<scenario name="lab-msk" version="1">
  <components><component id="msk" type="msk.lumbar"/></components>
  <connections/>
  <study normalize="20" model="{model}">
    <participant id="AB1" group="AB" height="1.75" mass="70" amputation="none">
      <trial id="T1" motion="{motion}" grf="{grf}" external_loads="{loads}" coordinate_map="map.xml" events="detect"/>
    </participant>
  </study>
  <outputs dir="out" timeseries="csv">
    <record variable="msk.L4_L5.compression_bw"/>
  </outputs>
</scenario>"#,
        model = repo()
            .join("scenarios/models/lumbar-full-body.osim")
            .display(),
        motion = motion.display(),
        grf = grf.display(),
        loads = loads.display()
    );
    let file = dir.join("lab-msk.xml");
    std::fs::write(&file, xml).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_spine"))
        .args(["run", file.to_str().unwrap(), "--quiet", "--jobs", "1"])
        .output()
        .expect("spine runs");
    assert!(
        out.status.success(),
        "spine run failed:\n{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = std::fs::read_to_string(dir.join("out/AB1/T1.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 20);
    // the grid starts at the detected lift-off (the committed trial's t = 0), not at the
    // recording's start 0.5 s before
    assert!(
        rows[0][0].abs() < 1.0 / 120.0,
        "grid starts at {} s",
        rows[0][0]
    );
    let peak = rows.iter().map(|r| r[1]).fold(f64::MIN, f64::max);
    // as for the committed trial itself (master/tests/msk_component.rs): a few body weights
    assert!(
        (1.5..5.0).contains(&peak),
        "peak L4-L5 compression {peak} BW"
    );
}

#[test]
fn spine_cohort_prepare_prints_the_events_of_a_studys_lab_trials() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let (motion, grf, loads) = lab_files(dir);
    std::fs::write(dir.join("map.xml"), MAP).unwrap();
    let trials = format!(
        r#"      <trial id="T1" motion="{}" grf="{}" external_loads="{}" coordinate_map="map.xml" events="detect"/>
      <trial id="late" motion="{}" coordinate_map="map.xml" events="detect"/>"#,
        motion.display(),
        grf.display(),
        loads.display(),
        repo()
            .join("scenarios/sit-to-stand/cohort/AB1/AB1_T2.mot")
            .display()
    );
    scenario(dir, &trials);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_spine"))
        .args(["cohort", "prepare"])
        .arg(dir.join("study.xml"))
        .output()
        .expect("spine runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // the committed T2 starts at lift-off: no seated part, the pelvis rule refuses it
    assert_eq!(out.status.code(), Some(1), "{stdout}\n{stderr}");
    assert!(
        stderr.contains("AB1 late: ")
            && stderr.contains("study.xml:7:7: trial late: ")
            && stderr.contains("the recording starts after lift-off"),
        "{stderr}"
    );
    let row = stdout
        .lines()
        .find(|l| l.starts_with("AB1\tT1\t"))
        .unwrap_or_else(|| panic!("{stdout}"));
    let cells: Vec<&str> = row.split('\t').collect();
    // lift-off from the plates at the committed trial's first sample
    assert_eq!(cells[2], "0.0000", "{row}");
    let upright: f64 = cells[3].parse().unwrap();
    assert!((0.8..1.3).contains(&upright), "{row}");
    assert!(Path::new(cells[5]).is_file(), "{row}");
    assert!(cells[5].ends_with("out/AB1/T1.prepared.mot"), "{row}");
}

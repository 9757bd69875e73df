//! The shipped sit-to-stand scenarios through the `spine` command as a user runs them:
//!
//! - `scenarios/sit-to-stand-quick.xml` (AB1 T1, coupled MSK → FE, coarse mesh) gives the same
//!   bytes with both components in-process (as shipped), in separate processes, as FMUs
//!   (`kind="fmu"`, the FMUs packed here by tools/build_fmus.sh), and as
//!   FMUs in separate processes;
//! - `scenarios/sit-to-stand.xml` at `--set tissue.mesh=coarse` runs end to end: all 40
//!   trials complete, every recorded outcome is finite and the report has every section with
//!   nothing missing. It takes minutes, so it is `#[ignore]`d here and `.ci/run` runs it
//!   explicitly (`cargo test --release -p spine-master --test sit_to_stand -- --ignored`).
//!
//! Every test uses an iceoryx2 domain of its own (`SPINE_IPC_DOMAIN`), so it can check that
//! no shared-memory file is left behind.

#[path = "common/domain.rs"]
mod domain;

use domain::assert_clean;
use spine_host::Domain;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

const SPINE: &str = env!("CARGO_BIN_EXE_spine");

fn scenarios() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../scenarios")
        .canonicalize()
        .unwrap()
}

/// A shipped scenario's text with its cohort paths made absolute (so a variant can live in a
/// temporary folder) and each `(from, to)` replacement made (each must occur).
fn variant(dir: &Path, shipped: &str, name: &str, replace: &[(&str, String)]) -> PathBuf {
    let path = scenarios().join(shipped);
    let mut text = std::fs::read_to_string(&path).unwrap();
    let cohort = "\"sit-to-stand/cohort/";
    assert!(text.contains(cohort));
    text = text.replace(
        cohort,
        &format!("\"{}/sit-to-stand/cohort/", scenarios().display()),
    );
    for (from, to) in replace {
        assert!(text.contains(from), "{shipped} changed: no {from}");
        text = text.replace(from, to);
    }
    let file = dir.join(format!("{name}.xml"));
    std::fs::write(&file, text).unwrap();
    file
}

fn spine_run(file: &Path, out: &Path, d: &Domain, extra: &[&str]) -> Output {
    let o = Command::new(SPINE)
        .arg("run")
        .arg(file)
        .arg("--out")
        .arg(out)
        .arg("--quiet")
        .args(extra)
        .env(spine_host::DOMAIN_ENV, d.name.as_deref().unwrap_or(""))
        .env_remove(spine_host::HOST_ENV)
        .output()
        .expect("spine runs");
    assert!(
        o.status.success(),
        "{}: {}",
        file.display(),
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// msk.lumbar and tissue.lumbar packed as FMUs by the documented command,
/// tools/build_fmus.sh (built once per test binary, into this build's target folder):
/// (folder, msk FMU, tissue FMU).
fn fmus() -> &'static (tempfile::TempDir, PathBuf, PathBuf) {
    static FMUS: OnceLock<(tempfile::TempDir, PathBuf, PathBuf)> = OnceLock::new();
    FMUS.get_or_init(|| {
        // target/release/deps/<test> → target
        let exe = std::env::current_exe().unwrap();
        let target = exe.ancestors().nth(3).unwrap().to_path_buf();
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let dir = tempfile::tempdir().unwrap();
        let status = Command::new("bash")
            .arg(root.join("tools/build_fmus.sh"))
            .arg(dir.path())
            .env("CARGO_TARGET_DIR", &target)
            .status()
            .expect("bash runs tools/build_fmus.sh");
        assert!(status.success(), "tools/build_fmus.sh failed");
        let msk = dir.path().join("spine_msk_lumbar.fmu");
        let tissue = dir.path().join("spine_tissue_lumbar.fmu");
        assert!(
            msk.is_file() && tissue.is_file(),
            "{}",
            dir.path().display()
        );
        (dir, msk, tissue)
    })
}

#[test]
fn quick_scenario_is_bit_identical_in_process_separate_and_as_fmus() {
    let dir = tempfile::tempdir().unwrap();
    let d = domain::domain("sts", "quick");
    let (_, msk_fmu, tissue_fmu) = fmus();
    let msk = r#"<component id="msk" type="msk.lumbar"/>"#;
    let tissue = r#"<component id="tissue" type="tissue.lumbar">"#;
    let as_fmu = |process: &str| {
        vec![
            (
                msk,
                format!(
                    r#"<component id="msk" kind="fmu" path="{}"{process}/>"#,
                    msk_fmu.display()
                ),
            ),
            (
                tissue,
                format!(
                    r#"<component id="tissue" kind="fmu" path="{}"{process}>"#,
                    tissue_fmu.display()
                ),
            ),
        ]
    };
    let quick = "sit-to-stand-quick.xml";
    let runs = [
        ("in-process", variant(dir.path(), quick, "inproc", &[])),
        (
            "separate processes",
            variant(
                dir.path(),
                quick,
                "separate",
                &[
                    (msk, msk.replace("/>", r#" process="separate"/>"#)),
                    (tissue, tissue.replace('>', r#" process="separate">"#)),
                ],
            ),
        ),
        ("FMUs", variant(dir.path(), quick, "fmu", &as_fmu(""))),
        (
            "FMUs in separate processes",
            variant(
                dir.path(),
                quick,
                "fmu-separate",
                &as_fmu(r#" process="separate""#),
            ),
        ),
    ];
    let mut expected: Option<Vec<u8>> = None;
    for (k, (how, file)) in runs.iter().enumerate() {
        let out = dir.path().join(format!("out{k}"));
        spine_run(file, &out, &d, &[]);
        let csv = read(&out.join("AB1/T1.csv"));
        let text = String::from_utf8_lossy(&csv);
        let header = text.lines().next().unwrap();
        // time, the 2 382 connected variables, L5-S1 and the outcomes, the FE outputs
        assert_eq!(header.split(',').count(), 1 + 2452, "{how}");
        assert_eq!(
            text.lines().count(),
            1 + 100,
            "{how}: 100 normalized points"
        );
        match &expected {
            None => expected = Some(csv),
            Some(e) => assert!(*e == csv, "AB1/T1.csv {how} differs from in-process"),
        }
    }
    assert_clean(d);
}

/// Every section of the report, every trial done, every recorded value finite.
#[test]
#[ignore = "minutes: run by .ci/run (cargo test --release -p spine-master --test sit_to_stand -- --ignored)"]
fn full_study_at_the_coarse_mesh_runs_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let d = domain::domain("sts", "study");
    let file = variant(dir.path(), "sit-to-stand.xml", "sit-to-stand", &[]);
    let out = dir.path().join("out");
    let o = spine_run(&file, &out, &d, &["--set", "tissue.mesh=coarse"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("failed:") && !err.contains("error"), "{err}");
    let mut trials = 0;
    for p in ["AB1", "AB2", "AB3", "AB4", "TTA1", "TTA2", "TTA3", "TTA4"] {
        for t in 1..=5 {
            let csv = String::from_utf8(read(&out.join(format!("{p}/T{t}.csv")))).unwrap();
            let mut lines = csv.lines();
            let header: Vec<&str> = lines.next().unwrap().split(',').collect();
            let mut rows = 0;
            for l in lines {
                for (name, x) in header.iter().zip(l.split(',')) {
                    let x: f64 = x.parse().unwrap();
                    assert!(x.is_finite(), "{p} T{t}: {name} = {x}");
                }
                rows += 1;
            }
            assert_eq!(rows, 100, "{p} T{t}");
            trials += 1;
        }
    }
    assert_eq!(trials, 40);
    for f in ["summary.csv", "groups.csv", "table2.csv", "table2_all.csv"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let html = String::from_utf8(read(&out.join("report.html"))).unwrap();
    for (id, _) in spine_master::report::SECTIONS {
        assert!(html.contains(&format!("<h2 id=\"{id}\">")), "section {id}");
    }
    assert!(
        !html.contains("class=\"missing\""),
        "something is missing from the report"
    );
    assert!(!html.contains("class=\"failed\""), "a trial failed");
    assert_clean(d);
}

/// The shipped study as the issue asks: the 8 × 5 committed trials with each participant's
/// height, mass, amputation and intact side from `participants.csv`, both components in
/// separate processes, the full mesh, 100 points, and every outcome of both components
/// recorded; the quick scenario is AB1 T1 alone, in-process, coarse.
#[test]
fn shipped_study_scenarios_hold_the_cohort_and_record_every_outcome() {
    use spine_master::scenario::{Process, Side};
    use spine_master::{Scenario, System};
    let study = Scenario::from_file(&scenarios().join("sit-to-stand.xml")).unwrap();
    let s = study.study.as_ref().unwrap();
    assert_eq!(s.normalize, 100);
    let csv =
        std::fs::read_to_string(scenarios().join("sit-to-stand/cohort/participants.csv")).unwrap();
    let side = |t: &str| match t {
        "left" => Some(Side::Left),
        "right" => Some(Side::Right),
        _ => None,
    };
    let rows: Vec<Vec<&str>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 8);
    assert_eq!(s.participants.len(), 8);
    for (p, r) in s.participants.iter().zip(&rows) {
        assert_eq!((p.id.as_str(), p.group.as_str()), (r[0], r[1]));
        assert_eq!(p.height, r[4].parse::<f64>().unwrap(), "{}", p.id);
        assert_eq!(p.mass, r[5].parse::<f64>().unwrap(), "{}", p.id);
        assert_eq!(p.amputation, side(r[6]), "{}", p.id);
        assert_eq!(p.intact, side(r[7]), "{}", p.id);
        let ids: Vec<&str> = p.trials.iter().map(|t| t.id.as_str()).collect();
        assert_eq!(ids, ["T1", "T2", "T3", "T4", "T5"], "{}", p.id);
        for t in &p.trials {
            let stem = format!("{}_{}", p.id, t.id);
            assert!(t.motion.ends_with(format!("{stem}.mot")));
            assert!(t.grf.as_ref().unwrap().ends_with(format!("{stem}_grf.mot")));
            let loads = t.external_loads.as_ref().unwrap();
            assert!(loads.ends_with(format!("{stem}_loads.xml")));
        }
    }
    for c in &study.components {
        assert_eq!(c.process, Process::Separate, "{}", c.id);
    }
    let mesh = |sc: &Scenario| {
        sc.components
            .iter()
            .find(|c| c.id == "tissue")
            .and_then(|c| c.values.iter().find(|v| v.name == "mesh"))
            .map(|v| v.value.clone())
    };
    assert_eq!(mesh(&study).as_deref(), Some("full"));
    // every outcome recorded: resolving starts no process (descriptions are the master's)
    let system = System::resolve(&study).unwrap();
    let recorded: Vec<&str> = system.recorded.iter().map(|r| r.name.as_str()).collect();
    let mut wanted: Vec<String> = spine_api::outcomes::msk_outcomes()
        .iter()
        .map(|v| format!("msk.{}", v.name))
        .collect();
    let fe = system.components.iter().find(|c| c.spec.id == "tissue");
    for v in &fe.unwrap().description().model_variables {
        if v.causality == spine_api::Causality::Output {
            wanted.push(format!("tissue.{}", v.name));
        }
    }
    assert_eq!(wanted.len(), 23 + 44);
    for w in &wanted {
        assert!(recorded.contains(&w.as_str()), "{w} is not recorded");
    }
    let quick = Scenario::from_file(&scenarios().join("sit-to-stand-quick.xml")).unwrap();
    let q = quick.study.as_ref().unwrap();
    assert_eq!(q.participants.len(), 1);
    let mut ab1_t1 = s.participants[0].clone();
    ab1_t1.trials.truncate(1);
    assert_eq!(q.participants[0], ab1_t1);
    assert_eq!(mesh(&quick).as_deref(), Some("coarse"));
    for c in &quick.components {
        assert_eq!(c.process, Process::InProcess, "{}", c.id);
    }
}

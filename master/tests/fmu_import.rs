//! FMUs in scenarios and on the command line, with the third-party-style C FMU of spine-fmi's
//! tests (components/fmi/tests/c/decay.c, x' = -a x + u with a from a resource file):
//! `spine run` against the analytic solution, an fmi2Error and an fmi2Discard mid-run
//! (clear message, partial results kept), capability checks, `spine describe` and
//! `spine simulate`.

#[path = "../../components/fmi/tests/common/mod.rs"]
mod common;

use common::{analytic, compile, pack, Layout};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn spine(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spine"))
        .args(args)
        .output()
        .expect("spine runs")
}

fn scenario(dir: &Path, extra_parameters: &str, experiment: &str) -> String {
    let text = format!(
        r#"<scenario name="decay" version="1">
  <components>
    <component id="decay" kind="fmu" path="decay.fmu">
      <parameter name="x0" value="2"/>
      <parameter name="u" value="0.3"/>
      {extra_parameters}
    </component>
  </components>
  <experiment {experiment}/>
  <outputs dir="out" timeseries="csv">
    <record variable="decay.x"/>
    <record variable="decay.a"/>
  </outputs>
</scenario>
"#
    );
    let path = dir.join("decay.xml");
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

/// (time, columns…) rows of a CSV with a header line.
fn rows(path: &Path) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A temporary folder with the C FMU packed whole as `decay.fmu`, and its path.
fn decay_fmu() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let so = compile(dir.path(), &[]);
    let fmu = pack(dir.path(), "decay.fmu", &Layout::whole(&so));
    (dir, fmu)
}

/// `spine simulate FMU --stop-time 1 --step-size 0.25` with these `--start NAME=VALUE`s and
/// then `extra` arguments.
fn simulate(fmu: &str, starts: &[&str], extra: &[&str]) -> Output {
    let mut args = vec!["simulate", fmu, "--stop-time", "1", "--step-size", "0.25"];
    for s in starts {
        args.extend(["--start", s]);
    }
    args.extend(extra);
    spine(&args)
}

#[test]
fn a_scenario_runs_the_c_fmu_and_matches_the_analytic_solution() {
    let (dir, _) = decay_fmu();
    let file = scenario(dir.path(), "", r#"start="0" stop="2" step="0.1""#);
    let out = spine(&["run", "--quiet", &file]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let r = rows(&dir.path().join("out/decay.csv"));
    assert_eq!(r.len(), 21);
    let worst = r
        .iter()
        .map(|row| (row[1] - analytic(2.0, 0.3, row[0])).abs())
        .fold(0.0, f64::max);
    // exact per step; rounding only (achieved 1.1e-15)
    assert!(worst < 5e-15, "{worst:e}");
    assert!(r.iter().all(|row| row[2] == common::RATE));
}

/// Runs the decay FMU over 0…1 s (step 0.1) with its parameter `name` = `value`, which makes
/// it fail; asserts exit code 1 and returns stderr and the rows kept in
/// `decay.incomplete.csv`.
fn failing_run(name: &str, value: &str) -> (String, Vec<Vec<f64>>) {
    let (dir, _) = decay_fmu();
    let file = scenario(
        dir.path(),
        &format!(r#"<parameter name="{name}" value="{value}"/>"#),
        r#"start="0" stop="1" step="0.1""#,
    );
    let out = spine(&["run", "--quiet", &file]);
    let e = stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{e}");
    (e, rows(&dir.path().join("out/decay.incomplete.csv")))
}

#[test]
fn an_fmu_error_mid_run_stops_cleanly_and_keeps_the_rows() {
    let (e, r) = failing_run("error_time", "0.35");
    assert!(
        e.contains("component 'decay': fmi2DoStep at t = 0.4 s returned fmi2Error")
            && e.contains("error_time 0.35 s reached at t = 0.400 s"),
        "{e}"
    );
    assert_eq!(r.len(), 5, "rows at 0, 0.1, …, 0.4 are kept");
}

#[test]
fn an_fmu_that_terminates_with_discard_is_named_with_its_time() {
    let (e, r) = failing_run("discard_time", "0.75");
    assert!(
        e.contains("component 'decay': fmi2DoStep at t = 0.7000000000000001 s returned fmi2Discard: the FMU ended the simulation (fmi2Terminated) at its last successful time t = 0.7000000000000001 s"),
        "{e}"
    );
    assert_eq!(r.len(), 8);
}

#[test]
fn what_the_fmu_cannot_do_is_refused_before_running() {
    let dir = tempfile::tempdir().unwrap();
    let so = compile(dir.path(), &[]);
    let mut layout = Layout::whole(&so);
    layout.capabilities = r#"canGetAndSetFMUstate="false""#;
    pack(dir.path(), "decay.fmu", &layout);
    let file = scenario(
        dir.path(),
        "",
        r#"start="0" stop="1" step="0.1" iterations="3""#,
    );
    let out = spine(&["check", &file]);
    let e = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{e}");
    assert!(
        e.contains("decay.xml:3:")
            && e.contains("iterations=\"3\"")
            && e.contains("canGetAndSetFMUstate=\"false\""),
        "{e}"
    );
    // a broken FMU is named at its component's line
    let mut layout = Layout::whole(&so);
    layout.binary = None;
    pack(dir.path(), "decay.fmu", &layout);
    let out = spine(&["check", &file]);
    let e = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{e}");
    assert!(
        e.contains("decay.xml:3:") && e.contains("binaries/linux64/decay.so is missing"),
        "{e}"
    );
}

#[test]
fn describe_lists_the_variables_of_an_fmu() {
    let (_dir, fmu) = decay_fmu();
    let out = spine(&["describe", fmu.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("decay: FMI 2.0 co-simulation, modelIdentifier decay, GUID {8c4e810f-"),
        "{text}"
    );
    let line = |name: &str| {
        text.lines()
            .find(|l| l.split_whitespace().next() == Some(name))
            .unwrap_or_else(|| panic!("no line for {name} in {text}"))
            .split_whitespace()
            .collect::<Vec<_>>()
    };
    assert_eq!(
        line("name"),
        [
            "name",
            "vr",
            "type",
            "causality",
            "variability",
            "unit",
            "start"
        ]
    );
    assert_eq!(line("x0"), ["x0", "2", "Real", "parameter", "fixed", "1"]);
    assert_eq!(line("a"), ["a", "3", "Real", "output", "continuous", "1/s"]);
    assert_eq!(
        line("error_time"),
        [
            "error_time",
            "5",
            "Real",
            "parameter",
            "fixed",
            "s",
            "1e300"
        ]
    );
}

#[test]
fn simulate_runs_one_fmu_like_fmpy() {
    let (dir, fmu) = decay_fmu();
    let csv = dir.path().join("out.csv");
    let f = fmu.to_str().unwrap();
    let c = csv.to_str().unwrap();
    let out = simulate(f, &["x0=2", "u=0.3"], &["--output-file", c]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().next(), Some("time,x,a"));
    let r = rows(&csv);
    let times: Vec<f64> = r.iter().map(|row| row[0]).collect();
    assert_eq!(times, [0.0, 0.25, 0.5, 0.75, 1.0]);
    for row in &r {
        assert!(
            (row[1] - analytic(2.0, 0.3, row[0])).abs() < 5e-15,
            "{row:?}"
        );
    }
    // the FMU ends the run early: the rows up to its last successful time, and a note
    let out = simulate(f, &["discard_time=0.6"], &["--output-file", c]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("the FMU ended the simulation at t = 0.5 s"),
        "{}",
        stderr(&out)
    );
    assert_eq!(rows(&csv).len(), 3);
    // an error keeps the rows computed so far
    let out = simulate(f, &["error_time=0.5"], &["--output-file", c]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("fmi2DoStep at t = 0.5 s"),
        "{}",
        stderr(&out)
    );
    assert_eq!(rows(&dir.path().join("out.incomplete.csv")).len(), 3);
    // bad names are refused with the choices
    let out = simulate(f, &["k=1"], &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out)
            .contains("no variable 'k' (parameters and inputs: u, x0, discard_time, error_time)"),
        "{}",
        stderr(&out)
    );
}

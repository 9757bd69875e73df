//! An FMU in a separate process: the third-party-style C FMU of spine-fmi's tests
//! (components/fmi/tests/c/decay.c) run by `spine` in-process and in a `spine host`, with
//! fixed-point iteration (FMU states saved and restored across the process boundary), gives
//! the same bytes; an fmi2Error mid-run comes back with the FMU's own message.

#[path = "../../components/fmi/tests/common/mod.rs"]
mod common;
#[path = "common/domain.rs"]
mod domain;

use common::{compile, pack, Layout};
use spine_host::Domain;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn scenario(dir: &Path, name: &str, process: &str, extra: &str) -> PathBuf {
    let text = format!(
        r#"<scenario name="decay" version="1">
  <components>
    <component id="decay" kind="fmu" path="decay.fmu" process="{process}">
      <parameter name="x0" value="2"/>
      <parameter name="u" value="0.3"/>
      {extra}
    </component>
  </components>
  <experiment start="0" stop="2" step="0.01" iterations="3" tolerance="1e-300"/>
  <outputs dir="out-{name}" timeseries="csv sto">
    <record variable="decay.x"/>
    <record variable="decay.a"/>
  </outputs>
</scenario>
"#
    );
    let path = dir.join(format!("{name}.xml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn spine(file: &Path, domain: &Domain) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spine"))
        .arg("run")
        .arg("--quiet")
        .arg(file)
        .env(spine_host::DOMAIN_ENV, domain.name.as_deref().unwrap_or(""))
        .env_remove(spine_host::HOST_ENV)
        .output()
        .expect("spine runs")
}

#[test]
fn fmu_in_a_host_gives_the_same_bytes_as_in_process_with_iteration() {
    let dir = tempfile::tempdir().unwrap();
    let d = domain::domain("fmu", "host");
    let so = compile(dir.path(), &[]);
    pack(dir.path(), "decay.fmu", &Layout::whole(&so));
    for (name, process) in [("inproc", "in-process"), ("separate", "separate")] {
        let out = spine(&scenario(dir.path(), name, process, ""), &d);
        // tolerance 1e-300: a step converges only if iterations 2 and 3, each started from
        // the restored FMU state, agree exactly
        assert!(
            out.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    for ext in ["csv", "sto"] {
        let a = std::fs::read(dir.path().join(format!("out-inproc/decay.{ext}"))).unwrap();
        let b = std::fs::read(dir.path().join(format!("out-separate/decay.{ext}"))).unwrap();
        assert!(a.len() > 2000, "{ext}: {} bytes", a.len());
        assert!(
            a == b,
            "decay.{ext} differs between in-process and separate"
        );
    }

    // An fmi2Error mid-run: the same message either way.
    let extra = r#"<parameter name="error_time" value="0.355"/>"#;
    let mut messages = Vec::new();
    for (name, process) in [("err-inproc", "in-process"), ("err-separate", "separate")] {
        let out = spine(&scenario(dir.path(), name, process, extra), &d);
        let e = String::from_utf8_lossy(&out.stderr).into_owned();
        assert_eq!(out.status.code(), Some(1), "{e}");
        let first = e.lines().next().unwrap_or("").to_string();
        assert!(
            first.contains("component 'decay': fmi2DoStep at t = 0.36 s returned fmi2Error"),
            "{first}"
        );
        messages.push(first.replace(&format!("{name}.xml"), "X"));
    }
    assert_eq!(messages[0], messages[1]);
    domain::assert_clean(d);
}

//! The spawned hosts of one resolved system serve its runs one after the other (the trials of
//! a study): the second run of the shipped two-mass scenario with both components separate
//! uses the same two host processes, both runs give the in-process bytes, and the hosts exit
//! and leave no iceoryx2 file when the system is dropped.
//!
//! One test in this file: it sets `SPINE_IPC_DOMAIN` for its process.

#[path = "common/domain.rs"]
mod domain;

use spine_master::master::output_settings;
use spine_master::scenario::{Format, Process};
use spine_master::{run, Scenario, System};
use std::path::Path;
use std::time::{Duration, Instant};

/// Live child processes of this process (any thread's), from /proc.
fn children() -> Vec<u32> {
    let me = std::process::id();
    let mut out: Vec<u32> = std::fs::read_dir("/proc")
        .unwrap()
        .flatten()
        .filter_map(|e| e.file_name().to_str()?.parse::<u32>().ok())
        .filter(|pid| {
            // "pid (comm) state ppid …"; comm may hold spaces, so split after the last ')'
            std::fs::read_to_string(format!("/proc/{pid}/stat"))
                .ok()
                .and_then(|s| {
                    let rest = &s[s.rfind(')')? + 1..];
                    let mut f = rest.split_whitespace();
                    let state = f.next()?;
                    let ppid: u32 = f.next()?.parse().ok()?;
                    Some(ppid == me && state != "Z")
                })
                .unwrap_or(false)
        })
        .collect();
    out.sort();
    out
}

fn run_csv(system: &System, scenario: &Scenario, dir: &Path) -> Vec<u8> {
    let out = output_settings(dir, "run", &[Format::Csv]);
    run(system, &scenario.experiment, &out, &mut |_, _| {})
        .unwrap_or_else(|f| panic!("{}", f.error));
    let file = dir.join("run.csv");
    std::fs::read(&file).unwrap_or_else(|e| panic!("{}: {e}", file.display()))
}

#[test]
fn a_systems_runs_reuse_its_hosts_bit_identically_and_leave_nothing() {
    let d = domain::domain("reuse", "runs");
    std::env::set_var(spine_host::DOMAIN_ENV, d.name.as_deref().unwrap());
    std::env::remove_var(spine_host::HOST_ENV);
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenarios/two-mass-oscillator.xml");
    let mut scenario = Scenario::from_file(&file).unwrap_or_else(|e| panic!("{e}"));
    scenario.experiment.stop = 1.0;
    let tmp = tempfile::tempdir().unwrap();

    for c in &mut scenario.components {
        c.process = Process::InProcess;
    }
    let local = System::resolve(&scenario).unwrap_or_else(|e| panic!("{e}"));
    let expected = run_csv(&local, &scenario, &tmp.path().join("in-process"));
    assert_eq!(children(), Vec::<u32>::new());

    for c in &mut scenario.components {
        c.process = Process::Separate;
    }
    let separate = System::resolve(&scenario).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(children(), Vec::<u32>::new(), "resolving starts no process");
    let first = run_csv(&separate, &scenario, &tmp.path().join("first"));
    let hosts = children();
    assert_eq!(hosts.len(), 2, "one host per component, idle after the run");
    let second = run_csv(&separate, &scenario, &tmp.path().join("second"));
    assert_eq!(
        children(),
        hosts,
        "the second run is served by the same hosts"
    );
    assert!(
        first == expected,
        "first separate run differs from in-process"
    );
    assert!(
        second == expected,
        "second separate run differs from in-process"
    );

    drop(separate);
    // the hosts were told to exit and waited for (reaped) before the drop returned
    let until = Instant::now() + Duration::from_secs(2);
    while !children().is_empty() && Instant::now() < until {
        std::thread::sleep(Duration::from_millis(10));
    }
    assert_eq!(children(), Vec::<u32>::new());
    domain::assert_clean(d);
}

//! The study runner on a test component that declares the study parameters: every trial
//! runs on its normalized grid with its participant's and trial's values, a broken trial
//! fails alone, complete trials are skipped on a second run unless forced, and the summaries
//! hold each participant's and group's metrics.

mod common;

use spine_api::study::{PARTICIPANT_AMPUTATION, PARTICIPANT_MASS, TRIAL_MOTION};
use spine_api::{
    Causality, ComponentType, Fmi2Error, Fmi2Result, Instance, InstantiateArgs, ModelDescription,
    ScalarVariable, Simulator, Status, Variables,
};
use spine_master::registry::Registry;
use spine_master::report::{write_report, Provenance};
use spine_master::study::{run_study, write_summaries, StudySeries, StudySettings, TrialStatus};
use spine_master::{Scenario, System};
use std::path::Path;

/// `test.trial`: outputs the trial motion's first coordinate at the current time (linear
/// interpolation), the participant's mass and whether they have an amputation; writes the
/// motion's path into the file `mark` names, if any.
const TRIAL: ComponentType = ComponentType {
    name: "test.trial",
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
    // a per-trial file: written at initialization with the trial's motion path
    let mark = ScalarVariable::string_parameter("mark", 103, "");
    common::study_description(
        "test.trial",
        "study runner test",
        &[("q", "rad"), ("mass", "kg"), ("amputated", "")],
        vec![mark],
    )
}

#[derive(Default)]
struct Echo {
    q: common::MotionColumn,
}

impl Simulator for Echo {
    fn initialize(&mut self, t: f64, v: &mut Variables) -> Fmi2Result {
        self.q = common::MotionColumn::read(v.string(TRIAL_MOTION), None)?;
        v.set("q", self.q.at(t));
        v.set("mass", v.real(PARTICIPANT_MASS));
        let amputated = v.string(PARTICIPANT_AMPUTATION) != "none";
        v.set("amputated", f64::from(u8::from(amputated)));
        if !v.string("mark").is_empty() {
            std::fs::write(v.string("mark"), v.string(TRIAL_MOTION))
                .map_err(|e| Fmi2Error::error(e.to_string()))?;
        }
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, v: &mut Variables) -> Fmi2Result<Status> {
        v.set("q", self.q.at(t + h));
        Ok(Status::Ok)
    }
    fn save_state(&self, _out: &mut Vec<u8>) {}
    fn restore_state(&mut self, _bytes: &[u8]) -> Fmi2Result {
        Ok(())
    }
}

fn scenario(dir: &Path) -> Scenario {
    use common::motion;
    motion(&dir.join("A1_T1.mot"), 0.0, 1.0, 1.0);
    motion(&dir.join("A1_T2.mot"), 0.5, 1.0, 1.25);
    motion(&dir.join("A2_T1.mot"), 0.2, 2.0, 0.9);
    motion(&dir.join("B1_T1.mot"), 1.0, -1.0, 1.5);
    std::fs::write(dir.join("B2_T1.mot"), "not a motion file\n").unwrap();
    let mark = dir.join("{participant}-{trial}.mark");
    let xml = r#"<scenario name="study-test" version="1">
  <components><component id="c" type="test.trial"><parameter name="mark" value="MARK"/></component></components>
  <connections/>
  <study normalize="100">
    <participant id="A1" group="TTA" height="1.84" mass="99" amputation="left">
      <trial id="T1" motion="A1_T1.mot"/><trial id="T2" motion="A1_T2.mot"/>
    </participant>
    <participant id="A2" group="TTA" height="1.80" mass="90" amputation="right">
      <trial id="T1" motion="A2_T1.mot"/>
    </participant>
    <participant id="B1" group="AB" height="1.66" mass="60" amputation="none">
      <trial id="T1" motion="B1_T1.mot"/>
    </participant>
    <participant id="B2" group="AB" height="1.70" mass="65" amputation="none">
      <trial id="T1" motion="B2_T1.mot"/>
    </participant>
  </study>
  <outputs dir="out" timeseries="csv">
    <record variable="c.q"/><record variable="c.mass"/><record variable="c.amputated"/>
  </outputs>
</scenario>"#
        .replace("MARK", &mark.display().to_string());
    let file = dir.join("study.xml");
    std::fs::write(&file, xml).unwrap();
    Scenario::from_file(&file).unwrap()
}

fn rows(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

#[test]
fn every_trial_runs_on_its_grid_with_its_parameters() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario(dir.path());
    let registry = Registry::builtin().with(TRIAL);
    let system = System::resolve_with(&scenario, &registry).unwrap();
    spine_master::study::check_study_parameters(&system).unwrap();
    let out = dir.path().join("out");
    let settings = StudySettings {
        jobs: 2,
        force: false,
    };
    let outcomes = run_study(&scenario, &system, &out, &settings, &|_| {});
    let status: Vec<(&str, &str, &TrialStatus)> = outcomes
        .iter()
        .map(|o| (o.participant.as_str(), o.trial.as_str(), &o.status))
        .collect();
    assert_eq!(status.len(), 5);
    for (p, t, s) in &status[..4] {
        assert_eq!(**s, TrialStatus::Done, "{p} {t}");
    }
    // the broken motion fails its trial only, naming the file
    let TrialStatus::Failed(why) = status[4].2 else {
        panic!("B2 T1 should fail: {:?}", status[4].2)
    };
    assert!(why.contains("B2_T1.mot"), "{why}");

    // 100 points from the first to the last sample, q(t) reproduced, parameters received
    for (id, a, b, duration, mass, amputated) in [
        ("A1/T1", 0.0, 1.0, 1.0, 99.0, 1.0),
        ("A1/T2", 0.5, 1.0, 1.25, 99.0, 1.0),
        ("A2/T1", 0.2, 2.0, 0.9, 90.0, 1.0),
        ("B1/T1", 1.0, -1.0, 1.5, 60.0, 0.0),
    ] {
        let r = rows(&out.join(format!("{id}.csv")));
        assert_eq!(r.len(), 100, "{id}");
        // {participant} and {trial} in a string parameter name the trial's own file
        let mark = dir.path().join(format!("{}.mark", id.replace('/', "-")));
        let motion = std::fs::read_to_string(&mark).unwrap();
        assert!(
            motion.ends_with(&format!("{}.mot", id.replace('/', "_"))),
            "{motion}"
        );
        assert_eq!(r[0][0], 0.0);
        assert!((r[99][0] - duration).abs() < 1e-12, "{id}: {}", r[99][0]);
        for (k, row) in r.iter().enumerate() {
            let t = duration * k as f64 / 99.0;
            assert!((row[0] - t).abs() < 1e-12, "{id} point {k}: t {}", row[0]);
            assert!((row[1] - (a + b * t)).abs() < 1e-12, "{id} point {k}: q");
            assert_eq!((row[2], row[3]), (mass, amputated), "{id}");
        }
    }

    // summaries: participant A1's TOT of q is the mean of its two trials' curve means
    let series = StudySeries::read(&outcomes).unwrap();
    assert_eq!(series.trials.len(), 4);
    assert_eq!(series.groups, ["TTA", "AB"]);
    let files = write_summaries(&series, &out).unwrap();
    let summary = std::fs::read_to_string(&files.summary).unwrap();
    let a1 = summary
        .lines()
        .find(|l| l.starts_with("participant,A1,TTA,,c.q [rad],"))
        .expect("A1 row");
    let tot: f64 = a1.rsplit(',').next().unwrap().parse().unwrap();
    let expect = (0.5 + (0.5 + 0.625)) / 2.0; // means of a + b·t over [0, T]
    assert!((tot - expect).abs() < 1e-12, "{tot} vs {expect}");
    let groups = std::fs::read_to_string(&files.groups).unwrap();
    let header = groups.lines().next().unwrap();
    assert!(header.contains("TTA mean") && header.contains("p Welch (TTA vs AB)"));
    let mass_max = groups
        .lines()
        .find(|l| l.starts_with("c.mass [kg],MAX,"))
        .unwrap();
    // TTA participants 99 and 90 kg; AB only B1 (B2 failed): SD undefined
    assert!(mass_max.starts_with("c.mass [kg],MAX,94.5,"), "{mass_max}");

    // the report: provenance with hashes, every trial, the group table, one figure per
    // recorded variable with a band for the group of two participants
    let provenance = Provenance {
        scenario: scenario.file.clone(),
        inputs: vec![dir.path().join("A1_T1.mot")],
    };
    let report = write_report(&scenario.name, &provenance, &outcomes, &series, &out).unwrap();
    let html = std::fs::read_to_string(report).unwrap();
    let motion_row = html
        .split("<tr>")
        .find(|r| r.contains("A1_T1.mot</code>"))
        .expect("the motion file in the provenance");
    let hash = motion_row
        .split("<code>")
        .nth(2)
        .unwrap()
        .split('<')
        .next()
        .unwrap();
    assert!(
        hash.len() == 64 && hash.chars().all(|c| c.is_ascii_hexdigit()),
        "{hash}"
    );
    // no study outcome recorded: every section says what is missing instead of failing
    for (id, _) in spine_master::report::SECTIONS {
        assert!(html.contains(&format!("<h2 id=\"{id}\">")), "section {id}");
    }
    assert_eq!(html.matches("<figure><svg").count(), 0);
    for what in [
        "not recorded (trunk_pelvis.flexion_extension)",
        "not recorded (muscle_group.erector_spinae)",
        "not recorded: L4_L5.flexion_extension",
        "not recorded: L4_L5.intradiscal_pressure (FE) and L4_L5.compression (MSK)",
        "Not recorded: residual.FX",
        "Symmetry index: not recorded: ground_reaction.left.vertical",
    ] {
        assert!(html.contains(what), "{what}");
    }
    assert!(html.contains("failed: ") && html.contains("B2_T1.mot"));
    assert_eq!(
        html.matches("<tr><td><code>").count(),
        2,
        "scenario and one input"
    );

    // a second run skips what is complete and retries what failed
    let again = run_study(&scenario, &system, &out, &settings, &|_| {});
    assert!(again[..4].iter().all(|o| o.status == TrialStatus::Skipped));
    assert!(matches!(again[4].status, TrialStatus::Failed(_)));
    let forced = run_study(
        &scenario,
        &system,
        &out,
        &StudySettings {
            jobs: 1,
            force: true,
        },
        &|_| {},
    );
    assert!(forced[..4].iter().all(|o| o.status == TrialStatus::Done));
}

/// The report renders in a real browser: headless Chromium loads it, the DOM it builds has
/// every figure, nothing is logged to the console, and a screenshot is taken.
#[test]
#[ignore = "needs chromium (Debian package chromium); .ci/run installs it and runs this"]
fn report_renders_in_headless_chromium() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = common::outcomes_scenario(dir.path());
    let out = dir.path().join("out");
    common::run_outcomes(&scenario, &out);
    let report = out.join("report.html");
    let browser = |extra: &[&str]| {
        let profile = tempfile::tempdir().unwrap();
        let out = std::process::Command::new("chromium")
            .args([
                "--headless",
                "--no-sandbox",
                "--disable-gpu",
                "--disable-quic",
                "--no-first-run",
                "--disable-background-networking",
                "--disable-component-update",
                "--disable-sync",
                "--enable-logging=stderr",
                "--v=0",
                "--window-size=1200,1800",
            ])
            .arg(format!("--user-data-dir={}", profile.path().display()))
            .args(extra)
            .arg(format!("file://{}", report.display()))
            .output()
            .expect("chromium runs (apt-get install chromium)");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        out
    };
    let dom = browser(&["--dump-dom"]);
    let stderr = String::from_utf8_lossy(&dom.stderr);
    let console: Vec<&str> = stderr.lines().filter(|l| l.contains(":CONSOLE")).collect();
    assert!(console.is_empty(), "console messages: {console:#?}");
    let html = String::from_utf8_lossy(&dom.stdout);
    // Figs. 6 (3), 7 (6), net loads (2), 8 (9), 10 (3), 11 (3), connector moments (4)
    assert_eq!(
        html.matches("<svg").count(),
        30,
        "figures in the rendered DOM"
    );
    for (_, title) in spine_master::report::SECTIONS {
        let title = title.replace('&', "&amp;");
        assert!(html.contains(&title), "section {title}");
    }
    let png = dir.path().join("report.png");
    browser(&[&format!("--screenshot={}", png.display())]);
    let bytes = std::fs::read(&png).expect("screenshot written");
    assert!(
        bytes.starts_with(b"\x89PNG") && bytes.len() > 20_000,
        "{} bytes",
        bytes.len()
    );
}

/// A component that declares a study parameter with another unit than `spine_api::study`
/// is refused before anything runs, naming the component and the parameter.
#[test]
fn a_study_parameter_of_the_wrong_unit_is_refused() {
    const WRONG: ComponentType = ComponentType {
        name: "test.wrong",
        model_description: || {
            ModelDescription::new(
                "test.wrong",
                "test_wrong",
                "height in cm",
                vec![ScalarVariable::real(
                    "participant.height",
                    0,
                    Causality::Parameter,
                    "cm",
                    Some(170.0),
                )],
            )
        },
        instantiate: |_| Err(Fmi2Error::error("not instantiated in this test")),
    };
    let dir = tempfile::tempdir().unwrap();
    let mut scenario = scenario(dir.path());
    scenario.components[0].kind = spine_master::scenario::ComponentKind::Builtin {
        type_name: "test.wrong".into(),
    };
    scenario.outputs.record.clear();
    scenario.components[0].values.clear();
    let system = System::resolve_with(&scenario, &Registry::builtin().with(WRONG)).unwrap();
    let e = spine_master::study::check_study_parameters(&system)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("'c'") && e.contains("participant.height") && e.contains("in cm"),
        "{e}"
    );
}

//! `test.outcomes`: a component that outputs every study outcome the report reads
//! (`spine_api::outcomes` and the FE component's L4–L5 tissue loads and rotations) as known
//! multiples of the trial motion's first coordinate q(t), so the tables' values can be
//! computed by hand:
//!
//! - trunk–pelvis angles and L4–L5 rotations: q and q/2 rad;
//! - muscle group k (0…5): 0.1·(k+1)·q BW;
//! - L4–L5 compression 1000·q N, shear 300·q N, in BW 1.5·q and 0.4·q;
//! - vertical GRF: left 500·q N, right 400·q N;
//! - pelvis residuals: forces 0.005·m·g·q N, moments 0.02·m·g·q N·m (m the participant's
//!   mass); reserve 2·q N·m; strength factor 1 + (amputated ? 1 : 0);
//! - intradiscal pressure 1e6·q Pa, annulus von Mises peak 2e6·q Pa, facet force sum 100·q N;
//! - connector reaction moments of every FE level (3, 4, 12)·q N·m, magnitude 13·|q|.

#![allow(dead_code)]

use spine_api::study::{study_parameters, PARTICIPANT_AMPUTATION, PARTICIPANT_MASS, TRIAL_MOTION};
use spine_api::{
    Causality, ComponentType, Fmi2Error, Fmi2Result, Instance, InstantiateArgs, ModelDescription,
    ScalarVariable, Simulator, Status, Variables,
};
use std::path::Path;

/// Standard gravity used by the report for body weight, m/s².
pub const G: f64 = 9.80665;

/// Every output with its unit and its factor on q (`m·g` factors marked by `mg = true`).
pub fn outputs() -> Vec<(String, &'static str, f64, bool)> {
    let mut v: Vec<(String, &'static str, f64, bool)> = Vec::new();
    for name in spine_api::outcomes::TRUNK_PELVIS {
        v.push((name.into(), "rad", 1.0, false));
    }
    for (k, (name, _)) in spine_api::outcomes::MUSCLE_GROUPS.iter().enumerate() {
        v.push((name.to_string(), "BW", 0.1 * (k + 1) as f64, false));
    }
    v.push(("L4_L5.compression".into(), "N", 1000.0, false));
    v.push(("L4_L5.shear".into(), "N", 300.0, false));
    v.push(("L4_L5.compression_bw".into(), "BW", 1.5, false));
    v.push(("L4_L5.shear_bw".into(), "BW", 0.4, false));
    v.push(("ground_reaction.left.vertical".into(), "N", 500.0, false));
    v.push(("ground_reaction.right.vertical".into(), "N", 400.0, false));
    for (name, unit) in spine_api::outcomes::PELVIS_RESIDUALS {
        let f = if unit == "N" { 0.005 } else { 0.02 };
        v.push((name.into(), unit, f, true));
    }
    v.push(("reserve.max".into(), "N.m", 2.0, false));
    v.push(("L4_L5.intradiscal_pressure".into(), "Pa", 1e6, false));
    v.push((
        "L4_L5.annulus_von_mises_posterior_peak".into(),
        "Pa",
        2e6,
        false,
    ));
    v.push(("L4_L5.facet_force.sum".into(), "N", 100.0, false));
    for r in ["flexion_extension", "lateral_bending", "axial_rotation"] {
        v.push((format!("L4_L5.{r}"), "rad", 0.5, false));
    }
    for level in spine_api::coupling::Level::FE {
        for (c, f) in [("x", 3.0), ("y", 4.0), ("z", 12.0)] {
            v.push((
                format!("{}.reaction_moment.{c}", level.name()),
                "N.m",
                f,
                false,
            ));
        }
    }
    v
}

pub const OUTCOMES: ComponentType = ComponentType {
    name: "test.outcomes",
    model_description: description,
    instantiate: |args: &InstantiateArgs| {
        Ok(Box::new(Instance::new(
            description(),
            args.clone(),
            |_| Ok(Outcomes::default()),
        )?))
    },
};

fn description() -> ModelDescription {
    let outputs: Vec<(String, &str)> = outputs().into_iter().map(|(n, u, ..)| (n, u)).collect();
    let outputs: Vec<(&str, &str)> = outputs.iter().map(|(n, u)| (n.as_str(), *u)).collect();
    let strength = ScalarVariable::real("strength_factor", 99, Causality::Output, "1", None);
    study_description(
        "test.outcomes",
        "study outcomes test",
        &outputs,
        vec![strength],
    )
}

/// A test component's model description: the study parameters (`spine_api::study`), then
/// `outputs` (name, unit) as Real outputs with value references from 100, then `extra`.
pub fn study_description(
    name: &str,
    description: &str,
    outputs: &[(&str, &str)],
    extra: Vec<ScalarVariable>,
) -> ModelDescription {
    let mut vars = study_parameters(0);
    for (k, &(output, unit)) in outputs.iter().enumerate() {
        vars.push(ScalarVariable::real(
            output,
            100 + k as u32,
            Causality::Output,
            unit,
            None,
        ));
    }
    vars.extend(extra);
    ModelDescription::new(name, name.replace('.', "_"), description, vars)
}

/// One column of a trial's motion file, linearly interpolated in time (the test components'
/// input signal).
#[derive(Default)]
pub struct MotionColumn {
    time: Vec<f64>,
    values: Vec<f64>,
}

impl MotionColumn {
    /// The column `label` of the motion file `path`, or its first column for `None`.
    pub fn read(path: &str, label: Option<&str>) -> Result<Self, Fmi2Error> {
        let table = spine_api::storage::Table::read(path)
            .map_err(|e| Fmi2Error::error(format!("{path}: {e}")))?;
        let values = match label {
            Some(l) => table
                .column(l)
                .ok_or_else(|| Fmi2Error::error(format!("{path}: no {l}")))?,
            None => table.rows.iter().map(|r| r[0]).collect(),
        };
        Ok(MotionColumn {
            time: table.time.clone(),
            values,
        })
    }

    /// The value at `t` (s), linear between samples, extrapolated from the end intervals.
    pub fn at(&self, t: f64) -> f64 {
        let j = self
            .time
            .partition_point(|&x| x <= t)
            .clamp(1, self.time.len() - 1);
        let (t0, t1) = (self.time[j - 1], self.time[j]);
        let q = &self.values;
        q[j - 1] + (t - t0) / (t1 - t0) * (q[j] - q[j - 1])
    }
}

#[derive(Default)]
struct Outcomes {
    q: MotionColumn,
    mg: f64,
}

impl Outcomes {
    fn set(&self, t: f64, v: &mut Variables) {
        let q = self.q.at(t);
        for (name, _, f, mg) in outputs() {
            v.set(&name, f * q * if mg { self.mg } else { 1.0 });
        }
    }
}

impl Simulator for Outcomes {
    fn initialize(&mut self, t: f64, v: &mut Variables) -> Fmi2Result {
        self.q = MotionColumn::read(v.string(TRIAL_MOTION), None)?;
        self.mg = v.real(PARTICIPANT_MASS) * G;
        let amputated = v.string(PARTICIPANT_AMPUTATION) != "none";
        v.set("strength_factor", 1.0 + f64::from(u8::from(amputated)));
        self.set(t, v);
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64, v: &mut Variables) -> Fmi2Result<Status> {
        self.set(t + h, v);
        Ok(Status::Ok)
    }
    fn save_state(&self, _out: &mut Vec<u8>) {}
    fn restore_state(&mut self, _bytes: &[u8]) -> Fmi2Result {
        Ok(())
    }
}

/// A motion with q = a + b·t sampled at 120 Hz over `duration` s.
pub fn motion(path: &Path, a: f64, b: f64, duration: f64) {
    let n = (duration * 120.0).round() as usize + 1;
    let mut text =
        format!("motion\nversion=1\nnRows={n}\nnColumns=2\ninDegrees=no\nendheader\ntime\tq\n");
    for i in 0..n {
        let t = i as f64 / 120.0;
        text += &format!("{t}\t{}\n", a + b * t);
    }
    std::fs::write(path, text).unwrap();
}

/// The trials of the outcomes study: (participant, trial, a, b, duration).
pub const TRIALS: [(&str, &str, f64, f64, f64); 5] = [
    ("A1", "T1", 0.0, 1.0, 1.0),
    ("A1", "T2", 0.5, 1.0, 1.25),
    ("A2", "T1", 0.2, 2.0, 0.9),
    ("B1", "T1", 1.0, -1.0, 1.5),
    ("B2", "T1", 0.1, 1.0, 1.0),
];

/// A study of `test.outcomes` in `dir`: TTA participants A1 (amputation left, so intact
/// right) and A2 (amputation right, intact left), able-bodied B1 (dominant right) and B2
/// (dominant left), the trials of [`TRIALS`], every output recorded, 100 points per trial.
pub fn outcomes_scenario(dir: &Path) -> spine_master::Scenario {
    outcomes_study(
        dir,
        &[
            (
                "A1",
                r#"group="TTA" height="1.84" mass="99" amputation="left""#,
            ),
            (
                "A2",
                r#"group="TTA" height="1.80" mass="90" amputation="right""#,
            ),
            (
                "B1",
                r#"group="AB" height="1.66" mass="60" amputation="none" intact="right""#,
            ),
            ("B2", r#"group="AB" height="1.70" mass="65" intact="left""#),
        ],
        &TRIALS,
    )
}

/// A study of `test.outcomes` in `dir` (`outcomes.xml`): each participant (id, its XML
/// attributes) with its trials of `trials` (participant, trial, a, b, duration: motion
/// q = a + b·t), every output recorded, 100 points per trial.
pub fn outcomes_study(
    dir: &Path,
    participants: &[(&str, &str)],
    trials: &[(&str, &str, f64, f64, f64)],
) -> spine_master::Scenario {
    let mut study = String::new();
    for (id, attributes) in participants {
        study += &format!("\n    <participant id=\"{id}\" {attributes}>\n      ");
        for (p, t, a, b, d) in trials.iter().filter(|t| t.0 == *id) {
            motion(&dir.join(format!("{p}_{t}.mot")), *a, *b, *d);
            study += &format!("<trial id=\"{t}\" motion=\"{p}_{t}.mot\"/>");
        }
        study += "\n    </participant>";
    }
    let mut record = String::new();
    for (name, _, _, _) in outputs() {
        record += &format!("<record variable=\"body.{name}\"/>");
    }
    record += "<record variable=\"body.strength_factor\"/>";
    let xml = format!(
        r#"<scenario name="outcomes-test" version="1">
  <components><component id="body" type="test.outcomes"/></components>
  <connections/>
  <study normalize="100">{study}
  </study>
  <outputs dir="out" timeseries="csv">{record}</outputs>
</scenario>"#
    );
    let file = dir.join("outcomes.xml");
    std::fs::write(&file, xml).unwrap();
    spine_master::Scenario::from_file(&file).unwrap()
}

/// A study of `test.outcomes` run to the end with its tables and report.
pub struct OutcomesRun {
    pub outcomes: Vec<spine_master::study::TrialOutcome>,
    pub series: spine_master::study::StudySeries,
    pub files: spine_master::study::SummaryFiles,
    /// The text of `report.html`.
    pub html: String,
}

/// Runs `scenario` (2 jobs; every trial must complete) into `out`, writes the summaries and
/// the report there.
pub fn run_outcomes(scenario: &spine_master::Scenario, out: &Path) -> OutcomesRun {
    use spine_master::report::{write_report, Provenance};
    use spine_master::study::{
        run_study, write_summaries, StudySeries, StudySettings, TrialStatus,
    };
    let registry = spine_master::registry::Registry::builtin().with(OUTCOMES);
    let system = spine_master::System::resolve_with(scenario, &registry).unwrap();
    let settings = StudySettings {
        jobs: 2,
        force: false,
    };
    let outcomes = run_study(scenario, &system, out, &settings, &|_| {});
    assert!(
        outcomes.iter().all(|o| o.status == TrialStatus::Done),
        "{outcomes:?}"
    );
    let series = StudySeries::read_study(&outcomes, scenario.study.as_ref()).unwrap();
    let files = write_summaries(&series, out).unwrap();
    let provenance = Provenance {
        scenario: scenario.file.clone(),
        inputs: Vec::new(),
    };
    let report = write_report(&scenario.name, &provenance, &outcomes, &series, out).unwrap();
    let html = std::fs::read_to_string(report).unwrap();
    OutcomesRun {
        outcomes,
        series,
        files,
        html,
    }
}

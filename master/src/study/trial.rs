//! One trial of a study: the scenario's system with the study parameters set on every
//! component that declares them, and the normalized communication grid.

use crate::scenario::{Experiment, Participant, ScenarioError, Side, Trial};
use crate::system::{System, Value};
use spine_api::study::{
    PARTICIPANT_AMPUTATION, PARTICIPANT_HEIGHT, PARTICIPANT_MASS, TRIAL_EXTERNAL_LOADS, TRIAL_GRF,
    TRIAL_MOTION,
};
use spine_api::Causality;
use std::path::Path;

/// Refuses a component that declares a study parameter with another base type, unit or
/// causality than `spine_api::study` defines (the runner could not set it).
pub fn check_study_parameters(system: &System) -> Result<(), ScenarioError> {
    let defined = spine_api::study::study_parameters(0);
    for pc in &system.components {
        for d in &defined {
            let (name, base, unit) = (d.name.as_str(), d.base_type(), d.unit());
            if let Some(v) = pc.description().variable(name) {
                let unit_ok = unit.is_none() || v.unit() == unit;
                if v.base_type() != base || !unit_ok || v.causality != Causality::Parameter {
                    return Err(ScenarioError::at(
                        &pc.spec.at,
                        format!(
                            "component '{}' declares the study parameter '{name}' as a {:?} {:?}{}; \
                             the study sets it as a {base:?} parameter{}",
                            pc.spec.id,
                            v.causality,
                            v.base_type(),
                            v.unit().map(|u| format!(" in {u}")).unwrap_or_default(),
                            unit.map(|u| format!(" in {u}")).unwrap_or_default()
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

fn path_text(p: Option<&Path>) -> String {
    p.map(|p| p.display().to_string()).unwrap_or_default()
}

/// The scenario's system with this participant's and trial's study parameters set (after
/// the scenario's own start values, so they win) on every component that declares them, and
/// [`PARTICIPANT_PLACEHOLDER`] and [`TRIAL_PLACEHOLDER`] replaced in every string value.
pub fn trial_system(base: &System, participant: &Participant, trial: &Trial) -> System {
    let amputation = match participant.amputation {
        None => "none",
        Some(Side::Left) => "left",
        Some(Side::Right) => "right",
    };
    let values = [
        (PARTICIPANT_HEIGHT, Value::Real(participant.height)),
        (PARTICIPANT_MASS, Value::Real(participant.mass)),
        (PARTICIPANT_AMPUTATION, Value::String(amputation.into())),
        (TRIAL_MOTION, Value::String(path_text(Some(&trial.motion)))),
        (TRIAL_GRF, Value::String(path_text(trial.grf.as_deref()))),
        (
            TRIAL_EXTERNAL_LOADS,
            Value::String(path_text(trial.external_loads.as_deref())),
        ),
    ];
    let mut system = base.clone();
    for pc in &mut system.components {
        for (name, value) in &values {
            if let Some(v) = pc.source.model_description().variable(name) {
                let vr = v.value_reference;
                pc.start_values.retain(|(r, _)| *r != vr);
                pc.start_values.push((vr, value.clone()));
            }
        }
        // a per-trial file or folder (e.g. tissue.lumbar's `vtu_directory`) names its trial
        for (_, value) in &mut pc.start_values {
            if let Value::String(text) = value {
                *text = text
                    .replace(PARTICIPANT_PLACEHOLDER, &participant.id)
                    .replace(TRIAL_PLACEHOLDER, &trial.id);
            }
        }
    }
    system
}

/// In a study, every string parameter value has this replaced by the participant's id …
pub const PARTICIPANT_PLACEHOLDER: &str = "{participant}";
/// … and this by the trial's id (`--set tissue.vtu_directory=vtu/{participant}/{trial}`).
pub const TRIAL_PLACEHOLDER: &str = "{trial}";

/// The trial's grid: `points` evenly spaced times from the first to the last sample of its
/// motion file (lift-off to upright standing), the scenario's algorithm and iteration
/// settings otherwise.
pub fn trial_experiment(
    scenario_experiment: &Experiment,
    trial: &Trial,
    points: usize,
) -> Result<Experiment, String> {
    let table = spine_api::storage::Table::read(&trial.motion)
        .map_err(|e| format!("{}: {e}", trial.motion.display()))?;
    let (Some(&start), Some(&stop)) = (table.time.first(), table.time.last()) else {
        return Err(format!("{}: no samples", trial.motion.display()));
    };
    if points < 2 || stop.partial_cmp(&start) != Some(std::cmp::Ordering::Greater) {
        return Err(format!(
            "{}: cannot place {points} points between t = {start} s and t = {stop} s",
            trial.motion.display()
        ));
    }
    Ok(Experiment {
        start,
        stop,
        step: (stop - start) / (points - 1) as f64,
        ..scenario_experiment.clone()
    })
}

//! From the element tree to a [`Scenario`]: every element and attribute is known, every
//! number finite, every referenced file present.

use super::xml::{Attribute, Element};
use super::*;

const SCENARIO_VERSION: &str = "1";

/// A path attribute resolved against the scenario folder; it must exist.
fn existing_path(a: &Attribute, base: &Path) -> Result<PathBuf, ScenarioError> {
    let p = base.join(&a.value);
    if a.value.trim().is_empty() {
        return Err(ScenarioError::at(&a.at, format!("{} is empty", a.name)));
    }
    if !p.exists() {
        return Err(ScenarioError::at(
            &a.at,
            format!(
                "{}=\"{}\": file not found ({})",
                a.name,
                a.value,
                p.display()
            ),
        ));
    }
    Ok(p)
}

fn variable_ref(a: &Attribute) -> Result<VariableRef, ScenarioError> {
    match a.value.split_once('.') {
        Some((c, v)) if !c.is_empty() && !v.is_empty() => Ok(VariableRef {
            component: c.to_string(),
            variable: v.to_string(),
            at: a.at.clone(),
        }),
        _ => Err(ScenarioError::at(
            &a.at,
            format!(
                "{}=\"{}\" must be written component.variable",
                a.name, a.value
            ),
        )),
    }
}

fn component(e: &Element, base: &Path) -> Result<ComponentSpec, ScenarioError> {
    e.expect_only(
        &[
            "id",
            "kind",
            "type",
            "path",
            "resources",
            "process",
            "host",
            "timeout",
            "spin",
        ],
        &["parameter"],
    )?;
    let id = e.required("id")?;
    if id.value.is_empty() || id.value.contains('.') || id.value.contains(char::is_whitespace) {
        return Err(ScenarioError::at(
            &id.at,
            format!(
                "component id \"{}\" must be a non-empty name without '.' or spaces",
                id.value
            ),
        ));
    }
    let kind_attr = e.attribute("kind");
    let kind = match kind_attr.map(|a| a.value.as_str()).unwrap_or("builtin") {
        "builtin" => {
            if let Some(p) = e.attribute("path") {
                return Err(ScenarioError::at(
                    &p.at,
                    "a builtin component takes type=\"…\", not path= (use kind=\"fmu\" for an FMU)",
                ));
            }
            ComponentKind::Builtin {
                type_name: e.required("type")?.value.clone(),
            }
        }
        "fmu" => {
            if let Some(t) = e.attribute("type") {
                return Err(ScenarioError::at(
                    &t.at,
                    "an FMU component takes path=\"….fmu\", not type=",
                ));
            }
            ComponentKind::Fmu {
                path: existing_path(e.required("path")?, base)?,
            }
        }
        other => {
            let a = kind_attr.expect("kind given");
            return Err(ScenarioError::at(
                &a.at,
                format!("kind=\"{other}\" is not one of builtin, fmu"),
            ));
        }
    };
    let process = match e.attribute("process") {
        None => Process::InProcess,
        Some(a) => match a.value.as_str() {
            "in-process" => Process::InProcess,
            "separate" => Process::Separate,
            o => {
                return Err(ScenarioError::at(
                    &a.at,
                    format!("process=\"{o}\" is not one of in-process, separate"),
                ))
            }
        },
    };
    let host = e.attribute("host").map(|a| a.value.clone());
    if let (Some(h), Process::InProcess) = (e.attribute("host"), process) {
        if e.attribute("process").is_some() {
            return Err(ScenarioError::at(
                &h.at,
                "host=\"…\" attaches to a separate process; it cannot go with process=\"in-process\"",
            ));
        }
    }
    let process = if host.is_some() {
        Process::Separate
    } else {
        process
    };
    if let Some(h) = e.attribute("host") {
        if h.value.trim().is_empty() {
            return Err(ScenarioError::at(&h.at, "host=\"\" names no service"));
        }
    }
    let timeout = process_seconds(
        e,
        "timeout",
        process,
        |t| t.is_finite() && t > 0.0,
        "a positive number of seconds",
    )?;
    // at most one liveness slice (50 ms), so a crashed host is still noticed fast
    let spin = process_seconds(
        e,
        "spin",
        process,
        |t| (0.0..=0.05).contains(&t),
        "a number of seconds from 0 to 0.05 (e.g. 0.00005)",
    )?;
    let resources = e
        .attribute("resources")
        .map(|a| existing_path(a, base))
        .transpose()?;
    let mut values = Vec::new();
    for p in &e.children {
        p.expect_only(&["name", "value", "path", "unit"], &[])?;
        let name = p.required("name")?;
        let value = match (p.attribute("value"), p.attribute("path")) {
            (Some(v), None) => v.value.clone(),
            (None, Some(path)) => existing_path(path, base)?.display().to_string(),
            (Some(_), Some(path)) => {
                return Err(ScenarioError::at(
                    &path.at,
                    "give either value= or path=, not both",
                ))
            }
            (None, None) => {
                return Err(ScenarioError::at(
                    &p.at,
                    format!("<parameter name=\"{}\"> needs value= or path=", name.value),
                ))
            }
        };
        if values.iter().any(|v: &StartValue| v.name == name.value) {
            return Err(ScenarioError::at(
                &name.at,
                format!("parameter '{}' is given twice", name.value),
            ));
        }
        values.push(StartValue {
            name: name.value.clone(),
            value,
            unit: p.attribute("unit").map(|u| u.value.clone()),
            at: p.at.clone(),
        });
    }
    Ok(ComponentSpec {
        id: id.value.clone(),
        kind,
        resources,
        process,
        host,
        timeout,
        spin,
        values,
        at: e.at.clone(),
    })
}

/// A component's attribute `name` in seconds that only a component in a separate process
/// takes (`timeout=`, `spin=`): `None` when absent; refused when not a number for which
/// `valid` holds (the message says it must be `what`) or on an in-process component.
fn process_seconds(
    e: &Element,
    name: &str,
    process: Process,
    valid: impl Fn(f64) -> bool,
    what: &str,
) -> Result<Option<f64>, ScenarioError> {
    let Some(a) = e.attribute(name) else {
        return Ok(None);
    };
    let t = match a.value.trim().parse::<f64>() {
        Ok(t) if valid(t) => t,
        _ => {
            return Err(ScenarioError::at(
                &a.at,
                format!("{name}=\"{}\" must be {what}", a.value),
            ))
        }
    };
    if process == Process::InProcess {
        return Err(ScenarioError::at(
            &a.at,
            format!("{name}= applies to a component in a separate process (process=\"separate\")"),
        ));
    }
    Ok(Some(t))
}

fn connection(e: &Element) -> Result<ConnectionSpec, ScenarioError> {
    match e.name.as_str() {
        "connect" => {
            e.expect_only(&["from", "to"], &[])?;
            let from = variable_ref(e.required("from")?)?;
            let to = variable_ref(e.required("to")?)?;
            if from.variable.ends_with('*') != to.variable.ends_with('*') {
                return Err(ScenarioError::at(
                    &e.at,
                    "a wildcard '*' must end both from= and to=, or neither",
                ));
            }
            Ok(ConnectionSpec::Connect { from, to })
        }
        _ => {
            e.expect_only(&["name", "from", "to"], &[])?;
            let name = e.required("name")?;
            if !spine_api::coupling::BUNDLES.contains(&name.value.as_str()) {
                return Err(ScenarioError::at(
                    &name.at,
                    format!(
                        "unknown bundle \"{}\" (the coupling contract has: {})",
                        name.value,
                        spine_api::coupling::BUNDLES.join(", ")
                    ),
                ));
            }
            Ok(ConnectionSpec::Bundle {
                name: name.value.clone(),
                from: e.required("from")?.value.clone(),
                to: e.required("to")?.value.clone(),
                at: e.at.clone(),
            })
        }
    }
}

fn experiment(e: &Element) -> Result<Experiment, ScenarioError> {
    e.expect_only(
        &[
            "start",
            "stop",
            "step",
            "algorithm",
            "iterations",
            "tolerance",
        ],
        &[],
    )?;
    let mut x = Experiment::default();
    if let Some((v, _)) = e.number("start")? {
        x.start = v;
    }
    if let Some((v, _)) = e.number("stop")? {
        x.stop = v;
    }
    if let Some((v, at)) = e.number("step")? {
        if v <= 0.0 {
            return Err(ScenarioError::at(
                &at,
                format!("step=\"{v}\" must be positive"),
            ));
        }
        x.step = v;
    }
    if x.stop < x.start {
        return Err(ScenarioError::at(
            &e.at,
            format!("stop ({}) is before start ({})", x.stop, x.start),
        ));
    }
    if let Some(a) = e.attribute("algorithm") {
        x.algorithm = match a.value.as_str() {
            "gauss-seidel" => Algorithm::GaussSeidel,
            "jacobi" => Algorithm::Jacobi,
            o => {
                return Err(ScenarioError::at(
                    &a.at,
                    format!("algorithm=\"{o}\" is not one of gauss-seidel, jacobi"),
                ))
            }
        };
    }
    if let Some(a) = e.attribute("iterations") {
        x.iterations = match a.value.trim().parse::<usize>() {
            Ok(n) if n >= 1 => n,
            _ => {
                return Err(ScenarioError::at(
                    &a.at,
                    format!("iterations=\"{}\" must be a whole number ≥ 1", a.value),
                ))
            }
        };
    }
    if let Some((v, at)) = e.number("tolerance")? {
        if v <= 0.0 {
            return Err(ScenarioError::at(
                &at,
                format!("tolerance=\"{v}\" must be positive"),
            ));
        }
        x.tolerance = v;
    }
    crate::master::step_count(&x).map_err(|m| ScenarioError::at(&e.at, m))?;
    Ok(x)
}

fn positive(e: &Element, name: &str, unit: &str, range: (f64, f64)) -> Result<f64, ScenarioError> {
    let a = e.required(name)?;
    let v = a.number()?;
    if v < range.0 || v > range.1 {
        return Err(ScenarioError::at(
            &a.at,
            format!(
                "{name}=\"{}\" is outside {}–{} {unit}: {name} is in {unit}",
                a.value, range.0, range.1
            ),
        ));
    }
    Ok(v)
}

fn trial_from_motion(motion: PathBuf) -> Trial {
    let id = motion
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    Trial {
        id,
        motion,
        grf: None,
        external_loads: None,
        lab: None,
    }
}

/// The lab-data attributes of a `<trial>` (`markers`, `coordinate_map`, `events`,
/// `lift_off`); `None` if it has none of them.
fn lab_trial(t: &Element, base: &Path) -> Result<Option<LabTrial>, ScenarioError> {
    let markers = t
        .attribute("markers")
        .map(|a| existing_path(a, base))
        .transpose()?;
    let coordinate_map = t
        .attribute("coordinate_map")
        .map(|a| existing_path(a, base))
        .transpose()?;
    let detect = match t.attribute("events") {
        None => false,
        Some(a) => match a.value.as_str() {
            "detect" => true,
            "given" => false,
            o => {
                return Err(ScenarioError::at(
                    &a.at,
                    format!("events=\"{o}\" is not one of detect, given"),
                ))
            }
        },
    };
    let lift_off = match t.attribute("lift_off") {
        None => LiftOffSource::Auto,
        Some(a) if !detect => {
            return Err(ScenarioError::at(
                &a.at,
                "lift_off= applies with events=\"detect\"",
            ))
        }
        Some(a) => match a.value.as_str() {
            "plates" => LiftOffSource::Plates,
            "pelvis" => LiftOffSource::Pelvis,
            o => match o.strip_prefix("marker:") {
                Some(name) if markers.is_some() && !name.trim().is_empty() => {
                    LiftOffSource::Marker(name.trim().to_string())
                }
                Some(_) if markers.is_none() => {
                    return Err(ScenarioError::at(
                        &a.at,
                        format!("lift_off=\"{o}\" needs markers=\"….trc\""),
                    ))
                }
                _ => {
                    return Err(ScenarioError::at(
                        &a.at,
                        format!(
                            "lift_off=\"{o}\" is not one of plates, pelvis, marker:NAME, marker:A+B"
                        ),
                    ))
                }
            },
        },
    };
    if markers.is_none() && coordinate_map.is_none() && t.attribute("events").is_none() {
        return Ok(None);
    }
    Ok(Some(LabTrial {
        markers,
        coordinate_map,
        detect,
        lift_off,
        at: t.at.clone(),
    }))
}

fn participant(e: &Element, base: &Path) -> Result<Participant, ScenarioError> {
    e.expect_only(
        &[
            "id",
            "group",
            "height",
            "mass",
            "amputation",
            "intact",
            "trials",
        ],
        &["trial"],
    )?;
    let side = |name: &str, none_ok: bool| match e.attribute(name) {
        None => Ok(None),
        Some(a) => match a.value.as_str() {
            "none" if none_ok => Ok(None),
            "left" => Ok(Some(Side::Left)),
            "right" => Ok(Some(Side::Right)),
            o => Err(ScenarioError::at(
                &a.at,
                format!(
                    "{name}=\"{o}\" is not one of {}left, right",
                    if none_ok { "none, " } else { "" }
                ),
            )),
        },
    };
    let amputation = side("amputation", true)?;
    let intact = side("intact", false)?.or(amputation.map(|a| match a {
        Side::Left => Side::Right,
        Side::Right => Side::Left,
    }));
    if let (Some(a), Some(i)) = (amputation, intact) {
        if a == i {
            let at = e.attribute("intact").map_or(&e.at, |a| &a.at);
            return Err(ScenarioError::at(
                at,
                "intact= names the amputated side; the intact side is the other one",
            ));
        }
    }
    let mut trials = Vec::new();
    if let Some(pattern) = e.attribute("trials") {
        let full = base.join(&pattern.value);
        let paths = glob::glob(&full.to_string_lossy()).map_err(|err| {
            ScenarioError::at(&pattern.at, format!("trials=\"{}\": {err}", pattern.value))
        })?;
        let mut found: Vec<PathBuf> = paths.filter_map(Result::ok).collect();
        found.sort();
        if found.is_empty() {
            return Err(ScenarioError::at(
                &pattern.at,
                format!("trials=\"{}\" matches no file", pattern.value),
            ));
        }
        trials.extend(found.into_iter().map(trial_from_motion));
    }
    for t in e.children_named("trial") {
        t.expect_only(
            &[
                "id",
                "motion",
                "grf",
                "external_loads",
                "markers",
                "coordinate_map",
                "events",
                "lift_off",
            ],
            &[],
        )?;
        let mut trial = trial_from_motion(existing_path(t.required("motion")?, base)?);
        if let Some(id) = t.attribute("id") {
            trial.id = id.value.clone();
        }
        trial.grf = t
            .attribute("grf")
            .map(|a| existing_path(a, base))
            .transpose()?;
        trial.external_loads = t
            .attribute("external_loads")
            .map(|a| existing_path(a, base))
            .transpose()?;
        trial.lab = lab_trial(t, base)?;
        trials.push(trial);
    }
    if trials.is_empty() {
        return Err(ScenarioError::at(
            &e.at,
            "a participant needs trials=\"pattern\" or <trial> elements",
        ));
    }
    Ok(Participant {
        id: e.required("id")?.value.clone(),
        group: e.required("group")?.value.clone(),
        height: positive(e, "height", "m", (0.5, 2.5))?,
        mass: positive(e, "mass", "kg", (10.0, 300.0))?,
        amputation,
        intact,
        trials,
    })
}

fn study(e: &Element, base: &Path) -> Result<Study, ScenarioError> {
    e.expect_only(&["normalize", "wilke_match", "model"], &["participant"])?;
    let normalize = match e.attribute("normalize") {
        None => 100,
        Some(a) => match a.value.trim().parse::<usize>() {
            Ok(n) if n >= 2 => n,
            _ => {
                return Err(ScenarioError::at(
                    &a.at,
                    format!("normalize=\"{}\" must be a whole number ≥ 2", a.value),
                ))
            }
        },
    };
    let mut participants: Vec<Participant> = Vec::new();
    for p in &e.children {
        let part = participant(p, base)?;
        if participants.iter().any(|q| q.id == part.id) {
            return Err(ScenarioError::at(
                &p.at,
                format!("participant id '{}' is used twice", part.id),
            ));
        }
        participants.push(part);
    }
    if let Some(a) = e.attribute("wilke_match") {
        if !participants.iter().any(|p| p.id == a.value) {
            return Err(ScenarioError::at(
                &a.at,
                format!(
                    "wilke_match=\"{}\" is not a participant of the study",
                    a.value
                ),
            ));
        }
    }
    let wilke_match = e.attribute("wilke_match").map(|a| a.value.clone());
    let model = e
        .attribute("model")
        .map(|a| existing_path(a, base))
        .transpose()?;
    if model.is_none() {
        if let Some(lab) = participants
            .iter()
            .flat_map(|p| &p.trials)
            .find_map(|t| t.lab.as_ref())
        {
            return Err(ScenarioError::at(
                &lab.at,
                "a trial with lab data (markers, coordinate_map, events) needs <study model=\"….osim\">, the model it is prepared for",
            ));
        }
    }
    Ok(Study {
        normalize,
        wilke_match,
        model,
        participants,
    })
}

fn outputs(e: Option<&Element>, base: &Path) -> Result<Outputs, ScenarioError> {
    let mut out = Outputs {
        dir: base.join("results"),
        formats: vec![Format::Csv, Format::Sto],
        record: Vec::new(),
    };
    let Some(e) = e else { return Ok(out) };
    e.expect_only(&["dir", "timeseries"], &["record"])?;
    if let Some(d) = e.attribute("dir") {
        out.dir = lexical(&base.join(&d.value));
    }
    if let Some(t) = e.attribute("timeseries") {
        out.formats.clear();
        for word in t.value.split_whitespace() {
            out.formats.push(match word {
                "csv" => Format::Csv,
                "sto" => Format::Sto,
                o => {
                    return Err(ScenarioError::at(
                        &t.at,
                        format!("timeseries format \"{o}\" is not one of csv, sto"),
                    ))
                }
            });
        }
    }
    for r in &e.children {
        r.expect_only(&["variable"], &[])?;
        out.record.push(variable_ref(r.required("variable")?)?);
    }
    Ok(out)
}

/// `a/b/../c` → `a/c` without touching the file system (the output folder may not exist yet).
fn lexical(p: &Path) -> PathBuf {
    use std::path::Component;
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir
                if matches!(out.components().next_back(), Some(Component::Normal(_))) =>
            {
                out.pop();
            }
            other => out.push(other.as_os_str()),
        }
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

fn single<'a>(root: &'a Element, name: &'a str) -> Result<Option<&'a Element>, ScenarioError> {
    let mut it = root.children_named(name);
    let first = it.next();
    if let Some(second) = it.next() {
        return Err(ScenarioError::at(
            &second.at,
            format!("<{name}> may appear only once"),
        ));
    }
    Ok(first)
}

pub(super) fn scenario(root: &Element, file: &Path) -> Result<Scenario, ScenarioError> {
    if root.name != "scenario" {
        return Err(ScenarioError::at(
            &root.at,
            format!("the root element is <{}>, expected <scenario>", root.name),
        ));
    }
    root.expect_only(
        &["name", "version", "description"],
        &[
            "components",
            "connections",
            "experiment",
            "study",
            "outputs",
        ],
    )?;
    let version = root.required("version")?;
    if version.value != SCENARIO_VERSION {
        return Err(ScenarioError::at(
            &version.at,
            format!(
                "scenario version \"{}\" is not supported (this spine reads version {SCENARIO_VERSION})",
                version.value
            ),
        ));
    }
    let base = file.parent().unwrap_or(Path::new("."));
    let comps = single(root, "components")?
        .ok_or_else(|| ScenarioError::at(&root.at, "the scenario has no <components>"))?;
    comps.expect_only(&[], &["component"])?;
    let mut components: Vec<ComponentSpec> = Vec::new();
    for c in &comps.children {
        let spec = component(c, base)?;
        if components.iter().any(|o| o.id == spec.id) {
            return Err(ScenarioError::at(
                &c.at,
                format!("component id '{}' is used twice", spec.id),
            ));
        }
        components.push(spec);
    }
    if components.is_empty() {
        return Err(ScenarioError::at(&comps.at, "<components> is empty"));
    }
    let mut connections = Vec::new();
    if let Some(c) = single(root, "connections")? {
        c.expect_only(&[], &["connect", "bundle"])?;
        for e in &c.children {
            connections.push(connection(e)?);
        }
    }
    let experiment = match single(root, "experiment")? {
        Some(e) => experiment(e)?,
        None => Experiment::default(),
    };
    let study = single(root, "study")?.map(|s| study(s, base)).transpose()?;
    let outputs = outputs(single(root, "outputs")?, base)?;
    Ok(Scenario {
        name: root.required("name")?.value.clone(),
        description: root.attribute("description").map(|a| a.value.clone()),
        file: file.to_path_buf(),
        components,
        connections,
        experiment,
        study,
        outputs,
    })
}

#[cfg(test)]
mod tests {
    use super::lexical;
    use std::path::Path;

    #[test]
    fn lexical_normalization() {
        assert_eq!(
            lexical(Path::new("scenarios/../results/x")),
            Path::new("results/x")
        );
        assert_eq!(lexical(Path::new("./a/./b")), Path::new("a/b"));
        assert_eq!(lexical(Path::new("../up/a/..")), Path::new("../up"));
        assert_eq!(lexical(Path::new("/a/../b")), Path::new("/b"));
        assert_eq!(lexical(Path::new("a/..")), Path::new("."));
    }
}

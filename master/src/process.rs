//! Components in processes of their own (`process="separate"`, `host="…"`): the sources the
//! master steps through [`spine_host::RemoteComponent`] proxies. See `docs/process.md`.

use crate::scenario::{ComponentKind, ComponentSpec, ScenarioError};
use spine_api::ComponentSource;
use spine_host::{ProcessSettings, RemoteSource};
use std::sync::Arc;
use std::time::Duration;

/// The process settings of a component: the defaults with its `timeout=` and `spin=`.
pub fn settings(spec: &ComponentSpec) -> ProcessSettings {
    let mut s = ProcessSettings::default();
    if let Some(t) = spec.timeout {
        s.timeout = Duration::from_secs_f64(t);
    }
    if let Some(t) = spec.spin {
        s.spin = Duration::from_secs_f64(t);
    }
    s
}

/// What a spawned host is told to serve: the arguments of `spine host` naming the source.
pub fn host_arguments(kind: &ComponentKind) -> Vec<String> {
    match kind {
        ComponentKind::Builtin { type_name } => vec!["--type".into(), type_name.clone()],
        ComponentKind::Fmu { path } => vec!["--fmu".into(), path.display().to_string()],
    }
}

/// `process="separate"`: each instance of `local` in a host this master spawns.
pub fn spawned(
    spec: &ComponentSpec,
    local: &dyn ComponentSource,
) -> Result<Arc<dyn ComponentSource>, ScenarioError> {
    let source = RemoteSource::spawn(
        local.name(),
        local.model_description().clone(),
        host_arguments(&spec.kind),
        settings(spec),
    )
    .map_err(|e| ScenarioError::at(&spec.at, format!("component '{}': {e}", spec.id)))?;
    Ok(Arc::new(source.for_component(&spec.id)))
}

/// `host="SERVICE"`: the host started by hand at that service, which must serve what the
/// scenario names (its model name is the type name, or the FMU's model name).
pub fn attached(
    spec: &ComponentSpec,
    service: &str,
    expected_model: Option<&str>,
) -> Result<Arc<dyn ComponentSource>, ScenarioError> {
    let fail = |e: String| ScenarioError::at(&spec.at, format!("component '{}': {e}", spec.id));
    let source = RemoteSource::attach(service, settings(spec)).map_err(fail)?;
    let served = &source.model_description().model_name;
    if let Some(expected) = expected_model {
        if served != expected {
            return Err(fail(format!(
                "the host at \"{service}\" serves \"{served}\", not \"{expected}\""
            )));
        }
    }
    Ok(Arc::new(source))
}

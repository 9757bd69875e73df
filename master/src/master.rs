//! The master algorithm: instantiate, initialize in dependency order, then step every
//! component in lockstep on the grid t_n = t0 + n·h (computed, never accumulated),
//! Gauss–Seidel or Jacobi, with optional fixed-point iteration per step, checking every
//! status and recording every connected and requested variable at every communication point.

use crate::counters::{ComponentCounters, Counters};
use crate::exchange::{self, Exchange, Slot};
use crate::recorder::{Column, Recorder};
use crate::scenario::{Algorithm, Experiment, Format};
use crate::system::{System, Value};
use spine_api::{BaseType, Component, Fmi2Error, InstantiateArgs, Status};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Why a run stopped.
#[derive(Debug)]
pub enum RunError {
    /// A component call failed.
    Component {
        component: String,
        call: &'static str,
        /// s; `None` before the first step.
        time: Option<f64>,
        error: Fmi2Error,
    },
    /// Fixed-point iteration did not reach the tolerance.
    NotConverged {
        time: f64,
        iterations: usize,
        residual: f64,
        variable: String,
    },
    /// Writing results failed.
    Io(std::io::Error),
}

impl std::fmt::Display for RunError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Component {
                component,
                call,
                time,
                error,
            } => {
                write!(f, "component '{component}': {call}")?;
                if let Some(t) = time {
                    write!(f, " at t = {t} s")?;
                }
                write!(f, " returned {error}")
            }
            RunError::NotConverged {
                time,
                iterations,
                residual,
                variable,
            } => write!(
                f,
                "fixed-point iteration of the step at t = {time} s did not converge in {iterations} iterations (largest change {residual:e}, in '{variable}')"
            ),
            RunError::Io(e) => write!(f, "writing results: {e}"),
        }
    }
}

impl std::error::Error for RunError {}

/// What a run produced.
#[derive(Debug)]
pub struct RunReport {
    pub files: Vec<PathBuf>,
    pub counters: Counters,
    /// Calls that returned `fmi2Warning`.
    pub warnings: Vec<String>,
}

/// A failed run and the partial results it kept.
#[derive(Debug)]
pub struct RunFailure {
    pub error: RunError,
    pub files: Vec<PathBuf>,
}

/// Where a run writes its time series.
#[derive(Debug, Clone)]
pub struct OutputSettings {
    pub dir: PathBuf,
    /// File name without extension.
    pub stem: String,
    pub formats: Vec<Format>,
}

/// The number of steps of a grid: (stop − start)/step, which must be whole.
pub fn step_count(e: &Experiment) -> Result<usize, String> {
    let n = (e.stop - e.start) / e.step;
    let r = n.round();
    if (n - r).abs() > 1e-9 * r.max(1.0) {
        return Err(format!(
            "stop − start = {} s is not a whole number of steps of {} s",
            e.stop - e.start,
            e.step
        ));
    }
    Ok(r as usize)
}

struct Running<'a> {
    system: &'a System,
    instances: Vec<Box<dyn Component>>,
    counters: Counters,
    warnings: Vec<String>,
    /// The latest value of each connection's source.
    values: Vec<Value>,
    /// Per component: what it exchanges per step, batched.
    exchange: Vec<Exchange>,
    /// Per recorded column: (component, slot in its recorded batch).
    columns: Vec<(usize, Slot)>,
}

fn set(c: &mut dyn Component, vr: u32, v: &Value) -> Result<(), Fmi2Error> {
    match v {
        Value::Real(x) => c.set_real(&[vr], &[*x]),
        Value::Integer(x) => c.set_integer(&[vr], &[*x]),
        Value::Boolean(x) => c.set_boolean(&[vr], &[*x]),
        Value::String(x) => c.set_string(&[vr], std::slice::from_ref(x)),
    }
}

fn as_number(v: &Value) -> f64 {
    match v {
        Value::Real(x) => *x,
        Value::Integer(x) => *x as f64,
        Value::Boolean(x) => *x as u8 as f64,
        Value::String(_) => f64::NAN,
    }
}

impl<'a> Running<'a> {
    fn fail(&self, c: usize, call: &'static str, time: Option<f64>, error: Fmi2Error) -> RunError {
        RunError::Component {
            component: self.system.components[c].spec.id.clone(),
            call,
            time,
            error,
        }
    }

    /// Sets the inputs of component `c` from the latest source values: one `fmi2Set…` per
    /// base type.
    fn set_inputs(&mut self, c: usize, time: Option<f64>) -> Result<(), RunError> {
        let t0 = Instant::now();
        let x = &mut self.exchange[c];
        if !x.inputs.is_empty() {
            for &(k, slot) in &x.input_connections {
                x.input_values.put(slot, &self.values[k]);
            }
            let r = x.inputs.set(self.instances[c].as_mut(), &x.input_values);
            r.map_err(|e| self.fail(c, "fmi2Set (input)", time, e))?;
        }
        self.counters.components[c].exchange += t0.elapsed();
        Ok(())
    }

    /// Refreshes the source values of the connections leaving component `c`: one
    /// `fmi2Get…` per base type.
    fn read_outputs(&mut self, c: usize, time: Option<f64>) -> Result<(), RunError> {
        let t0 = Instant::now();
        let x = &mut self.exchange[c];
        if !x.outputs.is_empty() {
            let r = x
                .outputs
                .get(self.instances[c].as_mut(), &mut x.output_values);
            r.map_err(|e| self.fail(c, "fmi2Get (output)", time, e))?;
            let x = &self.exchange[c];
            for &(k, slot) in &x.output_connections {
                self.values[k] = x.output_values.get(slot);
            }
        }
        self.counters.components[c].exchange += t0.elapsed();
        Ok(())
    }

    fn step(&mut self, c: usize, t: f64, h: f64) -> Result<(), RunError> {
        let t0 = Instant::now();
        let r = self.instances[c].do_step(t, h, true);
        self.counters.components[c].do_step += t0.elapsed();
        self.counters.components[c].steps += 1;
        match r {
            Ok(Status::Warning) => self.warnings.push(format!(
                "{}: fmi2DoStep at t = {t} s returned fmi2Warning",
                self.system.components[c].spec.id
            )),
            Ok(Status::Ok) => {}
            Ok(other) => {
                return Err(self.fail(
                    c,
                    "fmi2DoStep",
                    Some(t),
                    Fmi2Error {
                        status: other,
                        message: "unexpected status".into(),
                    },
                ))
            }
            Err(e) => return Err(self.fail(c, "fmi2DoStep", Some(t), e)),
        }
        Ok(())
    }

    /// One sweep over all components from t by h.
    fn sweep(&mut self, algorithm: Algorithm, t: f64, h: f64) -> Result<(), RunError> {
        // `system` outlives `self`'s borrow: no copy of the order per step.
        let order = &self.system.order;
        match algorithm {
            Algorithm::GaussSeidel => {
                for &c in order {
                    self.set_inputs(c, Some(t))?;
                    self.step(c, t, h)?;
                    self.read_outputs(c, Some(t + h))?;
                }
            }
            Algorithm::Jacobi => {
                for &c in order {
                    self.set_inputs(c, Some(t))?;
                }
                for &c in order {
                    self.step(c, t, h)?;
                }
                for &c in order {
                    self.read_outputs(c, Some(t + h))?;
                }
            }
        }
        Ok(())
    }

    /// The recorded columns at `time`: one `fmi2Get…` per component and base type.
    fn row(&mut self, time: f64) -> Result<Vec<f64>, RunError> {
        for c in 0..self.instances.len() {
            let t0 = Instant::now();
            let x = &mut self.exchange[c];
            if !x.recorded.is_empty() {
                let r = x
                    .recorded
                    .get(self.instances[c].as_mut(), &mut x.recorded_values);
                r.map_err(|e| self.fail(c, "fmi2Get (record)", Some(time), e))?;
            }
            self.counters.components[c].exchange += t0.elapsed();
        }
        Ok(self
            .columns
            .iter()
            .map(|&(c, slot)| as_number(&self.exchange[c].recorded_values.get(slot)))
            .collect())
    }
}

/// Runs the system over the experiment's grid, writing time series to `output`.
/// `progress(n, total)` is called after every communication point.
pub fn run(
    system: &System,
    experiment: &Experiment,
    output: &OutputSettings,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RunReport, RunFailure> {
    let started = Instant::now();
    let columns: Vec<Column> = system
        .recorded
        .iter()
        .map(|r| Column {
            name: r.name.clone(),
            unit: r.unit.clone(),
        })
        .collect();
    let mut recorder = Recorder::new(&output.dir, &output.stem, &columns, &output.formats)
        .map_err(|e| RunFailure {
            error: RunError::Io(e),
            files: Vec::new(),
        })?;
    let (exchange, columns) = exchange::plan(system);
    let mut running = Running {
        system,
        exchange,
        columns,
        instances: Vec::new(),
        counters: Counters::default(),
        warnings: Vec::new(),
        values: system
            .connections
            .iter()
            .map(|c| match c.from.base {
                BaseType::Real => Value::Real(0.0),
                BaseType::Integer => Value::Integer(0),
                BaseType::Boolean => Value::Boolean(false),
                BaseType::String => Value::String(String::new()),
            })
            .collect(),
    };
    let result = drive(&mut running, experiment, &mut recorder, progress);
    let terminate = |running: &mut Running| {
        for c in running.instances.iter_mut() {
            let _ = c.terminate();
        }
    };
    match result {
        Ok(()) => {
            terminate(&mut running);
            running.counters.total = started.elapsed();
            let files = recorder.finish().map_err(|e| RunFailure {
                error: RunError::Io(e),
                files: Vec::new(),
            })?;
            Ok(RunReport {
                files,
                counters: running.counters,
                warnings: running.warnings,
            })
        }
        Err(error) => {
            terminate(&mut running);
            let files = recorder.abandon().unwrap_or_default();
            Err(RunFailure { error, files })
        }
    }
}

fn drive(
    running: &mut Running,
    experiment: &Experiment,
    recorder: &mut Recorder,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<(), RunError> {
    let system = running.system;
    let n_steps = step_count(experiment).map_err(|m| RunError::Component {
        component: "master".into(),
        call: "grid",
        time: None,
        error: Fmi2Error::error(m),
    })?;
    let (t0, h) = (experiment.start, experiment.step);
    let stop = t0 + n_steps as f64 * h;

    // Instantiate and initialize; hosts of separate processes start side by side first.
    for pc in &system.components {
        pc.source.prepare();
    }
    for (i, pc) in system.components.iter().enumerate() {
        let clock = Instant::now();
        running.counters.components.push(ComponentCounters {
            id: pc.spec.id.clone(),
            ..Default::default()
        });
        let mut args = InstantiateArgs::new(pc.spec.id.clone());
        args.resource_location = pc.spec.resources.clone();
        let mut inst = pc
            .source
            .instantiate(&args)
            .map_err(|e| running.fail(i, "fmi2Instantiate", None, e))?;
        for (vr, v) in &pc.start_values {
            set(inst.as_mut(), *vr, v)
                .map_err(|e| running.fail(i, "fmi2Set (start value)", None, e))?;
        }
        inst.setup_experiment(None, t0, Some(stop))
            .map_err(|e| running.fail(i, "fmi2SetupExperiment", None, e))?;
        inst.enter_initialization_mode()
            .map_err(|e| running.fail(i, "fmi2EnterInitializationMode", None, e))?;
        running.instances.push(inst);
        running.counters.components[i].setup += clock.elapsed();
    }
    let order = &system.order;
    let mut initialized = vec![false; system.components.len()];
    for &c in order {
        let clock = Instant::now();
        // Inputs from components already initialized; the others keep their start values.
        for (k, conn) in system.connections.iter().enumerate() {
            if conn.to.component == c && initialized[conn.from.component] {
                set(
                    running.instances[c].as_mut(),
                    conn.to.vr,
                    &running.values[k],
                )
                .map_err(|e| running.fail(c, "fmi2Set (input)", None, e))?;
            }
        }
        running.instances[c]
            .exit_initialization_mode()
            .map_err(|e| running.fail(c, "fmi2ExitInitializationMode", None, e))?;
        initialized[c] = true;
        running.read_outputs(c, None)?;
        running.counters.components[c].setup += clock.elapsed();
    }
    let row = running.row(t0)?;
    recorder.record(t0, &row).map_err(RunError::Io)?;
    progress(0, n_steps);

    let iterate = experiment.iterations > 1;
    for n in 0..n_steps {
        let t = t0 + n as f64 * h;
        let t_next = t0 + (n + 1) as f64 * h;
        // the last step lands exactly on the stop time
        let h_n = t_next - t;
        if !iterate {
            running.sweep(experiment.algorithm, t, h_n)?;
            running.counters.iterations += 1;
        } else {
            let mut states = Vec::with_capacity(running.instances.len());
            for (c, inst) in running.instances.iter_mut().enumerate() {
                states.push(inst.get_fmu_state().map_err(|e| RunError::Component {
                    component: system.components[c].spec.id.clone(),
                    call: "fmi2GetFMUstate",
                    time: Some(t),
                    error: e,
                })?);
            }
            let start_values = running.values.clone();
            let mut previous: Option<Vec<Value>> = None;
            let mut converged = false;
            let mut worst = (0.0, String::new());
            for it in 0..experiment.iterations {
                if it > 0 {
                    for (c, inst) in running.instances.iter_mut().enumerate() {
                        inst.set_fmu_state(&states[c])
                            .map_err(|e| RunError::Component {
                                component: system.components[c].spec.id.clone(),
                                call: "fmi2SetFMUstate",
                                time: Some(t),
                                error: e,
                            })?;
                    }
                }
                if it == 0 {
                    running.values = start_values.clone();
                }
                running.sweep(experiment.algorithm, t, h_n)?;
                running.counters.iterations += 1;
                if let Some(prev) = &previous {
                    worst = (0.0, String::new());
                    for (k, (a, b)) in prev.iter().zip(&running.values).enumerate() {
                        let d = (as_number(a) - as_number(b)).abs();
                        if d > worst.0 || d.is_nan() {
                            worst = (d, system.connections[k].from_name.clone());
                        }
                    }
                    if worst.0 <= experiment.tolerance {
                        converged = true;
                        break;
                    }
                }
                previous = Some(running.values.clone());
            }
            if !converged {
                return Err(RunError::NotConverged {
                    time: t,
                    iterations: experiment.iterations,
                    residual: worst.0,
                    variable: worst.1,
                });
            }
        }
        running.counters.steps += 1;
        let row = running.row(t_next)?;
        recorder.record(t_next, &row).map_err(RunError::Io)?;
        progress(n + 1, n_steps);
    }
    Ok(())
}

/// Default output settings for a scenario run into `dir`.
pub fn output_settings(dir: &Path, stem: &str, formats: &[Format]) -> OutputSettings {
    OutputSettings {
        dir: dir.to_path_buf(),
        stem: stem.to_string(),
        formats: formats.to_vec(),
    }
}

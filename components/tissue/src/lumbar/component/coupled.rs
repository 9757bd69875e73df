//! The coupled lumbar model: one warm-started Newton solve per communication point with the
//! intervertebral rotations prescribed through connectors (translations free), muscle forces
//! at their attachment points, the T12–L1 load on L1 and L5 as the fixed base.
//!
//! Inputs and outputs here are in SI units and in the musculoskeletal frames (the contract of
//! `spine_api::coupling`); inside, mm, N, MPa.

use super::history::History;
use crate::lumbar::{LumbarError, LumbarModel, LumbarParameters, LumbarSettings, MeshResolution};
use crate::model::{ModelError, State};
use crate::output::{model_grid, VtuSeries};
use crate::results::{Results, ResultsError, Stresses};
use crate::rigid::{Load, RotationSequence};
use crate::solver::{NewtonSettings, SolveError, Solver, StepReport, TangentReuse};
use nalgebra::{UnitQuaternion, Vector3};
use std::path::PathBuf;

/// Settings of the coupled model.
#[derive(Debug, Clone)]
pub struct CoupledSettings {
    /// Model parameters.
    pub parameters: LumbarParameters,
    /// Mesh.
    pub mesh: MeshResolution,
    /// Uniform scale factor.
    pub scale: f64,
    /// Newton settings (cutbacks inside a point included); by default quasi-Newton with the
    /// tangent kept across points ([`TangentReuse::Kept`], ratio [`KEPT_RATIO`], at most
    /// [`KEPT_UPDATES`] BFGS updates).
    pub newton: NewtonSettings,
    /// Number of converged points the start of the next point is extrapolated through (2:
    /// linear, 3: quadratic in time; 0: the solver's linearised predictor from the last point).
    pub extrapolation: usize,
    /// Write annulus VTU frames and a PVD collection into this folder.
    pub vtu: Option<PathBuf>,
}

impl Default for CoupledSettings {
    fn default() -> Self {
        Self {
            parameters: LumbarParameters::default(),
            mesh: MeshResolution::FULL,
            scale: 1.0,
            newton: NewtonSettings {
                tangent: TangentReuse::Kept {
                    ratio: KEPT_RATIO,
                    updates: KEPT_UPDATES,
                    iterations: KEPT_ITERATIONS,
                },
                ..Default::default()
            },
            extrapolation: EXTRAPOLATION_POINTS,
            vtu: None,
        }
    }
}

/// Residual ratio per iteration above which the coupled model's modified Newton assembles
/// and factorises a fresh tangent (see `docs/performance.md` for the iteration counts).
pub const KEPT_RATIO: f64 = 0.5;

/// Largest number of BFGS updates of the kept factor in one point (beyond it the oldest is
/// dropped).
pub const KEPT_UPDATES: usize = 10;

/// Iterations of a point after which a fresh tangent is factorised if it has not converged.
pub const KEPT_ITERATIONS: usize = 8;

/// Converged points through which the start of the next is extrapolated (quadratic).
pub const EXTRAPOLATION_POINTS: usize = 3;

/// A muscle force on a vertebra, in that vertebra's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuscleLoad {
    /// Vertebra index 0 = L1 … 4 = L5 (forces on other bodies are not part of the FE model).
    pub vertebra: usize,
    /// Force (N) in the vertebra's frame.
    pub force: Vector3<f64>,
    /// Point of application (m) in the vertebra's frame.
    pub point: Vector3<f64>,
}

/// The inputs of one communication point (SI, musculoskeletal frames).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PointInputs {
    /// Per level L1_L2 … L4_L5: Z–X–Y angles of the upper vertebra relative to the lower (rad).
    pub rotations: [[f64; 3]; 4],
    /// Muscle forces.
    pub muscles: Vec<MuscleLoad>,
    /// T12–L1 force on L1 (N, L1 frame).
    pub t12_force: Vector3<f64>,
    /// T12–L1 moment on L1 about the joint centre (N·m, L1 frame).
    pub t12_moment: Vector3<f64>,
}

/// The outputs of one level (SI).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LevelOutputs {
    /// Nucleus pressure (Pa).
    pub intradiscal_pressure: f64,
    /// Peak von Mises stress of the posterior annulus, endplate-adjacent layers excluded (Pa).
    pub annulus_von_mises_posterior_peak: f64,
    /// Facet contact force magnitudes left, right (N).
    pub facet_force: [f64; 2],
    /// Connector reaction moment on the child (N·m, parent frame).
    pub reaction_moment: Vector3<f64>,
    /// Translation of the child's joint centre relative to the parent's (m, parent frame).
    pub translation: Vector3<f64>,
}

/// Why a point failed.
#[derive(Debug, thiserror::Error)]
pub enum CoupledError {
    /// Building the model.
    #[error(transparent)]
    Build(#[from] LumbarError),
    /// The state.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The Newton solve failed after its cutbacks.
    #[error("lumbar FE: the point at t = {time} s failed: {source}")]
    Solve {
        /// Communication time (s).
        time: f64,
        /// Solver error (load fraction reached, cutbacks, last residual reason).
        source: SolveError,
    },
    /// Post-processing.
    #[error("lumbar FE at t = {time} s: {source}")]
    Results {
        /// Time (s).
        time: f64,
        /// Error.
        source: ResultsError,
    },
    /// VTU output.
    #[error("lumbar FE at t = {time} s: VTU output: {message}")]
    Output {
        /// Time (s).
        time: f64,
        /// Message.
        message: String,
    },
    /// An input is not finite.
    #[error("lumbar FE at t = {time} s: input {name} = {value} is not finite")]
    Input {
        /// Time (s).
        time: f64,
        /// Variable name.
        name: String,
        /// Value.
        value: f64,
    },
}

/// The coupled model and its warm-start state.
pub struct CoupledLumbar {
    /// The model.
    pub lumbar: LumbarModel,
    /// Converged state of the last point.
    pub state: State,
    /// The converged points the next start is extrapolated from (saved with the state).
    pub history: History,
    solver: Solver,
    /// Per vertebra (L1..L4): index of the force and moment load.
    loads: Vec<(usize, usize, usize)>,
    vtu: Option<VtuSeries>,
}

impl std::fmt::Debug for CoupledLumbar {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CoupledLumbar")
            .field("model", &self.lumbar.model)
            .finish()
    }
}

impl CoupledLumbar {
    /// Builds the model with connectors and solves its unloaded equilibrium.
    pub fn new(settings: &CoupledSettings) -> Result<Self, CoupledError> {
        let mut lumbar = LumbarModel::build(
            &settings.parameters,
            &LumbarSettings {
                mesh: settings.mesh,
                scale: settings.scale,
                levels: 0..4,
                connectors: true,
            },
        )?;
        let mut loads = Vec::new();
        for v in 0..4 {
            let Some(body) = lumbar.body(v) else { continue };
            let point = lumbar.model.bodies[body].centre;
            let f = lumbar.model.add_load(Load::BodyForce {
                body,
                point,
                force: Vector3::zeros(),
            });
            let m = lumbar.model.add_load(Load::BodyMoment {
                body,
                moment: Vector3::zeros(),
            });
            loads.push((body, f, m));
        }
        let mut state = State::new(&lumbar.model)?;
        let mut solver = Solver::new(settings.newton);
        solver
            .solve_step(&lumbar.model, &mut state)
            .map_err(|source| CoupledError::Solve {
                time: f64::NAN,
                source,
            })?;
        let vtu =
            match &settings.vtu {
                Some(dir) => Some(VtuSeries::new(dir, "lumbar_annulus").map_err(|e| {
                    CoupledError::Output {
                        time: f64::NAN,
                        message: e.to_string(),
                    }
                })?),
                None => None,
            };
        Ok(Self {
            lumbar,
            state,
            history: History::new(settings.extrapolation),
            solver,
            loads,
            vtu,
        })
    }

    /// Forgets the kept tangent factorisation: the next point starts with a fresh tangent at
    /// its state (after a restored state, so that the outputs depend on the state and the
    /// inputs only, not on what was solved before the restore).
    pub fn forget_tangent(&mut self) {
        self.solver.forget_tangent();
    }

    /// Rotation of every vertebra L1..L5 (global) for the connector angles `rot`.
    fn vertebra_rotations(rot: &[[f64; 3]; 4]) -> [UnitQuaternion<f64>; 5] {
        let mut r = [UnitQuaternion::identity(); 5];
        for i in (0..4).rev() {
            r[i] = r[i + 1] * RotationSequence::IntrinsicZxy.rotation(rot[i]);
        }
        r
    }

    /// Solves the point at time `time` (s); the state is kept only on success.
    pub fn solve_point(
        &mut self,
        time: f64,
        inputs: &PointInputs,
    ) -> Result<([LevelOutputs; 4], StepReport), CoupledError> {
        let check = |name: String, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err(CoupledError::Input {
                    time,
                    name,
                    value: v,
                })
            }
        };
        for (i, r) in inputs.rotations.iter().enumerate() {
            for (k, v) in r.iter().enumerate() {
                check(format!("rotation {i}.{k}"), *v)?;
            }
        }
        for (k, m) in inputs.muscles.iter().enumerate() {
            for v in m.force.iter().chain(m.point.iter()) {
                check(format!("muscle load {k}"), *v)?;
            }
        }
        for v in inputs.t12_force.iter().chain(inputs.t12_moment.iter()) {
            check("T12_L1 load".into(), *v)?;
        }
        let lm = &mut self.lumbar;
        for level in &lm.levels {
            if let Some(c) = level.connector {
                lm.model.connectors[c].set_angles(
                    RotationSequence::IntrinsicZxy,
                    inputs.rotations[level.index],
                );
            }
        }
        let rots = Self::vertebra_rotations(&inputs.rotations);
        // Resultant per vertebra about its centre, in its own frame (N, N·mm).
        let mut sums = [(Vector3::zeros(), Vector3::zeros()); 4];
        for m in &inputs.muscles {
            if m.vertebra < 4 {
                let p = m.point * 1000.0;
                sums[m.vertebra].0 += m.force;
                sums[m.vertebra].1 += p.cross(&m.force);
            }
        }
        let l1 = &lm.placement;
        let arm = l1.t12_l1 - l1.body_origins[0];
        sums[0].0 += inputs.t12_force;
        sums[0].1 += arm.cross(&inputs.t12_force) + inputs.t12_moment * 1000.0;
        for (v, &(body, f, m)) in self.loads.iter().enumerate() {
            let r = rots[v];
            lm.model.loads[f] = Load::BodyForce {
                body,
                point: lm.model.bodies[body].centre,
                force: r * sums[v].0,
            };
            lm.model.loads[m] = Load::BodyMoment {
                body,
                moment: r * sums[v].1,
            };
        }
        let guess = self.history.guess(time, &self.state);
        let report = self
            .solver
            .solve_step_from(&lm.model, &mut self.state, guess.as_ref())
            .map_err(|source| CoupledError::Solve { time, source })?;
        self.history.push(time, &self.state);
        // Stresses of the posterior annulus only (every element for the VTU frames).
        let posterior: Vec<usize> = lm
            .levels
            .iter()
            .flat_map(|l| l.posterior_interior.iter().copied())
            .collect();
        let stresses = match self.vtu {
            Some(_) => Stresses::All,
            None => Stresses::Of(&posterior),
        };
        let residual = self.solver.last_residual();
        let res = Results::evaluate_from(&lm.model, &self.state, residual, stresses)
            .map_err(|source| CoupledError::Results { time, source })?;
        let mut out = [LevelOutputs::default(); 4];
        let mut first = 0;
        for level in &lm.levels {
            let s = &self.state;
            let vm = match stresses {
                Stresses::All => level
                    .posterior_interior
                    .iter()
                    .map(|&e| res.elements[e].von_mises_max)
                    .fold(0.0, f64::max),
                Stresses::Of(_) => res.elements[first..first + level.posterior_interior.len()]
                    .iter()
                    .map(|e| e.von_mises_max)
                    .fold(0.0, f64::max),
            };
            first += level.posterior_interior.len();
            let parent_r = s.body_rotation[level.lower];
            let j = level.frame.origin;
            let xc = s.body_point(&lm.model, level.upper, &j);
            let xp = s.body_point(&lm.model, level.lower, &j);
            out[level.index] = LevelOutputs {
                intradiscal_pressure: res.cavities[level.cavity].pressure * 1e6,
                annulus_von_mises_posterior_peak: vm * 1e6,
                facet_force: level.facets.map(|c| res.contacts[c].force.norm()),
                reaction_moment: level.connector.map_or(Vector3::zeros(), |c| {
                    res.connector_moments_local[c] / 1000.0
                }),
                translation: parent_r.inverse() * (xc - xp) / 1000.0,
            };
        }
        if let Some(series) = &mut self.vtu {
            let grid = model_grid(&lm.model, &self.state, Some(&res.elements)).map_err(|e| {
                CoupledError::Output {
                    time,
                    message: e.to_string(),
                }
            })?;
            series
                .write_frame(time, &grid)
                .map_err(|e| CoupledError::Output {
                    time,
                    message: e.to_string(),
                })?;
        }
        Ok((out, report))
    }
}

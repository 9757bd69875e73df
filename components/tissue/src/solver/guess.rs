//! A step started from a guess of its end (an extrapolation from the converged points before,
//! [`Solver::solve_step_from`](super::Solver::solve_step_from)): the equation-space distance
//! of the guess from the state the step starts at, so that the correction test measures the
//! corrections against the whole increment of the step, as without a guess.

use crate::model::{DofMap, State};
use nalgebra::Vector3;

/// `to − from` in equation space: displacements (mm) of free node components and body
/// translations, the spin (rad, global frame) from `from`'s to `to`'s rotation of every free
/// rotation group's root, pressures (MPa).
pub fn equation_difference(dofs: &DofMap, from: &State, to: &State) -> Vec<f64> {
    let mut d = vec![0.0; dofs.n_equations()];
    for n in 0..dofs.n_nodes {
        for k in 0..3 {
            if let Some(e) = dofs.eq[dofs.node(n, k)] {
                d[e] = to.displacement[n][k] - from.displacement[n][k];
            }
        }
    }
    for b in 0..dofs.n_bodies {
        for k in 0..3 {
            if let Some(e) = dofs.eq[dofs.body(b, k)] {
                d[e] = to.body_translation[b][k] - from.body_translation[b][k];
            }
        }
    }
    for g in dofs.groups.iter().filter(|g| !g.prescribed) {
        if let Some(e) = dofs.eq[dofs.body(g.root, 3)] {
            let spin: Vector3<f64> =
                (to.body_rotation[g.root] * from.body_rotation[g.root].inverse()).scaled_axis();
            d[e..e + 3].copy_from_slice(spin.as_slice());
        }
    }
    for c in 0..dofs.n_cavities {
        if let Some(e) = dofs.eq[dofs.cavity(c)] {
            d[e] = to.cavity_pressure[c] - from.cavity_pressure[c];
        }
    }
    d
}

//! The converged points before (part of the component's saved state) and the start of the
//! next point's Newton iterations extrapolated from them: the node displacements, body
//! translations (mm) and cavity pressures (MPa) of the last points, continued to the new time
//! by the Lagrange polynomial through them (linear through two points, quadratic through
//! three); the rotations are those of the last point, and the solver sets the prescribed
//! values (the new connector rotations, the tied nodes) exactly.

use crate::model::State;
use nalgebra::Vector3;

/// The free values of one converged point.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// Communication time (s).
    pub time: f64,
    /// Node displacements (mm, global frame).
    pub displacement: Vec<Vector3<f64>>,
    /// Body translations (mm).
    pub body_translation: Vec<Vector3<f64>>,
    /// Cavity pressures (MPa).
    pub cavity_pressure: Vec<f64>,
}

impl Point {
    fn of(time: f64, state: &State) -> Self {
        Self {
            time,
            displacement: state.displacement.clone(),
            body_translation: state.body_translation.clone(),
            cavity_pressure: state.cavity_pressure.clone(),
        }
    }
}

/// The last converged points, oldest first, at increasing times.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// Points through which the next start is extrapolated (at most `len`).
    pub points: Vec<Point>,
    /// Number of points the polynomial goes through (0 or 1: no extrapolation).
    pub len: usize,
}

impl History {
    /// An empty history extrapolating through `len` points.
    pub fn new(len: usize) -> Self {
        Self {
            points: Vec::new(),
            len,
        }
    }

    /// Records the converged `state` at `time` (s); points at or after `time` (a point solved
    /// again) are dropped first.
    pub fn push(&mut self, time: f64, state: &State) {
        if !time.is_finite() || self.len < 2 {
            return;
        }
        self.points.retain(|p| p.time < time);
        self.points.push(Point::of(time, state));
        let extra = self.points.len().saturating_sub(self.len);
        self.points.drain(..extra);
    }

    /// The extrapolated start at `time` (s) from `last` (the state of the newest point, which
    /// gives everything but the extrapolated values); `None` with fewer than two points or a
    /// time not after them.
    pub fn guess(&self, time: f64, last: &State) -> Option<State> {
        let newest = self.points.last()?;
        if self.points.len() < 2 || time.is_nan() || time <= newest.time {
            return None;
        }
        let weights: Vec<f64> = lagrange_weights(
            &self.points.iter().map(|p| p.time).collect::<Vec<_>>(),
            time,
        );
        let mut g = last.clone();
        let combine3 = |field: fn(&Point) -> &Vec<Vector3<f64>>, out: &mut Vec<Vector3<f64>>| {
            for (i, x) in out.iter_mut().enumerate() {
                *x = self
                    .points
                    .iter()
                    .zip(&weights)
                    .fold(Vector3::zeros(), |s, (p, w)| s + field(p)[i] * *w);
            }
        };
        combine3(|p| &p.displacement, &mut g.displacement);
        combine3(|p| &p.body_translation, &mut g.body_translation);
        for (i, x) in g.cavity_pressure.iter_mut().enumerate() {
            *x = self
                .points
                .iter()
                .zip(&weights)
                .fold(0.0, |s, (p, w)| s + p.cavity_pressure[i] * *w);
        }
        Some(g)
    }
}

/// Weights `ℓ_j(t) = Π_{m≠j} (t − t_m) / (t_j − t_m)` of the Lagrange polynomial through the
/// distinct times `ts` at `t`.
fn lagrange_weights(ts: &[f64], t: f64) -> Vec<f64> {
    (0..ts.len())
        .map(|j| {
            (0..ts.len())
                .filter(|&m| m != j)
                .map(|m| (t - ts[m]) / (ts[j] - ts[m]))
                .product()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The quadratic through three unevenly spaced points is continued exactly, the linear
    /// through two likewise for a line.
    #[test]
    fn lagrange_weights_reproduce_polynomials_of_their_degree() {
        let f = |t: f64| 2.0 - 3.0 * t + 0.5 * t * t;
        let ts = [0.1, 0.25, 0.3];
        let w = lagrange_weights(&ts, 0.42);
        let value: f64 = ts.iter().zip(&w).map(|(t, w)| f(*t) * w).sum();
        assert!((value - f(0.42)).abs() < 1e-14, "{value} vs {}", f(0.42));
        let g = |t: f64| 1.0 + 4.0 * t;
        let w = lagrange_weights(&ts[1..], 0.5);
        let value: f64 = ts[1..].iter().zip(&w).map(|(t, w)| g(*t) * w).sum();
        assert!((value - g(0.5)).abs() < 1e-14);
    }
}

//! BFGS updates around a kept factorisation, in the product form of Matthies and Strang
//! (1979; Bathe, *Finite Element Procedures*, §8.4.2), as in FEBio's and Abaqus' quasi-Newton
//! solvers.
//!
//! With `K₀` the kept (factorised) tangent, the inverse after k updates is
//! `H_k = (I + w_k v_kᵀ) H_{k−1} (I + v_k w_kᵀ)`, `H_0 = K₀⁻¹`: each update is two vectors,
//! and a solve is the kept LDLᵀ solve between k dot-product-and-add passes on each side. An
//! update from the step `s` taken and the change `y` of the residual over it makes the
//! inverse satisfy the secant relation `H_k y = s` and equals the BFGS inverse update
//! `(I − ρ s yᵀ) H (I − ρ y sᵀ) + ρ s sᵀ`, `ρ = 1 / sᵀy` (`tests` below).

/// Largest accepted `c = √(sᵀy / sᵀBs)` (and smallest `1 / c`): Bathe's bound on the
/// condition number of an update, beyond which it is skipped.
const MAX_CONDITION: f64 = 1e5;

/// The BFGS updates since the last factorisation.
#[derive(Debug, Default, Clone)]
pub struct Bfgs {
    /// Pairs `(v_k, w_k)` in the order they were made.
    pairs: Vec<(Vec<f64>, Vec<f64>)>,
}

impl Bfgs {
    /// Number of updates held.
    pub fn len(&self) -> usize {
        self.pairs.len()
    }

    /// Whether there is no update (the kept factor alone).
    pub fn is_empty(&self) -> bool {
        self.pairs.is_empty()
    }

    /// Drops every update (after a new factorisation).
    pub fn clear(&mut self) {
        self.pairs.clear();
    }

    /// The right factors, before the kept solve: `b ← (I + v_1 w_1ᵀ) ⋯ (I + v_k w_kᵀ) b`.
    pub fn before_solve(&self, b: &mut [f64]) {
        for (v, w) in self.pairs.iter().rev() {
            let a = dot(w, b);
            axpy(a, v, b);
        }
    }

    /// The left factors, after the kept solve: `x ← (I + w_k v_kᵀ) ⋯ (I + w_1 v_1ᵀ) x`.
    pub fn after_solve(&self, x: &mut [f64]) {
        for (v, w) in &self.pairs {
            let a = dot(v, x);
            axpy(a, w, x);
        }
    }

    /// Adds the update for the step `s` (equation space, mm, rad, MPa) that the current
    /// inverse gave for the right-hand side `b` (`s = η H b`, so that `B s = η b` with
    /// `B = H⁻¹`), over which the residual changed by `y` (N, N·mm, mm³: new minus old).
    /// Returns false, and adds nothing, when the curvature `sᵀy` or `sᵀBs` is not positive or
    /// the update would be ill-conditioned.
    pub fn update(&mut self, s: &[f64], b: &[f64], eta: f64, y: &[f64], keep: usize) -> bool {
        let sy = dot(s, y);
        let sbs = eta * dot(s, b);
        if !(sy > 0.0 && sbs > 0.0 && sy.is_finite() && sbs.is_finite()) {
            return false;
        }
        let c = (sy / sbs).sqrt();
        if !(1.0 / MAX_CONDITION..=MAX_CONDITION).contains(&c) {
            return false;
        }
        let w: Vec<f64> = s.iter().map(|x| x / sy).collect();
        let v: Vec<f64> = y.iter().zip(b).map(|(y, b)| -y - c * eta * b).collect();
        if self.pairs.len() >= keep {
            self.pairs.remove(0);
        }
        self.pairs.push((v, w));
        true
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (y, x) in y.iter_mut().zip(x) {
        *y += a * x;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// A symmetric positive definite matrix and a nearby one (the "tangent" and the kept).
    fn matrices(n: usize) -> (DMatrix<f64>, DMatrix<f64>) {
        let a = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64 / 11.0 - 0.4);
        let k = &a * a.transpose() + DMatrix::identity(n, n) * n as f64;
        let mut k0 = k.clone();
        for i in 0..n {
            k0[(i, i)] *= 1.0 + (i % 4) as f64;
        }
        (k, k0)
    }

    /// `H b` with the product form around `K₀⁻¹`.
    fn apply(bfgs: &Bfgs, k0: &DMatrix<f64>, b: &DVector<f64>) -> DVector<f64> {
        let mut x = b.as_slice().to_vec();
        bfgs.before_solve(&mut x);
        let mut x = k0.clone().lu().solve(&DVector::from_vec(x)).unwrap();
        bfgs.after_solve(x.as_mut_slice());
        x
    }

    /// Three updates from steps on a quadratic with Hessian `K`: the product form is the
    /// textbook BFGS inverse update and satisfies each secant relation.
    #[test]
    fn the_product_form_is_the_bfgs_inverse_update() {
        let n = 6;
        let (k, k0) = matrices(n);
        let mut h = k0.clone().try_inverse().unwrap();
        let mut bfgs = Bfgs::default();
        for step in 0..3 {
            let b = DVector::from_fn(n, |i, _| ((i + 2 * step) % 5) as f64 - 1.5);
            let eta = 0.8;
            let s = apply(&bfgs, &k0, &b) * eta;
            let y = &k * &s;
            assert!(bfgs.update(s.as_slice(), b.as_slice(), eta, y.as_slice(), 10));
            let rho = 1.0 / s.dot(&y);
            let id = DMatrix::<f64>::identity(n, n);
            h = (&id - &s * y.transpose() * rho) * &h * (&id - &y * s.transpose() * rho)
                + &s * s.transpose() * rho;
            // The secant relation of the newest update.
            let hy = apply(&bfgs, &k0, &y);
            assert!((hy - &s).norm() <= 1e-12 * s.norm(), "step {step}");
            // The whole inverse, column by column.
            for j in 0..n {
                let e = DVector::from_fn(n, |i, _| if i == j { 1.0 } else { 0.0 });
                let d = (apply(&bfgs, &k0, &e) - h.column(j)).norm();
                assert!(d <= 1e-12 * h.norm(), "step {step}, column {j}: {d:e}");
            }
        }
        assert_eq!(bfgs.len(), 3);
    }

    /// On a linear system, modified Newton with the updates converges in at most n + 1
    /// iterations (BFGS with exact steps on a quadratic terminates in n), the kept factor
    /// alone linearly.
    #[test]
    fn updates_accelerate_modified_newton_on_a_linear_system() {
        let n = 12;
        let (k, k0) = matrices(n);
        let f = DVector::from_fn(n, |i, _| 1.0 + i as f64);
        let iterations = |updates: bool| {
            let mut bfgs = Bfgs::default();
            let mut x = DVector::zeros(n);
            let mut r = &k * &x - &f;
            for it in 0..200 {
                if r.norm() <= 1e-12 * f.norm() {
                    return it;
                }
                let b = -&r;
                // Exact line search on the quadratic.
                let d = apply(&bfgs, &k0, &b);
                let eta = d.dot(&b) / d.dot(&(&k * &d));
                let s = d * eta;
                x += &s;
                let r_new = &k * &x - &f;
                if updates {
                    bfgs.update(
                        s.as_slice(),
                        b.as_slice(),
                        eta,
                        (&r_new - &r).as_slice(),
                        10,
                    );
                }
                r = r_new;
            }
            200
        };
        let (with, without) = (iterations(true), iterations(false));
        assert!(with <= n + 1, "{with} iterations with the updates");
        assert!(
            without > 2 * with,
            "{without} iterations without, {with} with"
        );
    }

    #[test]
    fn no_update_without_positive_curvature() {
        let mut bfgs = Bfgs::default();
        assert!(!bfgs.update(&[1.0, 0.0], &[1.0, 0.0], 1.0, &[-1.0, 0.0], 10));
        assert!(!bfgs.update(&[1.0, 0.0], &[-1.0, 0.0], 1.0, &[1.0, 0.0], 10));
        assert!(bfgs.is_empty());
    }
}

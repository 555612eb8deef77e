//! Discrete-time LQR about a set point: τ = u* − K x̃, x̃ = (q − q*, q̇),
//! u* = g(q*) + τ_f(0) (the model's inverse dynamics at rest).
//!
//! Design (once, at construction): linearise ẋ = f(x, u), x = (q, q̇), u = τ,
//! about (q*, 0, u*) from the model's derivatives
//! ([`RobotModel::forward_dynamics_derivatives`]: analytical for the numeric
//! model and the generated robots),
//! `A = [[0, 1], [∂q̈/∂q, ∂q̈/∂q̇]]`, `B = [[0], [∂q̈/∂τ]] = [[0], [B(q*)⁻¹]]`;
//! discretise at the control period T by the zero-order hold,
//! `exp([[A, B], [0, 0]] T) = [[A_d, B_d], [0, 1]]` (Franklin, Powell &
//! Workman, *Digital Control*, §4.3.3); solve the discrete algebraic Riccati
//! equation `P = Q + A_dᵀ P A_d − A_dᵀ P B_d (R + B_dᵀ P B_d)⁻¹ B_dᵀ P A_d` by
//! the structure-preserving doubling algorithm (Chu, Fan & Lin, 2005), which
//! converges quadratically; `K = (R + B_dᵀ P B_d)⁻¹ B_dᵀ P A_d`. The closed
//! loop of the discretised linearisation is `Φ = A_d − B_d K`; its spectral
//! radius ρ < 1 predicts the error's decay, `‖x̃_k‖ ∝ ρ^k`, i.e. the
//! continuous-equivalent rate σ = −ln ρ / T.

use nalgebra::{Complex, DMatrix, SMatrix, SVector};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement};

/// Diagonal LQR weights: `Q = diag(position, velocity)`, `R = diag(torque)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LqrWeights<const N: usize> {
    /// Weights on `q − q*` (≥ 0).
    pub position: SVector<f64, N>,
    /// Weights on `q̇` (≥ 0).
    pub velocity: SVector<f64, N>,
    /// Weights on `τ − u*` (> 0).
    pub torque: SVector<f64, N>,
}

/// The relative change of `P` between doubling steps at which the Riccati
/// iteration stops.
pub const RICCATI_TOLERANCE: f64 = 1e-12;
/// Doubling steps before the iteration is declared non-convergent (each
/// squares the horizon: 60 steps are 2⁶⁰ Riccati iterations).
pub const RICCATI_MAX_STEPS: usize = 60;

/// The design of an [`Lqr`]: the discretised linearisation, the Riccati
/// solution, the gain and the predicted closed loop (state order `(q, q̇)`).
#[derive(Clone, Debug, PartialEq)]
pub struct LqrDesign {
    /// Control period T \[s\].
    pub period: f64,
    /// Continuous-time `A` (2N × 2N).
    pub a: DMatrix<f64>,
    /// Continuous-time `B` (2N × N).
    pub b: DMatrix<f64>,
    /// Zero-order-hold `A_d`.
    pub a_d: DMatrix<f64>,
    /// Zero-order-hold `B_d`.
    pub b_d: DMatrix<f64>,
    /// The stabilising solution `P` of the discrete Riccati equation.
    pub p: DMatrix<f64>,
    /// The gain `K` (N × 2N).
    pub k: DMatrix<f64>,
    /// Doubling steps the Riccati solution took.
    pub doubling_steps: usize,
    /// Eigenvalues of `Φ = A_d − B_d K`.
    pub eigenvalues: Vec<Complex<f64>>,
}

impl LqrDesign {
    /// The closed loop `Φ = A_d − B_d K`.
    pub fn closed_loop(&self) -> DMatrix<f64> {
        &self.a_d - &self.b_d * &self.k
    }

    /// Spectral radius ρ of `Φ`.
    pub fn spectral_radius(&self) -> f64 {
        self.eigenvalues
            .iter()
            .map(|l| l.norm())
            .fold(0.0, f64::max)
    }

    /// The predicted (slowest) decay rate σ = −ln ρ / T [1/s].
    pub fn decay_rate(&self) -> f64 {
        -self.spectral_radius().ln() / self.period
    }
}

/// Zero-order-hold discretisation of `ẋ = A x + B u` at period `t`:
/// `(A_d, B_d)` from the exponential of the augmented matrix.
pub fn zero_order_hold(a: &DMatrix<f64>, b: &DMatrix<f64>, t: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.nrows(), b.ncols());
    let mut augmented = DMatrix::zeros(n + m, n + m);
    augmented.view_mut((0, 0), (n, n)).copy_from(&(a * t));
    augmented.view_mut((0, n), (n, m)).copy_from(&(b * t));
    let e = augmented.exp();
    (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    )
}

/// The stabilising solution `P` of the discrete algebraic Riccati equation
/// and the number of doubling steps, by the structure-preserving doubling
/// algorithm: from `A₀ = A`, `G₀ = B R⁻¹ Bᵀ`, `H₀ = Q`, with `W = (1 + G H)⁻¹`,
/// `A' = A W A`, `G' = G + A W G Aᵀ`, `H' = H + Aᵀ H W A`, and `H → P`.
/// `Err` when `R` or `1 + G H` is singular, when it has not converged in
/// [`RICCATI_MAX_STEPS`] steps, or when the result does not stabilise the
/// loop (`(A, B)` not stabilisable or `(A, Q)` not detectable).
pub fn solve_dare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<(DMatrix<f64>, usize), ControlError> {
    let n = a.nrows();
    let invalid = |m: String| Err(ControlError::InvalidParameter(m));
    let Some(r_inv) = r.clone().try_inverse() else {
        return invalid("the torque weight R is singular".into());
    };
    let (mut ak, mut g, mut h) = (a.clone(), b * r_inv * b.transpose(), q.clone());
    let identity = DMatrix::<f64>::identity(n, n);
    for step in 1..=RICCATI_MAX_STEPS {
        let Some(w) = (&identity + &g * &h).try_inverse() else {
            return invalid(format!(
                "Riccati doubling: 1 + G H is singular at step {step}"
            ));
        };
        let a_next = &ak * &w * &ak;
        let g_next = &g + &ak * &w * &g * ak.transpose();
        let h_next = &h + ak.transpose() * &h * &w * &ak;
        let change = (&h_next - &h).norm() / h_next.norm().max(f64::MIN_POSITIVE);
        (ak, g, h) = (a_next, g_next, h_next);
        if !h.iter().all(|v| v.is_finite()) {
            return invalid(format!(
                "Riccati doubling diverged at step {step}: (A, B) is not stabilisable or (A, Q) not detectable"
            ));
        }
        if change <= RICCATI_TOLERANCE {
            let p = (&h + h.transpose()) * 0.5;
            let k = gain(a, b, &p, r)?;
            let radius = (a - b * k)
                .complex_eigenvalues()
                .iter()
                .map(|l| l.norm())
                .fold(0.0, f64::max);
            if radius >= 1.0 {
                return invalid(format!(
                    "the Riccati solution does not stabilise the loop (spectral radius {radius}): (A, B) is not stabilisable or (A, Q) not detectable"
                ));
            }
            return Ok((p, step));
        }
    }
    invalid(format!(
        "the Riccati doubling did not converge to {RICCATI_TOLERANCE:e} in {RICCATI_MAX_STEPS} steps"
    ))
}

/// `K = (R + Bᵀ P B)⁻¹ Bᵀ P A`.
fn gain(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    p: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ControlError> {
    let s = r + b.transpose() * p * b;
    let rhs = b.transpose() * p * a;
    s.cholesky()
        .map(|c| c.solve(&rhs))
        .ok_or_else(|| ControlError::InvalidParameter("R + Bᵀ P B is not positive definite".into()))
}

/// Discrete LQR holding a set point.
#[derive(Clone, Debug)]
pub struct Lqr<const N: usize> {
    /// The set point q*.
    pub set_point: SVector<f64, N>,
    /// The torque at rest at the set point, u* = g(q*) + τ_f(0).
    pub u_star: SVector<f64, N>,
    /// Gain on `q − q*` (the first N columns of K).
    pub k_q: SMatrix<f64, N, N>,
    /// Gain on `q̇` (the last N columns of K).
    pub k_v: SMatrix<f64, N, N>,
    /// The design it came from.
    pub design: LqrDesign,
}

impl<const N: usize> Lqr<N> {
    /// Designs the controller for `model` about `set_point` at control period
    /// `period` (see the module doc). `Err` on unusable weights or period, a
    /// non-finite linearisation, or a Riccati equation without a stabilising
    /// solution.
    pub fn design<M: RobotModel<N>>(
        model: &M,
        set_point: SVector<f64, N>,
        weights: &LqrWeights<N>,
        period: f64,
    ) -> Result<Self, ControlError> {
        let invalid = |m: String| Err(ControlError::InvalidParameter(m));
        if !(period.is_finite() && period > 0.0) {
            return invalid(format!("control period {period} s must be finite and > 0"));
        }
        let state_weights = weights.position.iter().chain(weights.velocity.iter());
        if !state_weights
            .into_iter()
            .all(|w| w.is_finite() && *w >= 0.0)
            || !weights.torque.iter().all(|w| w.is_finite() && *w > 0.0)
        {
            return invalid(format!(
                "LQR weights {weights:?}: state weights must be finite and >= 0, torque weights > 0"
            ));
        }
        if !set_point.iter().all(|v| v.is_finite()) {
            return invalid(format!("set point {set_point:?} is not finite"));
        }
        let rest = SVector::<f64, N>::zeros();
        let u_star = model.inverse_dynamics(&set_point, &rest, &rest);
        let (d_q, d_qd, d_tau) = model.forward_dynamics_derivatives(&set_point, &rest, &u_star);
        let n2 = 2 * N;
        let mut a = DMatrix::<f64>::zeros(n2, n2);
        let mut b = DMatrix::<f64>::zeros(n2, N);
        for i in 0..N {
            a[(i, N + i)] = 1.0;
            for j in 0..N {
                a[(N + i, j)] = d_q[(i, j)];
                a[(N + i, N + j)] = d_qd[(i, j)];
                b[(N + i, j)] = d_tau[(i, j)];
            }
        }
        if !a.iter().chain(b.iter()).all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite(format!(
                "the linearisation at q* = {set_point:?} (is B(q*) positive definite?)"
            )));
        }
        let (a_d, b_d) = zero_order_hold(&a, &b, period);
        let q = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            n2,
            weights
                .position
                .iter()
                .chain(weights.velocity.iter())
                .copied(),
        ));
        let r = DMatrix::from_diagonal(&nalgebra::DVector::from_iterator(
            N,
            weights.torque.iter().copied(),
        ));
        let (p, doubling_steps) = solve_dare(&a_d, &b_d, &q, &r)?;
        let k = gain(&a_d, &b_d, &p, &r)?;
        let eigenvalues = (&a_d - &b_d * &k)
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect();
        Ok(Lqr {
            set_point,
            u_star,
            k_q: SMatrix::from_fn(|i, j| k[(i, j)]),
            k_v: SMatrix::from_fn(|i, j| k[(i, N + j)]),
            design: LqrDesign {
                period,
                a,
                b,
                a_d,
                b_d,
                p,
                k,
                doubling_steps,
                eigenvalues,
            },
        })
    }
}

impl<const N: usize> Controller<N> for Lqr<N> {
    /// `τ = u* − K_q (q − q*) − K_v q̇`. `Err` on a non-finite measurement or
    /// a sampling period other than the design's (the gain is for that one).
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        if !m.q.iter().chain(m.qd.iter()).all(|v| v.is_finite()) {
            return Err(ControlError::NonFinite(format!(
                "measurement q = {:?}, qd = {:?}",
                m.q.as_slice(),
                m.qd.as_slice()
            )));
        }
        let period = self.design.period;
        if (m.dt - period).abs() > 1e-9 * period {
            return Err(ControlError::InvalidParameter(format!(
                "sampled every {} s, designed for {period} s",
                m.dt
            )));
        }
        Ok(self.u_star - self.k_q * (m.q - self.set_point) - self.k_v * m.qd)
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            q: Some(self.set_point),
            qd: Some(SVector::zeros()),
            ..Default::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_order_hold_of_a_double_integrator() {
        // ẍ = u: A_d = [[1, T], [0, 1]], B_d = [T²/2, T] exactly.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, 0.0, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        let t = 0.01;
        let (a_d, b_d) = zero_order_hold(&a, &b, t);
        let expected_a = DMatrix::from_row_slice(2, 2, &[1.0, t, 0.0, 1.0]);
        let expected_b = DMatrix::from_row_slice(2, 1, &[t * t / 2.0, t]);
        assert!((a_d - expected_a).norm() < 1e-15);
        assert!((b_d - expected_b).norm() < 1e-15);
    }

    #[test]
    fn scalar_riccati_has_its_closed_form() {
        // p = q + a² p − a² b² p² / (r + b² p) ⇔ b² p² − (q b² + r (a² − 1)) p − q r = 0.
        let (a, b, q, r): (f64, f64, f64, f64) = (1.2, 0.5, 2.0, 0.3);
        let (c1, c0) = (q * b * b + r * (a * a - 1.0), q * r);
        let expected = (c1 + (c1 * c1 + 4.0 * b * b * c0).sqrt()) / (2.0 * b * b);
        let m = |x: f64| DMatrix::from_element(1, 1, x);
        let (p, _) = solve_dare(&m(a), &m(b), &m(q), &m(r)).unwrap();
        assert!(
            (p[(0, 0)] - expected).abs() < 1e-12 * expected,
            "{p} vs {expected}"
        );
    }

    #[test]
    fn riccati_residual_vanishes() {
        let a = DMatrix::from_row_slice(3, 3, &[1.1, 0.2, 0.0, 0.0, 0.9, 0.3, 0.1, 0.0, 1.05]);
        let b = DMatrix::from_row_slice(3, 2, &[0.0, 1.0, 0.5, 0.0, 0.2, 0.3]);
        let q = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[1.0, 2.0, 0.5]));
        let r = DMatrix::identity(2, 2) * 0.1;
        let (p, _) = solve_dare(&a, &b, &q, &r).unwrap();
        let s = &r + b.transpose() * &p * &b;
        let bpa = b.transpose() * &p * &a;
        let residual =
            &q + a.transpose() * &p * &a - bpa.transpose() * s.try_inverse().unwrap() * &bpa - &p;
        assert!(residual.norm() < 1e-10 * p.norm(), "{residual}");
    }

    #[test]
    fn an_unstable_uncontrollable_mode_is_an_error() {
        // x₂ grows by 1.5 per step and no input reaches it.
        let a = DMatrix::from_row_slice(2, 2, &[0.5, 0.0, 0.0, 1.5]);
        let b = DMatrix::from_row_slice(2, 1, &[1.0, 0.0]);
        let q = DMatrix::identity(2, 2);
        let r = DMatrix::identity(1, 1);
        assert!(matches!(
            solve_dare(&a, &b, &q, &r),
            Err(ControlError::InvalidParameter(_))
        ));
    }
}

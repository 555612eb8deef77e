//! Joint-space inverse dynamics (computed torque) control (report section 7;
//! Siciliano et al. eqs. (8.57)–(8.58)): τ = B̂(q) y + n̂(q, q̇) with
//! y = q̈_d + K_D (q̇_d − q̇) + K_P (q_d − q).
//!
//! With the exact model the closed loop is the set of decoupled double
//! integrators ë + K_D ė + K_P e = 0 (e = q_d − q); [`PerturbedModel`] gives
//! the controller a wrong B̂, Ĉ, ĝ.

use nalgebra::{Matrix4, SMatrix, SVector};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_reference};
use crate::trajectory::{Reference, Trajectory};

/// Computed-torque controller on the controller's own model `M`.
#[derive(Clone, Debug)]
pub struct InverseDynamics<'m, M, T, const N: usize> {
    /// The controller's model (exact or perturbed).
    pub model: &'m M,
    /// The joint reference q_d(t).
    pub trajectory: T,
    /// Proportional gain K_P.
    pub kp: SMatrix<f64, N, N>,
    /// Derivative gain K_D.
    pub kd: SMatrix<f64, N, N>,
    last: Reference<N>,
}

impl<'m, M: RobotModel<N>, T: Trajectory<N>, const N: usize> InverseDynamics<'m, M, T, N> {
    /// A computed-torque controller with diagonal gains.
    pub fn new(model: &'m M, trajectory: T, kp: SVector<f64, N>, kd: SVector<f64, N>) -> Self {
        let last = trajectory.sample(0.0);
        InverseDynamics {
            model,
            trajectory,
            kp: SMatrix::from_diagonal(&kp),
            kd: SMatrix::from_diagonal(&kd),
            last,
        }
    }

    /// Gains of a critically damped error dynamics with settling time
    /// `t_settle` (2 % criterion, t_s ≈ 5.8/ω_n for ζ = 1): K_P = ω_n², K_D = 2ω_n.
    pub fn critically_damped(model: &'m M, trajectory: T, t_settle: f64) -> Self {
        let omega = 5.8335 / t_settle;
        Self::new(
            model,
            trajectory,
            SVector::repeat(omega * omega),
            SVector::repeat(2.0 * omega),
        )
    }
}

impl<M: RobotModel<N>, T: Trajectory<N>, const N: usize> Controller<N>
    for InverseDynamics<'_, M, T, N>
{
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("joint reference", &r)?;
        self.last = r;
        let y = r.acceleration + self.kd * (r.velocity - m.qd) + self.kp * (r.position - m.q);
        // B̂ y + Ĉ q̇ + ĝ (+ the model's friction) is the model's inverse dynamics at q̈ = y.
        Ok(self.model.inverse_dynamics(&m.q, &m.qd, &y))
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            q: Some(self.last.position),
            qd: Some(self.last.velocity),
            ..Default::default()
        }
    }
}

/// A model whose inertia, Coriolis and gravity terms are scaled by
/// constant factors: B̂ = b·B, Ĉ = c·C, ĝ = g·g (a controller's imperfect
/// knowledge of the plant). Kinematics and friction are the inner model's.
#[derive(Clone, Copy, Debug)]
pub struct PerturbedModel<'m, M> {
    /// The true model.
    pub inner: &'m M,
    /// Factor on B.
    pub inertia: f64,
    /// Factor on C.
    pub coriolis: f64,
    /// Factor on g.
    pub gravity: f64,
}

impl<M: RobotModel<N>, const N: usize> RobotModel<N> for PerturbedModel<'_, M> {
    fn fkine(&self, q: &SVector<f64, N>) -> Matrix4<f64> {
        self.inner.fkine(q)
    }
    fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.inner.jacobian(q)
    }
    fn jacobian_dot(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        self.inner.jacobian_dot(q, qd)
    }
    fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.inner.mass_matrix(q) * self.inertia
    }
    fn coriolis(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.inner.coriolis(q, qd) * self.coriolis
    }
    fn coriolis_torque(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SVector<f64, N> {
        self.inner.coriolis_torque(q, qd) * self.coriolis
    }
    fn gravity(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        self.inner.gravity(q) * self.gravity
    }
    fn friction(&self, qd: &SVector<f64, N>) -> SVector<f64, N> {
        self.inner.friction(qd)
    }
    fn inverse_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N> {
        self.mass_matrix(q) * qdd
            + self.coriolis_torque(q, qd)
            + self.gravity(q)
            + self.friction(qd)
    }
    fn kinetic_energy(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        self.inner.kinetic_energy(q, qd) * self.inertia
    }
    fn potential_energy(&self, q: &SVector<f64, N>) -> f64 {
        self.inner.potential_energy(q) * self.gravity
    }
}

//! Parallel force/position control (report section 14; Siciliano et al.
//! sec. 9.4.3):
//!
//! y = J_P⁺ M_d⁻¹ (M_d ẍ_d + K_D (ẋ_d − ẋ_e) + K_P (x̃ + x_F) − M_d J̇_P q̇),
//! x̃ = x_d − x_e,  x_F = C_F(f_d − f_e),  τ = B y + n + J_Pᵀ f_e.
//!
//! (For a constant x_d this is Siciliano's law; the feedforward M_d ẍ_d + K_D ẋ_d
//! lets x_d move.) Along the contact normal the force loop wins: with PI
//! action f_e → f_d whatever x_d is. With P only the equilibrium
//! x_d − x_e + K_F (f_d − f_e) = 0 leaves a force error that depends on x_d
//! ([`ParallelForcePosition::proportional_equilibrium_force`]). In the free
//! directions (no contact force, f_d = 0 there) x_e → x_d.

use nalgebra::{Matrix3, SVector, Vector3};
use symdyn_model::RobotModel;

use super::force::{ForceLaw, inner_loop};
use super::{ControlError, Controller, Desired, Measurement, check_finite, check_reference};
use crate::operational::PositionState;
use crate::trajectory::{Reference, Trajectory};

/// Parallel force/position controller.
#[derive(Clone, Debug)]
pub struct ParallelForcePosition<'m, M, T> {
    /// The controller's model.
    pub model: &'m M,
    /// Position reference x_d(t).
    pub trajectory: T,
    /// Force reference f_d.
    pub f_d: Vector3<f64>,
    /// The force regulator C_F.
    pub law: ForceLaw,
    /// Desired mass M_d.
    pub m_d: Matrix3<f64>,
    /// K_P.
    pub kp: Matrix3<f64>,
    /// K_D.
    pub kd: Matrix3<f64>,
    last: Reference<3>,
}

impl<'m, M, T: Trajectory<3>> ParallelForcePosition<'m, M, T> {
    /// A controller with isotropic gains.
    pub fn new(
        model: &'m M,
        trajectory: T,
        f_d: Vector3<f64>,
        law: ForceLaw,
        m_d: f64,
        kp: f64,
        kd: f64,
    ) -> Self {
        let last = trajectory.sample(0.0);
        ParallelForcePosition {
            model,
            trajectory,
            f_d,
            law,
            m_d: Matrix3::from_diagonal_element(m_d),
            kp: Matrix3::from_diagonal_element(kp),
            kd: Matrix3::from_diagonal_element(kd),
            last,
        }
    }

    /// The steady-state contact force of the P regulator (K_I = 0) against a
    /// surface of stiffness `k` whose rest point is `x_r` with normal `n`,
    /// for a constant x_d and f_d = f n (scalar algebra along the normal,
    /// with δ = n·(x_e − x_r) the signed height above the surface):
    /// K_P (n·(x_d − x_r) − δ + K_F (f − K δ)) = 0 ⇒ δ = (n·(x_d − x_r) + K_F f) / (1 + K_F K),
    /// and the force on the surface along n is K δ.
    pub fn proportional_equilibrium_force(
        x_d: &Vector3<f64>,
        x_r: &Vector3<f64>,
        n: &Vector3<f64>,
        f: f64,
        kf: f64,
        k: f64,
    ) -> f64 {
        let delta = (n.dot(&(x_d - x_r)) + kf * f) / (1.0 + kf * k);
        k * delta
    }
}

impl<M: RobotModel<N>, T: Trajectory<3>, const N: usize> Controller<N>
    for ParallelForcePosition<'_, M, T>
{
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("end-effector reference", &r)?;
        check_finite("the force reference f_d", self.f_d.as_slice())?;
        self.last = r;
        let s = PositionState::new(self.model, &m.q, &m.qd);
        let f_e = m.h_e.fixed_rows::<3>(0).into_owned();
        let x_f = self.law.update(&(self.f_d - f_e), m.dt);
        let a = self.m_d * r.acceleration
            + self.kd * (r.velocity - s.pd)
            + self.kp * (r.position - s.p + x_f);
        inner_loop(self.model, m, &s, &self.m_d, &a)
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            position: Some(self.last.position),
            force: Some(self.f_d),
            ..Default::default()
        }
    }
}

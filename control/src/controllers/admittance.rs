//! Admittance control (report section 12; Siciliano et al. sec. 9.3): an
//! outer loop turns the measured contact force into a compliant reference
//! x_t = x_d − z̃ through the mechanical impedance
//!
//! M_t z̃̈ + K_Dt z̃̇ + K_Pt z̃ = f_e,
//!
//! and an inner inverse-dynamics position loop with force compensation tracks
//! it: y = J_P⁺ (ẍ_t + K_D (ẋ_t − ẋ_e) + K_P (x_t − x_e) − J̇_P q̇),
//! τ = B y + n + J_Pᵀ f_e. Out of contact z̃ → 0 and x_e follows x_d; in
//! contact with f_e = K (x_e − x_r) the steady state is x_e = x_t and
//! K_Pt (x_d − x_e) = K (x_e − x_r), the compliance equilibrium with the
//! outer loop's stiffness, while the inner loop can stay stiff.
//! The impedance ODE is advanced by one RK4 step per control period with f_e
//! held.

use nalgebra::{Matrix3, SVector, Vector3, Vector6};
use std::convert::Infallible;
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_reference};
use crate::integrate::rk4_step;
use crate::operational::{PositionState, solve_jacobian};
use crate::trajectory::{Reference, Trajectory};

/// Admittance controller (position).
#[derive(Clone, Debug)]
pub struct Admittance<'m, M, T> {
    /// The controller's model.
    pub model: &'m M,
    /// The desired position x_d(t).
    pub trajectory: T,
    /// Impedance mass M_t.
    pub m_t: Matrix3<f64>,
    /// Impedance damping K_Dt.
    pub kd_t: Matrix3<f64>,
    /// Impedance stiffness K_Pt.
    pub kp_t: Matrix3<f64>,
    /// Inner-loop K_P.
    pub kp: Matrix3<f64>,
    /// Inner-loop K_D.
    pub kd: Matrix3<f64>,
    /// (z̃, z̃̇): the compliant displacement x_d − x_t and its rate.
    pub z: Vector6<f64>,
    last: Reference<3>,
    x_t: Vector3<f64>,
}

impl<'m, M, T: Trajectory<3>> Admittance<'m, M, T> {
    /// An admittance controller with isotropic impedance (mass `m_t`,
    /// damping `kd_t`, stiffness `kp_t`) and inner-loop gains `kp`, `kd`.
    pub fn new(
        model: &'m M,
        trajectory: T,
        m_t: f64,
        kd_t: f64,
        kp_t: f64,
        kp: f64,
        kd: f64,
    ) -> Self {
        let last = trajectory.sample(0.0);
        Admittance {
            model,
            trajectory,
            m_t: Matrix3::from_diagonal_element(m_t),
            kd_t: Matrix3::from_diagonal_element(kd_t),
            kp_t: Matrix3::from_diagonal_element(kp_t),
            kp: Matrix3::from_diagonal_element(kp),
            kd: Matrix3::from_diagonal_element(kd),
            z: Vector6::zeros(),
            x_t: last.position,
            last,
        }
    }

    /// (z̃̇, z̃̈) of the impedance for force `f_e`.
    fn impedance(
        &self,
        z: &Vector6<f64>,
        f_e: &Vector3<f64>,
        m_t_inv: &Matrix3<f64>,
    ) -> Vector6<f64> {
        let (zt, zt_dot) = (z.fixed_rows::<3>(0), z.fixed_rows::<3>(3));
        let zt_ddot = m_t_inv * (f_e - self.kd_t * zt_dot - self.kp_t * zt);
        Vector6::new(
            zt_dot[0], zt_dot[1], zt_dot[2], zt_ddot[0], zt_ddot[1], zt_ddot[2],
        )
    }
}

impl<M: RobotModel<N>, T: Trajectory<3>, const N: usize> Controller<N> for Admittance<'_, M, T> {
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("end-effector reference", &r)?;
        self.last = r;
        let m_t_inv = self.m_t.try_inverse().ok_or_else(|| {
            ControlError::InvalidParameter(format!(
                "the impedance mass M_t is singular: {}",
                self.m_t
            ))
        })?;
        let f_e = m.h_e.fixed_rows::<3>(0).into_owned();
        let dz = self.impedance(&self.z, &f_e, &m_t_inv);
        let x_t = r.position - self.z.fixed_rows::<3>(0);
        let xd_t = r.velocity - self.z.fixed_rows::<3>(3);
        let xdd_t = r.acceleration - dz.fixed_rows::<3>(3);
        self.x_t = x_t;
        let s = PositionState::new(self.model, &m.q, &m.qd);
        let a = xdd_t + self.kd * (xd_t - s.pd) + self.kp * (x_t - s.p) - s.bias;
        let y = solve_jacobian(&s.jacobian, &a, "positional Jacobian J_P")?;
        let tau = self.model.inverse_dynamics(&m.q, &m.qd, &y) + s.jacobian.tr_mul(&f_e);
        let mut f = |_: f64, z: &Vector6<f64>| -> Result<Vector6<f64>, Infallible> {
            Ok(self.impedance(z, &f_e, &m_t_inv))
        };
        self.z = rk4_step(&mut f, m.t, &self.z, m.dt)
            .map_err(|_| ControlError::NonFinite("the admittance state z".into()))?;
        Ok(tau)
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            position: Some(self.last.position),
            compliant: Some(self.x_t),
            ..Default::default()
        }
    }
}

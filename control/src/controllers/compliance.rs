//! Compliance control (report section 11; Siciliano et al. sec. 9.2): the
//! operational-space PD with gravity compensation, position error and gains
//! expressed in the desired frame R_d,
//! τ = g(q) + J_Pᵀ R_d (K_P R_dᵀ (p_d − p_e) − K_D R_dᵀ ṗ_e).
//!
//! In contact with an elastic environment h_e = K (x_e − x_r) the
//! equilibrium is J_Pᵀ (R_d K_P R_dᵀ (x_d − x_e) − h_e) = 0, i.e. for a
//! non-singular J_P, K_P (x_d − x_e) = K (x_e − x_r) along the contact normal:
//! the end effector stops where the two springs balance.
//!
//! Only the position is regulated: the report's arm has three joints, all
//! used by the 3-D position, and its orientation is not free to command.

use nalgebra::{Matrix3, SVector, Vector3};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_finite};
use crate::operational::PositionState;

/// Position compliance controller.
#[derive(Clone, Debug)]
pub struct Compliance<'m, M> {
    /// The controller's model.
    pub model: &'m M,
    /// The desired position x_d.
    pub x_d: Vector3<f64>,
    /// The desired frame's orientation R_d (gains are in its axes).
    pub r_d: Matrix3<f64>,
    /// Stiffness K_P (desired-frame axes).
    pub kp: Matrix3<f64>,
    /// Damping K_D (desired-frame axes).
    pub kd: Matrix3<f64>,
}

impl<'m, M> Compliance<'m, M> {
    /// Isotropic stiffness `kp` and damping `kd` about `x_d` (R_d = I).
    pub fn new(model: &'m M, x_d: Vector3<f64>, kp: f64, kd: f64) -> Self {
        Compliance {
            model,
            x_d,
            r_d: Matrix3::identity(),
            kp: Matrix3::from_diagonal_element(kp),
            kd: Matrix3::from_diagonal_element(kd),
        }
    }
}

impl<M: RobotModel<N>, const N: usize> Controller<N> for Compliance<'_, M> {
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        check_finite("the desired position x_d", self.x_d.as_slice())?;
        let s = PositionState::new(self.model, &m.q, &m.qd);
        let rt = self.r_d.transpose();
        let f = self.r_d * (self.kp * (rt * (self.x_d - s.p)) - self.kd * (rt * s.pd));
        Ok(self.model.gravity(&m.q) + s.jacobian.tr_mul(&f))
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            position: Some(self.x_d),
            ..Default::default()
        }
    }
}

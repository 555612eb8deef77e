//! Operational-space PD control with gravity compensation (report section 9;
//! Siciliano et al. eq. (8.110)): τ = g(q) + J_Aᵀ(q) (K_P x̃ + K_D (ẋ_d − J_A q̇)),
//! x = (p, φ_ZYZ), x̃ = x_d − x with wrapped angles.
//!
//! For a constant x_d (ẋ_d = 0) this is Siciliano's law; its equilibria satisfy
//! J_Aᵀ K_P x̃ = 0, so a reachable x_d is reached. Without g(q) they satisfy
//! J_Aᵀ K_P x̃ = g(q) instead, and the height (the axis gravity acts along)
//! stays off.

use nalgebra::{SMatrix, SVector, Vector3, Vector6};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_reference};
use crate::operational::{OperationalState, pose_error};
use crate::trajectory::{Reference, Trajectory};

/// Operational-space PD (+ gravity) controller.
#[derive(Clone, Debug)]
pub struct OpSpacePd<'m, M, T> {
    /// The controller's model.
    pub model: &'m M,
    /// The pose reference x_d(t) = (p_d, φ_d).
    pub trajectory: T,
    /// K_P (6×6).
    pub kp: SMatrix<f64, 6, 6>,
    /// K_D (6×6).
    pub kd: SMatrix<f64, 6, 6>,
    /// Whether g(q) is added.
    pub gravity_compensation: bool,
    last: Reference<6>,
}

impl<'m, M, T: Trajectory<6>> OpSpacePd<'m, M, T> {
    /// A controller with diagonal gains.
    pub fn new(
        model: &'m M,
        trajectory: T,
        kp: Vector6<f64>,
        kd: Vector6<f64>,
        gravity_compensation: bool,
    ) -> Self {
        let last = trajectory.sample(0.0);
        OpSpacePd {
            model,
            trajectory,
            kp: SMatrix::from_diagonal(&kp),
            kd: SMatrix::from_diagonal(&kd),
            gravity_compensation,
            last,
        }
    }
}

impl<M: RobotModel<N>, T: Trajectory<6>, const N: usize> Controller<N> for OpSpacePd<'_, M, T> {
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("end-effector reference", &r)?;
        self.last = r;
        let s = OperationalState::new(self.model, &m.q, &m.qd)?;
        let force = self.kp * pose_error(&r.position, &s.x) + self.kd * (r.velocity - s.xd);
        let mut tau = s.analytic_jacobian.tr_mul(&force);
        if self.gravity_compensation {
            tau += self.model.gravity(&m.q);
        }
        Ok(tau)
    }

    fn desired(&self) -> Desired<N> {
        let x = self.last.position;
        Desired {
            position: Some(Vector3::new(x[0], x[1], x[2])),
            orientation: Some(Vector3::new(x[3], x[4], x[5])),
            ..Default::default()
        }
    }
}

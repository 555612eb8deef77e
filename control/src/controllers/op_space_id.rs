//! Operational-space inverse dynamics control (report section 10; Siciliano
//! et al. eqs. (8.114)–(8.115)): τ = B(q) y + n(q, q̇) with
//! y = J_A⁺ (ẍ_d + K_D (ẋ_d − ẋ) + K_P x̃ − J̇_A q̇), x = (p, φ_ZYZ).
//!
//! J_A⁺ is J_A⁻¹ for a square J_A, the least-squares inverse for fewer joints
//! than task coordinates (the study's 3-DoF arm with a 6-D pose: exact along
//! a feasible trajectory, whose ẍ_d − J̇_A q̇ lies in the range of J_A), and the
//! minimum-norm inverse for redundant arms. With the exact model the error
//! obeys ẍ̃ + K_D ẋ̃ + K_P x̃ = 0 on the feasible subspace.

use nalgebra::{SMatrix, SVector, Vector3, Vector6};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_reference};
use crate::operational::{OperationalState, pose_error, solve_jacobian};
use crate::trajectory::{Reference, Trajectory};

/// Operational-space inverse dynamics controller.
#[derive(Clone, Debug)]
pub struct OpSpaceInverseDynamics<'m, M, T> {
    /// The controller's model.
    pub model: &'m M,
    /// The pose reference x_d(t) = (p_d, φ_d) with its derivatives.
    pub trajectory: T,
    /// K_P (6×6).
    pub kp: SMatrix<f64, 6, 6>,
    /// K_D (6×6).
    pub kd: SMatrix<f64, 6, 6>,
    last: Reference<6>,
}

impl<'m, M, T: Trajectory<6>> OpSpaceInverseDynamics<'m, M, T> {
    /// A controller with diagonal gains.
    pub fn new(model: &'m M, trajectory: T, kp: Vector6<f64>, kd: Vector6<f64>) -> Self {
        let last = trajectory.sample(0.0);
        OpSpaceInverseDynamics {
            model,
            trajectory,
            kp: SMatrix::from_diagonal(&kp),
            kd: SMatrix::from_diagonal(&kd),
            last,
        }
    }
}

impl<M: RobotModel<N>, T: Trajectory<6>, const N: usize> Controller<N>
    for OpSpaceInverseDynamics<'_, M, T>
{
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("end-effector reference", &r)?;
        self.last = r;
        let s = OperationalState::new(self.model, &m.q, &m.qd)?;
        let a = r.acceleration
            + self.kd * (r.velocity - s.xd)
            + self.kp * pose_error(&r.position, &s.x)
            - s.bias;
        let y = solve_jacobian(&s.analytic_jacobian, &a, "analytic Jacobian J_A")?;
        Ok(self.model.inverse_dynamics(&m.q, &m.qd, &y))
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

//! Joint-space PD control with gravity compensation (report section 6;
//! Siciliano et al. eq. (8.51)): τ = K_P (q_d − q) + K_D (q̇_d − q̇) + g̃,
//! with g̃ = g(q), nothing, or g(q_d).
//!
//! For a constant set point q̇_d = 0 and this is Siciliano's τ = g(q) +
//! K_P q̃ − K_D q̇, globally asymptotically stable at q_d (Lyapunov function
//! ½ q̇ᵀ B q̇ + ½ q̃ᵀ K_P q̃). Without compensation the equilibrium moves to
//! the solution of K_P (q_d − q) = g(q).

use nalgebra::{SMatrix, SVector};
use symdyn_model::RobotModel;

use super::{ControlError, Controller, Desired, Measurement, check_reference};
use crate::trajectory::{Reference, Trajectory};

/// Which gravity term the PD law adds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GravityCompensation {
    /// g(q) at the measured configuration.
    Measured,
    /// None: the law is a plain PD.
    Off,
    /// g(q_d) at the reference (constant for a constant set point).
    Desired,
}

/// Joint-space PD with gravity compensation.
#[derive(Clone, Debug)]
pub struct JointPd<'m, M, T, const N: usize> {
    /// The model used for g(·).
    pub model: &'m M,
    /// The joint reference q_d(t).
    pub trajectory: T,
    /// Proportional gain K_P.
    pub kp: SMatrix<f64, N, N>,
    /// Derivative gain K_D.
    pub kd: SMatrix<f64, N, N>,
    /// The gravity term.
    pub gravity: GravityCompensation,
    last: Reference<N>,
}

impl<'m, M: RobotModel<N>, T: Trajectory<N>, const N: usize> JointPd<'m, M, T, N> {
    /// A PD controller with diagonal gains `kp`, `kd`.
    pub fn new(
        model: &'m M,
        trajectory: T,
        kp: SVector<f64, N>,
        kd: SVector<f64, N>,
        gravity: GravityCompensation,
    ) -> Self {
        let last = trajectory.sample(0.0);
        JointPd {
            model,
            trajectory,
            kp: SMatrix::from_diagonal(&kp),
            kd: SMatrix::from_diagonal(&kd),
            gravity,
            last,
        }
    }
}

impl<M: RobotModel<N>, T: Trajectory<N>, const N: usize> Controller<N> for JointPd<'_, M, T, N> {
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("joint reference", &r)?;
        self.last = r;
        let g = match self.gravity {
            GravityCompensation::Measured => self.model.gravity(&m.q),
            GravityCompensation::Off => SVector::zeros(),
            GravityCompensation::Desired => self.model.gravity(&r.position),
        };
        Ok(self.kp * (r.position - m.q) + self.kd * (r.velocity - m.qd) + g)
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            q: Some(self.last.position),
            qd: Some(self.last.velocity),
            ..Default::default()
        }
    }
}

//! Adaptive control, Slotine–Li (report section 8; Siciliano et al.
//! eqs. (8.107)–(8.114)):
//!
//! q̇_r = q̇_d + Λ q̃,  q̈_r = q̈_d + Λ q̃̇,  σ = q̇_r − q̇ = q̃̇ + Λ q̃,
//! τ = Y(q, q̇, q̇_r, q̈_r) π̂ + K_D σ,  π̂̇ = K_π⁻¹ Yᵀ σ,
//!
//! where Y π = B(q) q̈_r + C(q, q̇) q̇_r + F q̇_r + g(q). With
//! V = ½ σᵀ B σ + q̃ᵀ Λ K_D q̃ + ½ π̃ᵀ K_π π̃ one gets V̇ = −σᵀ K_D σ − q̃̇ᵀ K_D q̃̇
//! − q̃ᵀ Λ K_D Λ q̃ ≤ 0: bounded estimates and q̃ → 0. The update law is
//! integrated at the control rate (explicit Euler over one period), as a
//! digital controller does.

use nalgebra::{SMatrix, SVector};
use symdyn_model::{RegressorModel, RobotModel};

use super::{ControlError, Controller, Desired, Measurement, check_reference};
use crate::trajectory::{Reference, Trajectory};

/// The regressor in Slotine–Li form: Y(q, q̇, q̇_r, q̈_r) π =
/// B(q) q̈_r + C(q, q̇) q̇_r + F q̇_r + g(q).
pub trait SlotineLiRegressor<const N: usize, const P: usize> {
    /// Y(q, q̇, q̇_r, q̈_r).
    fn regressor(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qd_r: &SVector<f64, N>,
        qdd_r: &SVector<f64, N>,
    ) -> SMatrix<f64, N, P>;
}

/// The 1-DoF link under gravity, I q̈ + F q̇ + G sin q = τ (q = 0 hanging
/// down, as `robots/pendulum.toml`), with π = (I, F, G): Y = [q̈_r, q̇_r, sin q].
/// Written in closed form because it is three columns long and includes the
/// viscous friction F, which the rigid-body regressor of the model does not.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OneLinkRegressor;

impl SlotineLiRegressor<1, 3> for OneLinkRegressor {
    fn regressor(
        &self,
        q: &SVector<f64, 1>,
        _qd: &SVector<f64, 1>,
        qd_r: &SVector<f64, 1>,
        qdd_r: &SVector<f64, 1>,
    ) -> SMatrix<f64, 1, 3> {
        SMatrix::<f64, 1, 3>::new(qdd_r[0], qd_r[0], q[0].sin())
    }
}

/// The Slotine–Li regressor of any robot from its rigid-body regressor
/// Y(q, q̇, q̈) (τ = B q̈ + C q̇ + g). The Christoffel form C(q, a) b is a
/// symmetric bilinear form S(a, b) of the velocities, and Y(q, v, 0) π =
/// S(v, v) + g, so by polarization
/// Y(q, q̇, q̇_r, q̈_r) = Y(q, 0, q̈_r) + ¼ [Y(q, q̇ + q̇_r, 0) − Y(q, q̇ − q̇_r, 0)].
#[derive(Clone, Copy, Debug)]
pub struct PolarizedRegressor<'m, M> {
    /// The robot's regressor.
    pub model: &'m M,
}

impl<M: RegressorModel<N, P>, const N: usize, const P: usize> SlotineLiRegressor<N, P>
    for PolarizedRegressor<'_, M>
{
    fn regressor(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qd_r: &SVector<f64, N>,
        qdd_r: &SVector<f64, N>,
    ) -> SMatrix<f64, N, P> {
        let zero = SVector::zeros();
        let inertial_and_gravity = self.model.regressor(q, &zero, qdd_r);
        let plus = self.model.regressor(q, &(qd + qd_r), &zero);
        let minus = self.model.regressor(q, &(qd - qd_r), &zero);
        inertial_and_gravity + (plus - minus) * 0.25
    }
}

/// The Slotine–Li adaptive controller with `P` parameters.
#[derive(Clone, Debug)]
pub struct Adaptive<R, T, const N: usize, const P: usize> {
    /// The regressor.
    pub regressor: R,
    /// The joint reference q_d(t).
    pub trajectory: T,
    /// Λ (positive definite).
    pub lambda: SMatrix<f64, N, N>,
    /// K_D (positive definite).
    pub kd: SMatrix<f64, N, N>,
    /// K_π⁻¹, the adaptation gain (positive definite).
    pub adaptation: SMatrix<f64, P, P>,
    /// The current estimate π̂.
    pub estimate: SVector<f64, P>,
    last: Reference<N>,
}

impl<R: SlotineLiRegressor<N, P>, T: Trajectory<N>, const N: usize, const P: usize>
    Adaptive<R, T, N, P>
{
    /// A controller with diagonal Λ, K_D, K_π⁻¹ and initial estimate `estimate`.
    pub fn new(
        regressor: R,
        trajectory: T,
        lambda: SVector<f64, N>,
        kd: SVector<f64, N>,
        adaptation: SVector<f64, P>,
        estimate: SVector<f64, P>,
    ) -> Self {
        let last = trajectory.sample(0.0);
        Adaptive {
            regressor,
            trajectory,
            lambda: SMatrix::from_diagonal(&lambda),
            kd: SMatrix::from_diagonal(&kd),
            adaptation: SMatrix::from_diagonal(&adaptation),
            estimate,
            last,
        }
    }
}

impl<R: SlotineLiRegressor<N, P>, T: Trajectory<N>, const N: usize, const P: usize> Controller<N>
    for Adaptive<R, T, N, P>
{
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        m.check_finite()?;
        let r = self.trajectory.sample(m.t);
        check_reference("joint reference", &r)?;
        self.last = r;
        let e = r.position - m.q;
        let e_dot = r.velocity - m.qd;
        let qd_r = r.velocity + self.lambda * e;
        let qdd_r = r.acceleration + self.lambda * e_dot;
        let sigma = qd_r - m.qd;
        let y = self.regressor.regressor(&m.q, &m.qd, &qd_r, &qdd_r);
        let tau = y * self.estimate + self.kd * sigma;
        self.estimate += self.adaptation * y.tr_mul(&sigma) * m.dt;
        Ok(tau)
    }

    fn desired(&self) -> Desired<N> {
        Desired {
            q: Some(self.last.position),
            qd: Some(self.last.velocity),
            ..Default::default()
        }
    }

    fn estimates(&self) -> &[f64] {
        self.estimate.as_slice()
    }
}

/// Y(q, q̇, q̇_r, q̈_r) π evaluated through a full model, for checking a
/// regressor: B q̈_r + C(q, q̇) q̇_r + g (no friction).
pub fn slotine_li_torque<M: RobotModel<N>, const N: usize>(
    model: &M,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qd_r: &SVector<f64, N>,
    qdd_r: &SVector<f64, N>,
) -> SVector<f64, N> {
    model.mass_matrix(q) * qdd_r + model.coriolis(q, qd) * qd_r + model.gravity(q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_model::{NumericModel, Spec};

    #[test]
    fn polarized_regressor_reproduces_the_mixed_velocity_torque() {
        let m = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
        let q = SVector::<f64, 3>::new(0.3, -0.1, 1.2);
        let qd = SVector::<f64, 3>::new(1.5, 0.4, -2.0);
        let qd_r = SVector::<f64, 3>::new(-0.7, 1.1, 0.3);
        let qdd_r = SVector::<f64, 3>::new(2.0, -1.0, 0.5);
        let y = PolarizedRegressor { model: &m }.regressor(&q, &qd, &qd_r, &qdd_r);
        let lhs = y * RegressorModel::<3, 30>::parameters(&m);
        let rhs = slotine_li_torque(&m, &q, &qd, &qd_r, &qdd_r);
        assert!(
            (lhs - rhs).norm() < 1e-9 * (1.0 + rhs.norm()),
            "{lhs} vs {rhs}"
        );
    }
}

//! The traits consumers (controllers, simulators) are written against,
//! implemented by the numeric model and by every generated robot.

use nalgebra::{Matrix4, SMatrix, SVector, Vector6};

use crate::error::ModelError;

/// A serial robot's kinematics and dynamics at `f64`, fixed size.
///
/// Conventions: world axes; Jacobian rows `[v; ω]` of the end-effector
/// origin; `B` includes the drives' armature; `C` is the Christoffel
/// matrix (so `Ḃ − 2C` is skew-symmetric); friction is the drives'
/// `τ_f(q̇)`; `inverse_dynamics = B q̈ + C q̇ + g + τ_f`.
pub trait RobotModel<const N: usize> {
    /// Number of joints.
    fn dof(&self) -> usize {
        N
    }
    /// End-effector pose `T_E(q)` (homogeneous, world frame).
    fn fkine(&self, q: &SVector<f64, N>) -> Matrix4<f64>;
    /// Geometric Jacobian `J(q)` of the end effector.
    fn jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 6, N>;
    /// `J̇(q, q̇)`.
    fn jacobian_dot(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, 6, N>;
    /// Joint-space inertia `B(q)`, armature included.
    fn mass_matrix(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N>;
    /// Coriolis/centrifugal matrix `C(q, q̇)` (Christoffel symbols, ERRATA item 6).
    fn coriolis(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SMatrix<f64, N, N>;
    /// Gravity torques `g(q)`.
    fn gravity(&self, q: &SVector<f64, N>) -> SVector<f64, N>;
    /// Friction torques `τ_f(q̇) = F_v q̇ + τ_c(sign q̇)`.
    fn friction(&self, qd: &SVector<f64, N>) -> SVector<f64, N>;
    /// `τ = B q̈ + C q̇ + g + τ_f`.
    fn inverse_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SVector<f64, N>;
    /// Kinetic energy `T = ½ q̇ᵀ B q̇`.
    fn kinetic_energy(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64;
    /// Potential energy `U = −Σ m_i gᵀ p_c,i`.
    fn potential_energy(&self, q: &SVector<f64, N>) -> f64;

    /// `C(q, q̇) q̇`.
    fn coriolis_torque(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> SVector<f64, N> {
        self.coriolis(q, qd) * qd
    }

    /// `q̈ = B⁻¹ (τ − C q̇ − g − τ_f)` by Cholesky; `Err` if `B` is not
    /// positive definite.
    fn forward_dynamics(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, ModelError> {
        let rhs = tau - self.coriolis_torque(q, qd) - self.gravity(q) - self.friction(qd);
        solve_spd(self.mass_matrix(q), rhs)
    }

    /// `q̈ = B⁻¹ (τ − C q̇ − g − τ_f − Jᵀ h)` for a wrench `h = [f; μ]` the
    /// end effector exerts on the environment (world axes).
    fn forward_dynamics_with_wrench(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
        h: &Vector6<f64>,
    ) -> Result<SVector<f64, N>, ModelError> {
        let rhs = tau
            - self.coriolis_torque(q, qd)
            - self.gravity(q)
            - self.friction(qd)
            - self.jacobian(q).tr_mul(h);
        solve_spd(self.mass_matrix(q), rhs)
    }
}

/// Solve `B x = rhs` for a symmetric positive-definite `B` by Cholesky.
pub fn solve_spd<const N: usize>(
    b: SMatrix<f64, N, N>,
    rhs: SVector<f64, N>,
) -> Result<SVector<f64, N>, ModelError> {
    let chol = b.cholesky().ok_or_else(|| {
        ModelError::Singular(format!("the inertia matrix is not positive definite: {b}"))
    })?;
    Ok(chol.solve(&rhs))
}

/// The dynamic regressor: `τ_rigid = Y(q, q̇, q̈) π` (armature and friction
/// excluded), `P = 10 N` parameters `[m, mx, my, mz, Ixx, Ixy, Ixz, Iyy,
/// Iyz, Izz]` per link, first moments and inertia about the link frame origin
/// in link axes. (Stable Rust has no `10 * N` in types, hence `P`.)
pub trait RegressorModel<const N: usize, const P: usize> {
    /// `Y(q, q̇, q̈)`.
    fn regressor(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> SMatrix<f64, N, P>;
    /// The robot's parameter vector `π`.
    fn parameters(&self) -> SVector<f64, P>;
}

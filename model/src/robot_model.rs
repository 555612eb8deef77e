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

    /// `B⁻¹(q)`. The default inverts `B` by Cholesky (every entry NaN if
    /// `B` is not positive definite); generated robots emit it closed-form.
    fn mass_matrix_inverse(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.mass_matrix(q)
            .cholesky()
            .map_or(SMatrix::from_element(f64::NAN), |c| c.inverse())
    }

    /// `(∂τ/∂q, ∂τ/∂q̇)` of [`RobotModel::inverse_dynamics`] (`∂τ/∂q̈ = B`).
    ///
    /// The default is numerical: central differences of `inverse_dynamics`
    /// with the step `ε^⅓ (1 + |x|)` (relative error about 1e-10 on smooth
    /// dynamics; Coulomb friction makes it wrong within a step of `q̇ = 0`).
    /// Generated robots override it with the differentiated Newton–Euler
    /// graph.
    fn inverse_dynamics_derivatives(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        qdd: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        let step = |x: f64| f64::EPSILON.cbrt() * (1.0 + x.abs());
        let mut dq = SMatrix::<f64, N, N>::zeros();
        let mut dqd = SMatrix::<f64, N, N>::zeros();
        for k in 0..N {
            let (mut plus, mut minus) = (*q, *q);
            let h = step(q[k]);
            plus[k] += h;
            minus[k] -= h;
            let column = (self.inverse_dynamics(&plus, qd, qdd)
                - self.inverse_dynamics(&minus, qd, qdd))
                / (plus[k] - minus[k]);
            dq.set_column(k, &column);
            let (mut plus, mut minus) = (*qd, *qd);
            let h = step(qd[k]);
            plus[k] += h;
            minus[k] -= h;
            let column = (self.inverse_dynamics(q, &plus, qdd)
                - self.inverse_dynamics(q, &minus, qdd))
                / (plus[k] - minus[k]);
            dqd.set_column(k, &column);
        }
        (dq, dqd)
    }

    /// `(∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ)` of the forward dynamics at `(q, q̇, τ)`.
    ///
    /// Differentiating `inverse_dynamics(q, q̇, q̈) = τ` at fixed `τ`:
    /// `∂q̈/∂x = −B⁻¹ ∂τ/∂x` at `q̈ = FD(q, q̇, τ)`, and `∂q̈/∂τ = B⁻¹`
    /// (the default composes the other methods; a non-positive-definite `B`
    /// gives NaN entries).
    fn forward_dynamics_derivatives(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        tau: &SVector<f64, N>,
    ) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
        let inverse = self.mass_matrix_inverse(q);
        let qdd = self
            .forward_dynamics(q, qd, tau)
            .unwrap_or(SVector::from_element(f64::NAN));
        let (dq, dqd) = self.inverse_dynamics_derivatives(q, qd, &qdd);
        (-inverse * dq, -inverse * dqd, inverse)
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

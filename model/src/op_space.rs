//! The operational-space model (Siciliano §7.8, ERRATA item 7):
//! `B_A ẍ + C_A ẋ + g_A = γ_A` with
//! `B_A = (J_A B⁻¹ J_Aᵀ)⁻¹`, `C_A ẋ = B_A J_A B⁻¹ C q̇ − B_A J̇_A q̇`,
//! `g_A = B_A J_A B⁻¹ g`.

use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use symdyn_core::euler;

use crate::error::ModelError;
use crate::euler::{EulerKind, analytic_jacobian, t_inverse_apply};
use crate::robot_model::RobotModel;

/// The operational-space quantities for an `M`-dimensional task.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperationalSpace<const M: usize> {
    /// `B_A`.
    pub inertia: SMatrix<f64, M, M>,
    /// `C_A ẋ`.
    pub coriolis_torque: SVector<f64, M>,
    /// `g_A`.
    pub gravity: SVector<f64, M>,
}

/// The model from joint-space `B`, `C q̇`, `g` and the task's `J_A`, `J̇_A q̇`.
/// `Err` when `B` is not positive definite or `J_A` is rank deficient (a
/// kinematic singularity or a task with more rows than joints).
pub fn operational_space<const M: usize, const N: usize>(
    b: &SMatrix<f64, N, N>,
    j_a: &SMatrix<f64, M, N>,
    j_a_dot_qd: &SVector<f64, M>,
    c_qd: &SVector<f64, N>,
    g: &SVector<f64, N>,
) -> Result<OperationalSpace<M>, ModelError> {
    let b_chol = b.cholesky().ok_or_else(|| {
        ModelError::Singular("the joint-space inertia B is not positive definite".into())
    })?;
    let b_inv_jt = b_chol.solve(&j_a.transpose());
    let lambda_inv = j_a * b_inv_jt;
    let inertia = lambda_inv.cholesky().map(|c| c.inverse()).ok_or_else(|| {
        ModelError::Singular(format!(
            "J_A B⁻¹ J_Aᵀ is not invertible: the {M}-row task Jacobian is rank deficient here (a singularity, or more task rows than joints)"
        ))
    })?;
    let j_b_inv = b_inv_jt.transpose();
    Ok(OperationalSpace {
        inertia,
        coriolis_torque: inertia * (j_b_inv * c_qd) - inertia * j_a_dot_qd,
        gravity: inertia * (j_b_inv * g),
    })
}

/// `J̇_A q̇` of the orientation rows: the time derivative of
/// `φ̇ = T⁻¹(R) ω` along the motion with `Ṙ = [ω]× R` and `ω̇ = J̇_O q̇`,
/// `(d/dt T⁻¹) ω + T⁻¹ ω̇` with `T⁻¹` written with the column of `R` that
/// moves as `ω × (R e_k)` (`symdyn_core::euler`). Unchecked: call it where
/// `J_A` exists.
pub fn euler_rate_dot(
    kind: EulerKind,
    r: &Matrix3<f64>,
    omega: &Vector3<f64>,
    omega_dot: &Vector3<f64>,
) -> Vector3<f64> {
    let abc = r.column(kind.singular_column()).into_owned();
    euler::t_inverse_rate_of_column(&abc, &omega.cross(&abc)) * omega
        + euler::t_inverse_of_column(&abc) * omega_dot
}

/// The full-pose (position + Euler angles) operational-space model of a
/// robot at `(q, q̇)`; needs `N ≥ 6`. `Err` at representation or kinematic
/// singularities.
pub fn pose_operational_space<R: RobotModel<N>, const N: usize>(
    model: &R,
    kind: EulerKind,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> Result<OperationalSpace<6>, ModelError> {
    let t = model.fkine(q);
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let j = model.jacobian(q);
    let j_a = analytic_jacobian(kind, &r, &j)?;
    let twist_dot = model.jacobian_dot(q, qd) * qd;
    let omega = j.fixed_rows::<3>(3) * qd;
    let mut j_a_dot_qd = twist_dot;
    j_a_dot_qd.fixed_rows_mut::<3>(3).copy_from(&euler_rate_dot(
        kind,
        &r,
        &omega,
        &twist_dot.fixed_rows::<3>(3).into_owned(),
    ));
    operational_space(
        &model.mass_matrix(q),
        &j_a,
        &j_a_dot_qd,
        &model.coriolis_torque(q, qd),
        &model.gravity(q),
    )
}

/// The position-only (3-row) operational-space model, e.g. for the study's
/// 3-DoF arm.
pub fn position_operational_space<R: RobotModel<N>, const N: usize>(
    model: &R,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> Result<OperationalSpace<3>, ModelError> {
    let j_p = model.jacobian(q).fixed_rows::<3>(0).into_owned();
    let j_p_dot_qd = (model.jacobian_dot(q, qd) * qd)
        .fixed_rows::<3>(0)
        .into_owned();
    operational_space(
        &model.mass_matrix(q),
        &j_p,
        &j_p_dot_qd,
        &model.coriolis_torque(q, qd),
        &model.gravity(q),
    )
}

/// `φ̇ = T⁻¹ ω` at `f64` (re-exported for controllers).
pub fn euler_rates(kind: EulerKind, r: &Matrix3<f64>, omega: &Vector3<f64>) -> Vector3<f64> {
    t_inverse_apply(kind, r, omega)
}

//! The analytical Jacobian `J_A = diag(I, T(φ)⁻¹) J` and its time
//! derivative, from the geometric Jacobian and the end-effector rotation
//! (Siciliano et al., *Robotics*, eqs. 3.64–3.66).
//!
//! Generated robots compute `R`, `J` and `J̇` in closed form and call these;
//! the model and the controllers call them too.

use nalgebra::{Matrix3, SMatrix, SVector};

use crate::euler::{
    Euler, Singularity, checked_column, t_inverse, t_inverse_of_column, t_inverse_rate_of_column,
};

/// `J_A = diag(I, T(φ)⁻¹) J` for the end-effector rotation `r` and the
/// geometric Jacobian `j` (rows `[v; ω]`), or the singularity.
pub fn analytic_jacobian<const N: usize>(
    r: &Matrix3<f64>,
    j: &SMatrix<f64, 6, N>,
    euler: Euler,
) -> Result<SMatrix<f64, 6, N>, Singularity> {
    let t_inv = t_inverse(r, euler)?;
    let mut ja = *j;
    let bottom = t_inv * j.fixed_rows::<3>(3);
    ja.fixed_rows_mut::<3>(3).copy_from(&bottom);
    Ok(ja)
}

/// `J̇_A`: the top rows are `J̇`'s, the bottom ones
/// `d/dt (T⁻¹ J_ω) = (d/dt T⁻¹) J_ω + T⁻¹ J̇_ω`, where the column of `R`
/// that `T⁻¹` is written with moves as `ω × (R e_k)`, `ω = J_ω q̇`.
pub fn analytic_jacobian_dot<const N: usize>(
    r: &Matrix3<f64>,
    j: &SMatrix<f64, 6, N>,
    j_dot: &SMatrix<f64, 6, N>,
    qd: &SVector<f64, N>,
    euler: Euler,
) -> Result<SMatrix<f64, 6, N>, Singularity> {
    let abc = checked_column(r, euler)?;
    let j_omega = j.fixed_rows::<3>(3);
    let omega = j_omega * qd;
    let rate = omega.cross(&abc);
    let t_inv = t_inverse_of_column(&abc);
    let t_inv_dot = t_inverse_rate_of_column(&abc, &rate);
    let mut out = *j_dot;
    let bottom = t_inv_dot * j_omega + t_inv * j_dot.fixed_rows::<3>(3);
    out.fixed_rows_mut::<3>(3).copy_from(&bottom);
    Ok(out)
}

//! What the benchmark rows that are not a single trait method compute, once
//! for both sides: the same formula on the generated robot and on the
//! numeric model, so the ratio compares the building blocks.

use nalgebra::SVector;
use symdyn_model::{ModelError, RobotModel, solve_spd};

/// `n(q, q̇) = C(q, q̇) q̇ + g(q) + τ_f(q̇)`: inverse dynamics at `q̈ = 0`, one
/// pass (the generated recursion with zero accelerations; one numeric RNE).
#[inline]
pub fn nle<R: RobotModel<N> + ?Sized, const N: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> SVector<f64, N> {
    robot.inverse_dynamics(q, qd, &SVector::zeros())
}

/// `q̈ = B(q)⁻¹ (τ − n(q, q̇))` by Cholesky: generated `B` and `n`, or
/// numeric CRBA and RNE.
#[inline]
pub fn forward_dynamics<R: RobotModel<N> + ?Sized, const N: usize>(
    robot: &R,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    tau: &SVector<f64, N>,
) -> Result<SVector<f64, N>, ModelError> {
    solve_spd(robot.mass_matrix(q), tau - nle(robot, q, qd))
}

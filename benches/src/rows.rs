//! The benchmark row that is not a single trait method, computed once for
//! both sides: the same formula on the generated robot and on the numeric
//! model, so the ratio compares the building blocks.

use nalgebra::SVector;
use symdyn_model::RobotModel;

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

//! Proves that symdyn's generated code builds in a `#![no_std]` crate: the
//! study's arm and the seeded general 6-DoF arm (whose derivatives are
//! emitted staged, calling `symdyn::rnea_derivatives`) are derived here with
//! the facade's `std` feature off (nalgebra without `std`, `libm` for the
//! trigonometry and Cholesky's square roots), and their functions are
//! exported so they are compiled to machine code, not only type-checked.
//! CI builds this crate alone (`cargo build -p symdyn-nostd-check`) so that
//! no other member's features leak in.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

use nalgebra::{Matrix4, SMatrix, SVector};
use symdyn::{Euler, Robot, Singularity};

/// The study's RPR arm (ERRATA parameters), derived without `std`.
#[derive(Robot)]
#[robot(base = translate(0, 0, 0.15), gravity = [0, 0, -9.81])]
#[dh(theta = q1,        d = 0,         a = 0.40, alpha = 0)]
#[dh(theta = 0,         d = 0.30 + q2, a = 0,    alpha = PI/2)]
#[dh(theta = PI/2 + q3, d = 0,         a = 0.24, alpha = 0)]
#[inertial(mass = 3.5186, com = [-0.20, 0, 0], inertia = box(0.40, 0.05, 0.05))]
#[inertial(mass = 2.16,   com = [0, -0.15, 0], inertia = box(0.05, 0.30, 0.05))]
#[inertial(mass = 2.41,   com = [-0.12, 0, 0], inertia = box(0.24, 0.05, 0.05))]
pub struct Rpr;

/// Joint torques of the arm (generated inverse dynamics).
pub fn torque(q: &SVector<f64, 3>, qd: &SVector<f64, 3>, qdd: &SVector<f64, 3>) -> SVector<f64, 3> {
    Rpr::inverse_dynamics(q, qd, qdd)
}

/// End-effector pose of the arm.
pub fn pose(q: &SVector<f64, 3>) -> Matrix4<f64> {
    Rpr::fkine(q)
}

/// Inertia matrix of the arm.
pub fn inertia(q: &SVector<f64, 3>) -> SMatrix<f64, 3, 3> {
    Rpr::mass_matrix(q)
}

/// Analytical Jacobian (ZYZ) of the arm, or the singularity.
pub fn analytic_jacobian(q: &SVector<f64, 3>) -> Result<SMatrix<f64, 6, 3>, Singularity> {
    Rpr::analytic_jacobian(q, Euler::Zyz)
}

/// Regressor of the arm.
pub fn regressor(
    q: &SVector<f64, 3>,
    qd: &SVector<f64, 3>,
    qdd: &SVector<f64, 3>,
) -> SMatrix<f64, 3, 30> {
    Rpr::regressor(q, qd, qdd)
}

/// The seeded general 6-DoF arm (`robots/general6.toml`), derived without `std`.
#[derive(Robot)]
#[robot(spec = "../robots/general6.toml")]
pub struct General6;

/// `(∂τ/∂q, ∂τ/∂q̇)` of the general arm (staged: straight-line per-joint
/// vectors, then `symdyn::rnea_derivatives::assemble`).
pub fn general_torque_derivatives(
    q: &SVector<f64, 6>,
    qd: &SVector<f64, 6>,
    qdd: &SVector<f64, 6>,
) -> (SMatrix<f64, 6, 6>, SMatrix<f64, 6, 6>) {
    General6::inverse_dynamics_derivatives(q, qd, qdd)
}

/// `(∂q̈/∂q, ∂q̈/∂q̇, B⁻¹)` of the general arm (staged: the run time's
/// `forward_dynamics_derivatives`, with Cholesky).
pub fn general_acceleration_derivatives(
    q: &SVector<f64, 6>,
    qd: &SVector<f64, 6>,
    tau: &SVector<f64, 6>,
) -> (SMatrix<f64, 6, 6>, SMatrix<f64, 6, 6>, SMatrix<f64, 6, 6>) {
    General6::forward_dynamics_derivatives(q, qd, tau)
}

/// All three joint angles' sines and cosines in one vectorised call.
pub fn joint_sin_cos(q: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    symdyn::math::sin_cos_array(q)
}

//! The analytical Jacobian `J_A = diag(I, T(φ)⁻¹) J`, its time derivative
//! and the Euler-angle maps they are built from (Siciliano et al.,
//! *Robotics*, eqs. 2.19–2.22 and 3.64–3.66), as `symdyn-core` defines
//! them for the generated code, the model and the controllers alike.
//!
//! Generated robots compute `R`, `J` and `J̇` in closed form and call these
//! helpers: the map `ω = T(φ) φ̇` is the same for every robot, and at a
//! representation singularity the answer is an `Err`, never a NaN.

pub use symdyn_core::analytic::{analytic_jacobian, analytic_jacobian_dot};
pub use symdyn_core::euler::{
    Euler, SINGULARITY_TOLERANCE, Singularity, euler_accelerations, euler_angles, euler_rates,
    rotation, t_inverse, t_matrix, t_matrix_dot,
};

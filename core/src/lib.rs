//! symdyn-core: what symdyn's generated code, its model and its controllers
//! share, in one `#![no_std]` crate with no dependency on the expression
//! engine or the model (nalgebra, its `num-traits` and libm, default
//! features off).
//!
//! - [`math`]: all joint angles' sines and cosines in one vectorised call;
//!   [`mul_add`]: how a body forms `a·b + c` (the separate path).
//! - [`cholesky`]: `B⁻¹` of a symmetric positive-definite matrix.
//! - [`euler`]: ZYZ and roll–pitch–yaw angles, `T(φ)`, `Ṫ`, `T(φ)⁻¹` and its
//!   rate, the one singularity tolerance; [`analytic`]: `J_A` and `J̇_A`.
//! - [`OpCount`]: the one operation count (engine, code generator,
//!   generated `*_OPS` constants) and the cost the scheduler minimises.
//! - [`JointKind`], [`MAX_DOF`] and [`with_dof!`]: joints and DOF dispatch.
//! - [`spatial`]: the parallel-axis shift, motion axes, `[v]×`.
//! - [`rnea_derivatives`]: the `O(N²)` dot products of the analytical RNEA
//!   derivatives, which generated code on large arms calls.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analytic;
pub mod cholesky;
mod dof;
pub mod euler;
mod joint;
pub mod math;
pub mod mul_add;
mod op_count;
pub mod pair;
pub mod rnea_derivatives;
pub mod spatial;

pub use dof::MAX_DOF;
pub use euler::{Euler, SINGULARITY_TOLERANCE, Singularity};
pub use joint::JointKind;
pub use op_count::OpCount;

//! symdyn: closed-form, allocation-free robot kinematics and dynamics generated
//! at compile time from a symbolic model.
//!
//! Users depend on this crate only. `#[derive(Robot)]` turns a DH table and
//! inertial data into associated functions on the type (see the crate README,
//! "Deriving a robot"); the generated code refers to this crate by absolute
//! paths (`::symdyn::…`).
//!
//! Features: `std` (default) adds the model ([`model`], the `RobotModel`
//! and `RegressorModel` traits the generated robots implement) and the
//! expression engine ([`expr`]). Without it the crate is `#![no_std]`: the
//! derive still emits every associated function (nalgebra without `std`,
//! `libm` for the trigonometry), but no trait impls.

#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod analytic;
pub mod math;
mod op_count;
pub mod rnea_derivatives;
pub mod simd;
mod traits;

pub use analytic::{Euler, Singularity};
pub use nalgebra;
pub use op_count::OpCount;
pub use symdyn_macro::Robot;

/// What the trait impls of generated robots use from `std`, reachable from a
/// `#![no_std]` crate that depends on the facade with `std` on (features unify
/// across a workspace).
#[cfg(feature = "std")]
#[doc(hidden)]
pub mod __private {
    pub use std::format;
}

pub use symdyn_core::JointKind;
/// Two `f64` lanes of one SIMD register (SSE2 on x86-64, NEON on AArch64,
/// two scalars elsewhere): generated code computes pairs of statements of
/// one shape on it.
pub use symdyn_core::pair::f64x2;
#[cfg(feature = "std")]
pub use symdyn_expr as expr;
#[cfg(feature = "std")]
pub use symdyn_model as model;

/// The matrix with these columns (`columns[j]` is column `j`); generated
/// code builds its results with it.
#[inline(always)]
#[must_use]
pub const fn from_columns<const R: usize, const C: usize>(
    columns: [[f64; R]; C],
) -> nalgebra::SMatrix<f64, R, C> {
    nalgebra::SMatrix::from_array_storage(nalgebra::ArrayStorage(columns))
}

/// The column vector with these entries.
#[inline(always)]
#[must_use]
pub const fn vector<const N: usize>(entries: [f64; N]) -> nalgebra::SVector<f64, N> {
    from_columns([entries])
}

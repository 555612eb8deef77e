//! The run-time half of the staged derivatives that generated code calls
//! (`symdyn_core::rnea_derivatives`, where the algorithm and its
//! documentation live), each a function of its own compiled on both paths
//! of [`crate::simd`].
//!
//! A generated function's fused body runs in x86-64-v3 code, but a function
//! it calls is compiled for the build's baseline unless it is inlined, and
//! these are kept out of the caller on purpose (unrolled into a large arm's
//! derivative function they would push it out of the instruction cache).
//! So each is its own [`Kernel`], dispatched again: the backward loops, the
//! `LDLᵀ` and the products by `−B⁻¹` run with AVX2 where the CPU has it.

use nalgebra::{SMatrix, SVector};
use symdyn_core::rnea_derivatives as staged;
pub use symdyn_core::rnea_derivatives::{
    Stage, assemble_ops, coriolis_entries, forward_dynamics_ops, inertia_entries,
};

use crate::simd::{Kernel, run};

/// [`symdyn_core::rnea_derivatives::assemble`]: `(∂τ/∂q, ∂τ/∂q̇)` from the stage.
#[inline(never)]
#[must_use]
pub fn assemble<const N: usize>(stage: &Stage<f64, N>) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    run(Assemble(stage))
}

/// [`symdyn_core::rnea_derivatives::forward_dynamics_derivatives`]:
/// `(∂q̈/∂q, ∂q̈/∂q̇, B⁻¹)` from the stage at `q̈ = 0`.
#[inline(never)]
#[must_use]
pub fn forward_dynamics_derivatives<const N: usize>(
    stage: &Stage<f64, N>,
    tau: &SVector<f64, N>,
    armature: &[f64; N],
    viscous: &[f64; N],
) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    run(ForwardDynamics {
        stage,
        tau,
        armature,
        viscous,
    })
}

struct Assemble<'a, const N: usize>(&'a Stage<f64, N>);

impl<const N: usize> Kernel for Assemble<'_, N> {
    type Output = (SMatrix<f64, N, N>, SMatrix<f64, N, N>);

    #[inline(always)]
    fn separate(self) -> Self::Output {
        staged::assemble(self.0)
    }

    #[inline(always)]
    fn fused(self) -> Self::Output {
        staged::assemble(self.0)
    }
}

struct ForwardDynamics<'a, const N: usize> {
    stage: &'a Stage<f64, N>,
    tau: &'a SVector<f64, N>,
    armature: &'a [f64; N],
    viscous: &'a [f64; N],
}

impl<const N: usize> ForwardDynamics<'_, N> {
    #[inline(always)]
    fn body(self) -> <Self as Kernel>::Output {
        staged::forward_dynamics_derivatives(self.stage, self.tau, self.armature, self.viscous)
    }
}

impl<const N: usize> Kernel for ForwardDynamics<'_, N> {
    type Output = (SMatrix<f64, N, N>, SMatrix<f64, N, N>, SMatrix<f64, N, N>);

    #[inline(always)]
    fn separate(self) -> Self::Output {
        self.body()
    }

    #[inline(always)]
    fn fused(self) -> Self::Output {
        self.body()
    }
}

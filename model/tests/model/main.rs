//! The model crate's integration tests, one binary: each module was a test
//! binary of its own, and linking the model's generic code fourteen times
//! was a third of the test suite's build. `allocation_free` (a global
//! counting allocator) and `readers_never_panic` (proptest's regression
//! file beside its source) stay binaries of their own.

mod common;
mod derivatives;
mod fixtures;
mod identities;
mod ik_op_space;
mod kinematic_model;
mod pinocchio;
mod rnea_derivatives;
mod study_arm;
mod symbolic;
mod urdf;
mod urdf_pinocchio;
mod urdf_strict;
mod urdf_tree;

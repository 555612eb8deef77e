//! Every generated function of every robot against independent references:
//! the numeric model, the Robotics Toolbox fixtures, finite differences,
//! identities of the dynamics, the ERRATA reference values, and a counting
//! allocator. One test binary (the generated code is large; linking it once
//! keeps the suite fast).

mod allocations;
mod common;
mod derivatives;
mod errata;
mod fixtures;
mod identities;
mod numeric;
mod simd;

//! symdyn's benchmarks and cost study: shared pieces of the criterion
//! benchmarks (`benches/`) and of the `scaling` binary.
//!
//! - [`states`]: seeded random states, a different one every timed call;
//! - [`robots`]: the benchmarked robots' spec files and numeric models;
//! - [`general_arms`]: the seeded random 6- and 7-DoF arms' generator;
//! - [`rows`]: the row that is a formula over a trait method (`nle`), the
//!   same on both sides;
//! - [`calls`]: the trait functions the per-call timing binaries time;
//! - [`agreement`]: generated vs numeric on the same states, before timing;
//! - [`references`]: published operation counts (and Pinocchio's given times);
//! - [`criterion_results`]: criterion's medians read back for the tables;
//! - [`synthetic`]: the 1–12-joint family for "how cost grows";
//! - [`growth`], [`growth_plot`]: its operation counts, derivation times,
//!   code sizes, table and figure (the `scaling` binary).

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod agreement;
pub mod calls;
pub mod criterion_results;
pub mod general_arms;
pub mod growth;
pub mod growth_plot;
pub mod references;
pub mod robots;
pub mod rows;
pub mod states;
pub mod synthetic;

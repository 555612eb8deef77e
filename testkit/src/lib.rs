//! Dev-only helpers shared by symdyn's tests and benchmarks (never a
//! dependency of a published crate's library):
//!
//! - [`alloc`]: a counting global allocator, the proof that a hot path does
//!   not allocate;
//! - [`cpu_time`]: the calling thread's CPU time as a criterion
//!   [`Measurement`](criterion::measurement::Measurement), the clock every
//!   benchmark and the Pinocchio harness report.
//!
//! `unsafe` is denied everywhere but in the one `GlobalAlloc` impl, which the
//! trait requires.

#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod alloc;
pub mod cpu_time;

pub use alloc::{CountingAllocator, allocations, allocations_in};
pub use cpu_time::{ThreadCpuTime, thread_cpu_time};

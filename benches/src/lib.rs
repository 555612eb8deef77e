//! Shared helpers for symdyn's benchmarks.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

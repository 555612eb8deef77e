//! Shared helpers for symdyn's cross-crate tests.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

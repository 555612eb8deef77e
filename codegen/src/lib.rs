//! From a robot spec to closed-form Rust source.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

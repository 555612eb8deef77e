//! Proves that symdyn's generated code builds in a `#![no_std]` crate.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

//! Robots declared with symdyn's derive.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

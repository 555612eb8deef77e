//! Simulator and controllers on symdyn robot models.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod environment;
pub mod integrate;
pub mod log;
pub mod trajectory;

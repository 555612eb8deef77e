//! Simulator and controllers on symdyn robot models.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

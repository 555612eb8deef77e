//! symdyn: closed-form, allocation-free robot kinematics and dynamics generated
//! at compile time from a symbolic model.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub use nalgebra;
pub use symdyn_expr as expr;
pub use symdyn_model as model;

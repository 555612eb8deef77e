//! symdyn-core: what symdyn's generated code, its model and its controllers
//! share, in one `#![no_std]` crate with no dependency on the expression
//! engine or the model (nalgebra and libm only, default features off).
//!
//! - [`math`]: all joint angles' sines and cosines in one vectorised call.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod math;

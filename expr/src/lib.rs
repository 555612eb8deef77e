//! symdyn's symbolic engine.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

//! Robot description, validation and scalar-generic model algorithms.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

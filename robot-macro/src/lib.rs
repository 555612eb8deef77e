//! `#[derive(Robot)]`: closed-form robot kinematics and dynamics at compile time.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

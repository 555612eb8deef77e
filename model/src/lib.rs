//! Robot description, validation and scalar-generic model algorithms.
//!
//! Stages, with plain data between them: a front end ([`toml_spec`],
//! [`urdf`], or the derive macro) produces a [`Spec`]; [`Spec::validate`]
//! checks it; a [`Chain`] (fixed placements and joint axes) is built from it
//! over a [`Scalar`] (`f64` or `symdyn_expr::Expr`); the generic algorithms
//! run on the chain.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod spec;
pub mod validate;

pub use spec::{
    Angle, BodyAxis, Convention, Drive, Geometry, Joint, JointKind, Limits, Link, MAX_DOF, Spec,
    Transform,
};
pub use validate::{Field, Location, ValidationError};

//! Robot description, validation and scalar-generic model algorithms.
//!
//! Stages, with plain data between them: a front end ([`toml_spec`],
//! [`urdf`], or the derive macro) produces a [`Spec`]; [`Spec::validate`]
//! checks it; a [`Chain`] (fixed placements and joint axes) is built from it
//! over a [`Scalar`] (`f64` or `symdyn_expr::Expr`); the generic algorithms
//! ([`kinematics`], [`jacobian`], [`rne`], [`rnea_derivatives`], [`crba`], [`aba`], [`energy`]) run
//! on the chain, on `f64`, on `Expr` or on [`Dual`] numbers (exact
//! derivatives). [`NumericModel`] is the `f64` reference behind the
//! [`RobotModel`] trait; [`symbolic::derive`] is the `Expr` run for code generation.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod aba;
pub mod chain;
pub use symdyn_core::cholesky;
pub mod coriolis;
pub mod crba;
pub mod dual;
pub mod energy;
pub mod error;
pub mod euler;
pub mod gravity;
pub mod grouping;
pub mod ik;
pub mod jacobian;
pub mod kinematic_model;
pub mod kinematics;
pub mod local_crba;
pub mod numeric;
pub mod op_space;
pub mod rne;
pub mod rnea_derivatives;
pub mod robot_model;
pub mod scalar;
pub mod schema;
pub mod spec;
pub mod symbolic;
pub mod toml_spec;
pub mod urdf;
pub mod validate;

pub use chain::{Chain, PARAMS_PER_LINK, Pose};
pub use dual::Dual;
pub use error::ModelError;
pub use numeric::NumericModel;
pub use robot_model::{RegressorModel, RobotModel, solve_spd};
pub use scalar::Scalar;
pub use spec::{
    Angle, BodyAxis, Convention, Drive, Geometry, Joint, JointKind, Limits, Link, LockSource,
    MAX_DOF, Reduction, Shape, Spec, Transform,
};
pub use validate::{Field, KEEP_NONPHYSICAL, Location, ValidationError};

//! The crate's error type: every failure names what is wrong and where.

use std::fmt;

use crate::validate::ValidationError;

/// Errors of the model crate.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    /// The spec failed validation.
    Validation(ValidationError),
    /// A model of `expected` joints was asked of a spec with `found`.
    Dof {
        /// The model's const-generic DOF.
        expected: usize,
        /// The spec's DOF.
        found: usize,
    },
    /// A TOML spec file could not be read (with its 1-based line and column).
    Toml {
        /// 1-based line, when known.
        line: Option<usize>,
        /// 1-based column, when known.
        column: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// A URDF file could not be read or is not a serial chain.
    Urdf(String),
    /// A matrix that must be invertible is not (`what` says which, where).
    Singular(String),
    /// A representation singularity of Euler angles.
    RepresentationSingularity(String),
    /// Numeric inverse kinematics did not converge.
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// Remaining task-space error norm.
        residual: f64,
    },
    /// The target lies outside the workspace.
    Unreachable(String),
    /// An input is out of range or not finite.
    InvalidInput(String),
    /// An algorithm's option is unusable (`name`: the option).
    InvalidParameter {
        /// The option, e.g. `"tolerance"`.
        name: &'static str,
        /// What is wrong with its value.
        message: String,
    },
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Validation(e) => write!(f, "invalid robot spec: {e}"),
            ModelError::Dof { expected, found } => write!(
                f,
                "the model has {expected} joints but the spec has {found}"
            ),
            ModelError::Toml {
                line,
                column,
                message,
            } => match (line, column) {
                (Some(l), Some(c)) => write!(f, "TOML spec, line {l}, column {c}: {message}"),
                _ => write!(f, "TOML spec: {message}"),
            },
            ModelError::Urdf(m) => write!(f, "URDF: {m}"),
            ModelError::Singular(m) => write!(f, "singular matrix: {m}"),
            ModelError::RepresentationSingularity(m) => {
                write!(f, "representation singularity: {m}")
            }
            ModelError::NotConverged {
                iterations,
                residual,
            } => write!(
                f,
                "inverse kinematics did not converge in {iterations} iterations (residual {residual:.3e})"
            ),
            ModelError::Unreachable(m) => write!(f, "unreachable target: {m}"),
            ModelError::InvalidInput(m) => write!(f, "invalid input: {m}"),
            ModelError::InvalidParameter { name, message } => {
                write!(f, "invalid option `{name}`: {message}")
            }
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ValidationError> for ModelError {
    fn from(e: ValidationError) -> Self {
        ModelError::Validation(e)
    }
}

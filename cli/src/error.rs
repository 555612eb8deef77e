//! The error of every subcommand and the exit status it maps to.
//!
//! A user's mistake (an unknown name, a bad spec file, a number out of range,
//! an unreachable target) exits with status 2, like clap's own usage errors;
//! a failure while doing the work (a diverging simulation, a file that cannot
//! be written) exits with status 1. Either way the message is one readable
//! paragraph on stderr, never a panic or a backtrace.

use std::fmt;
use std::path::{Path, PathBuf};

/// Exit status for a mistake in the user's input.
pub const EXIT_USAGE: u8 = 2;
/// Exit status for a failure while doing the work.
pub const EXIT_FAILURE: u8 = 1;

/// What went wrong.
#[derive(Debug)]
pub enum CliError {
    /// A name that is not one of the known ones (scenario, robot, ...).
    UnknownName {
        /// What kind of thing was named, e.g. `"scenario"`.
        kind: &'static str,
        /// The name given.
        name: String,
        /// Every valid name.
        valid: Vec<String>,
    },
    /// A command-line value that is malformed or out of range.
    InvalidArgument {
        /// The option, e.g. `"--q"`.
        option: String,
        /// What is wrong with it.
        message: String,
    },
    /// A spec file that cannot be read or is invalid; the message names the
    /// file, and the line and field where the reader knows them.
    Spec {
        /// The file.
        path: PathBuf,
        /// The reader's or validator's message.
        message: String,
    },
    /// An inverse-kinematics target the arm cannot reach.
    Unreachable(String),
    /// A simulation that stopped with an error.
    Simulation {
        /// The scenario.
        scenario: String,
        /// Why it stopped.
        message: String,
    },
    /// Scenario checks that failed (the study's claims not reproduced).
    ChecksFailed(Vec<String>),
    /// A model quantity that could not be computed (singular matrix, ...).
    Model(String),
    /// A figure that could not be drawn.
    Plot(String),
    /// A file or directory that could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
}

impl CliError {
    /// An I/O error on `path`.
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        CliError::Io {
            path: path.to_path_buf(),
            source,
        }
    }

    /// A malformed or out-of-range value of `option`.
    pub fn invalid(option: &str, message: impl Into<String>) -> Self {
        CliError::InvalidArgument {
            option: option.to_string(),
            message: message.into(),
        }
    }

    /// The process exit status for this error.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::UnknownName { .. }
            | CliError::InvalidArgument { .. }
            | CliError::Spec { .. }
            | CliError::Unreachable(_) => EXIT_USAGE,
            CliError::Simulation { .. }
            | CliError::ChecksFailed(_)
            | CliError::Model(_)
            | CliError::Plot(_)
            | CliError::Io { .. } => EXIT_FAILURE,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::UnknownName { kind, name, valid } => write!(
                f,
                "unknown {kind} '{name}'; valid {kind}s are: {}",
                valid.join(", ")
            ),
            CliError::InvalidArgument { option, message } => {
                write!(f, "invalid value for {option}: {message}")
            }
            CliError::Spec { path, message } => {
                write!(f, "invalid robot spec {}: {message}", path.display())
            }
            CliError::Unreachable(message) => write!(f, "unreachable target: {message}"),
            CliError::Simulation { scenario, message } => {
                write!(f, "simulation of '{scenario}' failed: {message}")
            }
            CliError::ChecksFailed(names) => write!(
                f,
                "the check of {} scenario(s) failed: {}",
                names.len(),
                names.join(", ")
            ),
            CliError::Model(message) => write!(f, "{message}"),
            CliError::Plot(message) => write!(f, "plot: {message}"),
            CliError::Io { path, source } => write!(f, "{}: {source}", path.display()),
        }
    }
}

impl std::error::Error for CliError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CliError::Io { source, .. } => Some(source),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn user_mistakes_and_failures_have_distinct_exit_codes() {
        let unknown = CliError::UnknownName {
            kind: "robot",
            name: "r2d2".into(),
            valid: vec!["rpr".into(), "puma560".into()],
        };
        assert_eq!(unknown.exit_code(), EXIT_USAGE);
        assert_eq!(
            unknown.to_string(),
            "unknown robot 'r2d2'; valid robots are: rpr, puma560"
        );
        let io = CliError::io(
            Path::new("/nonexistent/x"),
            std::io::Error::from(std::io::ErrorKind::NotFound),
        );
        assert_eq!(io.exit_code(), EXIT_FAILURE);
        assert!(io.to_string().starts_with("/nonexistent/x: "));
    }
}

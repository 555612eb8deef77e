//! Runs the `symdyn` binary cargo built for these tests.

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The outcome of one run: exit status and both streams as text.
pub struct Run {
    /// Exit status code (`None` if killed by a signal).
    pub code: Option<i32>,
    /// Standard output.
    pub stdout: String,
    /// Standard error.
    pub stderr: String,
}

impl Run {
    /// Asserts success and returns stdout.
    pub fn ok(&self) -> &str {
        assert_eq!(
            self.code,
            Some(0),
            "expected success; stderr:\n{}",
            self.stderr
        );
        &self.stdout
    }

    /// Asserts that the run failed as a user mistake (status 2) without a
    /// panic or backtrace, and returns stderr.
    pub fn user_error(&self) -> &str {
        assert_eq!(
            self.code,
            Some(2),
            "expected exit status 2; stdout:\n{}\nstderr:\n{}",
            self.stdout,
            self.stderr
        );
        self.no_panic();
        &self.stderr
    }

    /// Asserts that stderr shows no panic or backtrace.
    pub fn no_panic(&self) {
        for sign in ["panicked", "RUST_BACKTRACE", "stack backtrace"] {
            assert!(
                !self.stderr.contains(sign),
                "panic on stderr:\n{}",
                self.stderr
            );
        }
    }
}

/// Runs `symdyn ARGS` in `dir`.
pub fn symdyn_in(dir: &Path, args: &[&str]) -> Run {
    let Output {
        status,
        stdout,
        stderr,
    } = Command::new(env!("CARGO_BIN_EXE_symdyn"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the symdyn binary runs");
    Run {
        code: status.code(),
        stdout: String::from_utf8_lossy(&stdout).into_owned(),
        stderr: String::from_utf8_lossy(&stderr).into_owned(),
    }
}

/// Runs `symdyn ARGS` in the crate directory.
pub fn symdyn(args: &[&str]) -> Run {
    symdyn_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

/// A fresh, empty scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("symdyn-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch directory");
    dir
}

/// The workspace's robot spec file `name`.toml.
pub fn robot_file(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../robots")
        .join(format!("{name}.toml"))
        .display()
        .to_string()
}

/// The quantity `name` of `symdyn eval --json`'s output.
pub fn eval_quantity(eval: &serde_json::Value, name: &str) -> serde_json::Value {
    eval["quantities"]
        .as_array()
        .expect("quantities")
        .iter()
        .find(|q| q["name"] == name)
        .unwrap_or_else(|| panic!("no {name}"))
        .clone()
}

/// The entries of an eval quantity under `key` (`"numeric"` or `"symbolic"`).
pub fn eval_entries(quantity: &serde_json::Value, key: &str) -> Vec<f64> {
    quantity[key]
        .as_array()
        .expect(key)
        .iter()
        .map(|v| v.as_f64().expect("number"))
        .collect()
}

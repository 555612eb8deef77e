//! One compile-fail test per diagnostic of `#[derive(Robot)]`: `tests/ui/*.rs`,
//! each with the expected compiler output in the `.stderr` beside it
//! (regenerate with `TRYBUILD=overwrite` and review the diff); `tests/ui-pass/*.rs`
//! compile and run.

use std::path::PathBuf;

/// Spec and URDF paths are relative to the manifest directory of the crate
/// being compiled, which for trybuild is its generated project under the
/// target directory; the files the UI tests read are copied there.
///
/// The project also gets a Cargo config that builds everything unoptimised.
/// trybuild builds its own copy of every dependency (its `--cfg trybuild`
/// changes their fingerprints), and the workspace's profile optimises the
/// derive's crates for the speed of `cargo build`. The UI cases stop at a
/// diagnostic or derive a two-joint arm, in under 10 s together, so that
/// speed buys nothing here: on a clean 2-core machine this test took 298 s
/// with the optimised build and 90 s without. Cargo reads the config from
/// the directory it runs in, and a config's profile overrides the manifest's.
fn install_ui_project() {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| manifest.join("../target"));
    let project = target.join("tests/trybuild/symdyn-macro");
    let robots = project.join("robots");
    std::fs::create_dir_all(&robots).expect("create the trybuild project directory");
    for entry in std::fs::read_dir(manifest.join("tests/ui-robots")).expect("tests/ui-robots") {
        let path = entry.expect("a directory entry").path();
        let name = path.file_name().expect("a file name");
        std::fs::copy(&path, robots.join(name)).expect("copy a UI robot");
    }
    std::fs::create_dir_all(project.join(".cargo")).expect("create the project's .cargo");
    std::fs::write(project.join(".cargo/config.toml"), UNOPTIMISED)
        .expect("write the project's Cargo config");
}

/// Every optimisation the workspace's `[profile.dev…]` sections ask for, off
/// (a package override there outranks a general one here, so each is named).
const UNOPTIMISED: &str = "\
[profile.dev.build-override]
opt-level = 0
debug = 0
[profile.dev.package.symdyn-core]
opt-level = 0
[profile.dev.package.symdyn-model]
opt-level = 0
[profile.dev.package.nalgebra]
opt-level = 0
";

#[test]
fn diagnostics() {
    install_ui_project();
    let cases = trybuild::TestCases::new();
    cases.compile_fail("tests/ui/*.rs");
    cases.pass("tests/ui-pass/*.rs");
}

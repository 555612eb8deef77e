//! One compile-fail test per diagnostic of `#[derive(Robot)]`: `tests/ui/*.rs`,
//! each with the expected compiler output in the `.stderr` beside it
//! (regenerate with `TRYBUILD=overwrite` and review the diff); `tests/ui-pass/*.rs`
//! compile and run.

use std::path::PathBuf;

/// Spec and URDF paths are relative to the manifest directory of the crate
/// being compiled, which for trybuild is its generated project under the
/// target directory; the files the UI tests read are copied there.
fn install_ui_robots() {
    let manifest = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| manifest.join("../target"));
    let project = target.join("tests/trybuild/symdyn-macro/robots");
    std::fs::create_dir_all(&project).expect("create the trybuild project directory");
    for entry in std::fs::read_dir(manifest.join("tests/ui-robots")).expect("tests/ui-robots") {
        let path = entry.expect("a directory entry").path();
        let name = path.file_name().expect("a file name");
        std::fs::copy(&path, project.join(name)).expect("copy a UI robot");
    }
}

#[test]
fn diagnostics() {
    install_ui_robots();
    let cases = trybuild::TestCases::new();
    cases.compile_fail("tests/ui/*.rs");
    cases.pass("tests/ui-pass/*.rs");
}

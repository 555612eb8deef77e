//! Command-line parsing: help, versions and malformed arguments.

mod common;

use common::symdyn;

#[test]
fn help_lists_every_subcommand() {
    let run = symdyn(&["--help"]);
    let out = run.ok();
    for sub in ["report", "simulate", "list", "generate", "eval"] {
        assert!(out.contains(sub), "help lacks '{sub}':\n{out}");
    }
}

#[test]
fn an_unknown_subcommand_is_a_usage_error() {
    let run = symdyn(&["frobnicate"]);
    let err = run.user_error();
    assert!(err.contains("frobnicate"), "{err}");
}

#[test]
fn a_malformed_number_names_the_option_and_the_entry() {
    let run = symdyn(&["eval", "rpr", "--q", "0.1,zero,0.2"]);
    let err = run.user_error();
    assert!(err.contains("--q"), "{err}");
    assert!(err.contains("entry 2") && err.contains("zero"), "{err}");
}

#[test]
fn a_non_finite_number_is_rejected() {
    let run = symdyn(&["simulate", "pd_gravity", "--duration", "inf"]);
    let err = run.user_error();
    assert!(
        err.contains("--duration") && err.contains("not finite"),
        "{err}"
    );
}

//! Which derivative functions are emitted staged: a large arm's (the
//! seeded general 6-DoF arm: its straight-line `∂τ` is over 5000
//! operations) computes the recursion's per-joint vectors and calls
//! `symdyn::rnea_derivatives::assemble`; a smaller one's (the Puma 560,
//! about 2100) stays straight-line. Their values are checked against the
//! numeric model and finite differences in `generated/tests/robots`.

use symdyn_codegen::{Options, generate_source};
use symdyn_model::Spec;

fn spec(stem: &str) -> Spec {
    let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    symdyn_model::toml_spec::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn function<'a>(source: &'a str, name: &str) -> &'a str {
    source
        .split("pub fn ")
        .find(|f| f.starts_with(&format!("{name}(")))
        .unwrap_or_else(|| panic!("no {name}"))
}

#[test]
fn a_large_arms_derivatives_are_staged_and_a_small_ones_are_not() {
    let general = generate_source(&spec("general6"), &Options::new("General6")).unwrap();
    let puma = generate_source(&spec("puma560"), &Options::new("Puma560")).unwrap();
    for (name, run_time) in [
        (
            "inverse_dynamics_derivatives",
            "::symdyn::rnea_derivatives::assemble(&stage)",
        ),
        (
            "forward_dynamics_derivatives",
            "::symdyn::rnea_derivatives::forward_dynamics_derivatives(",
        ),
    ] {
        assert!(
            function(&general, name).contains(run_time),
            "general6 {name} is not staged"
        );
        assert!(
            !function(&puma, name).contains("rnea_derivatives"),
            "puma560 {name} is staged"
        );
    }
    // general6 has no drives: ∂τ/∂q̇ gets no friction term, so `dqd` is not `mut`.
    assert!(!function(&general, "inverse_dynamics_derivatives").contains("mut dqd"));
}

/// The same arm with drives: the staged ∂τ adds each viscous coefficient
/// to ∂τ/∂q̇'s diagonal (none where it is zero), the staged ∂q̈ hands the
/// run time every armature and viscous coefficient and `τ` less the
/// friction.
#[test]
fn a_staged_arm_with_drives_passes_them_to_the_run_time() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../generated/tests/robots/general6_drives.toml"
    );
    let text = std::fs::read_to_string(path).expect(path);
    let spec = symdyn_model::toml_spec::from_str(&text).expect(path);
    let source = generate_source(&spec, &Options::new("General6Drives")).unwrap();
    let tau = function(&source, "inverse_dynamics_derivatives");
    assert!(tau.contains("let (dq, mut dqd)"), "{tau}");
    assert!(tau.contains("dqd[(0, 0)] += 1.3;"), "{tau}");
    assert!(
        !tau.contains("dqd[(2, 2)]"),
        "joint 3 has no viscous friction:\n{tau}"
    );
    let qdd = function(&source, "forward_dynamics_derivatives");
    assert!(
        qdd.contains("let tau = &(tau - Self::friction(qd));"),
        "{qdd}"
    );
    assert!(
        qdd.contains("&[0.21, 0.18, 0.11, 0.05, 0.0, 0.02]"),
        "{qdd}"
    );
    assert!(qdd.contains("&[1.3, 0.9, 0.0, 0.4, 0.25, 0.1]"), "{qdd}");
}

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
    for name in [
        "inverse_dynamics_derivatives",
        "forward_dynamics_derivatives",
    ] {
        assert!(
            function(&general, name).contains("::symdyn::rnea_derivatives::assemble(&stage)"),
            "general6 {name} is not staged"
        );
        assert!(
            !function(&puma, name).contains("rnea_derivatives"),
            "puma560 {name} is staged"
        );
    }
    // The Puma's drives have viscous friction: its staged form would add it
    // to ∂τ/∂q̇'s diagonal; general6 has none, so `dqd` is not `mut`.
    assert!(!function(&general, "inverse_dynamics_derivatives").contains("mut dqd"));
    // The staged ∂q̈ multiplies by B⁻¹ at run time.
    assert!(
        function(&general, "forward_dynamics_derivatives")
            .contains("(-(bi * dq), -(bi * dqd), bi)")
    );
}

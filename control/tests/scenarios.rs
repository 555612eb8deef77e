//! Every scenario of the study, run and checked: each test asserts the
//! physical claim of one report figure (the tolerances live in the
//! scenario's check and are computed from its set-up, including the
//! sampling period, so the claims hold at any sensible rate).
//!
//! The tests run the scenarios at 250 Hz with one RK4 step per period, an
//! eighth of the work of the study's 1 kHz with two, to keep the debug
//! test suite short (the fastest closed-loop mode, the force loop at
//! 36 rad/s, still has ω T = 0.14); the CLI runs them at 1 kHz for the
//! report.

use std::time::Instant;
use symdyn_control::scenarios::{self, Sampling};

const TEST_SAMPLING: Sampling = Sampling {
    control_period: 4e-3,
    steps_per_sample: 1,
};

fn run_and_check(name: &str) {
    let s = scenarios::find(name).unwrap_or_else(|| panic!("no scenario {name}"));
    let start = Instant::now();
    let log = s
        .run_with(&TEST_SAMPLING)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    println!("{name}: ran in {:.2} s", start.elapsed().as_secs_f64());
    let result = s.check(&log);
    println!("{name}: {}\n{result}", s.claim());
    assert!(result.passed(), "{name}: {}\n{result}", s.claim());
}

macro_rules! scenario_tests {
    ($($test:ident => $name:literal),* $(,)?) => {
        $(#[test] fn $test() { run_and_check($name); })*

        #[test]
        fn every_scenario_has_a_test() {
            let tested = [$($name),*];
            for s in scenarios::all() {
                assert!(tested.contains(&s.name()), "scenario {} has no test", s.name());
            }
        }
    };
}

scenario_tests! {
    joint_pd_gravity => "joint-pd-gravity",
    joint_pd_no_gravity => "joint-pd-no-gravity",
    joint_pd_constant_gravity => "joint-pd-constant-gravity",
    joint_pd_sinusoid => "joint-pd-sinusoid",
    joint_inverse_dynamics_exact => "joint-inverse-dynamics-exact",
    joint_inverse_dynamics_perturbed => "joint-inverse-dynamics-perturbed",
    joint_inverse_dynamics_wrong_link => "joint-inverse-dynamics-wrong-link",
    joint_inverse_dynamics_fast => "joint-inverse-dynamics-fast",
    adaptive_sinusoid => "adaptive-sinusoid",
    adaptive_square_wave => "adaptive-square-wave",
    adaptive_two_frequencies => "adaptive-two-frequencies",
    op_space_pd_gravity => "op-space-pd-gravity",
    op_space_pd_no_gravity => "op-space-pd-no-gravity",
    op_space_inverse_dynamics => "op-space-inverse-dynamics",
    compliance_stiff_environment => "compliance-stiff-environment",
    compliance_equal_stiffness => "compliance-equal-stiffness",
    compliance_soft_environment => "compliance-soft-environment",
    admittance => "admittance",
    force_control_pi => "force-control-pi",
    force_control_p => "force-control-p",
    parallel_force_position_pi => "parallel-force-position-pi",
    parallel_force_position_p => "parallel-force-position-p",
    lqr_impulse => "lqr-impulse",
}

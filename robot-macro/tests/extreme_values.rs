//! No finite spec makes the pipeline panic: random one- and two-joint specs
//! whose numbers span 1e-300 … 1e300 with mixed signs go through validation
//! and, when they pass, through derivation and emission
//! (`symdyn_codegen::generate`), which must return `Ok` or `Err`.

use proptest::prelude::*;
use symdyn_model::{Angle, Joint, JointKind, Link, Spec};

/// `±m · 10^e` with `e` in −300 … 300, or an ordinary value, or zero.
fn extreme() -> impl Strategy<Value = f64> {
    prop_oneof![
        (any::<bool>(), 1.0f64..10.0, -300i32..=300).prop_map(|(negative, m, e)| if negative {
            -m
        } else {
            m
        } * 10f64.powi(e)),
        -2.0f64..2.0,
        Just(0.0),
    ]
}

fn joint() -> impl Strategy<Value = Joint> {
    (
        any::<bool>(),
        prop::array::uniform4(extreme()),
        extreme(),
        prop::array::uniform3(extreme()),
        prop::array::uniform3(extreme()),
    )
        .prop_map(|(prismatic, [theta, d, a, alpha], mass, com, moments)| {
            let kind = if prismatic {
                JointKind::Prismatic
            } else {
                JointKind::Revolute
            };
            Joint::dh(
                kind,
                Angle::radians(theta),
                d,
                a,
                Angle::radians(alpha),
                Link::new(
                    mass,
                    com,
                    [moments[0], moments[1], moments[2], 0.0, 0.0, 0.0],
                ),
            )
        })
}

fn spec() -> impl Strategy<Value = Spec> {
    (
        prop::collection::vec(joint(), 1..=2),
        prop::array::uniform3(extreme()),
        any::<bool>(),
    )
        .prop_map(|(joints, gravity, allow_nonphysical)| {
            let mut spec = Spec::new("extreme");
            spec.joints = joints;
            spec.gravity = gravity;
            spec.allow_nonphysical = allow_nonphysical;
            spec
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]
    #[test]
    fn extreme_finite_specs_never_panic(spec in spec()) {
        let errors = spec.validation_errors();
        for e in &errors {
            prop_assert!(!e.to_string().trim().is_empty());
        }
        if errors.is_empty() {
            let options = symdyn_codegen::Options::new("Extreme");
            let _ = symdyn_codegen::generate(&spec, &options);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 5000, ..ProptestConfig::default() })]
    #[test]
    #[ignore = "long run: cargo test -p symdyn-macro --release --test extreme_values -- --ignored"]
    fn long_extreme_finite_specs_never_panic(spec in spec()) {
        if spec.validate().is_ok() {
            let _ = symdyn_codegen::generate(&spec, &symdyn_codegen::Options::new("Extreme"));
        }
    }
}

#[test]
fn a_huge_length_is_refused_before_it_can_overflow() {
    // `a = 1e155` in the study arm: every input finite, `a²` is not.
    let mut spec = Spec::study_rpr();
    if let symdyn_model::Geometry::Dh { a, .. } = &mut spec.joints[0].geometry {
        *a = 1e155;
    }
    spec.allow_nonphysical = true;
    let err = spec.validate().unwrap_err().to_string();
    assert!(err.contains("a² of link 1 overflows f64"), "{err}");
}

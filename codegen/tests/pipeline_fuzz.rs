//! The whole path spec → validation → derivation → emission
//! ([`symdyn_codegen::generate`]) on generated and mutated specs: no panic,
//! no hang (each case runs on its own thread with a time bound), every
//! rejection is the validator's first error (one line naming the joint or
//! link and the field), and every accepted spec becomes Rust that parses.
//!
//! Cases are cheap by construction: at most three joints, most cases
//! rejected by validation, the regressor emitted in a quarter of the
//! accepted ones. The CI run has 10 000 hostile cases and 2 000 single
//! mutations of a valid spec; the long run (`#[ignore]`d, see the README)
//! has 1 000 000:
//!
//! ```text
//! cargo test --release -p symdyn-codegen --test pipeline_fuzz -- --ignored
//! ```

use std::sync::mpsc;
use std::time::Duration;

use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};
use symdyn_codegen::{Error, Options, generate};
use symdyn_model::{
    Angle, Convention, Drive, Field, Geometry, Joint, JointKind, Limits, Link, Location, Spec,
    Transform,
};

/// A case taking longer than this is a hang (a debug build emits a 3-DoF
/// spec with its regressor in well under a second on an idle core).
const CASE_TIME_BOUND: Duration = Duration::from_secs(120);

/// Floating-point values a hostile file can hold, ordinary ones most often.
fn value() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        6 => -2.0..2.0f64,
        1 => prop::sample::select(vec![
            0.0,
            -0.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e300,
            -1e300,
            1e-300,
            5e-324,
            f64::MAX,
            f64::MIN,
            1e12,
        ]),
    ]
}

fn positive() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![4 => 0.01..5.0f64, 1 => value()]
}

fn angle() -> impl Strategy<Value = Angle> {
    prop_oneof![
        value().prop_map(Angle::radians),
        (-12i64..12, -4i64..12).prop_map(|(p, q)| Angle::pi_times(p, q)),
    ]
}

fn triple(v: impl Strategy<Value = f64> + Clone) -> impl Strategy<Value = [f64; 3]> {
    [v.clone(), v.clone(), v]
}

fn transform() -> impl Strategy<Value = Transform> {
    prop_oneof![
        3 => Just(Transform::IDENTITY),
        3 => (triple(value()), triple(value())).prop_map(|(rpy, t)| Transform::from_rpy(rpy, t)),
        1 => (triple(value()), triple(value()), triple(value()), triple(value())).prop_map(
            |(r0, r1, r2, translation)| Transform {
                rotation: [r0, r1, r2],
                translation,
            }
        ),
    ]
}

fn link() -> impl Strategy<Value = Link> {
    prop_oneof![
        3 => (positive(), triple(-0.3..0.3f64), triple(0.02..0.5f64))
            .prop_map(|(m, com, size)| Link::solid_box(m, com, size)),
        1 => (value(), triple(value()), [value(), value(), value(), value(), value(), value()])
            .prop_map(|(m, com, inertia)| Link::new(m, com, inertia)),
    ]
}

/// Names from files: empty, keywords, duplicates, punctuation, markup.
fn name() -> impl Strategy<Value = Option<String>> {
    prop_oneof![
        3 => Just(None),
        1 => prop::sample::select(vec![
            "q1", "shoulder", "", "fn", "self", "Self", "a b", "1st", "é", "<script>", "*/ x /*",
            "\"quoted\"", "line\nbreak", "q1",
        ])
        .prop_map(|s| Some(s.to_string())),
        1 => "[a-z_]{1,6}".prop_map(Some),
    ]
}

fn limits() -> impl Strategy<Value = Limits> {
    (
        prop::option::weighted(0.3, [value(), value()]),
        prop::option::weighted(0.2, value()),
        prop::option::weighted(0.2, value()),
    )
        .prop_map(|(position, velocity, effort)| Limits {
            position,
            velocity,
            effort,
        })
}

fn drive() -> impl Strategy<Value = Drive> {
    prop_oneof![
        4 => Just(Drive::default()),
        1 => (value(), value(), [value(), value()]).prop_map(|(armature, viscous, coulomb)| {
            Drive {
                armature,
                viscous,
                coulomb,
            }
        }),
    ]
}

fn geometry() -> impl Strategy<Value = Geometry> {
    prop_oneof![
        4 => (angle(), value(), value(), angle())
            .prop_map(|(theta, d, a, alpha)| Geometry::Dh { theta, d, a, alpha }),
        1 => (transform(), triple(value())).prop_map(|(origin, axis)| Geometry::Axis { origin, axis }),
    ]
}

fn joint() -> impl Strategy<Value = Joint> {
    (
        name(),
        prop::bool::ANY,
        geometry(),
        limits(),
        drive(),
        link(),
    )
        .prop_map(|(name, revolute, geometry, limits, drive, link)| Joint {
            name,
            kind: if revolute {
                JointKind::Revolute
            } else {
                JointKind::Prismatic
            },
            geometry,
            limits,
            drive,
            link,
        })
}

/// A hostile spec of 0 to 3 joints (0: rejected for its DOF), or 13 (more
/// than the maximum; the joints repeat, so this stays cheap to generate).
fn spec() -> impl Strategy<Value = Spec> {
    (
        "[a-z][a-z0-9_]{0,8}|self|fn|",
        prop::bool::ANY,
        prop_oneof![4 => Just([0.0, 0.0, -9.81]), 1 => triple(value())],
        transform(),
        transform(),
        prop_oneof![12 => prop::collection::vec(joint(), 0..=3), 1 => joint().prop_map(|j| vec![j; 13])],
        prop::bool::weighted(0.2),
    )
        .prop_map(
            |(name, modified, gravity, base, tool, joints, allow_nonphysical)| {
                let mut spec = Spec::new(name);
                spec.convention = if modified {
                    Convention::Modified
                } else {
                    Convention::Standard
                };
                spec.gravity = gravity;
                spec.base = base;
                spec.tool = tool;
                spec.joints = joints;
                spec.allow_nonphysical = allow_nonphysical;
                spec
            },
        )
}

/// What one case did.
#[derive(Debug)]
enum Outcome {
    /// Emitted code that parses as a Rust file.
    Emitted,
    /// Rejected by validation with this message.
    Invalid(String),
    /// Rejected as undefined (a division by an exact zero).
    Undefined,
    /// Rejected: a constant folded from finite numbers overflowed f64.
    Overflow(String),
}

/// Runs the pipeline on `spec` on a thread of its own (the expression graph
/// is per thread) and waits at most [`CASE_TIME_BOUND`].
fn run_pipeline(spec: &Spec, regressor: bool) -> Result<Outcome, String> {
    let (send, receive) = mpsc::channel();
    let case = spec.clone();
    let worker = std::thread::Builder::new()
        .stack_size(16 << 20)
        .spawn(move || {
            let mut options = Options::new("Fuzzed").with_struct();
            options.regressor = regressor;
            let outcome = match generate(&case, &options) {
                Ok(tokens) => match syn::parse2::<syn::File>(tokens) {
                    Ok(_) => Ok(Outcome::Emitted),
                    Err(e) => Err(format!("the emitted code does not parse: {e}")),
                },
                Err(Error::Invalid(message)) => Ok(Outcome::Invalid(message)),
                Err(Error::Undefined { .. }) => Ok(Outcome::Undefined),
                Err(e @ Error::NonFinite { .. }) => Ok(Outcome::Overflow(e.to_string())),
                Err(Error::TypeName(n)) => Err(format!("the fixed type name was refused: {n}")),
            };
            let _ = send.send(outcome);
        })
        .expect("spawn a case thread");
    match receive.recv_timeout(CASE_TIME_BOUND) {
        Ok(outcome) => {
            worker.join().ok();
            outcome
        }
        Err(mpsc::RecvTimeoutError::Timeout) => {
            Err(format!("no result within {CASE_TIME_BOUND:?}: a hang"))
        }
        // The sender was dropped without sending: the thread panicked.
        Err(mpsc::RecvTimeoutError::Disconnected) => {
            let panic = worker.join().err().map(|p| {
                p.downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default()
            });
            Err(format!("panicked: {}", panic.unwrap_or_default()))
        }
    }
}

/// The property: no panic or hang; a rejection is the validator's own first
/// error, on one line, naming where; an accepted spec validates.
fn check(spec: &Spec, regressor: bool) -> Result<Outcome, TestCaseError> {
    let outcome = run_pipeline(spec, regressor).map_err(TestCaseError::fail)?;
    let validation = spec.validate();
    match (&outcome, &validation) {
        (Outcome::Invalid(message), Err(first)) => {
            prop_assert!(
                message.contains(&first.to_string()),
                "the rejection '{message}' is not the validator's first error '{first}'"
            );
            prop_assert!(
                !message.contains('\n') || spec.joints.iter().any(has_newline_name),
                "a multi-line rejection: {message}"
            );
            let place = match first.location() {
                Location::Robot => "robot".to_string(),
                Location::Base => "base".to_string(),
                Location::Tool => "tool".to_string(),
                Location::Joint(i) => format!(" {} ", i + 1),
            };
            prop_assert!(
                message.contains(&place) && message.contains(first.field().key()),
                "the rejection '{message}' does not say where ({place}, {})",
                first.field().key()
            );
        }
        (Outcome::Invalid(message), Ok(())) => {
            prop_assert!(false, "rejected a valid spec: {message}");
        }
        (Outcome::Emitted | Outcome::Undefined | Outcome::Overflow(_), Err(e)) => {
            prop_assert!(false, "accepted a spec the validator rejects: {e}");
        }
        (Outcome::Overflow(message), Ok(())) => {
            // Finite numbers whose products overflow (a DH length of
            // f64::MAX panicked in the emitter before this was an error).
            prop_assert!(
                message.contains("overflows f64") && !message.contains('\n'),
                "{message}"
            );
        }
        (Outcome::Emitted | Outcome::Undefined, Ok(())) => {}
    }
    Ok(outcome)
}

fn has_newline_name(j: &Joint) -> bool {
    j.name.as_deref().is_some_and(|n| n.contains('\n'))
}

/// Runs `cases` hostile specs; returns (emitted, rejected) counts. The
/// runner gets a thread with a 64 MB stack: proptest's shrinking of these
/// nested strategies overflowed the 2 MB of a test thread.
fn hostile(cases: u32) -> (usize, usize) {
    std::thread::Builder::new()
        .stack_size(64 << 20)
        .spawn(move || hostile_on_this_thread(cases))
        .expect("spawn the runner")
        .join()
        .unwrap_or_else(|e| std::panic::resume_unwind(e))
}

fn hostile_on_this_thread(cases: u32) -> (usize, usize) {
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    let counts = std::cell::Cell::new((0, 0));
    runner
        .run(
            &(spec(), prop::bool::weighted(0.25)),
            |(spec, regressor)| {
                let (emitted, rejected) = counts.get();
                match check(&spec, regressor)? {
                    Outcome::Emitted | Outcome::Undefined => counts.set((emitted + 1, rejected)),
                    Outcome::Invalid(_) | Outcome::Overflow(_) => {
                        counts.set((emitted, rejected + 1))
                    }
                }
                Ok(())
            },
        )
        .unwrap_or_else(|e| panic!("{e}"));
    counts.get()
}

#[test]
fn hostile_specs_are_emitted_or_rejected_clearly() {
    let (emitted, rejected) = hostile(10_000);
    // Both paths are exercised, not only the cheap one.
    assert!(emitted >= 100, "only {emitted} specs reached emission");
    assert!(rejected >= 1000, "only {rejected} specs were rejected");
}

/// One mutation of a valid spec: which field it breaks and the expected
/// location of the error.
#[derive(Clone, Debug)]
enum Mutation {
    Mass(usize, f64),
    Com(usize, usize, f64),
    Inertia(usize, f64),
    Length(usize, f64),
    Gravity(usize, f64),
    BaseTranslation(usize, f64),
    ToolRotation(usize, f64),
}

fn bad_value() -> impl Strategy<Value = f64> {
    prop::sample::select(vec![f64::NAN, f64::INFINITY, f64::NEG_INFINITY])
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (
            0..3usize,
            prop::sample::select(vec![f64::NAN, f64::INFINITY, -1.0, 0.0])
        )
            .prop_map(|(j, v)| Mutation::Mass(j, v)),
        (0..3usize, 0..3usize, bad_value()).prop_map(|(j, k, v)| Mutation::Com(j, k, v)),
        (
            0..3usize,
            prop::sample::select(vec![f64::NAN, -1.0, f64::INFINITY])
        )
            .prop_map(|(j, v)| Mutation::Inertia(j, v)),
        (0..3usize, bad_value()).prop_map(|(j, v)| Mutation::Length(j, v)),
        (0..3usize, bad_value()).prop_map(|(k, v)| Mutation::Gravity(k, v)),
        (0..3usize, bad_value()).prop_map(|(k, v)| Mutation::BaseTranslation(k, v)),
        (0..3usize, bad_value()).prop_map(|(k, v)| Mutation::ToolRotation(k, v)),
    ]
}

impl Mutation {
    /// Applies the mutation; returns where the error must be and its field.
    fn apply(&self, spec: &mut Spec) -> (Location, Field) {
        match *self {
            Mutation::Mass(j, v) => {
                spec.joints[j].link.mass = v;
                (Location::Joint(j), Field::Mass)
            }
            Mutation::Com(j, k, v) => {
                spec.joints[j].link.com[k] = v;
                (Location::Joint(j), Field::Com)
            }
            Mutation::Inertia(j, v) => {
                spec.joints[j].link.inertia[1][1] = v;
                (Location::Joint(j), Field::Inertia)
            }
            Mutation::Length(j, v) => {
                if let Geometry::Dh { a, .. } = &mut spec.joints[j].geometry {
                    *a = v;
                }
                (Location::Joint(j), Field::A)
            }
            Mutation::Gravity(k, v) => {
                spec.gravity[k] = v;
                (Location::Robot, Field::Gravity)
            }
            Mutation::BaseTranslation(k, v) => {
                spec.base.translation[k] = v;
                (Location::Base, Field::Translation)
            }
            Mutation::ToolRotation(k, v) => {
                spec.tool.rotation[k][k] = v;
                (Location::Tool, Field::Rotation)
            }
        }
    }
}

#[test]
fn a_single_mutation_of_a_valid_spec_is_rejected_naming_it() {
    let mut runner = TestRunner::new(Config {
        cases: 2_000,
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&mutation(), |m| {
            let mut spec = Spec::study_rpr();
            let (location, field) = m.apply(&mut spec);
            match check(&spec, false)? {
                Outcome::Invalid(message) => {
                    let first = spec.validate().expect_err("rejected");
                    prop_assert_eq!(first.location(), location, "{:?}: {}", m, message);
                    prop_assert_eq!(first.field(), field, "{:?}: {}", m, message);
                }
                other => prop_assert!(false, "{m:?} was not rejected: {other:?}"),
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
}

/// Found by this suite (issue 15): a DH length of `f64::MAX` passed
/// validation, and its square overflowed to an infinite constant for which
/// the emitter had no literal, so `generate` panicked inside proc-macro2.
/// Now the validator bounds the products of lengths and masses (naming the
/// field) and the emitter refuses a non-finite constant as a backstop.
#[test]
fn regression_a_huge_length_is_an_error_not_a_panic() {
    for a in [f64::MAX, 1e200, 1e160] {
        let mut spec = Spec::new("a");
        spec.joints = vec![Joint::dh(
            JointKind::Revolute,
            Angle::ZERO,
            0.0,
            a,
            Angle::ZERO,
            Link::solid_box(0.01, [0.0; 3], [0.02; 3]),
        )];
        match run_pipeline(&spec, false) {
            Ok(Outcome::Invalid(message)) => {
                assert!(message.contains("joint 1 `a`"), "{a:e}: {message}")
            }
            Ok(Outcome::Overflow(message)) => {
                assert!(message.contains("overflows f64"), "{a:e}: {message}")
            }
            other => panic!("{a:e}: {other:?}"),
        }
    }
}

#[test]
#[ignore = "long run: 1 000 000 cases; see the README"]
fn hostile_specs_long_run() {
    let (emitted, rejected) = hostile(1_000_000);
    assert!(
        emitted >= 10_000 && rejected >= 100_000,
        "{emitted} emitted, {rejected} rejected"
    );
}

//! Property tests of the attribute reader: valid derive inputs mutated at
//! token boundaries (values replaced by booleans, paths, NaN, huge numbers,
//! repeated variables, broken shapes; tokens deleted) go through parse,
//! check and validation without a panic, within a time bound, and every
//! rejection is a message. 2 000 cases in CI; the `#[ignore]`d long run
//! 200 000 (README, "Fuzzing").

use proptest::prelude::*;
use std::time::{Duration, Instant};

const SOURCES: [&str; 3] = [
    r#"#[robot(base = translate(0, 0, 0.15), gravity = [0, 0, -9.81])]
       #[dh(theta = q1, d = 0, a = 0.40, alpha = 0)]
       #[dh(theta = 0, d = 0.30 + q2, a = 0, alpha = PI/2)]
       #[dh(theta = PI/2 + q3, d = 0, a = 0.24, alpha = 0, limits = [-1, 1], viscous = 0.1)]
       #[inertial(mass = 3.5186, com = [-0.20, 0, 0], inertia = box(0.40, 0.05, 0.05))]
       #[inertial(mass = 2.16, com = [0, -0.15, 0], inertia = cylinder(0.05, 0.3, y))]
       #[inertial(mass = 2.41, com = [-0.12, 0, 0], inertia = [0.01, 0.02, 0.02, 0, 0, 0])]
       pub struct Rpr;"#,
    r#"#[robot(convention = modified, tool = translate(0, 0, 0.1) * rot_z(-PI/4), skip(regressor), name = "two")]
       #[dh(theta = q1, d = 0.3, a = 0, alpha = 0, armature = 0.5, coulomb = [0.2, -0.3])]
       #[dh(theta = 0, d = q2, a = 0.1, alpha = -PI/2, velocity = 1, effort = 2)]
       #[inertial(mass = 1, com = [0, 0, 0.1], inertia = sphere(0.1))]
       #[inertial(mass = 2, com = [0, 0, 0], inertia = rod(0.3, z))]
       struct Two;"#,
    r#"#[robot(urdf = "tests/ui-robots/gripper.urdf", base_link = "base", tip_link = "arm", lock(finger = 0.01))]
       struct Gripper;"#,
];

const SNIPPETS: [&str; 24] = [
    "true",
    "f64::NAN",
    "f64::INFINITY",
    "1e400",
    "-1e300",
    "1e-300",
    "q1",
    "q1 + q1",
    "PI/0",
    "box(-1, 0, 0)",
    "sphere()",
    "[1, 2]",
    "\"s\"",
    "lock(x = 1)",
    "=",
    ",",
    "",
    "0",
    "spec = \"tests/ui-robots/broken.toml\"",
    "urdf = \"tests/ui-robots/twice.urdf\"",
    "rot_x(q1)",
    "std::f64::consts::PI",
    "-q2",
    "2 * q3",
];

/// Replaces the `at`-th token-boundary piece of `source` with a snippet.
fn mutate(source: &str, edits: &[(usize, usize)]) -> String {
    let mut text = source.to_string();
    for &(at, snippet) in edits {
        let cuts: Vec<usize> = text
            .char_indices()
            .filter(|(_, c)| matches!(c, ',' | '=' | '(' | ')' | '[' | ']' | ' '))
            .map(|(k, _)| k)
            .collect();
        if cuts.len() < 2 {
            break;
        }
        let i = at % (cuts.len() - 1);
        let (start, end) = (cuts[i] + 1, cuts[i + 1]);
        text = format!("{}{}{}", &text[..start], SNIPPETS[snippet], &text[end..]);
    }
    text
}

fn outcome(text: &str) {
    // What does not parse as Rust never reaches the derive.
    let Ok(input) = syn::parse_str::<syn::DeriveInput>(text) else {
        return;
    };
    let start = Instant::now();
    let messages: Vec<String> = match crate::parse::parse(&input) {
        Err(e) => e.into_iter().map(|e| e.to_string()).collect(),
        Ok(parsed) => match crate::check::check(&parsed) {
            Err(failed) => failed.error.into_iter().map(|e| e.to_string()).collect(),
            Ok(checked) => checked
                .spec
                .validation_errors()
                .iter()
                .map(ToString::to_string)
                .collect(),
        },
    };
    for m in messages {
        assert!(!m.trim().is_empty(), "an empty error for {text}");
    }
    let took = start.elapsed();
    assert!(took < Duration::from_secs(2), "{took:?} for {text}");
}

fn edits() -> impl Strategy<Value = Vec<(usize, usize)>> {
    prop::collection::vec((any::<usize>(), 0..SNIPPETS.len()), 1..4)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]
    #[test]
    fn mutated_attributes_never_panic(source in 0..SOURCES.len(), edits in edits()) {
        outcome(&mutate(SOURCES[source], &edits));
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200_000, ..ProptestConfig::default() })]
    #[test]
    #[ignore = "long run: cargo test -p symdyn-macro --release --lib fuzz -- --ignored"]
    fn long_mutated_attributes_never_panic(source in 0..SOURCES.len(), edits in edits()) {
        outcome(&mutate(SOURCES[source], &edits));
    }
}

#[test]
fn the_unmutated_sources_are_valid_robots() {
    for source in SOURCES {
        let input = syn::parse_str::<syn::DeriveInput>(source).unwrap();
        let checked = crate::check::check(&crate::parse::parse(&input).unwrap())
            .unwrap_or_else(|f| panic!("{}", f.error));
        assert_eq!(checked.spec.validate(), Ok(()), "{source}");
    }
}

//! The generated source of the study's arm is checked in
//! (`tests/snapshots/rpr.rs`), so any change to the emitted code shows up
//! in review. After an intended change, regenerate it with
//! `UPDATE_SNAPSHOTS=1 cargo test -p symdyn-codegen --test snapshot` and
//! read the diff.

use symdyn_codegen::{Options, generate_source};
use symdyn_model::Spec;

#[test]
fn the_study_arm_source_matches_its_snapshot() {
    let source =
        generate_source(&Spec::study_rpr(), &Options::new("Rpr")).expect("the study arm generates");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/snapshots/rpr.rs");
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(path, &source).expect("write the snapshot");
        return;
    }
    let expected = std::fs::read_to_string(path)
        .expect("tests/snapshots/rpr.rs (run with UPDATE_SNAPSHOTS=1 to create it)");
    if source != expected {
        let first = source
            .lines()
            .zip(expected.lines())
            .position(|(a, b)| a != b);
        panic!(
            "the generated source of the study arm changed (first differing line: {:?}); \
             if intended, rerun with UPDATE_SNAPSHOTS=1 and review the diff",
            first.map(|l| l + 1)
        );
    }
}

#[test]
fn generation_is_deterministic() {
    let spec = Spec::study_rpr();
    let a = generate_source(&spec, &Options::new("Rpr")).unwrap();
    let b = generate_source(&spec, &Options::new("Rpr")).unwrap();
    assert_eq!(a, b);
}

#[test]
fn the_generated_code_has_the_promised_shape() {
    let source = generate_source(&Spec::study_rpr(), &Options::new("Rpr").with_struct()).unwrap();
    assert!(source.contains("pub struct Rpr;"));
    // Within a function, the sine and cosine of one angle are one `sin_cos` call.
    for function in source.split("pub fn ").skip(1) {
        for k in 1..=3 {
            let (s, c) = (format!("math::sin(q{k})"), format!("math::cos(q{k})"));
            assert!(
                !(function.contains(&s) && function.contains(&c)),
                "{function}"
            );
        }
    }
    // The mass matrix is mirrored: the column arrays repeat the upper triangle's locals.
    let mass = source
        .split("pub fn ")
        .find(|f| f.starts_with("mass_matrix("))
        .unwrap();
    assert_eq!(
        mass.matches("b23").count(),
        3,
        "b23 defined once and read for (2, 3) and (3, 2):\n{mass}"
    );
    assert_eq!(
        source.matches("#[inline]").count(),
        source.matches("pub fn ").count()
    );
    // Absolute paths only.
    for line in source.lines().filter(|l| l.contains("nalgebra")) {
        assert!(line.contains("::symdyn::nalgebra"), "{line}");
    }
    assert!(source.contains("#[automatically_derived]"));
    assert!(!source.contains("unsafe"));
}

/// Constants that are sums and products of the spec's short decimals print
/// as those decimals: the spec's numbers enter the engine as exact
/// rationals, so `0.15 + 0.30` is `0.45`, not the float sum
/// `0.44999999999999996`.
#[test]
fn sums_of_spec_decimals_print_as_short_decimals() {
    let source = generate_source(&Spec::study_rpr(), &Options::new("Rpr")).unwrap();
    // The prismatic column's height: base d_b = 0.15 plus the joint's offset 0.30.
    assert!(source.contains("q2 + 0.45;"), "{source}");
    // The gravity load on the prismatic joint: (m₂ + m₃)·g = 4.57 · 9.81 = 44.8317.
    assert!(source.contains("44.8317 "), "{source}");
    for long in ["0.4499999", "0.4500000", "44.8316999", "44.8317000"] {
        assert!(!source.contains(long), "{long} in the generated source");
    }
}

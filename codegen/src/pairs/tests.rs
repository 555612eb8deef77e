use std::collections::BTreeMap;

use super::*;
use crate::eval::run;

fn var(s: &str) -> Code {
    Code::Var(s.to_owned())
}

fn num(x: f64) -> Code {
    Code::Num(x)
}

fn value(name: &str, code: Code) -> Let {
    Let::Value(name.to_owned(), code)
}

/// `k·x + l·y`.
fn combination(k: f64, x: &str, l: f64, y: &str) -> Code {
    Code::Sum(vec![
        (false, Code::Product(vec![num(k), var(x)])),
        (false, Code::Product(vec![num(l), var(y)])),
    ])
}

/// The body of these statements whose outputs are these locals.
fn body_of(lets: Vec<Let>, outputs: &[&str]) -> Body {
    Body {
        lets,
        outputs: outputs.iter().map(|o| var(o)).collect(),
    }
}

fn pairs_of(body: &Body) -> Vec<&Let> {
    body.lets
        .iter()
        .filter(|l| matches!(l, Let::Pair { .. }))
        .collect()
}

#[test]
fn two_rows_of_a_rotation_become_one_pair_with_splat_operands() {
    let body = body_of(
        vec![
            value("t1", combination(0.3, "s1", 0.7, "c1")),
            value("t2", combination(-0.2, "s1", 0.9, "c1")),
        ],
        &["t1", "t2"],
    );
    let paired = pair(&body, 0);
    let [Let::Pair { value, names, .. }] = pairs_of(&paired)[..] else {
        panic!("one pair: {paired:?}")
    };
    assert_eq!(names, &["t1".to_owned(), "t2".to_owned()]);
    assert_eq!(
        *value,
        Lanes::Sum(vec![
            (
                false,
                Lanes::Product(vec![
                    Lanes::Constants(0.3, -0.2),
                    Lanes::Splat("s1".to_owned())
                ])
            ),
            (
                false,
                Lanes::Product(vec![
                    Lanes::Constants(0.7, 0.9),
                    Lanes::Splat("c1".to_owned())
                ])
            ),
        ])
    );
    assert_eq!(paired.op_count(), body.op_count());
}

#[test]
fn a_subtracted_constant_term_shares_the_shape_of_an_added_one() {
    let minus = Code::Sum(vec![
        (false, Code::Product(vec![num(0.3), var("a")])),
        (true, Code::Product(vec![num(0.7), var("b")])),
    ]);
    let body = body_of(
        vec![
            value("t1", minus),
            value("t2", combination(0.2, "a", 0.9, "b")),
        ],
        &["t1", "t2"],
    );
    assert_eq!(pairs_of(&pair(&body, 0)).len(), 1);
}

#[test]
fn a_short_body_stays_scalar() {
    let body = body_of(
        vec![
            value("t1", combination(0.3, "s1", 0.7, "c1")),
            value("t2", combination(-0.2, "s1", 0.9, "c1")),
        ],
        &["t1", "t2"],
    );
    assert_eq!(paired(&body), body);
}

#[test]
fn no_pair_when_it_would_pack_two_locals_or_the_splats_cost_what_it_saves() {
    // Two locals to pack.
    let body = body_of(
        vec![
            value("t1", combination(0.3, "a", 0.7, "b")),
            value("t2", combination(0.2, "c", 0.9, "d")),
        ],
        &["t1", "t2"],
    );
    assert!(pairs_of(&pair(&body, 0)).is_empty());
    // One multiplication each, one splat: nothing to gain.
    let body = body_of(
        vec![
            value("t1", Code::Product(vec![num(2.0), var("a")])),
            value("t2", Code::Product(vec![num(3.0), var("a")])),
        ],
        &["t1", "t2"],
    );
    assert!(pairs_of(&pair(&body, 0)).is_empty());
}

#[test]
fn a_statement_reading_its_candidate_is_not_paired_with_it() {
    let body = body_of(
        vec![
            value("t1", combination(0.3, "a", 0.7, "b")),
            value("t2", combination(0.2, "t1", 0.9, "b")),
        ],
        &["t2"],
    );
    assert!(pairs_of(&pair(&body, 0)).is_empty());
}

#[test]
fn a_pair_reading_an_earlier_pairs_lanes_in_order_reads_its_vector() {
    let body = body_of(
        vec![
            value("t1", combination(0.3, "a", 0.7, "b")),
            value("t2", combination(0.2, "a", 0.9, "b")),
            value(
                "t3",
                Code::Sum(vec![
                    (false, Code::Product(vec![num(2.0), var("t1")])),
                    (false, num(1.0)),
                ]),
            ),
            value(
                "t4",
                Code::Sum(vec![
                    (false, Code::Product(vec![num(3.0), var("t2")])),
                    (false, num(-1.0)),
                ]),
            ),
        ],
        &["t3", "t4"],
    );
    let paired = pair(&body, 0);
    let pairs = pairs_of(&paired);
    let [
        Let::Pair {
            vector: Some(p),
            names: first,
            ..
        },
        Let::Pair { value, .. },
    ] = pairs[..]
    else {
        panic!("two pairs, the first read whole: {paired:?}")
    };
    // Nothing reads t1 and t2 as scalars any more.
    assert_eq!(first, &["_".to_owned(), "_".to_owned()]);
    let mut vectors = Vec::new();
    value.for_each_leaf(&mut |leaf| {
        if let Lanes::Vector(v) = leaf {
            vectors.push(v.clone());
        }
    });
    assert_eq!(vectors, vec![p.clone()]);
}

#[test]
fn the_source_text_groups_each_lane_as_the_scalar_statement_did() {
    let nested = Code::Sum(vec![
        (true, Code::Product(vec![var("a"), var("b")])),
        (
            true,
            Code::Sum(vec![
                (false, var("c")),
                (false, Code::Product(vec![num(2.0), var("d")])),
            ]),
        ),
    ]);
    let lanes = Lanes::Sum(vec![
        (
            true,
            Lanes::Product(vec![Lanes::Vector("p1".into()), Lanes::Splat("b".into())]),
        ),
        (
            true,
            Lanes::Sum(vec![
                (false, Lanes::Splat("c".into())),
                (
                    false,
                    Lanes::Product(vec![Lanes::Constants(2.0, 3.0), Lanes::Splat("d".into())]),
                ),
            ]),
        ),
    ]);
    let (mut scalar, mut vector) = (String::new(), String::new());
    nested.write(&mut scalar);
    lanes.write(&mut vector);
    assert_eq!(scalar, "- a * b - (c + 2.0 * d)");
    assert_eq!(
        vector,
        "- p1 * f64x2::splat(b) - (f64x2::splat(c) + f64x2::new([2.0, 3.0]) * f64x2::splat(d))"
    );
}

#[test]
fn a_general_arms_paired_bodies_compute_the_scalar_bodies_bit_for_bit() {
    let spec = symdyn_model::toml_spec::from_str(include_str!("../../../robots/general6.toml"))
        .expect("general6 parses");
    let inputs: BTreeMap<String, f64> = ["q", "qd", "qdd", "tau"]
        .iter()
        .enumerate()
        .flat_map(|(k, prefix)| {
            (1..=6).map(move |i| (format!("{prefix}{i}"), 0.37 * (i + 7 * k) as f64 - 1.9))
        })
        .collect();
    let mut pairs = 0;
    for function in crate::compiled(&spec).expect("general6 derives") {
        let names: Vec<String> = (0..function.outputs.len())
            .map(|k| format!("y{k}"))
            .collect();
        let mut local = crate::names::Names::with_inputs(inputs.keys().cloned());
        let body = crate::lower::lower(&function.outputs, &names, &mut local).expect("lowers");
        let paired = pair(&body, 0);
        pairs += pairs_of(&paired).len();
        let (expected, got) = (run(&body, &inputs), run(&paired, &inputs));
        for (e, g) in expected.iter().zip(&got) {
            assert_eq!(e.to_bits(), g.to_bits(), "{}: {e} vs {g}", function.name);
        }
    }
    assert!(pairs > 100, "only {pairs} pairs on a general arm");
}

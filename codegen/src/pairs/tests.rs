use std::collections::BTreeMap;

use super::*;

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

fn pairs_of(body: &Body) -> Vec<&Let> {
    body.lets
        .iter()
        .filter(|l| matches!(l, Let::Pair { .. }))
        .collect()
}

#[test]
fn two_rows_of_a_rotation_become_one_pair_with_splat_operands() {
    let body = Body {
        lets: vec![
            value("t1", combination(0.3, "s1", 0.7, "c1")),
            value("t2", combination(-0.2, "s1", 0.9, "c1")),
        ],
        outputs: vec![var("t1"), var("t2")],
    };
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
    let body = Body {
        lets: vec![
            value("t1", minus),
            value("t2", combination(0.2, "a", 0.9, "b")),
        ],
        outputs: vec![var("t1"), var("t2")],
    };
    assert_eq!(pairs_of(&pair(&body, 0)).len(), 1);
}

#[test]
fn a_short_body_stays_scalar() {
    let body = Body {
        lets: vec![
            value("t1", combination(0.3, "s1", 0.7, "c1")),
            value("t2", combination(-0.2, "s1", 0.9, "c1")),
        ],
        outputs: vec![var("t1"), var("t2")],
    };
    assert_eq!(paired(&body), body);
}

#[test]
fn no_pair_when_it_would_pack_two_locals_or_the_splats_cost_what_it_saves() {
    // Two locals to pack.
    let body = Body {
        lets: vec![
            value("t1", combination(0.3, "a", 0.7, "b")),
            value("t2", combination(0.2, "c", 0.9, "d")),
        ],
        outputs: vec![var("t1"), var("t2")],
    };
    assert!(pairs_of(&pair(&body, 0)).is_empty());
    // One multiplication each, one splat: nothing to gain.
    let body = Body {
        lets: vec![
            value("t1", Code::Product(vec![num(2.0), var("a")])),
            value("t2", Code::Product(vec![num(3.0), var("a")])),
        ],
        outputs: vec![var("t1"), var("t2")],
    };
    assert!(pairs_of(&pair(&body, 0)).is_empty());
}

#[test]
fn a_statement_reading_its_candidate_is_not_paired_with_it() {
    let body = Body {
        lets: vec![
            value("t1", combination(0.3, "a", 0.7, "b")),
            value("t2", combination(0.2, "t1", 0.9, "b")),
        ],
        outputs: vec![var("t2")],
    };
    assert!(pairs_of(&pair(&body, 0)).is_empty());
}

#[test]
fn a_pair_reading_an_earlier_pairs_lanes_in_order_reads_its_vector() {
    let body = Body {
        lets: vec![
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
        outputs: vec![var("t3"), var("t4")],
    };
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
    value.for_each_vector(&mut |v| vectors.push(v.to_owned()));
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

/// A value as the emitted text computes it: sums and products left to
/// right from their first operand, a subtracted term subtracted.
fn scalar(c: &Code, vars: &BTreeMap<String, f64>) -> f64 {
    match c {
        Code::Num(x) => *x,
        Code::Var(v) => vars[v],
        Code::Sum(ts) => {
            let first = scalar(&ts[0].1, vars);
            let start = if ts[0].0 { -first } else { first };
            ts[1..].iter().fold(start, |acc, (negated, t)| {
                let v = scalar(t, vars);
                if *negated { acc - v } else { acc + v }
            })
        }
        Code::Product(fs) => fs[1..]
            .iter()
            .fold(scalar(&fs[0], vars), |acc, f| acc * scalar(f, vars)),
        Code::Div(a, b) => scalar(a, vars) / scalar(b, vars),
        Code::Neg(a) => -scalar(a, vars),
        Code::Sqrt(a) => scalar(a, vars).sqrt(),
        Code::Sin(a) => scalar(a, vars).sin(),
        Code::Cos(a) => scalar(a, vars).cos(),
        Code::Atan2(y, x) => scalar(y, vars).atan2(scalar(x, vars)),
        Code::Abs(a) => scalar(a, vars).abs(),
        Code::Coulomb { speed, pos, neg } => match vars[speed] {
            v if v > 0.0 => *pos,
            v if v < 0.0 => *neg,
            _ => 0.0,
        },
    }
}

/// A two-lane value, each lane computed as [`scalar`] computes it.
fn vector(
    l: &Lanes,
    vars: &BTreeMap<String, f64>,
    vectors: &BTreeMap<String, [f64; 2]>,
) -> [f64; 2] {
    let lanewise =
        |a: [f64; 2], b: [f64; 2], f: fn(f64, f64) -> f64| [f(a[0], b[0]), f(a[1], b[1])];
    match l {
        Lanes::Vector(p) => vectors[p],
        Lanes::Splat(x) => [vars[x]; 2],
        Lanes::Constants(x, y) => [*x, *y],
        Lanes::Sum(ts) => {
            let first = vector(&ts[0].1, vars, vectors);
            let start = if ts[0].0 { first.map(|x| -x) } else { first };
            ts[1..].iter().fold(start, |acc, (negated, t)| {
                let v = vector(t, vars, vectors);
                if *negated {
                    lanewise(acc, v, |a, b| a - b)
                } else {
                    lanewise(acc, v, |a, b| a + b)
                }
            })
        }
        Lanes::Product(fs) => fs[1..]
            .iter()
            .fold(vector(&fs[0], vars, vectors), |acc, f| {
                lanewise(acc, vector(f, vars, vectors), |a, b| a * b)
            }),
        Lanes::Div(a, b) => lanewise(
            vector(a, vars, vectors),
            vector(b, vars, vectors),
            |a, b| a / b,
        ),
        Lanes::Neg(a) => vector(a, vars, vectors).map(|x| -x),
    }
}

/// The outputs of a body, pairs run on their lanes.
fn run(body: &Body, inputs: &BTreeMap<String, f64>) -> Vec<f64> {
    let mut vars = inputs.clone();
    let mut vectors: BTreeMap<String, [f64; 2]> = BTreeMap::new();
    for l in &body.lets {
        match l {
            Let::Value(name, c) => {
                let v = scalar(c, &vars);
                vars.insert(name.clone(), v);
            }
            Let::SinCos(s, c, a) => {
                let (sv, cv) = scalar(a, &vars).sin_cos();
                vars.insert(s.clone(), sv);
                vars.insert(c.clone(), cv);
            }
            Let::SinCosArray(lanes) => {
                for (s, c, a) in lanes {
                    let (sv, cv) = scalar(a, &vars).sin_cos();
                    vars.insert(s.clone(), sv);
                    vars.insert(c.clone(), cv);
                }
            }
            Let::Pair {
                vector: p,
                names,
                value,
                ..
            } => {
                let v = vector(value, &vars, &vectors);
                for (name, x) in names.iter().zip(v) {
                    vars.insert(name.clone(), x);
                }
                if let Some(p) = p {
                    vectors.insert(p.clone(), v);
                }
            }
        }
    }
    body.outputs.iter().map(|o| scalar(o, &vars)).collect()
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

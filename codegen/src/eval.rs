//! A body run as the emitted Rust computes it (the tests' interpreter):
//! sums and products left to right, each pair on its two lanes.

use std::collections::BTreeMap;

use crate::code::{Body, Code, Let};
use crate::pairs::Lanes;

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
        // The separate path's `a * b + c`.
        Code::MulAdd(a, b, c) => scalar(a, vars) * scalar(b, vars) + scalar(c, vars),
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
pub(crate) fn run(body: &Body, inputs: &BTreeMap<String, f64>) -> Vec<f64> {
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
            Let::SinCosArray { lanes, .. } => {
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

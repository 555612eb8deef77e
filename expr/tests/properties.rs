//! Properties on random expressions, checked against an independent `f64`
//! evaluation of the same expression tree: construction, scheduling and
//! simplification preserve values; derivatives match central finite
//! differences; equal constructions are one node.

use proptest::prelude::*;
use symdyn_expr::{Env, Expr, Schedule};

const NAMES: [&str; 3] = ["x", "y", "z"];

/// An expression tree, built only from operations that are defined and
/// well conditioned everywhere (divisions by `2 + b²`, roots of `1 + a²`).
#[derive(Clone, Debug)]
enum Ast {
    Sym(usize),
    Int(i8),
    Float(f64),
    Add(Box<Ast>, Box<Ast>),
    Sub(Box<Ast>, Box<Ast>),
    Mul(Box<Ast>, Box<Ast>),
    Neg(Box<Ast>),
    Sin(Box<Ast>),
    Cos(Box<Ast>),
    Square(Box<Ast>),
    Div(Box<Ast>, Box<Ast>),
    Sqrt(Box<Ast>),
    Atan2(Box<Ast>, Box<Ast>),
}

fn ast() -> impl Strategy<Value = Ast> {
    let leaf = prop_oneof![
        (0..3usize).prop_map(Ast::Sym),
        (-3i8..4).prop_map(Ast::Int),
        (0.1f64..2.0).prop_map(Ast::Float),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        let b = |a: Ast| Box::new(a);
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(move |(a, c)| Ast::Add(b(a), b(c))),
            (inner.clone(), inner.clone()).prop_map(move |(a, c)| Ast::Sub(b(a), b(c))),
            (inner.clone(), inner.clone()).prop_map(move |(a, c)| Ast::Mul(b(a), b(c))),
            inner.clone().prop_map(move |a| Ast::Neg(b(a))),
            inner.clone().prop_map(move |a| Ast::Sin(b(a))),
            inner.clone().prop_map(move |a| Ast::Cos(b(a))),
            inner.clone().prop_map(move |a| Ast::Square(b(a))),
            (inner.clone(), inner.clone()).prop_map(move |(a, c)| Ast::Div(b(a), b(c))),
            inner.clone().prop_map(move |a| Ast::Sqrt(b(a))),
            (inner.clone(), inner).prop_map(move |(a, c)| Ast::Atan2(b(a), b(c))),
        ]
    })
}

impl Ast {
    /// The `Expr`; `mirror` swaps the operands of every commutative operation.
    fn build(&self, mirror: bool) -> Expr {
        let two = || Expr::int(2);
        match self {
            Ast::Sym(i) => Expr::sym(NAMES[*i]),
            Ast::Int(n) => Expr::int(*n as i64),
            Ast::Float(v) => Expr::num(*v),
            Ast::Add(a, b) if mirror => b.build(mirror) + a.build(mirror),
            Ast::Add(a, b) => a.build(mirror) + b.build(mirror),
            Ast::Sub(a, b) => a.build(mirror) - b.build(mirror),
            Ast::Mul(a, b) if mirror => b.build(mirror) * a.build(mirror),
            Ast::Mul(a, b) => a.build(mirror) * b.build(mirror),
            Ast::Neg(a) => -a.build(mirror),
            Ast::Sin(a) => a.build(mirror).sin(),
            Ast::Cos(a) => a.build(mirror).cos(),
            Ast::Square(a) => a.build(mirror).powi(2),
            Ast::Div(a, b) => {
                let b = b.build(mirror);
                a.build(mirror) / (two() + b * b)
            }
            Ast::Sqrt(a) => {
                let a = a.build(mirror);
                (Expr::int(1) + a * a).sqrt()
            }
            Ast::Atan2(a, b) => {
                let b = b.build(mirror);
                a.build(mirror).atan2(two() + b * b)
            }
        }
    }

    /// The value, in plain `f64` arithmetic (the oracle).
    fn value(&self, x: &[f64; 3]) -> f64 {
        match self {
            Ast::Sym(i) => x[*i],
            Ast::Int(n) => *n as f64,
            Ast::Float(v) => *v,
            Ast::Add(a, b) => a.value(x) + b.value(x),
            Ast::Sub(a, b) => a.value(x) - b.value(x),
            Ast::Mul(a, b) => a.value(x) * b.value(x),
            Ast::Neg(a) => -a.value(x),
            Ast::Sin(a) => a.value(x).sin(),
            Ast::Cos(a) => a.value(x).cos(),
            Ast::Square(a) => a.value(x).powi(2),
            Ast::Div(a, b) => a.value(x) / (2.0 + b.value(x).powi(2)),
            Ast::Sqrt(a) => (1.0 + a.value(x).powi(2)).sqrt(),
            Ast::Atan2(a, b) => a.value(x).atan2(2.0 + b.value(x).powi(2)),
        }
    }

    /// A bound on the magnitudes met on the way (scales the tolerance of
    /// comparisons, so that cancellation is not mistaken for an error).
    fn magnitude(&self, x: &[f64; 3]) -> f64 {
        match self {
            Ast::Sym(i) => x[*i].abs(),
            Ast::Int(n) => (*n as f64).abs(),
            Ast::Float(v) => v.abs(),
            Ast::Add(a, b) | Ast::Sub(a, b) => a.magnitude(x) + b.magnitude(x),
            Ast::Mul(a, b) => a.magnitude(x) * b.magnitude(x),
            Ast::Neg(a) => a.magnitude(x),
            Ast::Sin(a) | Ast::Cos(a) => 1.0 + a.magnitude(x),
            Ast::Square(a) => a.magnitude(x).powi(2),
            Ast::Div(a, b) | Ast::Atan2(a, b) => {
                (1.0 + a.magnitude(x)) * (2.0 + b.magnitude(x).powi(2))
            }
            Ast::Sqrt(a) => 1.0 + a.magnitude(x).powi(2),
        }
    }
}

fn env(x: &[f64; 3]) -> Env {
    let mut e = Env::new();
    for (n, v) in NAMES.iter().zip(x) {
        e.set(n, *v);
    }
    e
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    [-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0]
}

fn close(a: f64, b: f64, scale: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * (1.0 + scale)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn construction_schedule_and_simplification_preserve_values(tree in ast(), x in point()) {
        let e = tree.build(false);
        let want = tree.value(&x);
        let scale = tree.magnitude(&x);
        let env = env(&x);
        let got = e.eval(&env).unwrap();
        prop_assert!(close(got, want, scale, 1e-12), "eval {got} vs {want}: {e}");
        let scheduled = Schedule::new(&[e, e.sin()]).unwrap().eval(&env).unwrap();
        prop_assert!(close(scheduled[0], want, scale, 1e-12), "schedule {} vs {want}: {e}", scheduled[0]);
        prop_assert!(close(scheduled[1], want.sin(), scale, 1e-12));
        let simplified = e.simplify().eval(&env).unwrap();
        prop_assert!(close(simplified, want, scale, 1e-12), "simplified {simplified} vs {want}: {e}");
    }

    #[test]
    fn derivatives_match_central_differences(tree in ast(), x in point(), var in 0..3usize) {
        let e = tree.build(false);
        let d = e.diff(Expr::sym(NAMES[var])).eval(&env(&x)).unwrap();
        let h = 1e-5;
        let (mut xp, mut xm) = (x, x);
        xp[var] += h;
        xm[var] -= h;
        let fd = (tree.value(&xp) - tree.value(&xm)) / (2.0 * h);
        let scale = tree.magnitude(&x).powi(2);
        prop_assert!(close(d, fd, scale, 1e-6), "d/d{} = {d} vs {fd}: {e}", NAMES[var]);
    }

    #[test]
    fn equal_constructions_are_one_node(tree in ast()) {
        let a = tree.build(false);
        prop_assert_eq!(a.id(), tree.build(false).id());
        prop_assert_eq!(a.id(), tree.build(true).id(), "commuted operands give another node: {}", a);
    }

    #[test]
    fn substitution_agrees_with_evaluation_at_the_substituted_point(tree in ast(), x in point()) {
        let e = tree.build(false);
        let (xs, ys) = (Expr::sym("x"), Expr::sym("y"));
        let moved = e.subs(&[(xs, ys * 0.5 + 1.0)]);
        let mut at = x;
        at[0] = x[1] * 0.5 + 1.0;
        let want = tree.value(&at);
        let got = moved.eval(&env(&x)).unwrap();
        prop_assert!(close(got, want, tree.magnitude(&at), 1e-12), "{got} vs {want}");
    }
}

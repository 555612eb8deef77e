//! Schedules: meaning preserved (the interpreter agrees with direct
//! evaluation) and op counts as an emitter would execute them.

use symdyn_expr::{Env, Expr, Op, OpCount, Operand, Schedule, Step};

fn counts(outputs: &[Expr]) -> OpCount {
    Schedule::new(outputs).unwrap().op_count()
}

fn env() -> Env {
    Env::new()
        .with("a", 0.3)
        .with("b", -1.7)
        .with("c", 2.9)
        .with("d", 0.45)
        .with("q", 0.8)
}

fn assert_same_values(outputs: &[Expr]) {
    let s = Schedule::new(outputs).unwrap();
    let direct = symdyn_expr::eval_many(outputs, &env()).unwrap();
    let scheduled = s.eval(&env()).unwrap();
    for (x, y) in direct.iter().zip(&scheduled) {
        assert!((x - y).abs() <= 1e-12 * x.abs().max(1.0), "{x} vs {y}");
    }
}

/// The schedule of `outputs` costs `mul` multiplications, `add` additions
/// and `div` divisions, and computes what the expressions do.
fn assert_counts_and_values(outputs: &[Expr], mul: u32, add: u32, div: u32) {
    let expected = OpCount {
        mul,
        add,
        div,
        ..OpCount::default()
    };
    assert_eq!(counts(outputs), expected);
    assert_same_values(outputs);
}

fn syms() -> (Expr, Expr, Expr, Expr) {
    (
        Expr::sym("a"),
        Expr::sym("b"),
        Expr::sym("c"),
        Expr::sym("d"),
    )
}

#[test]
fn a_shared_product_is_computed_once() {
    let (a, b, c, _) = syms();
    let outs = [a * b, a * b * c];
    assert_counts_and_values(&outs, 2, 0, 0);
}

#[test]
fn equal_coefficients_factor_out_of_a_sum() {
    let (a, b, c, _) = syms();
    let outs = [2.5 * a + 2.5 * b + c];
    assert_counts_and_values(&outs, 1, 2, 0);
    // c·(a + b) costs one multiplication, however it was built.
    let outs = [3.0 * (a - b)];
    assert_counts_and_values(&outs, 1, 1, 0);
}

#[test]
fn a_sum_built_on_a_needed_sum_reuses_it() {
    let (a, b, c, d) = syms();
    let p1 = a * c + b;
    let p2 = p1 + d;
    let p3 = p2 - 2.0 * c;
    // p1: 1 mul + 1 add, p2 = p1 + d: 1 add, p3 = p2 − 2c: 1 mul + 1 add.
    let outs = [p1, p2, p3];
    assert_counts_and_values(&outs, 2, 3, 0);
}

#[test]
fn a_scaled_sum_read_once_merges_into_its_parent() {
    let (a, b, _, _) = syms();
    // 0.34a + 0.09(a − 0.032b) = 0.43a − 0.00288b: two multiplications, one addition.
    let outs = [0.34 * a + 0.09 * (a - 0.032 * b)];
    assert_counts_and_values(&outs, 2, 1, 0);
    // Read twice, the inner sum is computed once and scaled.
    let inner = a - 0.032 * b;
    let outs = [0.34 * a + 0.09 * inner, inner];
    assert_eq!(
        counts(&outs),
        OpCount {
            mul: 3,
            add: 2,
            ..OpCount::default()
        }
    );
}

#[test]
fn negation_is_free() {
    let (a, b, c, _) = syms();
    let outs = [c - a * b, -(a * b) - c * 3.0];
    let sched = Schedule::new(&outs).unwrap();
    let n = sched.op_count();
    assert_eq!((n.mul, n.add), (2, 2));
    // a·b is shared; the second output is all negative: one explicit
    // negation at the top (not an operation `OpCount` counts).
    fn negations(o: &Operand) -> usize {
        let Operand::Op(op) = o else { return 0 };
        match &**op {
            Op::Neg(a) => 1 + negations(a),
            Op::Sum(ts) => ts.iter().map(|t| negations(&t.value)).sum(),
            Op::Product(fs) => fs.iter().map(negations).sum(),
            Op::Div(a, b) | Op::Atan2(a, b) => negations(a) + negations(b),
            Op::Sin(a) | Op::Cos(a) | Op::Sqrt(a) | Op::Abs(a) => negations(a),
        }
    }
    let in_steps: usize = sched
        .steps
        .iter()
        .map(|s| match s {
            Step::Let { op, .. } => negations(&Operand::Op(Box::new(op.clone()))),
            Step::SinCos { arg, .. } => negations(arg),
        })
        .sum();
    assert_eq!(
        in_steps + sched.outputs.iter().map(negations).sum::<usize>(),
        1
    );
    assert_same_values(&outs);
}

#[test]
fn sine_and_cosine_of_one_argument_are_one_call() {
    let q = Expr::sym("q");
    let (s, c) = q.sin_cos();
    let outs = [s, c, s * c, (q + Expr::pi() / 2.0).sin()];
    let sched = Schedule::new(&outs).unwrap();
    assert_eq!(
        sched.op_count(),
        OpCount {
            trig: 1,
            mul: 1,
            ..OpCount::default()
        }
    );
    assert!(matches!(sched.steps[0], Step::SinCos { arg: Operand::Sym(ref n), .. } if n == "q"));
    assert_same_values(&outs);
}

#[test]
fn powers_and_quotients() {
    let (a, b, c, _) = syms();
    // a² = a·a (1), a³b/c = a²·a·b / c (2 and a division): the second
    // output reads the first.
    let outs = [a.powi(2), a.powi(3) * b / c];
    let sched = Schedule::new(&outs).unwrap();
    assert_eq!(
        sched.op_count(),
        OpCount {
            mul: 3,
            div: 1,
            ..OpCount::default()
        }
    );
    assert!(matches!(&sched.outputs[1], Operand::Op(op) if matches!(**op, Op::Div(..))));
    assert_same_values(&outs);
}

#[test]
fn a_power_of_a_needed_product_reads_it() {
    let (a, b, c, _) = syms();
    // ab (1), a²b² = (ab)² (1), a²bc = (ab)·(ac)... with ac not needed: (ab)·a·c (2).
    let outs = [a * b, (a * b).powi(2), a * a * b * c];
    assert_counts_and_values(&outs, 4, 0, 0);
}

#[test]
fn exact_constants_fold_into_coefficients() {
    let (a, b, _, _) = syms();
    let (s, c) = (Expr::pi() / 4.0).sin_cos();
    // √2/2·a + √2/2·b = √2/2·(a + b): one multiplication, no square root call.
    let outs = [s * a + c * b];
    assert_counts_and_values(&outs, 1, 1, 0);
}

#[test]
fn dividing_by_an_exact_zero_is_an_error() {
    let a = Expr::sym("a");
    assert!(Schedule::new(&[a / 0.0]).is_err());
}

/// A 3-link chain of symbolic DH transforms, built from scratch.
fn chain_outputs() -> Vec<Expr> {
    symdyn_expr::reset();
    let mut t: Vec<Vec<Expr>> = (0..4)
        .map(|i| (0..4).map(|j| Expr::int((i == j) as i64)).collect())
        .collect();
    for i in 1..=3 {
        let s = |n: &str| Expr::sym(&format!("{n}{i}"));
        let (st, ct) = s("q").sin_cos();
        let (sa, ca) = (Expr::pi() / 2.0 * (i as f64)).sin_cos();
        let (a, d, o, l) = (s("a"), s("d"), Expr::int(0), Expr::int(1));
        let m = [
            [ct, -st * ca, st * sa, a * ct],
            [st, ct * ca, -ct * sa, a * st],
            [o, sa, ca, d],
            [o, o, o, l],
        ];
        t = (0..4)
            .map(|r| {
                (0..4)
                    .map(|c| (0..4).map(|k| t[r][k] * m[k][c]).sum())
                    .collect()
            })
            .collect();
    }
    t.into_iter().take(3).flatten().collect()
}

#[test]
fn the_same_construction_gives_the_same_schedule() {
    let first = Schedule::new(&chain_outputs()).unwrap();
    let text: Vec<String> = chain_outputs().iter().map(|e| e.to_string()).collect();
    let second = Schedule::new(&chain_outputs()).unwrap();
    assert_eq!(first, second);
    assert_eq!(
        text,
        chain_outputs()
            .iter()
            .map(|e| e.to_string())
            .collect::<Vec<_>>()
    );
    // Exact twists of π/2 and π leave exact zeros: no sin/cos of a constant.
    assert_eq!(first.op_count().trig, 3);
    let env = Env::new().with("q1", 0.3).with("q2", -0.4).with("q3", 1.2);
    let env = ["a1", "a2", "a3", "d1", "d2", "d3"]
        .iter()
        .fold(env, |e, n| e.with(n, 0.25));
    let direct = symdyn_expr::eval_many(&chain_outputs(), &env).unwrap();
    let scheduled = Schedule::new(&chain_outputs()).unwrap().eval(&env).unwrap();
    for (x, y) in direct.iter().zip(&scheduled) {
        assert!((x - y).abs() < 1e-14);
    }
}

/// Every place an emitter would write something it must not: a temporary
/// that only renames an operand (`let t1 = c1;`), an empty sum, a product
/// with a factor 1 or with two constants (`2.0 * 0.5 * x`).
fn unclean(sched: &Schedule) -> Vec<String> {
    fn walk(o: &Operand, bad: &mut Vec<String>) {
        let Operand::Op(op) = o else { return };
        check(op, bad);
    }
    fn check(op: &Op, bad: &mut Vec<String>) {
        match op {
            Op::Sum(ts) => {
                if ts.is_empty() {
                    bad.push("empty sum".into());
                }
                ts.iter().for_each(|t| walk(&t.value, bad));
            }
            Op::Product(fs) => {
                let constants = fs.iter().filter(|f| matches!(f, Operand::Const(_))).count();
                if constants > 1 || fs.contains(&Operand::Const(1.0)) || fs.len() < 2 {
                    bad.push(format!("product {fs:?}"));
                }
                fs.iter().for_each(|f| walk(f, bad));
            }
            Op::Div(a, b) | Op::Atan2(a, b) => {
                walk(a, bad);
                walk(b, bad);
            }
            Op::Neg(a) | Op::Sin(a) | Op::Cos(a) | Op::Sqrt(a) | Op::Abs(a) => walk(a, bad),
        }
    }
    let mut bad = Vec::new();
    for s in &sched.steps {
        match s {
            Step::Let { temp, op } => {
                if let Op::Sum(ts) = op
                    && ts.len() == 1
                    && !ts[0].negated
                {
                    bad.push(format!("t{temp} renames {:?}", ts[0].value));
                }
                check(op, &mut bad);
            }
            Step::SinCos { arg, .. } => walk(arg, &mut bad),
        }
    }
    sched.outputs.iter().for_each(|o| walk(o, &mut bad));
    bad
}

#[test]
fn schedules_have_no_renaming_temporaries_empty_sums_or_unfolded_constants() {
    let (a, b, c, d) = syms();
    let cases: Vec<Vec<Expr>> = vec![
        // A shared one-term sum `1·(a·b)` read twice, and cancellation.
        vec![a * b + c - c, (a * b + c - c) * d, a - a],
        // `−a + b` is computed as −(a − b): read twice, it is a negated
        // read of the temporary `a − b`, not a temporary of its own.
        vec![(b - a) * c, (b - a) * d, a - b],
        // `−c` (the product −1·c) read twice: each reader negates `c`
        // itself (the emitted `let t1 = c1; … −t1` of the past).
        vec![-c, -c, (-c).atan2(d)],
        // Float coefficients that meet in a reused, factored sum.
        vec![
            a * 0.45 + b * 0.45,
            (a * 0.45 + b * 0.45) * 2.0 + c * 0.9,
            (a * 0.45 + b * 0.45) * 0.5 * d,
        ],
    ];
    for outs in cases {
        let sched = Schedule::new(&outs).unwrap();
        assert_eq!(unclean(&sched), Vec::<String>::new(), "{sched:#?}");
        assert_same_values(&outs);
    }
    let sched = Schedule::new(&chain_outputs()).unwrap();
    assert_eq!(unclean(&sched), Vec::<String>::new(), "{sched:#?}");
    // A DH chain with twists that are not rational multiples of π: float
    // coefficients everywhere.
    symdyn_expr::reset();
    let q: Vec<Expr> = (1..=3).map(|i| Expr::sym(&format!("q{i}"))).collect();
    let mut x = Expr::int(1);
    let mut y = Expr::int(0);
    for (i, qi) in q.iter().enumerate() {
        let (s, c) = qi.sin_cos();
        let (sa, ca) = (0.3 * (i + 1) as f64).sin_cos();
        (x, y) = (x * c * ca - y * s * sa + 0.45, x * s * 0.25 + y * c * ca);
    }
    let sched = Schedule::new(&[x, y, x * y]).unwrap();
    assert_eq!(unclean(&sched), Vec::<String>::new(), "{sched:#?}");
}

/// `dag_cost`, codegen's quick estimate for choosing between derivations of
/// one entry, agrees with the schedule's cost on small forms, counts a
/// shared node once, and ranks a factored form below its expansion.
#[test]
fn the_dag_estimate_ranks_forms_as_their_schedules_do() {
    symdyn_expr::reset();
    let (a, b, c) = (Expr::sym("a"), Expr::sym("b"), Expr::sym("c"));
    let factored = (a + b) * c;
    let expanded = a * c + b * c;
    let cost = |e: &[Expr]| Schedule::new(e).unwrap().op_count().cost();
    assert_eq!(symdyn_expr::dag_cost(&[factored]), cost(&[factored]));
    assert_eq!(symdyn_expr::dag_cost(&[expanded]), cost(&[expanded]));
    assert!(symdyn_expr::dag_cost(&[factored]) < symdyn_expr::dag_cost(&[expanded]));
    let s = (a * 0.5 + b).sin();
    assert_eq!(
        symdyn_expr::dag_cost(&[s, s * c]),
        symdyn_expr::dag_cost(&[s]) + 1,
        "the shared sine is counted once"
    );
}

/// Sets of sums and products built on one another — what the passes
/// rewrite: shared parts, the same terms up to scale and constant, sums
/// read once — drawn by a seeded generator: every schedule computes its
/// outputs. (It found a cycle, a stack overflow, in a rule tried on
/// 2026-12-23: a sum that `factor` had just created read back its creator.)
#[test]
fn random_sets_of_related_sums_and_products_schedule_to_their_values() {
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut draw = move |n: usize| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % n as u64) as usize
    };
    for _ in 0..20_000 {
        symdyn_expr::reset();
        let (a, b, c, d) = syms();
        let mut pool = vec![a, b, c, d];
        for _ in 0..3 + draw(6) {
            let x = pool[draw(pool.len())];
            let y = pool[draw(pool.len())];
            let k = [0.5, 1.5, -2.0, 0.3, 3.0, -1.0, 1.0][draw(7)];
            pool.push(match draw(5) {
                0 => x + y,
                1 => x * y,
                2 => x * k + y,
                3 => x + k,
                _ => (x + y) * k,
            });
        }
        let n = pool.len();
        assert_same_values(&pool[n - 1 - draw(3)..]);
    }
}

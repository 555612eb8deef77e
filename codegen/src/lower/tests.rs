use super::*;
use symdyn_expr::{Env, reset};

fn body(outputs: &[Expr]) -> Body {
    let names: Vec<String> = (0..outputs.len()).map(|i| format!("y{i}")).collect();
    lower(outputs, &names, &mut Names::default()).unwrap()
}

fn show(b: &Body) -> String {
    let mut s = b.let_tokens().to_string();
    for o in &b.outputs {
        s += " => ";
        s += &o.tokens().to_string();
    }
    s
}

/// Evaluates a body the way the emitted Rust would.
fn run(b: &Body, env: &Env) -> Vec<f64> {
    let inputs: BTreeMap<String, f64> = env.iter().map(|(k, v)| (k.to_owned(), v)).collect();
    crate::eval::run(b, &inputs)
}

#[test]
fn sines_and_cosines_of_a_joint_are_one_call_at_the_top() {
    reset();
    let (q1, q2) = (Expr::sym("q1"), Expr::sym("q2"));
    let y = q2 * 2.0 + q1.cos() * q1.sin();
    let b = body(&[y]);
    let text = show(&b);
    assert!(
        text.starts_with("let (s1 , c1) = :: symdyn :: math :: sin_cos (q1) ;"),
        "{text}"
    );
    assert_eq!(b.op_count().trig, 1);
}

#[test]
fn lowering_preserves_the_value_of_every_output() {
    reset();
    let (q1, q2, qd1) = (Expr::sym("q1"), Expr::sym("q2"), Expr::sym("qd1"));
    let a = q1.cos() * 0.4 + (q1 + q2).cos() * 0.24;
    let outputs = [
        a * qd1,
        a - q2.sin() * 3.0,
        (q1 + q2).sin() / (a + 2.0),
        Expr::num(-1.5),
        q2,
    ];
    let b = body(&outputs);
    let env = Env::new().with("q1", 0.3).with("q2", -1.1).with("qd1", 2.5);
    let expected = symdyn_expr::eval_many(&outputs, &env).unwrap();
    for (got, want) in run(&b, &env).iter().zip(&expected) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}\n{}", show(&b));
    }
    assert!(
        show(&b).contains("sin_cos (q1 + q2)") || show(&b).contains("s12"),
        "{}",
        show(&b)
    );
}

#[test]
fn several_joint_angles_share_one_sin_cos_array_call() {
    reset();
    let (q1, q2, q3) = (Expr::sym("q1"), Expr::sym("q2"), Expr::sym("q3"));
    let outputs = [q3.sin() * q1.cos() + q1.sin(), q2 * q3.sin()];
    let b = body(&outputs);
    let text = show(&b);
    assert!(
        text.starts_with(
            "let ([s1 , s3] , [c1 , _]) = :: symdyn :: math :: sin_cos_array ([q1 , q3]) ;"
        ),
        "{text}"
    );
    assert_eq!(b.op_count().trig, 2);
    let env = Env::new().with("q1", 0.7).with("q2", -0.4).with("q3", 2.1);
    let expected = symdyn_expr::eval_many(&outputs, &env).unwrap();
    for (got, want) in run(&b, &env).iter().zip(&expected) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}");
    }
}

/// A general arm's angles carry DH offsets (`q1 + 0.87`) and sums of
/// joints (`q2 + q3`): they join the one call too, written in place, and
/// the angle gets no temporary of its own unless something else reads it.
#[test]
fn angles_with_offsets_and_joint_sums_join_the_one_call() {
    reset();
    let (q1, q2, q3) = (Expr::sym("q1"), Expr::sym("q2"), Expr::sym("q3"));
    let a1 = q1 + 0.87;
    let a23 = q2 + q3;
    let outputs = [
        a1.sin() * a23.cos() + a1.cos(),
        a23.sin() * q3.cos(),
        a23 * 2.0,
    ];
    let b = body(&outputs);
    let text = show(&b);
    assert!(
        text.starts_with("let ([") && text.contains("sin_cos_array ([q1 + 0.87 , q2 + q3 , q3])"),
        "{text}"
    );
    assert!(
        !text.contains("sin_cos (") && !text.contains(". sin ()"),
        "{text}"
    );
    assert!(
        !text.contains("= q1 + 0.87"),
        "an angle only trig reads is bound: {text}"
    );
    assert_eq!(b.op_count().trig, 3);
    let env = Env::new().with("q1", 0.7).with("q2", -0.4).with("q3", 2.1);
    let expected = symdyn_expr::eval_many(&outputs, &env).unwrap();
    for (got, want) in run(&b, &env).iter().zip(&expected) {
        assert!((got - want).abs() < 1e-12, "{got} vs {want}\n{text}");
    }
}

/// Offset angles are numbered in the order of their joints, not of their
/// first use: the sine of `q1 + 0.3` is `sa1` though `q2 + 0.5`'s is read
/// first.
#[test]
fn offset_angles_are_numbered_by_joint() {
    reset();
    let (q1, q2) = (Expr::sym("q1"), Expr::sym("q2"));
    let (a1, a2) = (q1 + 0.3, q2 + 0.5);
    let outputs = [a2.sin() * 3.0, a2.cos() * a1.sin() + a1.cos()];
    let text = show(&body(&outputs));
    assert!(
        text.starts_with(
            "let ([sa1 , sa2] , [ca1 , ca2]) = :: symdyn :: math :: sin_cos_array ([q1 + 0.3 , q2 + 0.5]) ;"
        ),
        "{text}"
    );
    assert!(text.contains("3.0 * sa2"), "{text}");
}

#[test]
fn constants_and_inputs_are_not_bound() {
    reset();
    let q = Expr::sym("q1");
    let out = body(&[Expr::num(0.0), q, Expr::num(-1.5)]);
    assert!(out.lets.is_empty(), "{}", show(&out));
    assert_eq!(out.outputs[1], Code::Var("q1".into()));
    assert_eq!(run(&out, &Env::new().with("q1", 2.0)), vec![0.0, 2.0, -1.5]);
}

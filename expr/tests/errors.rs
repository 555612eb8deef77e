//! Bad input is an error value naming what is wrong, never a panic or NaN.

use symdyn_expr::{Env, EvalError, Expr, Schedule};

#[test]
fn a_missing_symbol_is_named() {
    let (x, y) = (Expr::sym("x"), Expr::sym("y"));
    let e = x * y + 1.0;
    let env = Env::new().with("x", 2.0);
    assert_eq!(e.eval(&env), Err(EvalError::MissingSymbol("y".into())));
    assert_eq!(
        Schedule::new(&[e]).unwrap().eval(&env),
        Err(EvalError::MissingSymbol("y".into()))
    );
    assert_eq!(
        EvalError::MissingSymbol("y".into()).to_string(),
        "no value given for symbol `y`"
    );
}

#[test]
fn an_unknown_symbol_name_is_an_error() {
    let _q1 = Expr::sym("q1");
    assert!(Expr::existing_sym("q1").is_ok());
    assert_eq!(
        Expr::existing_sym("q_one"),
        Err(EvalError::UnknownSymbol("q_one".into()))
    );
    let env = Env::new().with("q1", 0.1).with("qd_1", 0.2);
    assert_eq!(
        env.check_known(),
        Err(EvalError::UnknownSymbol("qd_1".into()))
    );
}

#[test]
fn division_by_an_exact_zero_is_an_error_everywhere() {
    let x = Expr::sym("x");
    let e = x / (x - x) + 1.0;
    assert!(e.is_undefined());
    assert_eq!(
        e.eval(&Env::new().with("x", 1.0)),
        Err(EvalError::DivisionByZero)
    );
    assert_eq!(Schedule::new(&[e]), Err(EvalError::DivisionByZero));
    assert_eq!(Expr::rational(1, 0).as_f64(), None);
    // A denominator that only evaluates to zero is caught at evaluation.
    let f = Expr::int(1) / x;
    assert_eq!(
        f.eval(&Env::new().with("x", 0.0)),
        Err(EvalError::DivisionByZero)
    );
    assert_eq!(
        Schedule::new(&[f])
            .unwrap()
            .eval(&Env::new().with("x", 0.0)),
        Err(EvalError::DivisionByZero)
    );
}

#[test]
fn domain_errors_and_non_finite_inputs() {
    let x = Expr::sym("x");
    assert!(matches!(
        x.sqrt().eval(&Env::new().with("x", -1.0)),
        Err(EvalError::Domain(_))
    ));
    assert!(Expr::int(-4).sqrt().is_undefined());
    assert!(matches!(
        x.eval(&Env::new().with("x", f64::NAN)),
        Err(EvalError::Domain(_))
    ));
    assert!(Expr::num(f64::INFINITY).is_undefined());
}

#[test]
fn calculus_on_a_non_symbol_is_an_error() {
    let x = Expr::sym("x");
    assert_eq!(
        x.try_diff(x * 2.0),
        Err(EvalError::NotASymbol("2*x".into()))
    );
    assert_eq!(
        x.try_subs(&[(x + 1.0, x)]),
        Err(EvalError::NotASymbol("x + 1".into()))
    );
}

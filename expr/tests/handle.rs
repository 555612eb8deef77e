//! `Expr` as a scalar: operators with `f64` on both sides, nalgebra matrix
//! products, hash-consing through the public handle.

use nalgebra::{Matrix3, SMatrix};
use num_traits::{One, Zero};
use symdyn_expr::{Env, Expr};

#[test]
fn operators_with_f64_on_both_sides_fold() {
    let x = Expr::sym("x");
    assert_eq!(2.0 * x, x * 2.0);
    assert_eq!(x + 0.0, x);
    assert_eq!(1.0 * x, x);
    assert_eq!(0.0 * x, Expr::zero());
    assert_eq!(x - x, Expr::zero());
    assert_eq!(x / x, Expr::one());
    assert_eq!(-(-x), x);
    assert_eq!(3.0 - x, -(x - 3.0));
    let mut y = x;
    y += 1.0;
    y *= 2.0;
    y -= x;
    y /= 2.0;
    // (2(x + 1) − x)/2 = x/2 + 1 (a scaled sum stays one term: equal in
    // value, not in form, until simplified)
    assert_eq!(y.eval(&Env::new().with("x", 3.0)), Ok(2.5));
    assert_eq!((x + 1.0) * 2.0 / 2.0, x + 1.0);
    assert_eq!((x + 1.0) * 2.0 - 2.0 * (x + 1.0), Expr::zero());
}

#[test]
fn nalgebra_products_of_rotations_with_exact_twists() {
    let q = Expr::sym("q1");
    let (s, c) = q.sin_cos();
    let (sa, ca) = Expr::num(std::f64::consts::FRAC_PI_2).sin_cos();
    let rz = Matrix3::new(
        c,
        -s,
        Expr::zero(),
        s,
        c,
        Expr::zero(),
        Expr::zero(),
        Expr::zero(),
        Expr::one(),
    );
    let rx = Matrix3::new(
        Expr::one(),
        Expr::zero(),
        Expr::zero(),
        Expr::zero(),
        ca,
        -sa,
        Expr::zero(),
        sa,
        ca,
    );
    let r = rz * rx;
    // A twist of π/2 leaves exact zeros, no numeric noise.
    assert!(r[(2, 0)].is_zero() && r[(2, 1)].is_one() && r[(2, 2)].is_zero());
    assert_eq!(r[(0, 2)], s);
    let rtr = r.transpose() * r;
    let env = Env::new().with("q1", 0.7);
    for i in 0..3 {
        for j in 0..3 {
            let v = rtr[(i, j)].eval(&env).unwrap();
            assert!((v - if i == j { 1.0 } else { 0.0 }).abs() < 1e-15);
        }
    }
    let m: SMatrix<Expr, 4, 4> = SMatrix::identity();
    assert_eq!(m * m, m);
}

#[test]
fn hash_consing_makes_equal_constructions_one_node() {
    let (a, b) = (Expr::sym("a"), Expr::sym("b"));
    let e1 = (a + b) * (a - b).sin() + 3.0 * a * b;
    let e2 = b * a * 3.0 + (-b + a).sin() * (b + a);
    assert_eq!(e1.id(), e2.id());
    assert_eq!(format!("{e1}"), format!("{e2}"));
}

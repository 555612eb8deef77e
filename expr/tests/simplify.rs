//! Simplification reaches the textbook form of a planar two-link arm's
//! inertia matrix (Siciliano et al., eq. 7.82), derived here from the link
//! Jacobians with the engine's own differentiation.

use symdyn_expr::{Env, Expr, latex};

struct Arm {
    q: [Expr; 2],
    m: [Expr; 2],
    l1: Expr,
    lc: [Expr; 2],
    inertia: [Expr; 2],
}

fn arm() -> Arm {
    let s = Expr::sym;
    Arm {
        q: [s("q1"), s("q2")],
        m: [s("m1"), s("m2")],
        l1: s("a1"),
        lc: [s("lc1"), s("lc2")],
        inertia: [s("I1"), s("I2")],
    }
}

/// B = Σ mᵢ Jₚᵢᵀ Jₚᵢ + Σ Iᵢ Jₒᵢᵀ Jₒᵢ with Jₚᵢ = ∂pᵢ/∂q of the centres of mass.
fn mass_matrix(a: &Arm) -> [[Expr; 2]; 2] {
    let [q1, q2] = a.q;
    let q12 = q1 + q2;
    let p1 = [a.lc[0] * q1.cos(), a.lc[0] * q1.sin()];
    let p2 = [
        a.l1 * q1.cos() + a.lc[1] * q12.cos(),
        a.l1 * q1.sin() + a.lc[1] * q12.sin(),
    ];
    // Angular Jacobians of a planar arm: link 1 turns with q1, link 2 with q1 + q2.
    let jo = [[Expr::int(1), Expr::int(0)], [Expr::int(1), Expr::int(1)]];
    let mut b = [[Expr::int(0); 2]; 2];
    for (i, row) in b.iter_mut().enumerate() {
        for (j, bij) in row.iter_mut().enumerate() {
            let mut e = Expr::int(0);
            for (k, p) in [p1, p2].iter().enumerate() {
                let jp = |c: usize, x: Expr| p[c].diff(x);
                e += a.m[k] * (jp(0, a.q[i]) * jp(0, a.q[j]) + jp(1, a.q[i]) * jp(1, a.q[j]));
                e += a.inertia[k] * jo[k][i] * jo[k][j];
            }
            *bij = e;
        }
    }
    b
}

#[test]
fn planar_arm_inertia_matrix_simplifies_to_the_textbook_form() {
    let a = arm();
    let b = mass_matrix(&a);
    let [m1, m2] = a.m;
    let [lc1, lc2] = a.lc;
    let [i1, i2] = a.inertia;
    let (l1, c2) = (a.l1, a.q[1].cos());
    let b11 = i1 + m1 * lc1 * lc1 + i2 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2);
    let b12 = i2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
    let b22 = i2 + m2 * lc2 * lc2;
    for (got, textbook) in [
        (b[0][0], b11),
        (b[0][1], b12),
        (b[1][0], b12),
        (b[1][1], b22),
    ] {
        assert_eq!(
            got.simplify(),
            textbook.simplify(),
            "{} vs {}",
            got.simplify(),
            textbook
        );
    }
    // The raw derivative form is longer than the simplified one.
    assert!(b[0][0].to_string().len() > b[0][0].simplify().to_string().len());
    let env = Env::new()
        .with("q1", 0.4)
        .with("q2", -1.1)
        .with("m1", 2.0)
        .with("m2", 1.5)
        .with("a1", 0.7)
        .with("lc1", 0.3)
        .with("lc2", 0.25)
        .with("I1", 0.1)
        .with("I2", 0.05);
    let v = b[0][0].eval(&env).unwrap();
    assert!((v - b[0][0].simplify().eval(&env).unwrap()).abs() < 1e-12 * v.abs());
}

#[test]
fn numeric_parameters_print_a_few_terms_per_entry() {
    let a = arm();
    let env_params = [
        (a.m[0], 2.0),
        (a.m[1], 1.5),
        (a.l1, 0.7),
        (a.lc[0], 0.3),
        (a.lc[1], 0.25),
        (a.inertia[0], 0.1),
        (a.inertia[1], 0.05),
    ];
    let subs: Vec<(Expr, Expr)> = env_params.iter().map(|&(s, v)| (s, Expr::num(v))).collect();
    let b11 = mass_matrix(&a)[0][0].subs(&subs).simplify();
    // I1 + I2 + m1 lc1² + m2 (a1² + lc2²) = 1.15875, 2 m2 a1 lc2 = 0.525.
    let expected = 0.525 * a.q[1].cos() + 1.15875;
    let env = Env::new().with("q2", 0.9);
    assert!((b11.eval(&env).unwrap() - expected.eval(&env).unwrap()).abs() < 1e-12);
    assert_eq!(b11.to_string().matches(['+', '-']).count(), 1, "{b11}");
    assert!(latex(b11).contains("\\cos{\\left(q_{2} \\right)}"));
}

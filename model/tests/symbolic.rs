//! The `Expr` run evaluated equals the `f64` run, output by output, and the
//! symbolic RNE of the Puma 560 meets its op-count budget.

mod common;

use common::{random_vector, rng};
use nalgebra::{DMatrix, SMatrix, SVector};
use std::path::PathBuf;
use symdyn_expr::{Env, Expr, Schedule, eval_many};
use symdyn_model::euler::{EulerKind, analytic_jacobian};
use symdyn_model::symbolic::{Derivation, derive};
use symdyn_model::{NumericModel, RegressorModel, RobotModel, Spec, toml_spec};

fn robot(stem: &str) -> Spec {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("../robots/{stem}.toml"));
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn env<const N: usize>(
    d: &Derivation,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
    qdd: &SVector<f64, N>,
) -> Env {
    let mut env = Env::new();
    for i in 0..N {
        env.set(&d.q[i].symbol_name().unwrap(), q[i]);
        env.set(&d.qd[i].symbol_name().unwrap(), qd[i]);
        env.set(&d.qdd[i].symbol_name().unwrap(), qdd[i]);
    }
    for (p, v) in d.parameters.iter().zip(&d.parameter_values) {
        env.set(&p.symbol_name().unwrap(), *v);
    }
    env
}

fn assert_matches(what: &str, exprs: &[Expr], expected: &[f64], env: &Env) {
    let values = eval_many(exprs, env).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert_eq!(values.len(), expected.len());
    for (k, (a, b)) in values.iter().zip(expected).enumerate() {
        assert!(
            (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
            "{what}[{k}]: symbolic {a} vs numeric {b}"
        );
    }
}

fn flat(m: &DMatrix<Expr>) -> Vec<Expr> {
    m.iter().copied().collect()
}

fn check<const N: usize, const P: usize>(spec: &Spec, seed: u64)
where
    NumericModel<N>: RegressorModel<N, P>,
{
    symdyn_expr::reset();
    let d = derive(spec).unwrap();
    let model = NumericModel::<N>::new(spec).unwrap();
    let mut rng = rng(seed);
    for _ in 0..3 {
        let q: SVector<f64, N> = random_vector(&mut rng, 1.2);
        let qd: SVector<f64, N> = random_vector(&mut rng, 2.0);
        let qdd: SVector<f64, N> = random_vector(&mut rng, 2.0);
        let env = env(&d, &q, &qd, &qdd);
        let t = model.fkine(&q);
        assert_matches(
            "end effector",
            &d.end_effector.iter().copied().collect::<Vec<_>>(),
            t.as_slice(),
            &env,
        );
        for (i, frame) in d.frames.iter().enumerate() {
            assert_matches(
                "frame",
                &frame.iter().copied().collect::<Vec<_>>(),
                model.frame_poses(&q)[i].as_slice(),
                &env,
            );
        }
        let j = model.jacobian(&q);
        assert_matches("J", &flat(&d.jacobian), j.as_slice(), &env);
        assert_matches(
            "J̇",
            &flat(&d.jacobian_dot),
            model.jacobian_dot(&q, &qd).as_slice(),
            &env,
        );
        let r = t.fixed_view::<3, 3>(0, 0).into_owned();
        for (kind, exprs) in [
            (EulerKind::Zyz, &d.analytic_jacobian_zyz),
            (EulerKind::Rpy, &d.analytic_jacobian_rpy),
        ] {
            if let Ok(ja) = analytic_jacobian::<N>(kind, &r, &j) {
                assert_matches("J_A", &flat(exprs), ja.as_slice(), &env);
            }
        }
        let b = model.mass_matrix(&q);
        assert_matches("B", &flat(&d.mass_matrix), b.as_slice(), &env);
        let h = 1e-6;
        let b_dot: SMatrix<f64, N, N> =
            (model.mass_matrix(&(q + qd * h)) - model.mass_matrix(&(q - qd * h))) / (2.0 * h);
        let bd = eval_many(&flat(&d.mass_matrix_dot), &env).unwrap();
        for (a, e) in bd.iter().zip(b_dot.iter()) {
            assert!(
                (a - e).abs() < 1e-6 * (1.0 + e.abs()),
                "Ḃ: {a} vs finite differences {e}"
            );
        }
        assert_matches(
            "C",
            &flat(&d.coriolis),
            model.coriolis(&q, &qd).as_slice(),
            &env,
        );
        assert_matches(
            "g",
            d.gravity.as_slice(),
            model.gravity(&q).as_slice(),
            &env,
        );
        assert_matches(
            "τ",
            d.tau.as_slice(),
            model.rne(&q, &qd, &qdd).as_slice(),
            &env,
        );
        assert_matches(
            "T",
            &[d.kinetic_energy],
            &[model.kinetic_energy(&q, &qd)],
            &env,
        );
        assert_matches(
            "U",
            &[d.potential_energy],
            &[model.potential_energy(&q)],
            &env,
        );
        assert_matches(
            "Y",
            &flat(&d.regressor),
            model.regressor(&q, &qd, &qdd).as_slice(),
            &env,
        );
    }
    assert_matches(
        "π",
        &d.parameters,
        model.parameters().as_slice(),
        &env(
            &d,
            &SVector::<f64, N>::zeros(),
            &SVector::zeros(),
            &SVector::zeros(),
        ),
    );
}

#[test]
fn study_arm() {
    check::<3, 30>(&Spec::study_rpr(), 11);
}

#[test]
fn puma560() {
    check::<6, 60>(&robot("puma560"), 12);
}

#[test]
fn panda_modified_dh() {
    check::<7, 70>(&robot("panda"), 13);
}

#[test]
fn stanford_prismatic() {
    check::<6, 60>(&robot("stanford"), 14);
}

#[test]
fn urdf_style_general_axes() {
    check::<4, 40>(&common::urdf_style(), 15);
}

/// The budget: 250 mul + 200 add (227 + 171 at this commit: the
/// link-frame RNE with `W = [ω̇]× + [ω]×²` shared by the link offset and the
/// centre of mass, and the centroidal link wrench).
#[test]
fn puma560_tau_op_count() {
    symdyn_expr::reset();
    let d = derive(&robot("puma560_nodrive")).unwrap();
    let count = Schedule::new(d.tau.as_slice()).unwrap().op_count();
    println!("Puma 560 τ: {count:?}");
    assert!(count.mul <= 250 && count.add <= 200, "{count:?}");
}

#[test]
fn exact_constants_fold() {
    symdyn_expr::reset();
    let d = derive(&Spec::study_rpr()).unwrap();
    // Joint 1 of the study's arm is vertical and never feels gravity.
    assert!(d.gravity[0].is_zero(), "g1 = {}", d.gravity[0]);
    // The base link turns about z only: B's first row couples nothing.
    assert!(d.mass_matrix[(0, 1)].is_zero() && d.mass_matrix[(0, 2)].is_zero());
    assert!(d.jacobian[(5, 1)].is_zero() && d.jacobian[(3, 0)].is_zero());
}

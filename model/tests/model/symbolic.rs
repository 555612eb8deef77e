//! The `Expr` run evaluated equals the `f64` run, output by output, and the
//! symbolic RNE of the Puma 560 meets its op-count budget.

use crate::common;

use common::{random_vector, rng};
use nalgebra::{DMatrix, SMatrix, SVector};
use std::path::PathBuf;
use symdyn_expr::{Env, Expr, Schedule, eval_many};
use symdyn_model::symbolic::{Derivation, JointSpaceLinks, derive};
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
        for (algorithm, pose) in &d.end_effector_forms {
            assert_matches(
                &format!("end effector ({algorithm})"),
                &flat(pose),
                t.as_slice(),
                &env,
            );
        }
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
        for (algorithm, jd) in &d.jacobian_dot {
            assert_matches(
                &format!("J̇ ({algorithm})"),
                &flat(jd),
                model.jacobian_dot(&q, &qd).as_slice(),
                &env,
            );
        }
        let b = model.mass_matrix(&q);
        for (algorithm, form) in &d.mass_matrix {
            assert_matches(&format!("B ({algorithm})"), &flat(form), b.as_slice(), &env);
        }
        let h = 1e-6;
        let b_dot: SMatrix<f64, N, N> =
            (model.mass_matrix(&(q + qd * h)) - model.mass_matrix(&(q - qd * h))) / (2.0 * h);
        for (algorithm, form) in &d.mass_matrix_dot {
            let bd = eval_many(&flat(form), &env).unwrap();
            for (a, e) in bd.iter().zip(b_dot.iter()) {
                assert!(
                    (a - e).abs() < 1e-6 * (1.0 + e.abs()),
                    "Ḃ ({algorithm}): {a} vs finite differences {e}"
                );
            }
        }
        let c = model.coriolis(&q, &qd);
        for (algorithm, form) in &d.coriolis {
            assert_matches(&format!("C ({algorithm})"), &flat(form), c.as_slice(), &env);
        }
        assert_matches(
            "C q̇",
            d.coriolis_torque.as_slice(),
            (c * qd).as_slice(),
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
        for (algorithm, t) in &d.kinetic_energy {
            assert_matches(
                &format!("T ({algorithm})"),
                &[*t],
                &[model.kinetic_energy(&q, &qd)],
                &env,
            );
        }
        // FD∘ID = identity, B⁻¹ against the numeric B, ∂τ by central differences.
        let mut env = env;
        let u = model.inverse_dynamics(&q, &qd, &qdd) - model.friction(&qd);
        for i in 0..N {
            env.set(&d.tau_in[i].symbol_name().unwrap(), u[i]);
        }
        assert_matches(
            "FD(ID)",
            d.forward_dynamics.as_slice(),
            qdd.as_slice(),
            &env,
        );
        let inverse = b.try_inverse().unwrap();
        assert_matches(
            "B⁻¹",
            &flat(&d.mass_matrix_inverse),
            inverse.as_slice(),
            &env,
        );
        // Every derivation of ∂τ against central differences.
        for (algorithm, [dq, dqd]) in &d.tau_derivatives {
            let (dq, dqd) = (
                eval_many(&flat(dq), &env).unwrap(),
                eval_many(&flat(dqd), &env).unwrap(),
            );
            for k in 0..N {
                let step = SVector::<f64, N>::from_fn(|i, _| if i == k { h } else { 0.0 });
                let by_q = (model.inverse_dynamics(&(q + step), &qd, &qdd)
                    - model.inverse_dynamics(&(q - step), &qd, &qdd))
                    / (2.0 * h);
                let by_qd = (model.inverse_dynamics(&q, &(qd + step), &qdd)
                    - model.inverse_dynamics(&q, &(qd - step), &qdd))
                    / (2.0 * h);
                for i in 0..N {
                    for (what, a, e) in [
                        ("∂τ/∂q", dq[k * N + i], by_q[i]),
                        ("∂τ/∂q̇", dqd[k * N + i], by_qd[i]),
                    ] {
                        assert!(
                            (a - e).abs() < 1e-6 * (1.0 + e.abs()),
                            "{what}[{i},{k}] ({algorithm:?}): {a} vs {e}"
                        );
                    }
                }
            }
        }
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

/// The issue's budget: 250 mul + 200 add (221 + 170 at this commit: the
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
    let b = symdyn_model::symbolic::primary(&d.mass_matrix);
    assert!(b[(0, 1)].is_zero() && b[(0, 2)].is_zero());
    assert!(d.jacobian[(5, 1)].is_zero() && d.jacobian[(3, 0)].is_zero());
}

/// Solid boxes off their links' axes on joints whose axes are parallel or
/// perpendicular (as the README's synthetic family): the physical links'
/// inertias about their centres of mass are diagonal in the link axes,
/// and the grouping would fill them in, so the joint-space quantities come
/// from the physical links here (from the grouped ones on the general
/// arm); every output still equals the `f64` run.
#[test]
fn box_links_on_aligned_axes_keep_the_physical_links() {
    let spec = toml_spec::from_str(
        r#"
        name = "boxes"
        convention = "standard"
        gravity = [0.0, 0.0, -9.81]

        [[joint]]
        name = "q1"
        type = "revolute"
        theta = 0.0
        d = 0.35
        a = 0.05
        alpha = "pi/2"
        mass = 4.0
        com = [0.03, -0.15, 0.02]
        box = [0.1, 0.35, 0.1]

        [[joint]]
        name = "q2"
        type = "revolute"
        theta = 0.0
        d = 0.0
        a = 0.42
        alpha = 0.0
        mass = 3.0
        com = [-0.21, 0.04, -0.03]
        box = [0.42, 0.08, 0.08]

        [[joint]]
        name = "q3"
        type = "revolute"
        theta = 0.0
        d = 0.0
        a = 0.31
        alpha = "-pi/2"
        mass = 2.0
        com = [-0.15, -0.02, 0.05]
        box = [0.31, 0.06, 0.06]

        [[joint]]
        name = "q4"
        type = "prismatic"
        theta = 0.0
        d = 0.1
        a = 0.0
        alpha = 0.0
        mass = 1.0
        com = [0.02, 0.01, -0.05]
        box = [0.05, 0.05, 0.1]
        "#,
    )
    .unwrap();
    symdyn_expr::reset();
    assert_eq!(
        derive(&spec).unwrap().joint_space_links,
        JointSpaceLinks::Physical
    );
    symdyn_expr::reset();
    assert_eq!(
        derive(&robot("general6")).unwrap().joint_space_links,
        JointSpaceLinks::Grouped
    );
    check::<4, 40>(&spec, 16);
}

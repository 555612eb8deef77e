//! Inverse kinematics (closed form for the study's arm, damped least squares
//! for any robot) and the operational-space model (ERRATA items 1 and 7).

use crate::common;

use common::{max_abs, random_vector, rng};
use nalgebra::{Matrix3, SVector, Vector3, Vector6};
use std::f64::consts::PI;
use symdyn_model::euler::{self, EulerKind};
use symdyn_model::ik::{IkOptions, RprLengths, rpr_closed_form, solve_dls};
use symdyn_model::op_space::{euler_rate_dot, pose_operational_space, position_operational_space};
use symdyn_model::{Drive, Geometry, ModelError, NumericModel, RobotModel, Spec};

fn position<const N: usize>(model: &NumericModel<N>, q: &SVector<f64, N>) -> Vector3<f64> {
    model.fkine(q).fixed_view::<3, 1>(0, 3).into_owned()
}

#[test]
fn study_arm_closed_form_has_both_solutions() {
    let spec = Spec::study_rpr();
    let model = NumericModel::<3>::new(&spec).unwrap();
    let lengths = RprLengths::from_spec(&spec).unwrap();
    let q = SVector::<f64, 3>::new(PI / 6.0, -0.15, -PI / 3.0);
    let p = position(&model, &q);
    let solutions = rpr_closed_form(&lengths, &p).unwrap();
    assert_eq!(solutions.len(), 2, "{solutions:?}");
    assert!(
        solutions.iter().any(|s| (s - q).abs().max() < 1e-12),
        "{solutions:?}"
    );
    for s in &solutions {
        assert!((position(&model, s) - p).norm() < 1e-12);
    }
    // The second solution is π − q3 with its own q2.
    let other = solutions
        .iter()
        .find(|s| (*s - q).abs().max() > 1e-6)
        .unwrap();
    assert!((other[2] - (PI + PI / 3.0 - 2.0 * PI)).abs() < 1e-12 && (other[1] - q[1]).abs() > 0.1);
    let mut rng = rng(5);
    for _ in 0..20 {
        let q = random_vector::<3>(&mut rng, 3.0);
        for s in rpr_closed_form(&lengths, &position(&model, &q)).unwrap() {
            assert!((position(&model, &s) - position(&model, &q)).norm() < 1e-12);
        }
    }
}

#[test]
fn study_arm_unreachable_targets() {
    let lengths = RprLengths::from_spec(&Spec::study_rpr()).unwrap();
    for p in [
        Vector3::new(0.7, 0.0, 0.3),
        Vector3::new(0.05, 0.05, 0.3),
        Vector3::zeros(),
    ] {
        match rpr_closed_form(&lengths, &p) {
            Err(ModelError::Unreachable(m)) => assert!(m.contains("[0.1600, 0.6400]"), "{m}"),
            other => panic!("{p:?}: {other:?}"),
        }
    }
    // A far target is named in a few digits, not Debug's 301 of 1e300.
    match rpr_closed_form(&lengths, &Vector3::new(1e300, 0.0, 0.0)) {
        Err(ModelError::Unreachable(m)) => {
            assert!(m.contains("(1.0000e300, 0.0000e0, 0.0000e0) m"), "{m}");
            assert!(m.len() < 200, "{m}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        rpr_closed_form(&lengths, &Vector3::new(f64::NAN, 0.0, 0.0)),
        Err(ModelError::InvalidInput(_))
    ));
    let mut puma = common::puma_like();
    puma.joints.truncate(3);
    assert!(
        RprLengths::from_spec(&puma)
            .unwrap_err()
            .to_string()
            .contains("not the study's R-P-R arm")
    );
}

#[test]
fn negative_radius_branch_when_d3_is_long() {
    // d1 + ρ ≤ d3: the branch q1 + π exists, four solutions.
    let mut spec = Spec::study_rpr();
    for (i, a) in [(0usize, 0.1), (2, 0.5)] {
        if let Geometry::Dh {
            a: ref mut length, ..
        } = spec.joints[i].geometry
        {
            *length = a;
        }
    }
    spec.joints[0].link.com = [-0.05, 0.0, 0.0];
    let model = NumericModel::<3>::new(&spec).unwrap();
    let lengths = RprLengths::from_spec(&spec).unwrap();
    let p = position(&model, &SVector::<f64, 3>::new(0.4, 0.1, 0.3));
    let solutions = rpr_closed_form(&lengths, &p).unwrap();
    assert_eq!(solutions.len(), 4, "{solutions:?}");
    for s in &solutions {
        assert!((position(&model, s) - p).norm() < 1e-12);
    }
}

#[test]
fn damped_least_squares() {
    let model = NumericModel::<6>::new(&common::puma_like()).unwrap();
    let mut rng = rng(6);
    for _ in 0..5 {
        let q = random_vector::<6>(&mut rng, 1.0);
        let target = model.fkine(&q);
        let start = q + random_vector::<6>(&mut rng, 0.3);
        let solution = solve_dls(&model, &target, &start, &IkOptions::default()).unwrap();
        assert!(max_abs(&(model.fkine(&solution) - target)) < 1e-9);
    }
    let mut far = model.fkine(&SVector::zeros());
    far[(0, 3)] = 5.0;
    let err = solve_dls(&model, &far, &SVector::zeros(), &IkOptions::default()).unwrap_err();
    assert!(
        matches!(
            err,
            ModelError::Unreachable(_) | ModelError::NotConverged { .. }
        ),
        "{err}"
    );
    let few = IkOptions {
        max_iterations: 2,
        ..IkOptions::default()
    };
    let target = model.fkine(&SVector::from_element(0.5));
    let err = solve_dls(&model, &target, &SVector::zeros(), &few).unwrap_err();
    assert!(
        err.to_string().contains("did not converge in 2 iterations"),
        "{err}"
    );
    // Position only, on the 3-DoF arm.
    let rpr = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let q = SVector::<f64, 3>::new(0.3, 0.1, -0.4);
    let options = IkOptions {
        orientation: false,
        ..IkOptions::default()
    };
    let s = solve_dls(
        &rpr,
        &rpr.fkine(&q),
        &SVector::<f64, 3>::new(0.1, 0.0, -0.2),
        &options,
    )
    .unwrap();
    assert!((position(&rpr, &s) - position(&rpr, &q)).norm() < 1e-9);
}

fn euler_angles_at(model: &NumericModel<6>, kind: EulerKind, q: &SVector<f64, 6>) -> Vector6<f64> {
    let t = model.fkine(q);
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into_owned();
    let phi = euler::angles(kind, &r).unwrap();
    Vector6::new(t[(0, 3)], t[(1, 3)], t[(2, 3)], phi.x, phi.y, phi.z)
}

#[test]
fn operational_space_dynamics_reproduce_the_task_acceleration() {
    // Command γ = B_A a + C_A ẋ + g_A through τ = J_Aᵀ γ: the arm's task
    // acceleration, by finite differences of the pose along q(t), must be a
    // (ERRATA item 7's sign decides it).
    let mut spec = common::puma_like();
    for j in &mut spec.joints {
        j.drive = Drive::default();
    }
    let model = NumericModel::<6>::new(&spec).unwrap();
    let mut rng = rng(8);
    for kind in [EulerKind::Zyz, EulerKind::Rpy] {
        let mut tested = 0;
        for _ in 0..40 {
            if tested == 4 {
                break;
            }
            let mut q = random_vector::<6>(&mut rng, 1.0);
            q[4] += 1.5; // away from the wrist singularity q5 = 0
            let qd = random_vector::<6>(&mut rng, 1.0);
            let a = random_vector::<6>(&mut rng, 1.0);
            let Ok(os) = pose_operational_space(&model, kind, &q, &qd) else {
                continue;
            };
            tested += 1;
            let gamma = os.inertia * a + os.coriolis_torque + os.gravity;
            let r: Matrix3<f64> = model.fkine(&q).fixed_view::<3, 3>(0, 0).into_owned();
            let j_a = euler::analytic_jacobian(kind, &r, &model.jacobian(&q)).unwrap();
            let qdd = model
                .forward_dynamics(&q, &qd, &(j_a.transpose() * gamma))
                .unwrap();
            let h = 1e-4;
            let at = |t: f64| euler_angles_at(&model, kind, &(q + qd * t + qdd * (t * t / 2.0)));
            // Angle differences wrapped to (−π, π]: atan2 may jump by 2π.
            let wrap = |mut d: Vector6<f64>| {
                for k in 3..6 {
                    d[k] = (d[k] + PI).rem_euclid(2.0 * PI) - PI;
                }
                d
            };
            let x_ddot = (wrap(at(h) - at(0.0)) - wrap(at(0.0) - at(-h))) / (h * h);
            assert!(
                (x_ddot - a).abs().max() < 1e-4,
                "{kind:?}: ẍ {x_ddot} vs commanded {a}"
            );
            // And exactly, with J̇_A q̇ from euler_rate_dot.
            let mut j_a_dot_qd = model.jacobian_dot(&q, &qd) * qd;
            let omega = (model.jacobian(&q) * qd).fixed_rows::<3>(3).into_owned();
            let rate_dot = euler_rate_dot(
                kind,
                &r,
                &omega,
                &j_a_dot_qd.fixed_rows::<3>(3).into_owned(),
            );
            j_a_dot_qd.fixed_rows_mut::<3>(3).copy_from(&rate_dot);
            let exact = (j_a * qdd + j_a_dot_qd - a).abs().max();
            assert!(exact < 1e-6, "{kind:?}: {exact:e}");
        }
        assert_eq!(tested, 4, "{kind:?}: too few regular states");
    }
}

#[test]
fn position_operational_space_of_the_study_arm() {
    let model = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let q = SVector::<f64, 3>::new(PI / 6.0, -0.15, -PI / 3.0);
    let qd = SVector::<f64, 3>::new(0.5, -0.2, 0.7);
    let os = position_operational_space(&model, &q, &qd).unwrap();
    let gamma = Vector3::new(1.0, -2.0, 30.0);
    let j = model.jacobian(&q).fixed_rows::<3>(0).into_owned();
    let qdd = model
        .forward_dynamics(&q, &qd, &(j.transpose() * gamma))
        .unwrap();
    let x_ddot = j * qdd + (model.jacobian_dot(&q, &qd) * qd).fixed_rows::<3>(0);
    let residual = os.inertia * x_ddot + os.coriolis_torque + os.gravity - gamma;
    assert!(residual.abs().max() < 1e-9, "{residual}");
    // At q3 = ±π/2 the arm is stretched along z3's plane: J_P loses rank.
    let singular = SVector::<f64, 3>::new(0.0, 0.0, 0.0);
    let j0 = model.jacobian(&singular).fixed_rows::<3>(0).into_owned();
    if j0.determinant().abs() < 1e-12 {
        assert!(position_operational_space(&model, &singular, &qd).is_err());
    }
}

//! Physical identities on random states, for every test robot: τ = B q̈ + C q̇ + g,
//! B symmetric positive definite, Ḃ − 2C skew, dE/dt = q̇ᵀτ, J and J̇ against
//! finite differences of forward kinematics, τ = Y π, forward ∘ inverse dynamics.

use crate::common;

use common::{max_abs, random_vector, rng};
use nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use symdyn_model::{NumericModel, RegressorModel, RobotModel, Spec};

const STATES: usize = 8;

fn angular_velocity(
    r_minus: &Matrix3<f64>,
    r_plus: &Matrix3<f64>,
    r: &Matrix3<f64>,
    h: f64,
) -> Vector3<f64> {
    let w = (r_plus - r_minus) / (2.0 * h) * r.transpose();
    Vector3::new(
        w[(2, 1)] - w[(1, 2)],
        w[(0, 2)] - w[(2, 0)],
        w[(1, 0)] - w[(0, 1)],
    ) * 0.5
}

fn check<const N: usize, const P: usize>(spec: &Spec, seed: u64)
where
    NumericModel<N>: RegressorModel<N, P>,
{
    let model = NumericModel::<N>::new(spec).unwrap();
    let mut rng = rng(seed);
    for _ in 0..STATES {
        let q: SVector<f64, N> = random_vector(&mut rng, 1.5);
        let qd: SVector<f64, N> = random_vector(&mut rng, 2.0);
        let qdd: SVector<f64, N> = random_vector(&mut rng, 3.0);
        let b = model.mass_matrix(&q);
        let c = model.coriolis(&q, &qd);
        // Independently: column j of the Christoffel C is the symmetric
        // bilinear form of the RNE's velocity terms R(v) = RNE(q, v, 0),
        // C e_j = ½ (R(q̇ + e_j) − R(q̇) − R(e_j)).
        let velocity_terms = |v: &SVector<f64, N>| {
            symdyn_model::rne::rne(model.chain(), &q, v, &SVector::zeros(), false)
        };
        for j in 0..N {
            let e_j = SVector::<f64, N>::from_fn(|i, _| if i == j { 1.0 } else { 0.0 });
            let column =
                (velocity_terms(&(qd + e_j)) - velocity_terms(&qd) - velocity_terms(&e_j)) * 0.5;
            assert!(
                max_abs(&(c.column(j) - column)) < 1e-9 * (1.0 + max_abs(&column)),
                "{}: C column {j} ≠ the RNE's bilinear velocity form",
                spec.name
            );
        }
        let g = model.gravity(&q);
        let tau = model.inverse_dynamics(&q, &qd, &qdd);
        let scale = 1.0 + tau.abs().max();
        let split = b * qdd + c * qd + g + model.friction(&qd);
        assert!(
            max_abs(&(tau - split)) < 1e-10 * scale,
            "{}: τ ≠ Bq̈ + Cq̇ + g",
            spec.name
        );

        assert!(
            max_abs(&(b - b.transpose())) < 1e-12,
            "{}: B not symmetric",
            spec.name
        );
        assert!(
            b.cholesky().is_some(),
            "{}: B not positive definite",
            spec.name
        );

        let h = 1e-6;
        let b_dot =
            (model.mass_matrix(&(q + qd * h)) - model.mass_matrix(&(q - qd * h))) / (2.0 * h);
        let n = b_dot - c * 2.0;
        assert!(
            max_abs(&(n + n.transpose())) < 1e-6 * (1.0 + b_dot.abs().max()),
            "{}: Ḃ − 2C not skew",
            spec.name
        );

        // E along q(t) = q + q̇ t + q̈ t²/2: dE/dt at t = 0 is q̇ᵀ (τ − τ_f).
        let energy = |t: f64| {
            let qt = q + qd * t + qdd * (t * t / 2.0);
            let qdt = qd + qdd * t;
            model.kinetic_energy(&qt, &qdt) + model.potential_energy(&qt)
        };
        let e_dot = (energy(h) - energy(-h)) / (2.0 * h);
        let power = qd.dot(&model.rne(&q, &qd, &qdd));
        assert!(
            (e_dot - power).abs() < 1e-5 * (1.0 + power.abs()),
            "{}: dE/dt {e_dot} ≠ q̇ᵀτ {power}",
            spec.name
        );
        let t = model.kinetic_energy(&q, &qd);
        assert!(
            (t - 0.5 * qd.dot(&(b * qd))).abs() < 1e-10 * (1.0 + t),
            "{}: T ≠ ½q̇ᵀBq̇",
            spec.name
        );

        let jac = model.jacobian(&q);
        let t0 = model.fkine(&q);
        let r0: Matrix3<f64> = t0.fixed_view::<3, 3>(0, 0).into();
        let mut fd = SMatrix::<f64, 6, N>::zeros();
        for j in 0..N {
            let mut e = SVector::<f64, N>::zeros();
            e[j] = h;
            let (tp, tm) = (model.fkine(&(q + e)), model.fkine(&(q - e)));
            let v = (tp.fixed_view::<3, 1>(0, 3) - tm.fixed_view::<3, 1>(0, 3)) / (2.0 * h);
            fd.fixed_view_mut::<3, 1>(0, j).copy_from(&v);
            let w = angular_velocity(
                &tm.fixed_view::<3, 3>(0, 0).into(),
                &tp.fixed_view::<3, 3>(0, 0).into(),
                &r0,
                h,
            );
            fd.fixed_view_mut::<3, 1>(3, j).copy_from(&w);
        }
        assert!(
            max_abs(&(jac - fd)) < 1e-7,
            "{}: J vs finite differences\n{jac}{fd}",
            spec.name
        );

        let jd = model.jacobian_dot(&q, &qd);
        let jd_fd = (model.jacobian(&(q + qd * h)) - model.jacobian(&(q - qd * h))) / (2.0 * h);
        assert!(
            max_abs(&(jd - jd_fd)) < 1e-6 * (1.0 + jd.abs().max()),
            "{}: J̇ vs finite differences",
            spec.name
        );

        for link in 0..N {
            let jc = model.com_jacobian(&q, link);
            let com = |q: &SVector<f64, N>| model.kinematics(q).com(model.chain(), link);
            for j in 0..N {
                let mut e = SVector::<f64, N>::zeros();
                e[j] = h;
                let v = (com(&(q + e)) - com(&(q - e))) / (2.0 * h);
                assert!(
                    (jc.fixed_view::<3, 1>(0, j) - v).abs().max() < 1e-7,
                    "{}: com Jacobian",
                    spec.name
                );
            }
        }

        let y = model.regressor(&q, &qd, &qdd);
        let armature = SVector::<f64, N>::from_fn(|i, _| spec.joints[i].drive.armature * qdd[i]);
        let rigid = model.rne(&q, &qd, &qdd) - armature;
        assert!(
            max_abs(&(y * model.parameters() - rigid)) < 1e-9 * scale,
            "{}: τ ≠ Yπ",
            spec.name
        );

        let qdd_back = model.forward_dynamics(&q, &qd, &tau).unwrap();
        assert!(
            max_abs(&(qdd_back - qdd)) < 1e-8 * (1.0 + qdd.abs().max()),
            "{}: forward ∘ inverse",
            spec.name
        );
    }
}

#[test]
fn study_arm() {
    check::<3, 30>(&Spec::study_rpr(), 1);
}

#[test]
fn puma_like_standard_dh_with_drives() {
    check::<6, 60>(&common::puma_like(), 2);
}

#[test]
fn seven_dof_modified_dh_with_a_prismatic_joint() {
    check::<7, 70>(&common::modified_seven(), 3);
}

#[test]
fn urdf_style_general_axes() {
    check::<4, 40>(&common::urdf_style(), 4);
}

#[test]
fn dof_mismatch_is_an_error() {
    let err = NumericModel::<4>::new(&Spec::study_rpr()).unwrap_err();
    assert_eq!(err.to_string(), "the model has 4 joints but the spec has 3");
}

#[test]
fn invalid_spec_is_an_error() {
    let mut spec = Spec::study_rpr();
    spec.joints[1].link.mass = -1.0;
    let err = NumericModel::<3>::new(&spec).unwrap_err();
    assert!(err.to_string().contains("link 2 `mass`"), "{err}");
}

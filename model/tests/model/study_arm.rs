//! The study's RPR arm at the study's state equals ERRATA's reference values
//! (an independent symbolic Lagrange derivation).

use nalgebra::{Matrix3, Vector3};
use std::f64::consts::PI;
use symdyn_model::{NumericModel, RobotModel, Spec};

fn state() -> (Vector3<f64>, Vector3<f64>, Vector3<f64>) {
    (
        Vector3::new(PI / 6.0, -0.15, -PI / 3.0),
        Vector3::new(9.0, 14.0, -7.0),
        Vector3::new(-4.0, 2.5, 5.0),
    )
}

#[test]
fn errata_reference_values() {
    let model = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let (q, qd, qdd) = state();
    let b = model.mass_matrix(&q);
    let b_ref = Matrix3::new(
        1.156187, 0.0, 0.0, 0.0, 4.57, 0.250455, 0.0, 0.250455, 0.046774,
    );
    assert!((b - b_ref).abs().max() < 5e-6, "B = {b}");
    let c_qd = model.coriolis(&q, &qd) * qd;
    let c_ref = Vector3::new(9.785028, -7.085400, 6.290375);
    assert!((c_qd - c_ref).abs().max() < 5e-6, "C qd = {c_qd}");
    assert!((model.coriolis_torque(&q, &qd) - c_ref).abs().max() < 5e-6);
    let g = model.gravity(&q);
    assert!(
        (g - Vector3::new(0.0, 44.8317, 2.456959)).abs().max() < 5e-5,
        "g = {g}"
    );
    let tau = model.inverse_dynamics(&q, &qd, &qdd);
    let tau_ref = Vector3::new(5.160281, 50.423573, 9.607341);
    assert!((tau - tau_ref).abs().max() < 5e-5, "tau = {tau}");
}

#[test]
fn forward_kinematics_matches_the_closed_form() {
    // x = c1 (d1 − d3 s3), y = s1 (d1 − d3 s3), z = d_b + d2 + q2 + d3 c3 (ERRATA item 1).
    let model = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let (q, _, _) = state();
    let t = model.fkine(&q);
    let radius = 0.40 - 0.24 * q[2].sin();
    let expected = Vector3::new(
        q[0].cos() * radius,
        q[0].sin() * radius,
        0.15 + 0.30 + q[1] + 0.24 * q[2].cos(),
    );
    assert!(
        (t.fixed_view::<3, 1>(0, 3) - expected).abs().max() < 1e-12,
        "{t}"
    );
}

//! The controllers run unchanged on the generated robot: with
//! `symdyn_robots::Rpr` in place of the numeric model every controller
//! computes the same torque (to round-off), and the polarized Slotine–Li
//! regressor built on the generated regressor equals B q̈_r + C(q, q̇) q̇_r + g.

use nalgebra::{SVector, Vector3, Vector6};
use std::f64::consts::PI;
use symdyn_control::controllers::adaptive::slotine_li_torque;
use symdyn_control::controllers::{
    Admittance, Compliance, Controller, ForceControl, ForceLaw, GravityCompensation,
    InverseDynamics, JointPd, Measurement, OpSpaceInverseDynamics, OpSpacePd,
    ParallelForcePosition, PolarizedRegressor, SlotineLiRegressor,
};
use symdyn_control::trajectory::{Constant, OperationalFromJoint, PointToPoint};
use symdyn_model::{NumericModel, RegressorModel, RobotModel, Spec};
use symdyn_robots::Rpr;

type V3 = SVector<f64, 3>;

fn torques<M: RobotModel<3>>(m: &M) -> Vec<V3> {
    let q = V3::new(0.3, 0.1, -PI / 4.0);
    let t = m.fkine(&q);
    let x0 = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    let joint_ref = PointToPoint::cubic(V3::zeros(), V3::new(-PI / 3.0, 0.3, PI / 2.0), 0.0, 4.0);
    let pose_ref = OperationalFromJoint::new(m, joint_ref, 0.0, 4.0).unwrap();
    let x_ref = PointToPoint::cubic(x0, x0 - Vector3::new(0.0, 0.0, 0.1), 0.0, 2.0);
    let (kp, kd) = (V3::repeat(100.0), V3::repeat(20.0));
    let f_d = Vector3::new(0.0, 0.0, -0.25);
    let pi = ForceLaw::proportional_integral(5.0, 5.0);
    let meas = Measurement {
        t: 0.7,
        dt: 1e-3,
        q,
        qd: V3::new(0.2, -0.1, 0.3),
        h_e: Vector6::new(0.0, 0.0, -0.2, 0.0, 0.0, 0.0),
    };
    let step = |c: &mut dyn Controller<3>| c.step(&meas).unwrap();
    vec![
        step(&mut JointPd::new(
            m,
            Constant { position: q },
            kp,
            kd,
            GravityCompensation::Measured,
        )),
        step(&mut InverseDynamics::new(m, joint_ref, kp, kd)),
        step(&mut OpSpacePd::new(
            m,
            pose_ref.clone(),
            Vector6::repeat(100.0),
            Vector6::repeat(20.0),
            true,
        )),
        step(&mut OpSpaceInverseDynamics::new(
            m,
            pose_ref,
            Vector6::repeat(100.0),
            Vector6::repeat(20.0),
        )),
        step(&mut Compliance::new(m, x0, 50.0, 30.0)),
        step(&mut Admittance::new(m, x_ref, 1.0, 15.5, 50.0, 400.0, 40.0)),
        step(&mut ForceControl::new(m, f_d, x0, pi, 1.0, 50.0, 72.1)),
        step(&mut ParallelForcePosition::new(
            m, x_ref, f_d, pi, 1.0, 50.0, 72.1,
        )),
    ]
}

#[test]
fn every_controller_gives_the_same_torque_on_generated_and_numeric_models() {
    let numeric = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    for (k, (a, b)) in torques(&Rpr).iter().zip(torques(&numeric)).enumerate() {
        assert!(
            (a - b).norm() < 1e-9 * (1.0 + b.norm()),
            "controller {k}: {a} vs {b}"
        );
    }
}

#[test]
fn polarized_regressor_on_the_generated_regressor() {
    let numeric = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let q = V3::new(-0.4, 0.2, 0.8);
    let qd = V3::new(1.0, -0.5, 2.0);
    let qd_r = V3::new(0.3, 0.7, -1.1);
    let qdd_r = V3::new(-2.0, 1.0, 0.4);
    let y = PolarizedRegressor { model: &Rpr }.regressor(&q, &qd, &qd_r, &qdd_r);
    let tau = y * RegressorModel::<3, 30>::parameters(&Rpr);
    let reference = slotine_li_torque(&numeric, &q, &qd, &qd_r, &qdd_r);
    assert!(
        (tau - reference).norm() < 1e-9 * (1.0 + reference.norm()),
        "{tau} vs {reference}"
    );
}

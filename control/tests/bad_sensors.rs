//! A failed sensor or a broken reference never becomes a torque: every
//! controller's `step` returns `ControlError::NonFinite` naming the reading
//! when any measured component (q, q̇, h_e, t, dt) or any reference is NaN or
//! infinite, and the same controller still works on the next healthy sample.
//!
//! The controllers use the generated model of the study's arm, whose g(q)
//! does not depend on q₁: without the check a NaN in q₁ would pass through
//! g(q) unnoticed wherever the law does not also use q₁ directly.

use nalgebra::{SVector, Vector3, Vector6};
use std::f64::consts::PI;
use symdyn_control::controllers::{
    Adaptive, Admittance, Compliance, ControlError, Controller, ForceControl, ForceLaw,
    GravityCompensation, InverseDynamics, JointPd, Measurement, OpSpaceInverseDynamics, OpSpacePd,
    ParallelForcePosition, PolarizedRegressor,
};
use symdyn_control::trajectory::Constant;
use symdyn_model::{NumericModel, RobotModel, Spec};
use symdyn_robots::Rpr;

type V3 = SVector<f64, 3>;

fn q0() -> V3 {
    V3::new(0.3, 0.1, -PI / 4.0)
}

fn healthy() -> Measurement<3> {
    Measurement {
        t: 0.01,
        dt: 1e-3,
        q: q0(),
        qd: V3::new(0.2, -0.1, 0.3),
        h_e: Vector6::new(0.0, 0.0, -0.5, 0.0, 0.0, 0.0),
    }
}

fn x0() -> Vector3<f64> {
    let t = Rpr.fkine(&q0());
    Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
}

/// Every corrupted copy of the healthy measurement: (what the error must
/// name, measurement).
fn corrupted() -> Vec<(String, Measurement<3>)> {
    let mut out = Vec::new();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for i in 0..3 {
            let mut m = healthy();
            m.q[i] = bad;
            out.push((format!("joint positions q: component {}", i + 1), m));
            let mut m = healthy();
            m.qd[i] = bad;
            out.push((format!("joint velocities qd: component {}", i + 1), m));
        }
        for i in 0..6 {
            let mut m = healthy();
            m.h_e[i] = bad;
            out.push((format!("h_e: component {}", i + 1), m));
        }
        let mut m = healthy();
        m.t = bad;
        out.push(("sampling time t".into(), m));
        let mut m = healthy();
        m.dt = bad;
        out.push(("control period dt".into(), m));
    }
    out
}

/// The controller gives a finite torque on a healthy sample, an error naming
/// the reading on every corrupted one, and the same torque as before on the
/// next healthy sample (a rejected sample changes no state).
fn rejects_bad_measurements<C: Controller<3> + Clone>(name: &str, c: &mut C) {
    let mut reference = c.clone();
    let tau = c.step(&healthy()).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(tau.iter().all(|v| v.is_finite()), "{name}: {tau}");
    let estimates = c.estimates().to_vec();
    for (what, m) in corrupted() {
        match c.step(&m) {
            Err(ControlError::NonFinite(message)) => {
                assert!(message.contains(&what), "{name}: '{message}' for {what}")
            }
            other => panic!("{name}: {what} corrupted gave {other:?}"),
        }
        assert_eq!(c.estimates(), &estimates[..], "{name}: state changed");
    }
    // The same step on a fresh copy (stepped once too) gives the same torque.
    reference.step(&healthy()).expect("healthy");
    let again = c.step(&healthy()).expect("healthy after bad samples");
    let expected = reference.step(&healthy()).expect("healthy");
    assert_eq!(again, expected, "{name}: bad samples left a trace");
}

/// A non-finite reference is an error naming it, never a torque.
fn rejects_bad_reference<C: Controller<3>>(name: &str, mut c: C, what: &str) {
    match c.step(&healthy()) {
        Err(ControlError::NonFinite(message)) => {
            assert!(message.contains(what), "{name}: '{message}'")
        }
        other => panic!("{name}: a NaN reference gave {other:?}"),
    }
}

fn gains() -> (V3, V3) {
    (V3::repeat(100.0), V3::repeat(20.0))
}

#[test]
fn joint_pd() {
    let (kp, kd) = gains();
    for g in [
        GravityCompensation::Measured,
        GravityCompensation::Off,
        GravityCompensation::Desired,
    ] {
        let target = Constant { position: q0() };
        rejects_bad_measurements("joint PD", &mut JointPd::new(&Rpr, target, kp, kd, g));
        let nan = Constant {
            position: V3::new(0.0, f64::NAN, 0.0),
        };
        rejects_bad_reference(
            "joint PD",
            JointPd::new(&Rpr, nan, kp, kd, g),
            "joint reference position: component 2",
        );
    }
}

#[test]
fn inverse_dynamics() {
    let (kp, kd) = gains();
    let target = Constant { position: q0() };
    rejects_bad_measurements(
        "inverse dynamics",
        &mut InverseDynamics::new(&Rpr, target, kp, kd),
    );
    let nan = Constant {
        position: V3::new(f64::INFINITY, 0.0, 0.0),
    };
    rejects_bad_reference(
        "inverse dynamics",
        InverseDynamics::new(&Rpr, nan, kp, kd),
        "joint reference position: component 1",
    );
}

#[test]
fn adaptive() {
    let m = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let make = |position: V3| {
        Adaptive::<_, _, 3, 30>::new(
            PolarizedRegressor { model: &m },
            Constant { position },
            SVector::repeat(5.0),
            SVector::repeat(2.0),
            SVector::repeat(0.1),
            symdyn_model::RegressorModel::<3, 30>::parameters(&m),
        )
    };
    rejects_bad_measurements("adaptive", &mut make(q0()));
    rejects_bad_reference(
        "adaptive",
        make(V3::new(0.0, 0.0, f64::NAN)),
        "joint reference position: component 3",
    );
}

fn pose(x: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(x[0], x[1], x[2], 0.1, 0.7, -0.2)
}

#[test]
fn op_space_pd() {
    let make = |p| {
        OpSpacePd::new(
            &Rpr,
            Constant { position: p },
            Vector6::repeat(100.0),
            Vector6::repeat(20.0),
            true,
        )
    };
    rejects_bad_measurements("op-space PD", &mut make(pose(x0())));
    let mut bad = pose(x0());
    bad[4] = f64::NAN;
    rejects_bad_reference(
        "op-space PD",
        make(bad),
        "end-effector reference position: component 5",
    );
}

#[test]
fn op_space_inverse_dynamics() {
    let make = |p| {
        OpSpaceInverseDynamics::new(
            &Rpr,
            Constant { position: p },
            Vector6::repeat(100.0),
            Vector6::repeat(20.0),
        )
    };
    rejects_bad_measurements("op-space inverse dynamics", &mut make(pose(x0())));
    let mut bad = pose(x0());
    bad[0] = f64::NEG_INFINITY;
    rejects_bad_reference(
        "op-space inverse dynamics",
        make(bad),
        "end-effector reference position: component 1",
    );
}

#[test]
fn compliance() {
    rejects_bad_measurements("compliance", &mut Compliance::new(&Rpr, x0(), 50.0, 30.0));
    let mut bad = x0();
    bad[2] = f64::NAN;
    rejects_bad_reference(
        "compliance",
        Compliance::new(&Rpr, bad, 50.0, 30.0),
        "desired position x_d: component 3",
    );
}

#[test]
fn admittance() {
    let make = |x| Admittance::new(&Rpr, Constant { position: x }, 1.0, 15.0, 50.0, 400.0, 40.0);
    rejects_bad_measurements("admittance", &mut make(x0()));
    let mut bad = x0();
    bad[1] = f64::NAN;
    rejects_bad_reference(
        "admittance",
        make(bad),
        "end-effector reference position: component 2",
    );
}

#[test]
fn force() {
    let f_d = Vector3::new(0.0, 0.0, -0.25);
    for law in [
        ForceLaw::proportional(5.0),
        ForceLaw::proportional_integral(5.0, 5.0),
    ] {
        let make = |f_d, x_o| ForceControl::new(&Rpr, f_d, x_o, law, 1.0, 50.0, 72.0);
        rejects_bad_measurements("force", &mut make(f_d, x0()));
        rejects_bad_reference(
            "force",
            make(Vector3::new(0.0, 0.0, f64::NAN), x0()),
            "force reference f_d: component 3",
        );
        rejects_bad_reference(
            "force",
            make(f_d, Vector3::new(f64::NAN, 0.0, 0.0)),
            "position reference x_o: component 1",
        );
    }
}

#[test]
fn parallel_force_position() {
    let f_d = Vector3::new(0.0, 0.0, -0.25);
    for law in [
        ForceLaw::proportional(5.0),
        ForceLaw::proportional_integral(5.0, 5.0),
    ] {
        let make = |x, f_d| {
            ParallelForcePosition::new(&Rpr, Constant { position: x }, f_d, law, 1.0, 50.0, 72.0)
        };
        rejects_bad_measurements("parallel", &mut make(x0(), f_d));
        rejects_bad_reference(
            "parallel",
            make(Vector3::new(f64::NAN, 0.0, 0.0), f_d),
            "end-effector reference position: component 1",
        );
        rejects_bad_reference(
            "parallel",
            make(x0(), Vector3::new(0.0, f64::INFINITY, 0.0)),
            "force reference f_d: component 2",
        );
    }
}

//! No controller allocates in `step`: a counting global allocator sees zero
//! allocations across many steps of each of the nine controllers and the
//! LQR on the study's arm (and the adaptive one on the 1-DoF link and, through the
//! polarized rigid-body regressor, on the arm).
//! The counting allocator is `symdyn-testkit`'s.

use nalgebra::{SVector, Vector1, Vector3, Vector6};
use std::f64::consts::PI;
use symdyn_control::controllers::{
    Adaptive, Admittance, Compliance, Controller, ForceControl, ForceLaw, GravityCompensation,
    InverseDynamics, JointPd, Lqr, LqrWeights, Measurement, OneLinkRegressor,
    OpSpaceInverseDynamics, OpSpacePd, ParallelForcePosition, PolarizedRegressor,
};
use symdyn_control::trajectory::{OperationalFromJoint, PointToPoint, Sinusoid};
use symdyn_model::{NumericModel, Spec};

use symdyn_testkit::{CountingAllocator, allocations};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Steps `c` 200 times over a moving state in contact; returns the number of
/// allocations (after one warm-up step, which may touch lazily initialised
/// thread-locals of the standard library).
fn count<C: Controller<N>, const N: usize>(c: &mut C, q0: SVector<f64, N>) -> usize {
    let measurement = |k: usize| {
        let t = k as f64 * 1e-3;
        Measurement {
            t,
            dt: 1e-3,
            q: q0.map(|v| v + 0.05 * (t * 3.0).sin()),
            qd: SVector::repeat(0.15 * (t * 3.0).cos()),
            h_e: Vector6::new(0.0, 0.0, -0.2 - 0.1 * t, 0.0, 0.0, 0.0),
        }
    };
    c.step(&measurement(0)).expect("warm-up step");
    let before = allocations();
    for k in 1..=200 {
        let tau = c.step(&measurement(k)).expect("step");
        assert!(tau.iter().all(|v| v.is_finite()));
    }
    allocations() - before
}

#[test]
fn no_controller_allocates_in_step() {
    let m = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let q0 = SVector::<f64, 3>::new(0.3, 0.1, -PI / 4.0);
    let x0 = {
        let t = symdyn_model::RobotModel::fkine(&m, &q0);
        Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)])
    };
    let joint_ref = PointToPoint::cubic(
        SVector::zeros(),
        SVector::<f64, 3>::new(-1.0, 0.3, 1.5),
        0.0,
        4.0,
    );
    let pose_ref = OperationalFromJoint::new(&m, joint_ref, 0.0, 4.0).unwrap();
    let x_ref = PointToPoint::cubic(x0, x0 - Vector3::new(0.0, 0.0, 0.1), 0.0, 2.0);
    let kp3 = SVector::<f64, 3>::repeat(100.0);
    let kd3 = SVector::<f64, 3>::repeat(20.0);
    let sin = Sinusoid {
        mean: q0,
        amplitude: SVector::repeat(0.1),
        omega: 2.0,
    };

    let mut counts = vec![];
    for g in [
        GravityCompensation::Measured,
        GravityCompensation::Off,
        GravityCompensation::Desired,
    ] {
        counts.push((
            "joint PD",
            count(&mut JointPd::new(&m, sin, kp3, kd3, g), q0),
        ));
    }
    counts.push((
        "inverse dynamics",
        count(&mut InverseDynamics::new(&m, joint_ref, kp3, kd3), q0),
    ));
    let polarized = PolarizedRegressor { model: &m };
    let mut adaptive_arm = Adaptive::<_, _, 3, 30>::new(
        polarized,
        sin,
        SVector::repeat(5.0),
        SVector::repeat(2.0),
        SVector::repeat(0.1),
        symdyn_model::RegressorModel::<3, 30>::parameters(&m),
    );
    counts.push((
        "adaptive (arm, polarized regressor)",
        count(&mut adaptive_arm, q0),
    ));
    counts.push((
        "op-space PD",
        count(
            &mut OpSpacePd::new(
                &m,
                pose_ref.clone(),
                Vector6::repeat(100.0),
                Vector6::repeat(20.0),
                true,
            ),
            q0,
        ),
    ));
    counts.push((
        "op-space inverse dynamics",
        count(
            &mut OpSpaceInverseDynamics::new(
                &m,
                pose_ref,
                Vector6::repeat(100.0),
                Vector6::repeat(20.0),
            ),
            q0,
        ),
    ));
    counts.push((
        "compliance",
        count(&mut Compliance::new(&m, x0, 50.0, 30.0), q0),
    ));
    counts.push((
        "admittance",
        count(
            &mut Admittance::new(&m, x_ref, 1.0, 15.0, 50.0, 400.0, 40.0),
            q0,
        ),
    ));
    for law in [
        ForceLaw::proportional(5.0),
        ForceLaw::proportional_integral(5.0, 5.0),
    ] {
        counts.push((
            "force",
            count(
                &mut ForceControl::new(&m, Vector3::new(0.0, 0.0, -0.25), x0, law, 1.0, 50.0, 72.0),
                q0,
            ),
        ));
        counts.push((
            "parallel",
            count(
                &mut ParallelForcePosition::new(
                    &m,
                    x_ref,
                    Vector3::new(0.0, 0.0, -0.25),
                    law,
                    1.0,
                    50.0,
                    72.0,
                ),
                q0,
            ),
        ));
    }
    let one_link = Sinusoid {
        mean: Vector1::zeros(),
        amplitude: Vector1::new(0.5),
        omega: 3.0,
    };
    let mut adaptive_link = Adaptive::new(
        OneLinkRegressor,
        one_link,
        Vector1::new(10.0),
        Vector1::new(1.0),
        Vector3::new(1.0, 1.0, 20.0),
        Vector3::new(0.04, 0.0, 1.2),
    );
    counts.push((
        "adaptive (1-DoF link)",
        count(&mut adaptive_link, Vector1::new(0.1)),
    ));

    let weights = LqrWeights {
        position: SVector::repeat(1e4),
        velocity: SVector::repeat(10.0),
        torque: SVector::repeat(1.0),
    };
    counts.push((
        "LQR",
        count(&mut Lqr::design(&m, q0, &weights, 1e-3).unwrap(), q0),
    ));

    // The counter itself works: a Vec allocates.
    let before = allocations();
    let v: Vec<f64> = Vec::with_capacity(8);
    assert_eq!(allocations() - before, 1);
    drop(v);

    let offenders: Vec<_> = counts.iter().filter(|(_, n)| *n > 0).collect();
    assert!(
        offenders.is_empty(),
        "controllers that allocated in step: {offenders:?}"
    );
}

//! Criterion benchmarks: one control step of each controller on the study's
//! arm, with the generated model (`symdyn_robots::Rpr`) and with the numeric
//! model in the controller, and simulated seconds per wall second of a 10 s
//! closed-loop run at 1 kHz (RK4, two steps per period; numeric plant,
//! generated controller model).

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::{SVector, Vector1, Vector3, Vector6};
use std::f64::consts::PI;
use std::hint::black_box;
use symdyn_control::controllers::{
    Adaptive, Admittance, Compliance, Controller, ForceControl, ForceLaw, GravityCompensation,
    InverseDynamics, JointPd, Measurement, OneLinkRegressor, OpSpaceInverseDynamics, OpSpacePd,
    ParallelForcePosition, PolarizedRegressor,
};
use symdyn_control::environment::PlanarSurface;
use symdyn_control::scenarios::Sampling;
use symdyn_control::trajectory::{Constant, OperationalFromJoint, PointToPoint, Sinusoid};
use symdyn_model::{NumericModel, RegressorModel, RobotModel, Spec};
use symdyn_robots::Rpr;

type V3 = SVector<f64, 3>;

fn measurement(q: V3) -> Measurement<3> {
    Measurement {
        t: 0.7,
        dt: 1e-3,
        q,
        qd: V3::new(0.2, -0.1, 0.3),
        h_e: Vector6::new(0.0, 0.0, -0.2, 0.0, 0.0, 0.0),
    }
}

fn bench_step<C: Controller<3>>(c: &mut Criterion, name: &str, controller: &mut C, q: V3) {
    let m = measurement(q);
    c.bench_function(name, |b| b.iter(|| controller.step(black_box(&m)).unwrap()));
}

fn steps_with<M: RobotModel<3> + RegressorModel<3, 30>>(c: &mut Criterion, m: &M, tag: &str) {
    let q = V3::new(0.3, 0.1, -PI / 4.0);
    let t = m.fkine(&q);
    let x0 = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    let joint_ref = PointToPoint::cubic(V3::zeros(), V3::new(-PI / 3.0, 0.3, PI / 2.0), 0.0, 4.0);
    let pose_ref = OperationalFromJoint::new(m, joint_ref, 0.0, 4.0).unwrap();
    let x_ref = PointToPoint::cubic(x0, x0 - Vector3::new(0.0, 0.0, 0.1), 0.0, 2.0);
    let (kp, kd) = (V3::repeat(100.0), V3::repeat(20.0));
    let f_d = Vector3::new(0.0, 0.0, -0.25);
    let name = |controller: &str| format!("step_{tag}/{controller}");

    bench_step(
        c,
        &name("joint_pd"),
        &mut JointPd::new(
            m,
            Constant { position: q },
            kp,
            kd,
            GravityCompensation::Measured,
        ),
        q,
    );
    bench_step(
        c,
        &name("inverse_dynamics"),
        &mut InverseDynamics::new(m, joint_ref, kp, kd),
        q,
    );
    let mut adaptive = Adaptive::<_, _, 3, 30>::new(
        PolarizedRegressor { model: m },
        joint_ref,
        V3::repeat(5.0),
        V3::repeat(2.0),
        SVector::repeat(0.1),
        m.parameters(),
    );
    bench_step(c, &name("adaptive_polarized_regressor"), &mut adaptive, q);
    bench_step(
        c,
        &name("op_space_pd"),
        &mut OpSpacePd::new(
            m,
            pose_ref.clone(),
            Vector6::repeat(100.0),
            Vector6::repeat(20.0),
            true,
        ),
        q,
    );
    bench_step(
        c,
        &name("op_space_inverse_dynamics"),
        &mut OpSpaceInverseDynamics::new(
            m,
            pose_ref,
            Vector6::repeat(100.0),
            Vector6::repeat(20.0),
        ),
        q,
    );
    bench_step(
        c,
        &name("compliance"),
        &mut Compliance::new(m, x0, 50.0, 30.0),
        q,
    );
    bench_step(
        c,
        &name("admittance"),
        &mut Admittance::new(m, x_ref, 1.0, 15.5, 50.0, 400.0, 40.0),
        q,
    );
    let pi = ForceLaw::proportional_integral(5.0, 5.0);
    bench_step(
        c,
        &name("force_pi"),
        &mut ForceControl::new(m, f_d, x0, pi, 1.0, 50.0, 72.1),
        q,
    );
    bench_step(
        c,
        &name("parallel_pi"),
        &mut ParallelForcePosition::new(m, x_ref, f_d, pi, 1.0, 50.0, 72.1),
        q,
    );
}

fn steps(c: &mut Criterion) {
    steps_with(c, &Rpr, "generated");
    steps_with(
        c,
        &NumericModel::<3>::new(&Spec::study_rpr()).unwrap(),
        "numeric",
    );
    let mut one_link = Adaptive::new(
        OneLinkRegressor,
        Sinusoid {
            mean: Vector1::zeros(),
            amplitude: Vector1::new(PI / 4.0),
            omega: PI,
        },
        Vector1::new(10.0),
        Vector1::new(1.0),
        Vector3::new(1.0, 1.0, 20.0),
        Vector3::new(0.04, 0.0, 1.2),
    );
    let m1 = Measurement {
        t: 0.7,
        dt: 1e-3,
        q: Vector1::new(0.3),
        qd: Vector1::new(0.5),
        h_e: Vector6::zeros(),
    };
    c.bench_function("step_closed_form/adaptive_one_link", |b| {
        b.iter(|| one_link.step(black_box(&m1)).unwrap())
    });
}

/// 10 s at 1 kHz: joint PD + g (free motion) and compliance against the
/// surface (contact). Simulated seconds per wall second = 10 s / the time.
fn simulation(c: &mut Criterion) {
    let plant = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let model = Rpr;
    let mut group = c.benchmark_group("simulate_10s_1kHz");
    group.sample_size(10);
    group.bench_function("joint_pd_gravity", |b| {
        b.iter(|| {
            let mut pd = JointPd::new(
                &model,
                Constant {
                    position: V3::new(PI / 6.0, 0.1, PI / 3.0),
                },
                V3::new(50.0, 200.0, 20.0),
                V3::new(15.0, 60.0, 2.0),
                GravityCompensation::Measured,
            );
            Sampling::default()
                .simulator(&plant)
                .run(&mut pd, V3::zeros(), V3::zeros(), 10.0)
                .unwrap()
        })
    });
    let q0 = V3::new(0.0, 0.1, -PI / 4.0);
    let t = plant.fkine(&q0);
    let x0 = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    group.bench_function("compliance_contact", |b| {
        b.iter(|| {
            let mut sim = Sampling::default().simulator(&plant);
            sim.environment = Some(
                PlanarSurface::new(x0 - Vector3::new(0.0, 0.0, 0.05), Vector3::z(), 500.0).unwrap(),
            );
            let mut c = Compliance::new(&model, x0 - Vector3::new(0.0, 0.0, 0.1), 50.0, 30.0);
            sim.run(&mut c, q0, V3::zeros(), 10.0).unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, steps, simulation);
criterion_main!(benches);

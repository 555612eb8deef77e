use super::*;
use crate::controllers::{Desired, GravityCompensation, JointPd, OpSpacePd, PerturbedModel};
use crate::trajectory::Constant;
use symdyn_model::{Angle, Joint, JointKind, Link, NumericModel, Spec};

type V3 = SVector<f64, 3>;

/// Applies a fixed torque and records when it was called.
struct Fixed<const N: usize> {
    tau: SVector<f64, N>,
    calls: Vec<(f64, f64)>,
}

impl<const N: usize> Controller<N> for Fixed<N> {
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError> {
        self.calls.push((m.t, m.dt));
        Ok(self.tau)
    }
    fn desired(&self) -> Desired<N> {
        Desired::default()
    }
}

fn fixed<const N: usize>(tau: SVector<f64, N>) -> Fixed<N> {
    Fixed {
        tau,
        calls: Vec::new(),
    }
}

fn weightless_rpr() -> NumericModel<3> {
    let mut spec = Spec::study_rpr();
    spec.gravity = [0.0, 0.0, 0.0];
    NumericModel::new(&spec).unwrap()
}

fn rpr() -> NumericModel<3> {
    NumericModel::new(&Spec::study_rpr()).unwrap()
}

#[test]
fn energy_is_conserved_with_zero_torque_no_gravity_no_friction() {
    let m = weightless_rpr();
    let (q0, qd0) = (V3::new(0.3, 0.1, -0.5), V3::new(1.0, 0.5, -2.0));
    let e0 = m.kinetic_energy(&q0, &qd0);
    for integrator in [
        Integrator::Rk4 {
            steps_per_sample: 4,
        },
        Integrator::Dopri5(Dopri5Options {
            rtol: 1e-10,
            atol: 1e-12,
            ..Default::default()
        }),
    ] {
        let mut sim = Simulator::new(&m);
        sim.integrator = integrator;
        let log = sim.run(&mut fixed(V3::zeros()), q0, qd0, 2.0).unwrap();
        let drift = (0..log.len())
            .map(|i| {
                let q = V3::from_column_slice(log.q.row(i));
                let qd = V3::from_column_slice(log.qd.row(i));
                (m.kinetic_energy(&q, &qd) - e0).abs() / e0
            })
            .fold(0.0, f64::max);
        // RK4 with h = 0.25 ms: local error ~ (ω h)^5 with ω ~ |q̇| ~ 2 rad/s.
        assert!(
            drift < 1e-9,
            "{integrator:?}: relative energy drift {drift:e}"
        );
    }
}

#[test]
fn rk4_and_dopri5_agree_on_a_closed_loop_run() {
    let plant = rpr();
    let model = rpr();
    let target = V3::new(0.5, 0.1, 1.0);
    let run = |integrator| {
        let mut sim = Simulator::new(&plant);
        sim.integrator = integrator;
        let mut c = JointPd::new(
            &model,
            Constant { position: target },
            V3::new(50.0, 200.0, 20.0),
            V3::new(15.0, 60.0, 2.0),
            GravityCompensation::Measured,
        );
        sim.run(&mut c, V3::zeros(), V3::zeros(), 1.0).unwrap()
    };
    let a = run(Integrator::Rk4 {
        steps_per_sample: 4,
    });
    let b = run(Integrator::Dopri5(Dopri5Options::default()));
    let gap = (0..a.len())
        .map(|i| (V3::from_column_slice(a.q.row(i)) - V3::from_column_slice(b.q.row(i))).norm())
        .fold(0.0, f64::max);
    assert!(gap < 1e-8, "max |q_rk4 - q_dopri5| = {gap:e}");
    assert_eq!(a.len(), 1001);
}

#[test]
fn the_controller_is_sampled_at_its_own_rate_and_held() {
    let m = rpr();
    let mut sim = Simulator::new(&m);
    sim.control_period = 0.01;
    let mut c = fixed(V3::new(0.0, 50.0, 0.0));
    let log = sim.run(&mut c, V3::zeros(), V3::zeros(), 0.5).unwrap();
    assert_eq!(c.calls.len(), 51);
    for (k, (t, dt)) in c.calls.iter().enumerate() {
        assert!((t - k as f64 * 0.01).abs() < 1e-12 && *dt == 0.01);
    }
    assert_eq!(log.len(), 51);
    assert!(log.tau.component(1).all(|v| v == 50.0));
}

#[test]
fn contact_enters_through_the_jacobian_transpose() {
    // The simulator's q̈ against the model's own forward_dynamics_with_wrench.
    let m = rpr();
    let q = V3::new(0.2, 0.1, -0.6);
    let qd = V3::new(0.3, -0.2, 0.5);
    let t = m.fkine(&q);
    let p = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
    let mut sim = Simulator::new(&m);
    sim.environment =
        Some(PlanarSurface::new(p + Vector3::new(0.0, 0.0, 0.01), Vector3::z(), 800.0).unwrap());
    let s = RobotState { q, qd };
    let h = sim.contact_wrench(&s);
    assert!((h[2] + 800.0 * 0.01).abs() < 1e-9, "{h}");
    let tau = V3::new(1.0, 40.0, -2.0);
    let ours = sim.dynamics(&s, &tau).unwrap().qd;
    let reference = m.forward_dynamics_with_wrench(&q, &qd, &tau, &h).unwrap();
    assert!((ours - reference).norm() < 1e-10);
    // Out of contact the two agree with the wrench-free dynamics.
    sim.environment = None;
    let free = m.forward_dynamics(&q, &qd, &tau).unwrap();
    assert!((sim.dynamics(&s, &tau).unwrap().qd - free).norm() < 1e-10);
}

#[test]
fn bad_runs_stop_with_an_error_saying_when_and_why() {
    let m = rpr();
    let sim = Simulator::new(&m);
    // Singular (negative) inertia in the plant.
    let broken = PerturbedModel {
        inner: &m,
        inertia: -1.0,
        coriolis: 1.0,
        gravity: 1.0,
    };
    let e = Simulator::new(&broken)
        .run(&mut fixed(V3::zeros()), V3::zeros(), V3::zeros(), 1.0)
        .unwrap_err();
    assert!(matches!(e, SimError::Plant { t, .. } if t == 0.0), "{e}");
    assert!(e.to_string().contains("positive definite"), "{e}");
    // A NaN torque.
    let e = sim
        .run(
            &mut fixed(V3::repeat(f64::NAN)),
            V3::zeros(),
            V3::zeros(),
            1.0,
        )
        .unwrap_err();
    assert!(
        matches!(e, SimError::NonFinite { t, .. } if t == 0.0),
        "{e}"
    );
    // Positive position feedback on the prismatic joint diverges.
    struct Unstable;
    impl Controller<3> for Unstable {
        fn step(&mut self, m: &Measurement<3>) -> Result<V3, ControlError> {
            Ok(V3::new(0.0, 1e4 * (m.q[1] + 0.01) + 44.8, 0.0))
        }
        fn desired(&self) -> Desired<3> {
            Desired::default()
        }
    }
    let mut s = Simulator::new(&m);
    s.divergence_limit = 1e3;
    let e = s
        .run(&mut Unstable, V3::zeros(), V3::zeros(), 10.0)
        .unwrap_err();
    assert!(
        matches!(e, SimError::Diverged { t, joint: 2, value, .. } if t > 0.0 && t < 10.0 && value.abs() > 1e3),
        "{e}"
    );
    assert_eq!(e.to_string().lines().count(), 1, "{e}");
    // Unusable set-ups name the field.
    let mut s = Simulator::new(&m);
    s.control_period = 0.0;
    let e = s
        .run(&mut fixed(V3::zeros()), V3::zeros(), V3::zeros(), 1.0)
        .unwrap_err();
    assert!(e.to_string().contains("control period"), "{e}");
    let e = sim
        .run(
            &mut fixed(V3::zeros()),
            V3::repeat(f64::INFINITY),
            V3::zeros(),
            1.0,
        )
        .unwrap_err();
    assert!(e.to_string().contains("initial state"), "{e}");
    let mut s = Simulator::new(&m);
    let mut surface = PlanarSurface::new(Vector3::zeros(), Vector3::z(), 10.0).unwrap();
    surface.stiffness = f64::NAN;
    s.environment = Some(surface);
    let e = s
        .run(&mut fixed(V3::zeros()), V3::zeros(), V3::zeros(), 1.0)
        .unwrap_err();
    assert!(e.to_string().contains("contact surface"), "{e}");
}

#[test]
fn stiff_gains_at_a_slow_rate_stop_as_divergence_naming_the_joint() {
    // `symdyn simulate joint-pd-gravity --kp 1e5`: at 1 kHz the sampled
    // loop with ω = √(K_P / b_jj) of the order of the sampling rate is
    // unstable, the state grows every period until a joint passes the
    // limit, and that (not the singular B of a blown-up state) is the
    // error.
    let plant = rpr();
    let mut c = JointPd::new(
        &plant,
        Constant {
            position: V3::new(0.5, 0.1, 1.0),
        },
        V3::repeat(1e5),
        V3::new(15.0, 60.0, 2.0),
        GravityCompensation::Measured,
    );
    let sim = Simulator::new(&plant);
    let e = sim.run(&mut c, V3::zeros(), V3::zeros(), 5.0).unwrap_err();
    let SimError::Diverged {
        t, joint, value, ..
    } = e
    else {
        panic!("expected divergence, got {e}");
    };
    assert!(t > 0.0 && t < 5.0 && (1..=3).contains(&joint), "{e}");
    assert!(value.abs() > sim.divergence_limit, "{e}");
    let message = e.to_string();
    assert_eq!(message.lines().count(), 1, "{message}");
    assert!(message.contains(&format!("{joint} = ")), "{message}");
}

#[test]
fn a_singular_analytic_jacobian_stops_the_run_with_its_time() {
    // A 1-joint arm about the vertical keeps ZYZ ϑ = 0: J_A does not exist.
    let mut spec = Spec::new("spinner");
    spec.joints = vec![Joint::dh(
        JointKind::Revolute,
        Angle::ZERO,
        0.0,
        0.5,
        Angle::ZERO,
        Link::solid_box(1.0, [-0.25, 0.0, 0.0], [0.5, 0.05, 0.05]),
    )];
    let m = NumericModel::<1>::new(&spec).unwrap();
    let mut c = OpSpacePd::new(
        &m,
        Constant {
            position: nalgebra::Vector6::zeros(),
        },
        nalgebra::Vector6::repeat(1.0),
        nalgebra::Vector6::repeat(1.0),
        true,
    );
    let e = Simulator::new(&m)
        .run(&mut c, SVector::<f64, 1>::new(0.1), SVector::zeros(), 1.0)
        .unwrap_err();
    assert!(
        matches!(e, SimError::Controller { t, .. } if t == 0.0),
        "{e}"
    );
    assert!(e.to_string().contains("representation singularity"), "{e}");
}

//! Claims that need more than one run of a scenario: the exact inverse
//! dynamics converging to the analytic error response as the sampling period
//! shrinks, torque peaks growing as the settling time shrinks, and the
//! uncompensated PD deflection against ERRATA's independently derived g(q).

use nalgebra::SVector;
use std::f64::consts::PI;
use symdyn_control::scenarios::{self, Sampling, inverse_dynamics_with_settling_time};
use symdyn_model::{NumericModel, RobotModel, Spec};

type V3 = SVector<f64, 3>;

fn sampling(period: f64) -> Sampling {
    Sampling {
        control_period: period,
        steps_per_sample: 1,
    }
}

/// max_t |e(t) − e0 (1 + ωt) e^{−ωt}| over a run to q_d = (π/6, 0.1, −π/3).
fn deviation_from_analytic(period: f64, t_settle: f64) -> f64 {
    let log = inverse_dynamics_with_settling_time(&sampling(period), t_settle, 1.0, 3.0).unwrap();
    let q_d = V3::new(PI / 6.0, 0.1, -PI / 3.0);
    let omega = 5.8335 / t_settle;
    let e0 = q_d - V3::from_column_slice(log.q.row(0));
    (0..log.len())
        .map(|i| {
            let t = log.t[i];
            let e = q_d - V3::from_column_slice(log.q.row(i));
            (e - e0 * ((1.0 + omega * t) * (-omega * t).exp())).amax()
        })
        .fold(0.0, f64::max)
}

#[test]
fn exact_inverse_dynamics_tends_to_the_analytic_solution_as_the_period_shrinks() {
    // The zero-order hold is the only difference, a first-order effect in T:
    // halving the period halves the deviation.
    let coarse = deviation_from_analytic(4e-3, 2.0);
    let fine = deviation_from_analytic(2e-3, 2.0);
    let ratio = coarse / fine;
    assert!(
        (1.8..2.2).contains(&ratio),
        "deviation {coarse:e} at 4 ms, {fine:e} at 2 ms: ratio {ratio}"
    );
}

#[test]
fn torque_peaks_grow_as_the_settling_time_shrinks() {
    let m = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let mut previous: Option<(f64, f64)> = None;
    for t_settle in [4.0, 2.0, 1.0, 0.5] {
        let log = inverse_dynamics_with_settling_time(&sampling(2e-3), t_settle, 1.0, 1.5).unwrap();
        let (mut peak_tau, mut peak_inertial) = (0.0f64, 0.0f64);
        for i in 0..log.len() {
            let (q, qd) = (
                V3::from_column_slice(log.q.row(i)),
                V3::from_column_slice(log.qd.row(i)),
            );
            let tau = V3::from_column_slice(log.tau.row(i));
            peak_tau = peak_tau.max(tau.amax());
            peak_inertial =
                peak_inertial.max((tau - m.inverse_dynamics(&q, &qd, &V3::zeros())).amax());
        }
        if let Some((tau_before, inertial_before)) = previous {
            assert!(
                peak_tau > tau_before,
                "t_s = {t_settle}: peak |tau| {peak_tau} <= {tau_before}"
            );
            // Halving t_s doubles ω_n: the inertial torque B ω² e0 quadruples.
            let ratio = peak_inertial / inertial_before;
            assert!(
                (ratio - 4.0).abs() < 0.05,
                "t_s = {t_settle}: inertial peak ratio {ratio}"
            );
        }
        previous = Some((peak_tau, peak_inertial));
    }
}

#[test]
fn uncompensated_pd_deflection_matches_the_errata_gravity() {
    // ERRATA (independent symbolic Lagrange derivation): g2 = 44.8317 N for
    // this arm at any q; the prismatic joint's steady error is g2 / K_P2.
    let s = scenarios::find("joint-pd-no-gravity").unwrap();
    let log = s.run_with(&sampling(4e-3)).unwrap();
    let last = log.len() - 1;
    let e2 = 0.1 - log.q.row(last)[1];
    assert!((e2 - 44.8317 / 200.0).abs() < 1e-6, "e2 = {e2}");
    let e1 = PI / 6.0 - log.q.row(last)[0];
    assert!(e1.abs() < 1e-8, "e1 = {e1}");
}

#[test]
fn adaptive_control_runs_on_the_generated_regressor_of_the_arm() {
    // Slotine–Li on the 3-DoF arm with all 30 inertial parameters estimated
    // from half their true values, through the polarized generated regressor.
    use nalgebra::SMatrix;
    use symdyn_control::controllers::{Adaptive, PolarizedRegressor};
    use symdyn_control::trajectory::Sinusoid;
    use symdyn_model::RegressorModel;
    use symdyn_robots::Rpr;
    let plant = NumericModel::<3>::new(&Spec::study_rpr()).unwrap();
    let truth = RegressorModel::<3, 30>::parameters(&Rpr);
    let reference = Sinusoid {
        mean: V3::new(PI / 6.0, 0.1, -PI / 3.0),
        amplitude: V3::new(0.3, 0.05, 0.4),
        omega: 2.0,
    };
    let (lambda, kd, gain) = (5.0, 10.0, 0.5);
    let mut c = Adaptive::<_, _, 3, 30>::new(
        PolarizedRegressor { model: &Rpr },
        reference,
        V3::repeat(lambda),
        V3::repeat(kd),
        SVector::repeat(gain),
        truth * 0.5,
    );
    let start = symdyn_control::trajectory::Trajectory::sample(&reference, 0.0);
    let log = sampling(4e-3)
        .simulator(&plant)
        .run(&mut c, start.position, start.velocity, 8.0)
        .unwrap();
    // V = ½ σᵀ B σ + Λ K_D |q̃|² + ½ |π̃|² / gain.
    let v = |i: usize| {
        let q = V3::from_column_slice(log.q.row(i));
        let e = V3::from_column_slice(log.q_d.row(i)) - q;
        let sigma = V3::from_column_slice(log.qd_d.row(i)) - V3::from_column_slice(log.qd.row(i))
            + e * lambda;
        let tilde = SMatrix::<f64, 30, 1>::from_column_slice(log.estimates.row(i)) - truth;
        0.5 * (sigma.transpose() * plant.mass_matrix(&q) * sigma)[0]
            + lambda * kd * e.norm_squared()
            + 0.5 * tilde.norm_squared() / gain
    };
    let v0 = v(0);
    let worst = (0..log.len())
        .map(|i| (SMatrix::<f64, 30, 1>::from_column_slice(log.estimates.row(i)) - truth).norm())
        .fold(0.0, f64::max);
    // Bounded: ½ |π̃|²/gain ≤ V(0). The run starts on the reference, so V(0)
    // is all parameter error and the bound is attained at t = 0 (round-off
    // aside); it must never be exceeded later.
    assert!(
        worst <= (2.0 * gain * v0).sqrt() * (1.0 + 1e-12),
        "|pi_hat - pi| = {worst}, bound {}",
        (2.0 * gain * v0).sqrt()
    );
    let ms = |a: usize, b: usize| {
        (a..b)
            .map(|i| {
                (V3::from_column_slice(log.q_d.row(i)) - V3::from_column_slice(log.q.row(i)))
                    .norm_squared()
            })
            .sum::<f64>()
            / (b - a) as f64
    };
    let period = (PI / 4e-3) as usize;
    let (first, last) = (ms(0, period), ms(log.len() - period, log.len()));
    assert!(
        last < 0.1 * first,
        "mean-square error first period {first:e}, last {last:e}"
    );
    assert!(v(log.len() - 1) < v0);
}

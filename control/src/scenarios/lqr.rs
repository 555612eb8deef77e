//! Discrete LQR holding the study's set point against an impulsive torque
//! disturbance, checked against its design: the decay rate that the
//! closed-loop eigenvalues of the discretised linearisation predict,
//! measured on the log by fitting the envelope of the error.

use nalgebra::{Complex, DMatrix, DVector, SVector};
use std::f64::consts::PI;
use symdyn_model::RobotModel;
use symdyn_robots::Rpr;

use super::{CheckResult, Sampling, Scenario, row, rpr};
use crate::controllers::lqr::{Lqr, LqrWeights, zero_order_hold};
use crate::log::Log;
use crate::simulator::SimError;

type V3 = SVector<f64, 3>;

/// The section-6 target.
fn set_point() -> V3 {
    V3::new(PI / 6.0, 0.1, PI / 3.0)
}

/// Ours: position errors of 1 cm / ~1° cost as much as 10 N·m / N of torque
/// (Bryson's rule), velocities lightly weighted.
fn weights() -> LqrWeights<3> {
    LqrWeights {
        position: V3::new(1e4, 1e4, 1e4),
        velocity: V3::new(10.0, 10.0, 1.0),
        torque: V3::new(1.0, 1.0, 1.0),
    }
}

/// The disturbance: an impulse `p` [N·m·s, N·s] at t = 0, which leaves the
/// arm at q* with q̇ = B(q*)⁻¹ p.
fn impulse() -> V3 {
    V3::new(0.5, 1.5, 0.05)
}

const DURATION: f64 = 4.0;

/// The controller, designed on the generated model (its analytical
/// derivatives); the plant and the check's re-linearisation are numeric.
fn design(period: f64) -> Result<Lqr<3>, String> {
    Lqr::design(&Rpr, set_point(), &weights(), period).map_err(|e| e.to_string())
}

fn run(sampling: &Sampling) -> Result<Log, SimError> {
    let plant = rpr()?;
    let mut c = design(sampling.control_period).map_err(SimError::InvalidSetup)?;
    let b = plant.mass_matrix(&set_point());
    let qd0 = b
        .cholesky()
        .ok_or_else(|| SimError::InvalidSetup("B(q*) is not positive definite".into()))?
        .solve(&impulse());
    sampling
        .simulator(&plant)
        .run(&mut c, set_point(), qd0, DURATION)
}

/// `x̃ = (q − q*, q̇)` at log row `i`.
fn error(log: &Log, i: usize) -> DVector<f64> {
    let e: V3 = row::<3>(&log.q, i) - set_point();
    let v: V3 = row(&log.qd, i);
    DVector::from_iterator(6, e.iter().chain(v.iter()).copied())
}

/// The envelope of the slowest mode's oscillation at sample `k`: for a
/// single mode `x_k = Re(c v λᵏ)`, `Im(c v λᵏ) = (Re λ x_k − x_{k+1}) / Im λ`,
/// so `E_k = ‖(x_k, (Re λ x_k − x_{k+1}) / Im λ)‖ = |c| ‖v‖ |λ|ᵏ` decays
/// exactly as `|λ|ᵏ`, without the oscillation of `‖x_k‖` (a discrete
/// analytic signal; `E_k = ‖x_k‖` for a real λ).
fn envelope(x: &DVector<f64>, next: &DVector<f64>, lambda: Complex<f64>) -> f64 {
    if lambda.im.abs() < 1e-12 {
        return x.norm();
    }
    let quadrature = (x * lambda.re - next) / lambda.im;
    (x.norm_squared() + quadrature.norm_squared()).sqrt()
}

/// Least-squares slope of `ln E` against `t` over rows `from..to`.
fn log_slope(t: &[f64], e: &[f64], from: usize, to: usize) -> f64 {
    let points: Vec<(f64, f64)> = (from..to)
        .filter(|&k| e[k] > 0.0)
        .map(|k| (t[k], e[k].ln()))
        .collect();
    if points.len() < 3 {
        return f64::NAN;
    }
    let n = points.len() as f64;
    let t_mean = points.iter().map(|p| p.0).sum::<f64>() / n;
    let y_mean = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxy: f64 = points.iter().map(|p| (p.0 - t_mean) * (p.1 - y_mean)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - t_mean).powi(2)).sum();
    sxy / sxx
}

/// The decay rate −ln ρ(Φ)/T of the closed loop linearised about another
/// state (same gain), to bound how much the rate changes along the
/// non-linear trajectory.
fn local_rate(lqr: &Lqr<3>, q: &V3, qd: &V3) -> Result<f64, String> {
    let model = rpr().map_err(|e| e.to_string())?;
    let tau = lqr.u_star - lqr.k_q * (q - lqr.set_point) - lqr.k_v * qd;
    let (d_q, d_qd, d_tau) = model.forward_dynamics_derivatives(q, qd, &tau);
    let mut a = DMatrix::<f64>::zeros(6, 6);
    let mut b = DMatrix::<f64>::zeros(6, 3);
    for i in 0..3 {
        a[(i, 3 + i)] = 1.0;
        for j in 0..3 {
            a[(3 + i, j)] = d_q[(i, j)];
            a[(3 + i, 3 + j)] = d_qd[(i, j)];
            b[(3 + i, j)] = d_tau[(i, j)];
        }
    }
    let period = lqr.design.period;
    let (a_d, b_d) = zero_order_hold(&a, &b, period);
    let radius = (a_d - b_d * &lqr.design.k)
        .complex_eigenvalues()
        .iter()
        .map(|l| l.norm())
        .fold(0.0, f64::max);
    Ok(-radius.ln() / period)
}

fn check(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    if log.len() < 10 {
        r.at_least("log rows", log.len() as f64, 10.0);
        return r;
    }
    let period = log.t[1] - log.t[0];
    let lqr = match design(period) {
        Ok(c) => c,
        Err(e) => {
            r.at_least(format!("LQR design ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let d = &lqr.design;
    let rho = d.spectral_radius();
    let sigma = d.decay_rate();
    // The slowest mode λ₁ (|λ₁| = ρ), and the next slower radius ρ₂, which
    // sets how fast the faster modes fade from the error.
    let slowest = d
        .eigenvalues
        .iter()
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .copied()
        .unwrap_or_default();
    let rho2 = d
        .eigenvalues
        .iter()
        .map(|l| l.norm())
        .filter(|&m| m < rho * (1.0 - 1e-6))
        .fold(0.0, f64::max);
    // Fit from when the faster modes are down by 1e-3 relative to the
    // slowest, to when the slowest predicts 1e-8 of the initial error
    // (integration and round-off stay far below), or the end of the log.
    let last = log.len() - 1;
    let from = if rho2 > 0.0 {
        ((1e-3f64).ln() / (rho2 / rho).ln()).ceil() as usize
    } else {
        0
    };
    let to = (((1e-8f64).ln() / rho.ln()).floor() as usize).min(last - 1);
    if to < from + 10 {
        r.at_least(
            format!("samples in the fit window {from}..{to}"),
            to.saturating_sub(from) as f64,
            10.0,
        );
        return r;
    }
    let errors: Vec<DVector<f64>> = (0..log.len()).map(|i| error(log, i)).collect();
    let envelopes: Vec<f64> = (0..last)
        .map(|k| envelope(&errors[k], &errors[k + 1], slowest))
        .collect();
    let measured = -log_slope(&log.t, &envelopes, from, to);

    // Tolerance from the set-up:
    // - the linear discrete loop x̃_{k+1} = Φ x̃_k from the same x̃₀, fitted
    //   the same way, shows the estimator's own bias (what is left of the
    //   faster modes in the window);
    // - the non-linearity: the rate of the loop linearised at the state at
    //   the start of the fit window (the largest in it) instead of at q*.
    let phi = d.closed_loop();
    let mut linear = Vec::with_capacity(log.len());
    let mut x = errors[0].clone();
    for _ in 0..log.len() {
        let next = &phi * &x;
        linear.push(envelope(&x, &next, slowest));
        x = next;
    }
    let linear_rate = -log_slope(&log.t, &linear, from, to);
    let nonlinear = match local_rate(&lqr, &row(&log.q, from), &row(&log.qd, from)) {
        Ok(rate) => (rate - sigma).abs(),
        Err(e) => {
            r.at_least(format!("local linearisation ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let tolerance = (linear_rate - sigma).abs() + nonlinear;
    r.at_most(
        "spectral radius of the discretised closed loop",
        rho,
        1.0 - 1e-9,
    );
    r.near(
        format!(
            "error-envelope decay rate [1/s], t in [{:.3}, {:.3}] s",
            log.t[from], log.t[to]
        ),
        measured,
        sigma,
        tolerance,
    );
    r
}

pub(super) const IMPULSE: Scenario = Scenario {
    name: "lqr-impulse",
    figure: "LQR (issue 12)",
    claim: "A discrete LQR designed on the zero-order-hold discretisation of the linearisation about $q^*$ returns the arm to $q^*$ after an impulsive torque, with the error envelope decaying at the rate $-\\ln(\\rho)/T$ that the closed-loop eigenvalues predict.",
    parameters: "$q^* = (\\pi/6, 0.1, \\pi/3)$, impulse $p = (0.5, 1.5, 0.05)$ N m s / N s at $t = 0$ ($q(0) = q^*$, $\\dot q(0) = B(q^*)^{-1} p$); $Q = \\mathrm{diag}(10^4, 10^4, 10^4, 10, 10, 1)$, $R = 1$; designed at the control period $T$ on the generated model; 4 s, RK4.",
    run,
    check,
};

#[cfg(test)]
mod tests {
    use super::*;

    /// The claim holds at the study's 1 kHz too (the scenario tests run it at 250 Hz).
    #[test]
    fn holds_at_the_study_rate() {
        let log = IMPULSE.run().unwrap();
        let result = IMPULSE.check(&log);
        assert!(result.passed(), "{result}");
    }

    /// A measurement that is not finite is an error, not a torque.
    #[test]
    fn a_non_finite_measurement_is_an_error() {
        use crate::controllers::{ControlError, Controller, Measurement};
        let mut c = design(1e-3).unwrap();
        let mut m = Measurement {
            t: 0.0,
            dt: 1e-3,
            q: set_point(),
            qd: V3::zeros(),
            h_e: nalgebra::Vector6::zeros(),
        };
        assert!((c.step(&m).unwrap() - c.u_star).norm() < 1e-12);
        m.qd[1] = f64::NAN;
        assert!(matches!(c.step(&m), Err(ControlError::NonFinite(_))));
        m.qd[1] = 0.0;
        m.dt = 2e-3;
        assert!(matches!(c.step(&m), Err(ControlError::InvalidParameter(_))));
    }
}

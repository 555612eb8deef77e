//! Adaptive control of the 1-DoF link under gravity (report section 8):
//! Slotine–Li with π = (I, F, G), on the numeric pendulum with viscous
//! friction F added by the simulator.

use nalgebra::{SVector, Vector1, Vector3};
use std::f64::consts::PI;

use super::{CheckResult, Sampling, Scenario, pendulum, row};
use crate::controllers::{Adaptive, OneLinkRegressor, SlotineLiRegressor};
use crate::log::Log;
use crate::simulator::SimError;
use crate::trajectory::{Sinusoid, SquareWave, SumOfSinusoids, Trajectory};

/// True (I, F, G) of the plant: I = m (L² + w²)/12 + m (L/2)² for the
/// 1 kg, 0.5 m × 0.02 m × 0.02 m bar, F = 0.1 N m s/rad (our choice), G = m g0 L/2.
pub const ONE_LINK_PARAMETERS: [f64; 3] = [
    1.0 * (0.25 + 0.0004) / 12.0 + 1.0 * 0.0625,
    0.1,
    1.0 * 9.81 * 0.25,
];
/// Initial estimates (ours): half the true inertia and gravity, no friction.
const INITIAL_ESTIMATE: [f64; 3] = [0.04, 0.0, 1.2];
const LAMBDA: f64 = 10.0;
const KD: f64 = 1.0;
/// K_π⁻¹ (adaptation gains).
const ADAPTATION: [f64; 3] = [1.0, 1.0, 20.0];
const DURATION: f64 = 20.0;

fn controller<T: Trajectory<1>>(trajectory: T) -> Adaptive<OneLinkRegressor, T, 1, 3> {
    Adaptive::new(
        OneLinkRegressor,
        trajectory,
        Vector1::new(LAMBDA),
        Vector1::new(KD),
        Vector3::from(ADAPTATION),
        Vector3::from(INITIAL_ESTIMATE),
    )
}

fn run<T: Trajectory<1>>(sampling: &Sampling, trajectory: T) -> Result<Log, SimError> {
    let plant = pendulum()?;
    let mut sim = sampling.simulator(&plant);
    sim.viscous_friction = Vector1::new(ONE_LINK_PARAMETERS[1]);
    // The link starts on the reference: the error comes from the wrong
    // parameter estimates alone, not from an initial velocity jump that the
    // sampled update law would first have to absorb.
    let start = trajectory.sample(0.0);
    let mut c = controller(trajectory);
    sim.run(&mut c, start.position, start.velocity, DURATION)
}

/// V = ½ I σ² + Λ K_D q̃² + ½ π̃ᵀ K_π π̃ at row `i`.
fn lyapunov(log: &Log, i: usize) -> f64 {
    let e = log.q_d.row(i)[0] - log.q.row(i)[0];
    let e_dot = log.qd_d.row(i)[0] - log.qd.row(i)[0];
    let sigma = e_dot + LAMBDA * e;
    let estimate: SVector<f64, 3> = row(&log.estimates, i);
    let tilde = estimate - Vector3::from(ONE_LINK_PARAMETERS);
    let k_pi = Vector3::from(ADAPTATION).map(|a| 1.0 / a);
    0.5 * ONE_LINK_PARAMETERS[0] * sigma * sigma
        + LAMBDA * KD * e * e
        + 0.5 * tilde.dot(&k_pi.component_mul(&tilde))
}

fn check(log: &Log, period: f64, reference: &impl Trajectory<1>) -> CheckResult {
    let mut r = CheckResult::default();
    if log.estimates.width() != 3 || log.q_d.width() != 1 || log.len() < 2 {
        r.at_least("logged estimates and reference", f64::NAN, 0.0);
        return r;
    }
    // In continuous time V̇ = −K_D q̃̇² − Λ K_D Λ q̃² − F σ² ≤ 0. Sampling adds,
    // per period T, at most ½ T² wᵀ K_π⁻¹ w from the explicit Euler update
    // (w = Yᵀσ, the update Δπ̂ = T K_π⁻¹ w) and T |σ| |τ_{k+1} − τ_k| from the
    // held torque: V may rise by no more than the sum of these over the run.
    let v0 = lyapunov(log, 0);
    let t_s = log.t[1] - log.t[0];
    let end = log.t[log.len() - 1];
    let last_period = log.index_at(end - period);
    let (mut rise, mut allowance, mut allowance_last) = (0.0, 0.0, 0.0);
    let mut v_prev = v0;
    for i in 1..log.len() {
        let v = lyapunov(log, i);
        rise += (v - v_prev).max(0.0);
        v_prev = v;
        let k = i - 1;
        let d = reference.sample(log.t[k]);
        let (q, qd) = (log.q.row(k)[0], log.qd.row(k)[0]);
        let (e, e_dot) = (d.position[0] - q, d.velocity[0] - qd);
        let sigma = e_dot + LAMBDA * e;
        let y = OneLinkRegressor.regressor(
            &Vector1::new(q),
            &Vector1::new(qd),
            &Vector1::new(d.velocity[0] + LAMBDA * e),
            &Vector1::new(d.acceleration[0] + LAMBDA * e_dot),
        );
        let w = y.transpose() * sigma;
        let update = 0.5 * t_s * t_s * w.dot(&Vector3::from(ADAPTATION).component_mul(&w));
        let hold = t_s * sigma.abs() * (log.tau.row(k + 1)[0] - log.tau.row(k)[0]).abs();
        allowance += update + hold;
        if k >= last_period {
            allowance_last += update + hold;
        }
    }
    r.at_most(
        "total increase of V over the run [J] vs the sampling allowance",
        rise,
        allowance,
    );
    r.at_most("V(T) / V(0)", v_prev / v0, 1.0);
    // Bounded estimates follow from V(t) ≤ V(0) (checked above): the
    // estimate error's own bound sqrt(2 V(0)/λ_min(K_π)) holds at t = 0 by
    // construction, so it would measure nothing and is not a check.
    // Vanishing error: ∫ Λ K_D Λ q̃² dt over [t1, t2] is at most V(t1) − V(t2)
    // plus what sampling may add over [t1, t2] (the allowance above), so the
    // mean square over the last period P is at most
    // (V(T − P) + allowance) / (Λ² K_D P); and it must have fallen by more
    // than an order of magnitude since the first period.
    let mean_square = |t0: f64, t1: f64| {
        let (a, b) = (log.index_at(t0), log.index_at(t1));
        (a..b)
            .map(|i| (log.q_d.row(i)[0] - log.q.row(i)[0]).powi(2))
            .sum::<f64>()
            / (b - a).max(1) as f64
    };
    let first = mean_square(0.0, period);
    let last = mean_square(end - period, end);
    let v_before = lyapunov(log, log.index_at(end - period));
    r.at_most(
        "mean-square error, last period [rad^2] vs (V(T - P) + sampling allowance) / (Lambda^2 K_D P)",
        last,
        (v_before + allowance_last) / (LAMBDA * LAMBDA * KD * period),
    );
    r.at_most("mean-square error, last / first period", last / first, 0.1);
    r
}

/// q_d = A sin(ωt), A = π/4 rad, ω = π rad/s (ours).
fn sinusoid() -> Sinusoid<1> {
    Sinusoid {
        mean: Vector1::zeros(),
        amplitude: Vector1::new(PI / 4.0),
        omega: PI,
    }
}

/// q̈_d = ±2 rad/s² square wave of period 2 s, integrated to a periodic q_d.
fn square_wave() -> SquareWave<1> {
    SquareWave::periodic(Vector1::zeros(), Vector1::new(2.0), 2.0)
}

/// Two frequencies (ours): π/4 rad at π/2 rad/s and 0.2 rad at 2π rad/s.
fn exciting() -> SumOfSinusoids<1, 2> {
    SumOfSinusoids {
        mean: Vector1::zeros(),
        terms: [
            (Vector1::new(PI / 4.0), PI / 2.0),
            (Vector1::new(0.2), 2.0 * PI),
        ],
    }
}

/// The exciting run's check: the adaptive claims, and convergence of every
/// estimate: its error at the end at most a tenth of its initial error
/// (the same order-of-magnitude criterion as the tracking error's).
fn check_exciting(log: &Log) -> CheckResult {
    let mut r = check(log, 4.0, &exciting());
    if log.estimates.width() != 3 {
        return r;
    }
    let truth = Vector3::from(ONE_LINK_PARAMETERS);
    let first: SVector<f64, 3> = row(&log.estimates, 0);
    let last: SVector<f64, 3> = row(&log.estimates, log.len() - 1);
    for (k, name) in ["I", "F", "G"].iter().enumerate() {
        r.at_most(
            format!("|{name}_hat(T) - {name}| / |{name}_hat(0) - {name}|"),
            (last[k] - truth[k]).abs() / (first[k] - truth[k]).abs(),
            0.1,
        );
    }
    r
}

pub(super) const EXCITING: Scenario = Scenario {
    name: "adaptive-two-frequencies",
    figure: "Figures 28-29",
    claim: "With a persistently exciting reference (two frequencies) the estimates of $(I, F, G)$ converge to the true values, which the single sinusoid cannot give: with $q_d = A \\sin \\omega t$ the regressor columns $\\ddot q_r$ and $\\sin q$ are nearly proportional ($\\ddot q_d = -\\omega^2 q_d$, $\\sin q \\approx q$), so only the combination $G - \\omega^2 I$ is excited and $I$ and $G$ are not told apart.",
    parameters: "as adaptive-sinusoid with $q_d = \\frac{\\pi}{4} \\sin \\frac{\\pi t}{2} + 0.2 \\sin 2\\pi t$; 20 s.",
    run: |sampling| run(sampling, exciting()),
    check: check_exciting,
};

pub(super) const SINUSOID: Scenario = Scenario {
    name: "adaptive-sinusoid",
    figure: "Figures 28-29",
    claim: "Slotine–Li adaptive control of the 1-DoF link tracks $q_d = A \\sin \\omega t$: the Lyapunov function $V$, and with it the estimate error, grows by no more than sampling allows, and the mean-square tracking error falls by more than ten times. The estimates need not converge: one sinusoid excites only $G - \\omega^2 I$ (see adaptive-two-frequencies).",
    parameters: "link: 1 kg, 0.5 m bar ($I = 0.08337$ kg m², $G = 2.4525$ N m), $F = 0.1$ N m s; $\\hat\\pi(0) = (0.04, 0, 1.2)$; $\\Lambda = 10$, $K_D = 1$, $K_\\pi^{-1} = \\mathrm{diag}(1, 1, 20)$; $A = \\pi/4$, $\\omega = \\pi$ rad/s; the link starts on the reference; 20 s.",
    run: |sampling| run(sampling, sinusoid()),
    check: |log| check(log, 2.0, &sinusoid()),
};

pub(super) const SQUARE_WAVE: Scenario = Scenario {
    name: "adaptive-square-wave",
    figure: "Figures 30-31",
    claim: "With a periodic square-wave $\\ddot q_d$ the adaptive controller still tracks: $V$ grows by no more than sampling allows, the estimates stay bounded and the mean-square error falls by more than ten times.",
    parameters: "as adaptive-sinusoid with $\\ddot q_d = \\pm 2$ rad/s², period 2 s, $\\dot q_d(0) = -1$ rad/s so $q_d$ is periodic.",
    run: |sampling| run(sampling, square_wave()),
    check: |log| check(log, 2.0, &square_wave()),
};

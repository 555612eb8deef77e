//! Joint-space PD with gravity compensation (report section 6) and joint-space
//! inverse dynamics (section 7) on the study's arm.

use nalgebra::SVector;
use std::f64::consts::PI;
use symdyn_model::RobotModel;
use symdyn_robots::Rpr;

use super::{
    CheckResult, Sampling, Scenario, decay_rate, hold_error_bound, newton, row, rpr,
    settled_tolerance,
};
use crate::controllers::{GravityCompensation, InverseDynamics, JointPd, PerturbedModel};
use crate::log::Log;
use crate::simulator::{SimError, Simulator};
use crate::trajectory::{Constant, Sinusoid, Trajectory};

type V3 = SVector<f64, 3>;

/// Report section 6: from q = 0 to q_d = (π/6, 0.1, π/3).
fn pd_target() -> V3 {
    V3::new(PI / 6.0, 0.1, PI / 3.0)
}
/// Section 6 gains (ours: the report gives none). Roughly critically damped
/// per joint with the diagonal of B: K_D ≈ 2 √(K_P b_ii).
fn pd_kp() -> V3 {
    V3::new(50.0, 200.0, 20.0)
}
fn pd_kd() -> V3 {
    V3::new(15.0, 60.0, 2.0)
}
const PD_DURATION: f64 = 5.0;

fn run_pd(sampling: &Sampling, gravity: GravityCompensation) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let mut c = JointPd::new(
        &model,
        Constant {
            position: pd_target(),
        },
        pd_kp(),
        pd_kd(),
        gravity,
    );
    sampling
        .simulator(&plant)
        .run(&mut c, V3::zeros(), V3::zeros(), PD_DURATION)
}

/// Converged to `q_expected` within the tolerance from the linearised decay rate.
fn check_settled(
    log: &Log,
    q_expected: &V3,
    law: impl Fn(&V3, &V3) -> V3,
    result: &mut CheckResult,
) -> Option<V3> {
    let model = rpr().ok()?;
    let sim = Simulator::new(&model);
    let last = log.len() - 1;
    let q_end: V3 = row(&log.q, last);
    let rate = match decay_rate(&sim, law, q_expected) {
        Ok(r) => r,
        Err(e) => {
            result.at_least(format!("closed-loop decay rate [1/s] ({e})"), f64::NAN, 0.0);
            return None;
        }
    };
    let q0: V3 = row(&log.q, 0);
    let tol = settled_tolerance((q0 - q_expected).norm(), rate, log.t[last]);
    result.near(
        "|q(T) - q_eq| [rad, m]",
        (q_end - q_expected).norm(),
        0.0,
        tol,
    );
    result.near(
        "|qd(T)| [rad/s, m/s]",
        row::<3>(&log.qd, last).norm(),
        0.0,
        tol * rate.max(1.0),
    );
    Some(q_end)
}

fn check_pd_converges(log: &Log, gravity: GravityCompensation) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    let (kp, kd, qd) = (pd_kp(), pd_kd(), pd_target());
    let law = |q: &V3, v: &V3| {
        let g = match gravity {
            GravityCompensation::Measured => m.gravity(q),
            GravityCompensation::Desired => m.gravity(&qd),
            GravityCompensation::Off => V3::zeros(),
        };
        kp.component_mul(&(qd - q)) - kd.component_mul(v) + g
    };
    check_settled(log, &qd, law, &mut r);
    r
}

pub(super) const PD_GRAVITY: Scenario = Scenario {
    name: "joint-pd-gravity",
    figure: "Figure 17",
    claim: "Joint PD with gravity compensation $g(q)$ drives $q$ from 0 to $q_d = (\\pi/6, 0.1, \\pi/3)$ with no steady-state error.",
    parameters: "$q_0 = 0$, $q_d = (\\pi/6, 0.1, \\pi/3)$; $K_P = \\mathrm{diag}(50, 200, 20)$, $K_D = \\mathrm{diag}(15, 60, 2)$; 5 s at 1 kHz, RK4.",
    run: |sampling| run_pd(sampling, GravityCompensation::Measured),
    check: |log| check_pd_converges(log, GravityCompensation::Measured),
};

pub(super) const PD_DESIRED_GRAVITY: Scenario = Scenario {
    name: "joint-pd-constant-gravity",
    figure: "Figure 19",
    claim: "Joint PD with the constant compensation $g(q_d)$ also reaches $q_d$ exactly, since $q_d$ is still an equilibrium.",
    parameters: "as joint-pd-gravity, with $g(q_d)$ in place of $g(q)$.",
    run: |sampling| run_pd(sampling, GravityCompensation::Desired),
    check: |log| check_pd_converges(log, GravityCompensation::Desired),
};

/// The equilibrium of PD without compensation: K_P (q_d − q) = g(q).
pub(crate) fn pd_uncompensated_equilibrium() -> Result<V3, String> {
    let m = rpr().map_err(|e| e.to_string())?;
    let (kp, qd) = (pd_kp(), pd_target());
    newton(|q| kp.component_mul(&(qd - q)) - m.gravity(q), qd)
}

fn check_pd_no_gravity(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    let q_star = match pd_uncompensated_equilibrium() {
        Ok(q) => q,
        Err(e) => {
            r.at_least(
                format!("equilibrium K_P (q_d - q) = g(q) ({e})"),
                f64::NAN,
                0.0,
            );
            return r;
        }
    };
    let (kp, kd, qd) = (pd_kp(), pd_kd(), pd_target());
    let law = |q: &V3, v: &V3| kp.component_mul(&(qd - q)) - kd.component_mul(v);
    let Some(q_end) = check_settled(log, &q_star, law, &mut r) else {
        return r;
    };
    // The error is the static deflection K_P⁻¹ g(q*): none in joint 1, whose
    // axis is vertical, g2 = (m2 + m3) g0 on the prismatic joint.
    let e = qd - q_end;
    let g = m.gravity(&q_star);
    let tol = (q_end - q_star).norm().max(1e-9) * 2.0;
    r.near("e1 = q_d1 - q1 [rad]", e[0], 0.0, tol);
    r.near("e2 [m] vs g2(q*)/K_P2", e[1], g[1] / kp[1], tol);
    r.near("e3 [rad] vs g3(q*)/K_P3", e[2], g[2] / kp[2], tol);
    // The study's observation: joints 2 and 3 do not reach q_d.
    r.at_least("|e2| [m]: joint 2 stays off", e[1].abs(), 1e3 * tol);
    r.at_least("|e3| [rad]: joint 3 stays off", e[2].abs(), 1e3 * tol);
    r
}

pub(super) const PD_NO_GRAVITY: Scenario = Scenario {
    name: "joint-pd-no-gravity",
    figure: "Figure 18",
    claim: "Without gravity compensation joints 2 and 3 settle with the static deflection $K_P^{-1} g(q^*)$ at the fixed point $K_P (q_d - q^*) = g(q^*)$; joint 1 has none.",
    parameters: "as joint-pd-gravity, with no gravity term.",
    run: |sampling| run_pd(sampling, GravityCompensation::Off),
    check: check_pd_no_gravity,
};

/// Section 6.3.4: q_d(t) = q̄ + Δ sin(ωt) about the section-6 target.
fn sinusoid() -> Sinusoid<3> {
    Sinusoid {
        mean: pd_target(),
        amplitude: V3::new(0.2, 0.05, 0.3),
        omega: 2.0,
    }
}
const SINUSOID_DURATION: f64 = 4.0 * PI;

fn check_pd_sinusoid(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    let s = sinusoid();
    let period = 2.0 * PI / s.omega;
    // Linearised about the reference, B ë + K_D ė + K_P e ≈ B(q_d) q̈_d + C q̇_d
    // =: τ_ff; at frequency ω, |e| ≤ |τ_ff| / λ_min(K_P − ω² B) (the real part
    // of the dynamic stiffness bounds it from below).
    let kp = nalgebra::Matrix3::from_diagonal(&pd_kp());
    let (mut tau_ff, mut lambda) = (0.0f64, f64::INFINITY);
    for k in 0..=200 {
        let t = period * k as f64 / 200.0;
        let d = s.sample(t);
        let b = m.mass_matrix(&d.position);
        let f = b * d.acceleration + m.coriolis(&d.position, &d.velocity) * d.velocity;
        tau_ff = tau_ff.max(f.norm());
        let stiffness = kp - b * (s.omega * s.omega);
        lambda = lambda.min(stiffness.symmetric_eigenvalues().min());
    }
    let error_in = |t0: f64, t1: f64| {
        (log.index_at(t0)..=log.index_at(t1))
            .map(|i| (row::<3>(&log.q_d, i) - row::<3>(&log.q, i)).norm())
            .fold(0.0, f64::max)
    };
    let end = log.t[log.len() - 1];
    let last = error_in(end - period, end);
    let previous = error_in(end - 2.0 * period, end - period);
    r.at_most(
        "max |q_d - q| over the last period [rad, m]",
        last,
        tau_ff / lambda,
    );
    // Settled into a periodic error: the envelope no longer grows.
    r.at_most(
        "last-period max error / previous-period max error",
        last / previous,
        1.0 + 1e-3,
    );
    r
}

pub(super) const PD_SINUSOID: Scenario = Scenario {
    name: "joint-pd-sinusoid",
    figure: "Figure 20",
    claim: "With $q_d(t) = \\bar q + \\Delta \\sin \\omega t$ the PD + $g(q)$ tracking error stays bounded by $\\|B \\ddot q_d + C \\dot q_d\\| / \\lambda_{\\min}(K_P - \\omega^2 B)$ and settles into a periodic oscillation.",
    parameters: "$\\bar q = (\\pi/6, 0.1, \\pi/3)$, $\\Delta = (0.2, 0.05, 0.3)$, $\\omega = 2$ rad/s; gains as joint-pd-gravity; $q_0 = 0$; $4\\pi$ s.",
    run: |sampling| {
        let plant = rpr()?;
        let model = Rpr;
        let mut c = JointPd::new(
            &model,
            sinusoid(),
            pd_kp(),
            pd_kd(),
            GravityCompensation::Measured,
        );
        sampling
            .simulator(&plant)
            .run(&mut c, V3::zeros(), V3::zeros(), SINUSOID_DURATION)
    },
    check: check_pd_sinusoid,
};

// ---- inverse dynamics ------------------------------------------------------

/// Report section 7: from q = 0 to q_d = (π/6, 0.1, −π/3).
fn id_target() -> V3 {
    V3::new(PI / 6.0, 0.1, -PI / 3.0)
}
/// Our nominal settling time (2 %) of the error dynamics; the report's
/// "small" one is 1 s.
const ID_SETTLING: f64 = 2.0;
const ID_FAST_SETTLING: f64 = 1.0;
/// Factor of the perturbed model on B, C and g (ours: 20 % low).
const ID_MODEL_FACTOR: f64 = 0.8;

/// ω_n of a critically damped second-order system with 2 % settling time t_s.
fn natural_frequency(t_settle: f64) -> f64 {
    5.8335 / t_settle
}

/// Inverse dynamics from 0 to the section-7 target with critically damped
/// error dynamics of settling time `t_settle`, the controller's model scaled
/// by `model_factor` (1 = exact), sampled as `sampling` says, for `duration` s.
pub fn inverse_dynamics_with_settling_time(
    sampling: &Sampling,
    t_settle: f64,
    model_factor: f64,
    duration: f64,
) -> Result<Log, SimError> {
    let plant = rpr()?;
    let true_model = Rpr;
    let model = PerturbedModel {
        inner: &true_model,
        inertia: model_factor,
        coriolis: model_factor,
        gravity: model_factor,
    };
    let mut c = InverseDynamics::critically_damped(
        &model,
        Constant {
            position: id_target(),
        },
        t_settle,
    );
    sampling
        .simulator(&plant)
        .run(&mut c, V3::zeros(), V3::zeros(), duration)
}

/// e(t) = e0 (1 + ω t) e^{−ω t}: ë + 2ω ė + ω² e = 0 from rest.
pub(crate) fn critically_damped_error(e0: &V3, omega: f64, t: f64) -> V3 {
    e0 * ((1.0 + omega * t) * (-omega * t).exp())
}

/// The analytic error e(t) = e0 (1 + ωt) e^{−ωt} of the exact
/// inverse-dynamics scenario (ω of its 2 s settling time), for plots.
pub fn exact_inverse_dynamics_error(e0: &V3, t: f64) -> V3 {
    critically_damped_error(e0, natural_frequency(ID_SETTLING), t)
}

fn check_id_exact(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    let omega = natural_frequency(ID_SETTLING);
    let e0 = id_target() - row::<3>(&log.q, 0);
    let mut worst = V3::zeros();
    for i in 0..log.len() {
        let e = id_target() - row::<3>(&log.q, i);
        worst = worst.sup(&(e - critically_damped_error(&e0, omega, log.t[i])).abs());
    }
    // The only departure from ë + K_D ė + K_P e = 0 is the zero-order hold.
    let bound = hold_error_bound(
        log,
        &m,
        |_| nalgebra::Matrix3::identity(),
        omega,
        0..log.len(),
    );
    for j in 0..3 {
        r.at_most(
            format!("max |e{} - e{}_analytic|", j + 1, j + 1),
            worst[j],
            bound[j] + 1e-12,
        );
    }
    r
}

pub(super) const ID_EXACT: Scenario = Scenario {
    name: "joint-inverse-dynamics-exact",
    figure: "Figure 23",
    claim: "With the exact model the joint error follows the analytic solution of $\\ddot e + K_D \\dot e + K_P e = 0$, within the zero-order-hold bound $\\max |B^{-1} (\\tau_{k+1} - \\tau_k)| / \\omega^2$.",
    parameters: "$q_0 = 0$, $q_d = (\\pi/6, 0.1, -\\pi/3)$; $K_P = \\omega^2$, $K_D = 2\\omega$ with $\\omega = 5.8335/t_s$, $t_s = 2$ s (2 % settling, critically damped); 4 s at 1 kHz.",
    run: |sampling| inverse_dynamics_with_settling_time(sampling, ID_SETTLING, 1.0, 4.0),
    check: check_id_exact,
};

/// Steady state of the perturbed computed torque: with q̇ = q̈_d = 0,
/// B̂(q) K_P (q_d − q) + ĝ(q) = g(q).
pub(crate) fn id_perturbed_equilibrium() -> Result<V3, String> {
    let m = rpr().map_err(|e| e.to_string())?;
    let kp = natural_frequency(ID_SETTLING).powi(2);
    let f = ID_MODEL_FACTOR;
    newton(
        |q| m.mass_matrix(q) * (id_target() - q) * (f * kp) + m.gravity(q) * f - m.gravity(q),
        id_target(),
    )
}

fn check_id_perturbed(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    let q_star = match id_perturbed_equilibrium() {
        Ok(q) => q,
        Err(e) => {
            r.at_least(format!("equilibrium ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let omega = natural_frequency(ID_SETTLING);
    let (kp, kd, f) = (omega * omega, 2.0 * omega, ID_MODEL_FACTOR);
    let law = |q: &V3, v: &V3| {
        let y = (id_target() - q) * kp - v * kd;
        (m.mass_matrix(q) * y + m.coriolis_torque(q, v) + m.gravity(q)) * f
    };
    let Some(q_end) = check_settled(log, &q_star, law, &mut r) else {
        return r;
    };
    let e = id_target() - q_end;
    let tol = (q_end - q_star).norm().max(1e-9) * 2.0;
    // Joint 2 is a vertical prismatic joint carrying everything after it, so
    // gravity acts like accelerating it: g(q) = B(q) (0, g0, 0). At rest the
    // law gives f B (K_P e) = (1 − f) g, hence e = ((1 − f)/f) (0, g0/K_P, 0):
    // the whole steady-state error is in joint 2.
    let e2 = (1.0 - f) / f * 9.81 / kp;
    r.near("e1 [rad]", e[0], 0.0, tol);
    r.near("e2 [m] vs ((1 - f)/f) g0 / K_P", e[1], e2, tol);
    r.near("e3 [rad]", e[2], 0.0, tol);
    r.at_least(
        "|e2| [m]: a steady-state error appears",
        e[1].abs(),
        1e3 * tol,
    );
    r
}

pub(super) const ID_PERTURBED: Scenario = Scenario {
    name: "joint-inverse-dynamics-perturbed",
    figure: "Figure 24",
    claim: "With $B$, $C$, $g$ all 20 % low in the controller the arm settles at the fixed point $\\hat B(q) K_P (q_d - q) = g(q) - \\hat g(q)$: since $g(q) = B(q) (0, g_0, 0)^T$ for this arm, the error is $\\frac{1 - f}{f} g_0/K_P$ in the prismatic joint 2 and zero in joints 1 and 3.",
    parameters: "as joint-inverse-dynamics-exact with $\\hat B = 0.8 B$, $\\hat C = 0.8 C$, $\\hat g = 0.8 g$; 8 s.",
    run: |sampling| {
        inverse_dynamics_with_settling_time(sampling, ID_SETTLING, ID_MODEL_FACTOR, 8.0)
    },
    check: check_id_perturbed,
};

/// Peak of the inertial torque |τ − n(q, q̇)| per joint over a log (n from
/// the plant's model: the part of τ that accelerates the arm).
fn inertial_peak(log: &Log, m: &symdyn_model::NumericModel<3>) -> V3 {
    let mut peak = V3::zeros();
    for i in 0..log.len() {
        let (q, qd) = (row::<3>(&log.q, i), row::<3>(&log.qd, i));
        let inertial = row::<3>(&log.tau, i) - m.coriolis_torque(&q, &qd) - m.gravity(&q);
        peak = peak.sup(&inertial.abs());
    }
    peak
}

/// Link 3's mass as the wrong controller model believes it (ours: 50 % high,
/// an unmodelled payload the other way round).
const ID_LINK3_MASS_FACTOR: f64 = 1.5;

/// The study arm with link 3's mass (and so its inertia) scaled.
fn heavy_link3_model() -> Result<symdyn_model::NumericModel<3>, SimError> {
    let mut spec = symdyn_model::Spec::study_rpr();
    let link = &mut spec.joints[2].link;
    link.mass *= ID_LINK3_MASS_FACTOR;
    for row in link.inertia.iter_mut() {
        for v in row.iter_mut() {
            *v *= ID_LINK3_MASS_FACTOR;
        }
    }
    symdyn_model::NumericModel::new(&spec).map_err(|e| SimError::InvalidSetup(e.to_string()))
}

fn run_id_wrong_link(sampling: &Sampling) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = heavy_link3_model()?;
    let mut c = InverseDynamics::critically_damped(
        &model,
        Constant {
            position: id_target(),
        },
        ID_SETTLING,
    );
    sampling
        .simulator(&plant)
        .run(&mut c, V3::zeros(), V3::zeros(), 8.0)
}

/// Steady state with the wrong link-3 mass: B̂(q) K_P (q_d − q) + ĝ(q) = g(q).
pub(crate) fn id_wrong_link_equilibrium() -> Result<V3, String> {
    let m = rpr().map_err(|e| e.to_string())?;
    let wrong = heavy_link3_model().map_err(|e| e.to_string())?;
    let kp = natural_frequency(ID_SETTLING).powi(2);
    newton(
        |q| wrong.mass_matrix(q) * (id_target() - q) * kp + wrong.gravity(q) - m.gravity(q),
        id_target(),
    )
}

fn check_id_wrong_link(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(wrong) = heavy_link3_model() else {
        return r;
    };
    let q_star = match id_wrong_link_equilibrium() {
        Ok(q) => q,
        Err(e) => {
            r.at_least(format!("equilibrium ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let omega = natural_frequency(ID_SETTLING);
    let (kp, kd) = (omega * omega, 2.0 * omega);
    let law = |q: &V3, v: &V3| {
        let y = (id_target() - q) * kp - v * kd;
        wrong.mass_matrix(q) * y + wrong.coriolis_torque(q, v) + wrong.gravity(q)
    };
    let Some(q_end) = check_settled(log, &q_star, law, &mut r) else {
        return r;
    };
    // g = B (0, g0, 0) holds for any masses of this geometry, so the rest
    // state is e = K_P⁻¹ B̂⁻¹ (B − B̂)(0, g0, 0): column 2 of B − B̂ is
    // (0, m3 − m̂3, −(m3 − m̂3) d3 sin q3 / 2), an error in joints 2 and 3.
    let e = id_target() - q_end;
    let tol = (q_end - q_star).norm().max(1e-9) * 2.0;
    r.near("e1 [rad]", e[0], 0.0, tol);
    r.at_least("|e2| [m]: joint 2 stays off", e[1].abs(), 1e3 * tol);
    r.at_least("|e3| [rad]: joint 3 stays off", e[2].abs(), 1e3 * tol);
    r
}

pub(super) const ID_WRONG_LINK: Scenario = Scenario {
    name: "joint-inverse-dynamics-wrong-link",
    figure: "Figure 24",
    claim: "With only link 3's mass wrong in the controller's model (50 % high) the error does not stay in joint 2: the arm rests at $\\hat B(q) K_P (q_d - q) = g(q) - \\hat g(q)$, off in joints 2 and 3, as the study observed.",
    parameters: "as joint-inverse-dynamics-exact with the controller's model (the numeric model) of the arm with $m_3$ and $I_3$ 1.5 times the true ones; 8 s.",
    run: run_id_wrong_link,
    check: check_id_wrong_link,
};

fn check_id_fast(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    // The design run, same sampling as this log's, with twice the settling
    // time: K_P = ω² with ω ∝ 1/t_s, so the commanded acceleration of the
    // step, y = ω² e0 e^{−ωt}(1 − ωt), and with it the inertial torque
    // scale as 1/t_s²: halving t_s must multiply the measured peaks by 4.
    let sampling = Sampling {
        control_period: log.t[1] - log.t[0],
        ..Sampling::default()
    };
    let design = match inverse_dynamics_with_settling_time(&sampling, ID_SETTLING, 1.0, 3.0) {
        Ok(l) => l,
        Err(e) => {
            r.at_least(format!("the t_s = 2 s run ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let (fast, slow) = (inertial_peak(log, &m), inertial_peak(&design, &m));
    let ratio = (ID_SETTLING / ID_FAST_SETTLING).powi(2);
    for j in 0..3 {
        // Both peaks are at the first sample, where the state is the same
        // rest state; the ratio is exact up to round-off.
        r.near(
            format!("peak |tau{0} - n{0}|, t_s = 1 s over t_s = 2 s", j + 1),
            fast[j] / slow[j],
            ratio,
            1e-6 * ratio,
        );
    }
    r
}

pub(super) const ID_FAST: Scenario = Scenario {
    name: "joint-inverse-dynamics-fast",
    figure: "Figure 25",
    claim: "Halving the settling time from 2 s to 1 s multiplies the measured peaks of the inertial torque $\\tau - n$ by four in every joint (the gains, and so the torques, grow as $1/t_s^2$).",
    parameters: "as joint-inverse-dynamics-exact with $t_s = 1$ s; 3 s.",
    run: |sampling| inverse_dynamics_with_settling_time(sampling, ID_FAST_SETTLING, 1.0, 3.0),
    check: check_id_fast,
};

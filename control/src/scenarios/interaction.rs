//! Interaction control against a planar surface (report sections 11–14):
//! compliance, admittance, force control with inner position loop, and
//! parallel force/position control, on the study's arm.
//!
//! Common set-up (ours; the report gives only the gains named below): the arm
//! starts at rest at q0 = (0, 0.1, −π/4), away from the J_P singularity
//! q3 = ±π/2; the surface is horizontal (normal +z, as in the report) and
//! frictionless.

use nalgebra::{SVector, Vector3};
use std::f64::consts::PI;
use symdyn_model::RobotModel;
use symdyn_robots::Rpr;

use super::{CheckResult, Sampling, Scenario, decay_rate, newton, row, rpr, settled_tolerance};
use crate::controllers::{Admittance, Compliance, ForceControl, ForceLaw, ParallelForcePosition};
use crate::environment::PlanarSurface;
use crate::log::Log;
use crate::simulator::{RobotState, SimError, Simulator};
use crate::trajectory::{PointToPoint, Trajectory};

type V3 = SVector<f64, 3>;

fn q0() -> V3 {
    V3::new(0.0, 0.1, -PI / 4.0)
}

/// End-effector position at q0.
fn x0() -> Result<Vector3<f64>, SimError> {
    let t = rpr()?.fkine(&q0());
    Ok(Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]))
}

fn surface(z_offset: f64, stiffness: f64) -> Result<PlanarSurface, SimError> {
    let point = x0()? + Vector3::new(0.0, 0.0, z_offset);
    PlanarSurface::new(point, Vector3::z(), stiffness)
        .map_err(|e| SimError::InvalidSetup(e.to_string()))
}

/// Slowest decay rate of the monic polynomial s^n + c[0] s^{n−1} + … + c[n−1].
fn polynomial_decay_rate(c: &[f64]) -> f64 {
    let n = c.len();
    let companion = nalgebra::DMatrix::from_fn(n, n, |i, j| {
        if i == 0 {
            -c[j]
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    companion
        .complex_eigenvalues()
        .iter()
        .map(|l| -l.re)
        .fold(f64::INFINITY, f64::min)
}

// ---- compliance (section 11) ----------------------------------------------

/// K_P = 50 N/m (report); K_D = 30 N s/m (ours, about critical for the 4.57 kg
/// vertical mass alone); x_d 10 cm below the start, surface 5 cm below.
const COMPLIANCE_KP: f64 = 50.0;
const COMPLIANCE_KD: f64 = 30.0;
const COMPLIANCE_DURATION: f64 = 6.0;

fn compliance_target() -> Result<Vector3<f64>, SimError> {
    Ok(x0()? - Vector3::new(0.0, 0.0, 0.10))
}

fn run_compliance(sampling: &Sampling, k: f64) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let mut sim = sampling.simulator(&plant);
    sim.environment = Some(surface(-0.05, k)?);
    let mut c = Compliance::new(&model, compliance_target()?, COMPLIANCE_KP, COMPLIANCE_KD);
    sim.run(&mut c, q0(), V3::zeros(), COMPLIANCE_DURATION)
}

/// Checks a log's end state against the equilibrium of a static law in
/// contact: the numeric fixed point (zero closed-loop acceleration at rest)
/// and the predicted end-effector position `x_pred`.
fn check_static_equilibrium(
    log: &Log,
    sim: &Simulator<'_, symdyn_model::NumericModel<3>, 3>,
    law: impl Fn(&V3, &V3) -> V3,
    x_pred: &Vector3<f64>,
    r: &mut CheckResult,
) {
    let last = log.len() - 1;
    let q_end: V3 = row(&log.q, last);
    let acceleration = |q: &V3| {
        let s = RobotState {
            q: *q,
            qd: V3::zeros(),
        };
        sim.dynamics(&s, &law(q, &V3::zeros()))
            .map(|d| d.qd)
            .unwrap_or(V3::repeat(f64::NAN))
    };
    let q_eq = match newton(acceleration, q_end) {
        Ok(q) => q,
        Err(e) => return r.at_least(format!("equilibrium ({e})"), f64::NAN, 0.0),
    };
    let rate = match decay_rate(sim, &law, &q_eq) {
        Ok(rate) => rate,
        Err(e) => return r.at_least(format!("decay rate ({e})"), f64::NAN, 0.0),
    };
    let tol = settled_tolerance((row::<3>(&log.q, 0) - q_eq).norm(), rate, log.t[last]);
    let x_end: V3 = row(&log.x_e, last);
    for (k, axis) in ["x", "y", "z"].iter().enumerate() {
        r.near(format!("{axis}_e(T) [m]"), x_end[k], x_pred[k], tol);
    }
}

fn check_compliance(log: &Log, k: f64) -> CheckResult {
    let mut r = CheckResult::default();
    let (Ok(m), Ok(x_d), Ok(s)) = (rpr(), compliance_target(), surface(-0.05, k)) else {
        return r;
    };
    let mut sim = Simulator::new(&m);
    sim.environment = Some(s);
    let c = Compliance::new(&m, x_d, COMPLIANCE_KP, COMPLIANCE_KD);
    let law = |q: &V3, v: &V3| {
        let p = crate::operational::PositionState::new(&m, q, v);
        m.gravity(q) + p.jacobian.tr_mul(&(c.kp * (x_d - p.p) - c.kd * p.pd))
    };
    // K_P (x_d − x_e) = K (x_e − x_r) along z, x_e = x_d across it.
    let z_r = s.point.z;
    let z_pred = (COMPLIANCE_KP * x_d.z + k * z_r) / (COMPLIANCE_KP + k);
    let x_pred = Vector3::new(x_d.x, x_d.y, z_pred);
    check_static_equilibrium(log, &sim, law, &x_pred, &mut r);
    let last = log.len() - 1;
    let (z_e, h_z) = (log.x_e.row(last)[2], log.h_e.row(last)[2]);
    r.near(
        "K_P (z_d - z_e) - h_e,z [N] (h_e = K (x_e - x_r))",
        COMPLIANCE_KP * (x_d.z - z_e) - h_z,
        0.0,
        1e-6 * COMPLIANCE_KP,
    );
    r
}

pub(super) const COMPLIANCE_STIFF: Scenario = Scenario {
    name: "compliance-stiff-environment",
    figure: "Figure 42",
    claim: "Compliance control with $K = 500 \\gg K_P = 50$: the surface stops the end effector, which rests at $K_P (x_d - x_e) = K (x_e - x_r)$, 4.5 mm into it.",
    parameters: "$q_0 = (0, 0.1, -\\pi/4)$; $x_d$ 0.10 m below the start, surface (normal $+z$) 0.05 m below; $K_P = 50$ N/m, $K_D = 30$ N s/m, $K = 500$ N/m; 6 s.",
    run: |sampling| run_compliance(sampling, 500.0),
    check: |log| check_compliance(log, 500.0),
};

pub(super) const COMPLIANCE_EQUAL: Scenario = Scenario {
    name: "compliance-equal-stiffness",
    figure: "Figure 43",
    claim: "With $K = K_P = 50$ the end effector rests halfway between $x_d$ and the surface's rest position.",
    parameters: "as compliance-stiff-environment with $K = 50$ N/m.",
    run: |sampling| run_compliance(sampling, 50.0),
    check: |log| check_compliance(log, 50.0),
};

pub(super) const COMPLIANCE_SOFT: Scenario = Scenario {
    name: "compliance-soft-environment",
    figure: "Figure 44",
    claim: "With $K = 1 \\ll K_P = 50$ the end effector almost reaches $x_d$ (1 mm short).",
    parameters: "as compliance-stiff-environment with $K = 1$ N/m.",
    run: |sampling| run_compliance(sampling, 1.0),
    check: |log| check_compliance(log, 1.0),
};

// ---- admittance (section 12) ----------------------------------------------

/// K_Pt = 50 N/m, K = 10 N/m (report); M_t = 1 kg, K_Dt = 2 √(M_t (K_Pt + K))
/// (critically damped in contact), inner loop ω_n = 20 rad/s (ours).
const ADMITTANCE_KPT: f64 = 50.0;
const ADMITTANCE_K: f64 = 10.0;
const ADMITTANCE_MT: f64 = 1.0;
const ADMITTANCE_INNER_OMEGA: f64 = 20.0;
const ADMITTANCE_DURATION: f64 = 8.0;

fn admittance_reference() -> Result<PointToPoint<3>, SimError> {
    let start = x0()?;
    Ok(PointToPoint::cubic(
        start,
        start - Vector3::new(0.0, 0.0, 0.10),
        0.0,
        2.0,
    ))
}

fn run_admittance(sampling: &Sampling) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let mut sim = sampling.simulator(&plant);
    sim.environment = Some(surface(-0.05, ADMITTANCE_K)?);
    let kd_t = 2.0 * (ADMITTANCE_MT * (ADMITTANCE_KPT + ADMITTANCE_K)).sqrt();
    let w = ADMITTANCE_INNER_OMEGA;
    let mut c = Admittance::new(
        &model,
        admittance_reference()?,
        ADMITTANCE_MT,
        kd_t,
        ADMITTANCE_KPT,
        w * w,
        2.0 * w,
    );
    sim.run(&mut c, q0(), V3::zeros(), ADMITTANCE_DURATION)
}

fn check_admittance(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let (Ok(reference), Ok(s)) = (admittance_reference(), surface(-0.05, ADMITTANCE_K)) else {
        return r;
    };
    if log.x_t.width() != 3 {
        r.at_least("logged x_t", f64::NAN, 0.0);
        return r;
    }
    let Ok(m) = rpr() else { return r };
    // Before contact z̃ = 0, x_t = x_d, and the inner loop tracks it within
    // the zero-order-hold bound.
    let contact = (0..log.len())
        .find(|&i| log.h_e.row(i)[2] != 0.0)
        .unwrap_or(log.len());
    let bound = super::hold_error_bound(
        log,
        &m,
        |q| m.jacobian(q).fixed_rows::<3>(0).into_owned(),
        ADMITTANCE_INNER_OMEGA,
        0..contact,
    );
    let before = (0..contact)
        .map(|i| (row::<3>(&log.x_e, i) - reference.sample(log.t[i]).position).norm())
        .fold(0.0, f64::max);
    // Contact starts when x_d reaches the surface, late by at most the
    // tracking error's travel time at the crossing speed and one period.
    let crossing = {
        let (mut a, mut b) = (0.0, ADMITTANCE_DURATION);
        for _ in 0..60 {
            let mid = 0.5 * (a + b);
            if reference.sample(mid).position.z > s.point.z {
                a = mid;
            } else {
                b = mid;
            }
        }
        0.5 * (a + b)
    };
    let speed = reference.sample(crossing).velocity.z.abs();
    let period = log.t[1] - log.t[0];
    match log.t.get(contact) {
        Some(&t_contact) => r.near(
            "contact time [s] vs x_d reaching the surface",
            t_contact,
            crossing,
            period + bound.norm() / speed.max(1e-12),
        ),
        None => r.at_least("contact time [s]: no contact in the run", f64::NAN, 0.0),
    }
    r.at_most(
        "max |x_e - x_d| before contact [m]",
        before,
        bound.norm() + 1e-12,
    );
    // After contact the end effector follows x_t, not x_d.
    let last = log.len() - 1;
    let after = (contact..log.len())
        .map(|i| (row::<3>(&log.x_e, i) - row::<3>(&log.x_t, i)).norm())
        .fold(0.0, f64::max);
    let departure = (row::<3>(&log.x_d, last) - row::<3>(&log.x_t, last)).norm();
    r.at_most(
        "max |x_e - x_t| after contact / |x_d - x_t| at the end",
        after / departure,
        0.05,
    );
    // Steady state: K_Pt (x_d − x_e) = K (x_e − x_r) along z.
    let x_d = reference.sample(ADMITTANCE_DURATION).position;
    let z_pred =
        (ADMITTANCE_KPT * x_d.z + ADMITTANCE_K * s.point.z) / (ADMITTANCE_KPT + ADMITTANCE_K);
    // The slowest mode in contact: M_t s² + K_Dt s + (K_Pt + K), critical.
    let omega = ((ADMITTANCE_KPT + ADMITTANCE_K) / ADMITTANCE_MT).sqrt();
    let tol = settled_tolerance(
        0.10,
        omega.min(ADMITTANCE_INNER_OMEGA),
        ADMITTANCE_DURATION - 2.0,
    );
    r.near(
        "z_e(T) [m] vs K_Pt (z_d - z_e) = K (z_e - z_r)",
        log.x_e.row(last)[2],
        z_pred,
        tol,
    );
    r.near(
        "x_e(T), y_e(T) vs x_d [m]",
        (row::<3>(&log.x_e, last) - x_d).xy().norm(),
        0.0,
        tol,
    );
    r
}

pub(super) const ADMITTANCE: Scenario = Scenario {
    name: "admittance",
    figure: "Figure 47",
    claim: "Admittance control follows $x_d$ until contact, then the compliant reference $x_t$, and settles where $K_{Pt} (x_d - x_e) = K (x_e - x_r)$.",
    parameters: "$q_0 = (0, 0.1, -\\pi/4)$; $x_d$: cubic 0.10 m down in 2 s; surface 0.05 m below the start; $K_{Pt} = 50$ N/m, $K = 10$ N/m, $M_t = 1$ kg, $K_{Dt} = 15.5$ N s/m; inner loop $K_P = 400$, $K_D = 40$; 8 s.",
    run: run_admittance,
    check: check_admittance,
};

// ---- force and parallel force/position control (sections 13-14) -----------

/// K_F = K_I = 5, K = 5 (report). f_d = 0.25 N pressing down (ours, so the
/// PI steady state is 5 cm into the 5 N/m surface); M_d = 1 kg, K_P = 50 and
/// K_D = 2 √(K_P (1 + K_F K)) (critically damped contact loop, ours). The
/// surface touches the end effector at t = 0.
const KF: f64 = 5.0;
const KI: f64 = 5.0;
const FORCE_K: f64 = 5.0;
const FORCE: f64 = -0.25;
const FORCE_KP: f64 = 50.0;
const FORCE_DURATION: f64 = 10.0;

fn force_kd() -> f64 {
    2.0 * (FORCE_KP * (1.0 + KF * FORCE_K)).sqrt()
}

fn force_reference() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, FORCE)
}

fn law(integral: bool) -> ForceLaw {
    if integral {
        ForceLaw::proportional_integral(KF, KI)
    } else {
        ForceLaw::proportional(KF)
    }
}

fn run_force(sampling: &Sampling, integral: bool) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let mut sim = sampling.simulator(&plant);
    let s = surface(0.0, FORCE_K)?;
    sim.environment = Some(s);
    let mut c = ForceControl::new(
        &model,
        force_reference(),
        s.point,
        law(integral),
        1.0,
        FORCE_KP,
        force_kd(),
    );
    sim.run(&mut c, q0(), V3::zeros(), FORCE_DURATION)
}

/// The tolerance on a steady state of the normal-direction loop: its
/// characteristic polynomial (M_d = 1) is s² + K_D s + K_P (1 + K_F K), with
/// PI action s³ + K_D s² + K_P (1 + K_F K) s + K_P K_I K.
fn force_tolerance(integral: bool, duration: f64) -> f64 {
    let stiffness = FORCE_KP * (1.0 + KF * FORCE_K);
    let rate = if integral {
        polynomial_decay_rate(&[force_kd(), stiffness, FORCE_KP * KI * FORCE_K])
    } else {
        polynomial_decay_rate(&[force_kd(), stiffness])
    };
    settled_tolerance(FORCE.abs(), rate, duration)
}

fn check_force_like(
    log: &Log,
    integral: bool,
    predicted_force: f64,
    x_free: &Vector3<f64>,
    z_r: f64,
) -> CheckResult {
    let mut r = CheckResult::default();
    let last = log.len() - 1;
    let f_tol = force_tolerance(integral, log.t[last]);
    let f_z = log.h_e.row(last)[2];
    r.near("f_e,z(T) [N]", f_z, predicted_force, f_tol);
    if integral {
        r.near(
            "K z_e - (K z_r + f_d) [N]",
            FORCE_K * log.x_e.row(last)[2] - (FORCE_K * z_r + FORCE),
            0.0,
            f_tol,
        );
    } else {
        r.at_least(
            "|f_e,z - f_d| [N]: a steady-state force error",
            (f_z - FORCE).abs(),
            1e3 * f_tol,
        );
    }
    // The free directions: no force, so they hold the position command.
    let xy = (row::<3>(&log.x_e, last) - x_free).xy().norm();
    r.near(
        "|(x_e, y_e)(T) - free-direction reference| [m]",
        xy,
        0.0,
        f_tol / FORCE_K + 1e-6,
    );
    r
}

fn check_force(log: &Log, integral: bool) -> CheckResult {
    let Ok(s) = surface(0.0, FORCE_K) else {
        return CheckResult::default();
    };
    // P: x_e − x_r = K_F (f_d − f_e) along z ⇒ f_e = K K_F f_d / (1 + K K_F).
    let predicted = if integral {
        FORCE
    } else {
        FORCE_K * KF * FORCE / (1.0 + FORCE_K * KF)
    };
    check_force_like(log, integral, predicted, &s.point, s.point.z)
}

pub(super) const FORCE_PI: Scenario = Scenario {
    name: "force-control-pi",
    figure: "Figures 48-49",
    claim: "Force control with inner position loop and $C_F = K_F + K_I/s$ reaches $f_d$ with zero steady-state error, at $K x_e = K x_r + f_d$.",
    parameters: "$q_0 = (0, 0.1, -\\pi/4)$, surface (normal $+z$, $K = 5$ N/m) touching the end effector; $f_d = 0.25$ N down; $K_F = 5$ m/N, $K_I = 5$ m/(N s); $M_d = 1$, $K_P = 50$, $K_D = 72.1$; $x_F$ measured from the surface point; 10 s.",
    run: |sampling| run_force(sampling, true),
    check: |log| check_force(log, true),
};

pub(super) const FORCE_P: Scenario = Scenario {
    name: "force-control-p",
    figure: "Figures 50-51",
    claim: "With $C_F = K_F$ only the contact force settles at $K K_F f_d / (1 + K K_F)$, short of $f_d$.",
    parameters: "as force-control-pi with $K_I = 0$.",
    run: |sampling| run_force(sampling, false),
    check: |log| check_force(log, false),
};

/// x_d: 5 cm along x and y in 3 s at 2 cm below the surface (ours).
fn parallel_reference() -> Result<PointToPoint<3>, SimError> {
    let start = x0()? - Vector3::new(0.0, 0.0, 0.02);
    Ok(PointToPoint::cubic(
        start,
        start + Vector3::new(0.05, 0.05, 0.0),
        0.0,
        3.0,
    ))
}

fn run_parallel(sampling: &Sampling, integral: bool) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let mut sim = sampling.simulator(&plant);
    sim.environment = Some(surface(0.0, FORCE_K)?);
    let mut c = ParallelForcePosition::new(
        &model,
        parallel_reference()?,
        force_reference(),
        law(integral),
        1.0,
        FORCE_KP,
        force_kd(),
    );
    sim.run(&mut c, q0(), V3::zeros(), FORCE_DURATION)
}

fn check_parallel(log: &Log, integral: bool) -> CheckResult {
    let (Ok(s), Ok(reference)) = (surface(0.0, FORCE_K), parallel_reference()) else {
        return CheckResult::default();
    };
    let x_d = reference.sample(FORCE_DURATION).position;
    let predicted = if integral {
        FORCE
    } else {
        ParallelForcePosition::<symdyn_model::NumericModel<3>, PointToPoint<3>>::proportional_equilibrium_force(
            &x_d,
            &s.point,
            &Vector3::z(),
            FORCE,
            KF,
            FORCE_K,
        )
    };
    check_force_like(log, integral, predicted, &x_d, s.point.z)
}

pub(super) const PARALLEL_PI: Scenario = Scenario {
    name: "parallel-force-position-pi",
    figure: "Figures 52-53",
    claim: "Parallel force/position control with PI force action: $x$ and $y$ follow the position reference, $z$ is ruled by the force, which reaches $f_d$ with zero steady-state error.",
    parameters: "as force-control-pi; $x_d$: cubic 5 cm along $x$ and $y$ in 3 s, 2 cm below the surface.",
    run: |sampling| run_parallel(sampling, true),
    check: |log| check_parallel(log, true),
};

pub(super) const PARALLEL_P: Scenario = Scenario {
    name: "parallel-force-position-p",
    figure: "Figures 54-55",
    claim: "With P force action the parallel controller settles at $f_e = K (n^T (x_d - x_r) + K_F f_d) / (1 + K_F K)$, a non-zero force error.",
    parameters: "as parallel-force-position-pi with $K_I = 0$.",
    run: |sampling| run_parallel(sampling, false),
    check: |log| check_parallel(log, false),
};

/// The contact set-up of an interaction scenario, for plots: the surface
/// (stiffness K, rest height z_r of its plane) and the end effector's
/// predicted rest height, each computed from the set-up as its check does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSetup {
    /// Surface stiffness K [N/m].
    pub stiffness: f64,
    /// Height z_r of the surface at rest \[m\].
    pub surface_z: f64,
    /// Predicted rest height z_e of the end effector \[m\].
    pub predicted_z: f64,
    /// Desired contact force along z, for force control \[N\].
    pub desired_force: Option<f64>,
    /// The stiffness with which the controller pulls the end effector
    /// toward x_d along z: K_P of compliance control, K_Pt of admittance
    /// control [N/m]; `None` for force control, which regulates the force.
    pub controller_stiffness: Option<f64>,
}

/// The [`ContactSetup`] of the scenario `name`, `None` for a scenario
/// without contact.
pub fn contact_setup(name: &str) -> Option<ContactSetup> {
    let compliance = |k: f64| -> Option<ContactSetup> {
        let (x_d, s) = (compliance_target().ok()?, surface(-0.05, k).ok()?);
        Some(ContactSetup {
            stiffness: k,
            surface_z: s.point.z,
            predicted_z: (COMPLIANCE_KP * x_d.z + k * s.point.z) / (COMPLIANCE_KP + k),
            desired_force: None,
            controller_stiffness: Some(COMPLIANCE_KP),
        })
    };
    let force = |f_e: f64| -> Option<ContactSetup> {
        let s = surface(0.0, FORCE_K).ok()?;
        Some(ContactSetup {
            stiffness: FORCE_K,
            surface_z: s.point.z,
            predicted_z: s.point.z + f_e / FORCE_K,
            desired_force: Some(FORCE),
            controller_stiffness: None,
        })
    };
    let proportional = FORCE_K * KF * FORCE / (1.0 + FORCE_K * KF);
    match name {
        "compliance-stiff-environment" => compliance(500.0),
        "compliance-equal-stiffness" => compliance(50.0),
        "compliance-soft-environment" => compliance(1.0),
        "admittance" => {
            let (reference, s) = (
                admittance_reference().ok()?,
                surface(-0.05, ADMITTANCE_K).ok()?,
            );
            let z_d = reference.sample(ADMITTANCE_DURATION).position.z;
            Some(ContactSetup {
                stiffness: ADMITTANCE_K,
                surface_z: s.point.z,
                predicted_z: (ADMITTANCE_KPT * z_d + ADMITTANCE_K * s.point.z)
                    / (ADMITTANCE_KPT + ADMITTANCE_K),
                desired_force: None,
                controller_stiffness: Some(ADMITTANCE_KPT),
            })
        }
        "force-control-pi" | "parallel-force-position-pi" => force(FORCE),
        "force-control-p" => force(proportional),
        "parallel-force-position-p" => {
            let (s, reference) = (surface(0.0, FORCE_K).ok()?, parallel_reference().ok()?);
            let x_d = reference.sample(FORCE_DURATION).position;
            let f = ParallelForcePosition::<symdyn_model::NumericModel<3>, PointToPoint<3>>::proportional_equilibrium_force(
                &x_d,
                &s.point,
                &Vector3::z(),
                FORCE,
                KF,
                FORCE_K,
            );
            force(f)
        }
        _ => None,
    }
}

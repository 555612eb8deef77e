//! Operational-space PD with gravity compensation (report section 9) and
//! operational-space inverse dynamics (section 10) on the study's arm, with
//! x = (p, φ_ZYZ).

use nalgebra::{SVector, Vector6};
use std::f64::consts::PI;
use symdyn_model::RobotModel;
use symdyn_robots::Rpr;

use super::{CheckResult, Sampling, Scenario, decay_rate, newton, row, rpr, settled_tolerance};
use crate::controllers::{OpSpaceInverseDynamics, OpSpacePd};
use crate::log::Log;
use crate::operational::{OperationalState, pose_error};
use crate::simulator::{SimError, Simulator};
use crate::trajectory::{Constant, OperationalFromJoint, PointToPoint};

type V3 = SVector<f64, 3>;

/// Section 9 target: the pose of q = (π/3, 0.4, −π/2).
fn pd_target_joints() -> V3 {
    V3::new(PI / 3.0, 0.4, -PI / 2.0)
}
/// Gains (ours): 400 N/m and 60 N s/m on position, 4 N m/rad and 1 N m s/rad
/// on the ZYZ angles.
fn pd_kp() -> Vector6<f64> {
    Vector6::new(400.0, 400.0, 400.0, 4.0, 4.0, 4.0)
}
fn pd_kd() -> Vector6<f64> {
    Vector6::new(60.0, 60.0, 60.0, 1.0, 1.0, 1.0)
}
const PD_DURATION: f64 = 6.0;

fn pd_target() -> Result<Vector6<f64>, SimError> {
    let m = rpr()?;
    OperationalState::new(&m, &pd_target_joints(), &V3::zeros())
        .map(|s| s.x)
        .map_err(|e| SimError::InvalidSetup(format!("the section-9 target pose: {e}")))
}

fn run_pd(sampling: &Sampling, gravity: bool) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let mut c = OpSpacePd::new(
        &model,
        Constant {
            position: pd_target()?,
        },
        pd_kp(),
        pd_kd(),
        gravity,
    );
    sampling
        .simulator(&plant)
        .run(&mut c, V3::zeros(), V3::zeros(), PD_DURATION)
}

/// τ of the OS PD law as a function of (q, q̇), for the equilibrium and the
/// linearisation of the checks.
fn pd_law<'a>(
    m: &'a symdyn_model::NumericModel<3>,
    x_d: Vector6<f64>,
    gravity: bool,
) -> impl Fn(&V3, &V3) -> V3 + 'a {
    move |q, v| {
        let Ok(s) = OperationalState::new(m, q, v) else {
            return V3::repeat(f64::NAN);
        };
        let f = pd_kp().component_mul(&pose_error(&x_d, &s.x)) - pd_kd().component_mul(&s.xd);
        let g = if gravity { m.gravity(q) } else { V3::zeros() };
        s.analytic_jacobian.tr_mul(&f) + g
    }
}

fn check_pd(log: &Log, gravity: bool) -> CheckResult {
    let mut r = CheckResult::default();
    let (Ok(m), Ok(x_d)) = (rpr(), pd_target()) else {
        return r;
    };
    let law = pd_law(&m, x_d, gravity);
    // The equilibrium: J_Aᵀ K_P x̃(q) + [g(q)] = g(q), from the section-9 joints.
    let q_eq = match newton(|q| law(q, &V3::zeros()) - m.gravity(q), pd_target_joints()) {
        Ok(q) => q,
        Err(e) => {
            r.at_least(format!("equilibrium ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let sim = Simulator::new(&m);
    let rate = match decay_rate(&sim, &law, &q_eq) {
        Ok(rate) => rate,
        Err(e) => {
            r.at_least(format!("decay rate ({e})"), f64::NAN, 0.0);
            return r;
        }
    };
    let last = log.len() - 1;
    let q_end: V3 = row(&log.q, last);
    let tol = settled_tolerance((row::<3>(&log.q, 0) - q_eq).norm(), rate, log.t[last]);
    r.near("|q(T) - q_eq| [rad, m]", (q_end - q_eq).norm(), 0.0, tol);
    let x_end: V3 = row(&log.x_e, last);
    let x_eq = m.fkine(&q_eq);
    let z_error = x_d[2] - x_end[2];
    if gravity {
        r.near(
            "|x_d - x_e(T)| position [m]",
            (x_d.fixed_rows::<3>(0) - x_end).norm(),
            0.0,
            tol,
        );
    } else {
        // Gravity acts along z: the height is off by the predicted amount.
        r.near(
            "z_d - z_e(T) [m] vs equilibrium",
            z_error,
            x_d[2] - x_eq[(2, 3)],
            tol,
        );
        r.at_least(
            "|z_d - z_e(T)| [m]: z does not converge",
            z_error.abs(),
            1e3 * tol,
        );
        // x and y are off too, by what the equilibrium predicts (gravity
        // moves joint 3, which moves the end effector horizontally).
        for (k, name) in [(0, "x"), (1, "y")] {
            r.near(
                format!("{name}_d - {name}_e(T) [m] vs equilibrium"),
                x_d[k] - x_end[k],
                x_d[k] - x_eq[(k, 3)],
                tol,
            );
        }
    }
    r
}

pub(super) const PD_GRAVITY: Scenario = Scenario {
    name: "op-space-pd-gravity",
    figure: "Figure 34",
    claim: "Operational-space PD with gravity compensation brings the end effector from $q = 0$ to the pose of $q = (\\pi/3, 0.4, -\\pi/2)$.",
    parameters: "$x = (p, \\phi_{ZYZ})$; $K_P = \\mathrm{diag}(400\\ \\mathrm{N/m} \\times 3, 4\\ \\mathrm{N\\,m/rad} \\times 3)$, $K_D = \\mathrm{diag}(60 \\times 3, 1 \\times 3)$; 6 s at 1 kHz.",
    run: |sampling| run_pd(sampling, true),
    check: |log| check_pd(log, true),
};

pub(super) const PD_NO_GRAVITY: Scenario = Scenario {
    name: "op-space-pd-no-gravity",
    figure: "Figures 35-36",
    claim: "Without gravity compensation the end effector settles at the fixed point $J_A^T K_P (x_d - x) = g(q)$: $z$ stays below its target, and $x$ and $y$ are off by the amounts that fixed point predicts.",
    parameters: "as op-space-pd-gravity without $g(q)$.",
    run: |sampling| run_pd(sampling, false),
    check: |log| check_pd(log, false),
};

/// Section 10: cubic joint trajectory from 0 to (−π/3, 0.3, π/2) in 4 s
/// (duration ours), mapped to the operational space.
fn id_joint_trajectory() -> PointToPoint<3> {
    PointToPoint::cubic(V3::zeros(), V3::new(-PI / 3.0, 0.3, PI / 2.0), 0.0, 4.0)
}
/// Critically damped error dynamics, ω_n = 10 rad/s (ours).
const ID_OMEGA: f64 = 10.0;
const ID_DURATION: f64 = 5.0;

fn run_id(sampling: &Sampling) -> Result<Log, SimError> {
    let plant = rpr()?;
    let model = Rpr;
    let reference = OperationalFromJoint::new(&model, id_joint_trajectory(), 0.0, ID_DURATION)
        .map_err(|e| SimError::InvalidSetup(e.to_string()))?;
    let mut c = OpSpaceInverseDynamics::new(
        &model,
        reference,
        Vector6::repeat(ID_OMEGA * ID_OMEGA),
        Vector6::repeat(2.0 * ID_OMEGA),
    );
    sampling
        .simulator(&plant)
        .run(&mut c, V3::zeros(), V3::zeros(), ID_DURATION)
}

fn check_id(log: &Log) -> CheckResult {
    let mut r = CheckResult::default();
    let Ok(m) = rpr() else { return r };
    // Starting on the reference, the only error source is the zero-order hold.
    let bound = super::hold_error_bound(
        log,
        &m,
        |q| {
            OperationalState::new(&m, q, &V3::zeros())
                .map(|s| s.analytic_jacobian)
                .unwrap_or_default()
        },
        ID_OMEGA,
        0..log.len(),
    );
    let mut worst = Vector6::<f64>::zeros();
    for i in 0..log.len() {
        let x =
            Vector6::from_iterator(log.x_e.row(i).iter().chain(log.orientation.row(i)).copied());
        let x_d = Vector6::from_iterator(
            log.x_d
                .row(i)
                .iter()
                .chain(log.orientation_d.row(i))
                .copied(),
        );
        worst = worst.sup(&pose_error(&x_d, &x).abs());
    }
    let names = [
        "x [m]",
        "y [m]",
        "z [m]",
        "phi [rad]",
        "theta [rad]",
        "psi [rad]",
    ];
    // θ ≡ π/2 for this arm whatever q is: its error is identically zero and
    // measures nothing, so it is not a check.
    for k in [0, 1, 2, 3, 5] {
        r.at_most(
            format!("max tracking error {}", names[k]),
            worst[k],
            bound[k] + 1e-9,
        );
    }
    r
}

pub(super) const INVERSE_DYNAMICS: Scenario = Scenario {
    name: "op-space-inverse-dynamics",
    figure: "Figures 39-40",
    claim: "Operational-space inverse dynamics tracks the cubic joint trajectory from 0 to $(-\\pi/3, 0.3, \\pi/2)$ mapped through the direct kinematics, in position and ZYZ orientation, within the zero-order-hold bound $\\max |J_A B^{-1} (\\tau_{k+1} - \\tau_k)| / \\omega^2$.",
    parameters: "cubic in joint space over 4 s; $K_P = 100$, $K_D = 20$ on all six coordinates ($\\omega_n = 10$ rad/s, critically damped); least-squares $J_A^{+}$ ($6 \\times 3$); 5 s at 1 kHz.",
    run: run_id,
    check: check_id,
};

//! Forward dynamics, `B⁻¹` and the analytical derivatives of the dynamics,
//! each against a reference the generated function does not share: central
//! finite differences of the generated `inverse_dynamics` and
//! `forward_dynamics`, the numeric model's `B`, and the structure of the
//! equations of motion.

use crate::common::{States, assert_close, numeric, spec};
use nalgebra::{SMatrix, SVector};
use symdyn::model::{RobotModel, Spec};
use symdyn_robots::{General6, General7, Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};

const STATES: usize = 8;
/// Central differences with step `H` are accurate to about `H²`·(third derivative).
const H: f64 = 1e-5;
const FD_TOL: f64 = 1e-6;

/// Column `k` of the Jacobian of `f` at `x` by central differences.
fn jacobian_fd<const N: usize>(
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    x: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    let mut j = SMatrix::<f64, N, N>::zeros();
    for k in 0..N {
        let mut step = SVector::<f64, N>::zeros();
        step[k] = H;
        j.set_column(k, &((f(&(x + step)) - f(&(x - step))) / (2.0 * H)));
    }
    j
}

macro_rules! derivatives {
    ($test:ident, $robot:ty, $n:literal, $spec:expr) => {
        #[test]
        fn $test() {
            let spec: Spec = $spec;
            let model = numeric::<$n>(&spec);
            let identity = SMatrix::<f64, $n, $n>::identity();
            let mut states = States::<$n>::new(&spec);
            for k in 0..STATES {
                let (q, qd, qdd) = states.next();
                let at = |f: &str| format!("{} {f}, state {k}: q = {q}, q̇ = {qd}", spec.name);

                // B B⁻¹ = I with the numeric model's B.
                let inverse = <$robot>::mass_matrix_inverse(&q);
                let b = model.mass_matrix(&q);
                assert_close(&(b * inverse), &identity, 1e-9, &at("B B⁻¹ = I"));

                // FD∘ID = identity, friction included.
                let tau = <$robot>::inverse_dynamics(&q, &qd, &qdd);
                let fd = <$robot>::forward_dynamics(&q, &qd, &tau);
                assert_close(&fd, &qdd, 1e-8, &at("FD(ID(q̈)) = q̈"));

                // ∂τ/∂q and ∂τ/∂q̇ by central differences of inverse_dynamics.
                let (dq, dqd) = <$robot>::inverse_dynamics_derivatives(&q, &qd, &qdd);
                let dq_fd = jacobian_fd(|x| <$robot>::inverse_dynamics(x, &qd, &qdd), &q);
                let dqd_fd = jacobian_fd(|x| <$robot>::inverse_dynamics(&q, x, &qdd), &qd);
                assert_close(&dq, &dq_fd, FD_TOL, &at("∂τ/∂q vs finite differences"));
                assert_close(&dqd, &dqd_fd, FD_TOL, &at("∂τ/∂q̇ vs finite differences"));

                // ∂τ/∂q̇ = 2C + ∂τ_f/∂q̇ (the viscous coefficients): the
                // Christoffel C is half the q̇-Jacobian of the velocity torque.
                let viscous = SMatrix::<f64, $n, $n>::from_fn(|i, j| {
                    if i == j {
                        spec.joints[i].drive.viscous
                    } else {
                        0.0
                    }
                });
                assert_close(
                    &dqd,
                    &(<$robot>::coriolis(&q, &qd) * 2.0 + viscous),
                    1e-9,
                    &at("∂τ/∂q̇ = 2C + F_v"),
                );

                // ∂q̈/∂(q, q̇, τ) by central differences of forward_dynamics.
                let (fq, fqd, ftau) = <$robot>::forward_dynamics_derivatives(&q, &qd, &tau);
                let fq_fd = jacobian_fd(|x| <$robot>::forward_dynamics(x, &qd, &tau), &q);
                let fqd_fd = jacobian_fd(|x| <$robot>::forward_dynamics(&q, x, &tau), &qd);
                let ftau_fd = jacobian_fd(|x| <$robot>::forward_dynamics(&q, &qd, x), &tau);
                assert_close(&fq, &fq_fd, FD_TOL, &at("∂q̈/∂q vs finite differences"));
                assert_close(&fqd, &fqd_fd, FD_TOL, &at("∂q̈/∂q̇ vs finite differences"));
                assert_close(&ftau, &ftau_fd, FD_TOL, &at("∂q̈/∂τ vs finite differences"));

                // ∂q̈/∂q = −B⁻¹ ∂τ/∂q at q̈ = FD(q, q̇, τ) = qdd.
                assert_close(&fq, &(-inverse * dq), 1e-9, &at("∂q̈/∂q = −B⁻¹ ∂τ/∂q"));
                assert_close(&ftau, &inverse, 1e-12, &at("∂q̈/∂τ = B⁻¹"));

                // The trait forwards to the generated code, and the numeric
                // model's dual-number derivatives agree.
                let robot = <$robot>::default();
                assert_close(
                    &RobotModel::<$n>::forward_dynamics(&robot, &q, &qd, &tau).unwrap(),
                    &qdd,
                    1e-8,
                    &at("trait forward dynamics"),
                );
                let (mq, mqd) = model.inverse_dynamics_derivatives(&q, &qd, &qdd);
                assert_close(&mq, &dq, 1e-9, &at("numeric ∂τ/∂q"));
                assert_close(&mqd, &dqd, 1e-9, &at("numeric ∂τ/∂q̇"));
                let (nq, nqd, ntau) = model.forward_dynamics_derivatives(&q, &qd, &tau);
                assert_close(&nq, &fq, 1e-9, &at("numeric ∂q̈/∂q"));
                assert_close(&nqd, &fqd, 1e-9, &at("numeric ∂q̈/∂q̇"));
                assert_close(&ntau, &ftau, 1e-9, &at("numeric ∂q̈/∂τ"));
                assert_close(
                    &RobotModel::<$n>::coriolis_torque(&robot, &q, &qd),
                    &(model.coriolis(&q, &qd) * qd),
                    1e-9,
                    &at("C q̇ from the recursion"),
                );
            }
        }
    };
}

derivatives!(rpr_derivatives, Rpr, 3, Spec::study_rpr());
derivatives!(pendulum_derivatives, Pendulum, 1, spec("pendulum"));
derivatives!(puma560_derivatives, Puma560, 6, spec("puma560"));
derivatives!(
    puma560_rigid_derivatives,
    Puma560Rigid,
    6,
    spec("puma560_nodrive")
);
derivatives!(stanford_derivatives, Stanford, 6, spec("stanford"));
derivatives!(panda_derivatives, Panda, 7, spec("panda"));
derivatives!(general6_derivatives, General6, 6, spec("general6"));
derivatives!(general7_derivatives, General7, 7, spec("general7"));

/// general6 with a drive on every joint: its derivatives are emitted staged
/// (straight-line up to the recursion's per-joint vectors), so the armature
/// and the viscous friction enter through the run-time half.
#[derive(symdyn::Robot, Clone, Copy, Debug, Default)]
#[robot(spec = "tests/robots/general6_drives.toml")]
struct General6Drives;

/// A test robot's spec, `tests/robots/<stem>.toml`.
fn test_robot(stem: &str) -> Spec {
    let path = format!("{}/tests/robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    symdyn::model::toml_spec::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

derivatives!(
    general6_drives_derivatives,
    General6Drives,
    6,
    test_robot("general6_drives")
);

/// A 12-joint arm (`MAX_DOF`, two prismatic joints, nothing aligned): the
/// largest chain the derive takes, its derivatives staged at `N = 12`. Its
/// `C` and `Ḃ` have over 3 000 statements each: compiling this test in the
/// dev profile crashed rustc (LLVM's debug info over 3 000 nested `let`
/// scopes) until the emitter declared long bodies' values in groups.
#[derive(symdyn::Robot, Clone, Copy, Debug, Default)]
#[robot(spec = "tests/robots/general12.toml", skip(regressor))]
struct General12;

derivatives!(
    general12_derivatives,
    General12,
    12,
    test_robot("general12")
);

/// The 12-joint arm's kinematics and dynamics against the numeric model.
#[test]
fn general12_matches_the_numeric_model() {
    let spec = test_robot("general12");
    let model = numeric::<12>(&spec);
    let mut states = States::<12>::new(&spec);
    for k in 0..50 {
        let (q, qd, qdd) = states.next();
        let at = |f: &str| format!("general12 {f}, state {k}: q = {q}");
        assert_close(&General12::fkine(&q), &model.fkine(&q), 1e-9, &at("fkine"));
        assert_close(
            &General12::jacobian(&q),
            &model.jacobian(&q),
            1e-9,
            &at("J"),
        );
        assert_close(
            &General12::mass_matrix(&q),
            &model.mass_matrix(&q),
            1e-9,
            &at("B"),
        );
        assert_close(
            &General12::inverse_dynamics(&q, &qd, &qdd),
            &model.inverse_dynamics(&q, &qd, &qdd),
            1e-9,
            &at("τ"),
        );
        assert_close(
            &General12::coriolis(&q, &qd),
            &model.coriolis(&q, &qd),
            1e-9,
            &at("C"),
        );
        assert_close(&General12::gravity(&q), &model.gravity(&q), 1e-9, &at("g"));
    }
}

/// The Puma 560 derived with `skip(derivatives)`: no derivative functions
/// are emitted, so its `RobotModel` derivative methods are the trait's
/// defaults (central differences of the generated `inverse_dynamics`).
#[derive(symdyn::Robot, Clone, Copy, Debug, Default)]
#[robot(spec = "../robots/puma560.toml", skip(derivatives))]
struct Puma560NoDerivatives;

/// Without its derivative functions the robot still answers the trait's
/// derivative methods, by the defaults, and they agree with the numeric
/// model's analytical derivatives (to the finite differences' accuracy).
#[test]
fn skipped_derivatives_fall_back_to_the_trait_defaults() {
    let spec = spec("puma560");
    let model = numeric::<6>(&spec);
    let robot = Puma560NoDerivatives;
    let mut states = States::<6>::new(&spec);
    for k in 0..STATES {
        let (q, qd, qdd) = states.next();
        let at = |f: &str| format!("skip(derivatives) {f}, state {k}");
        let (dq, dqd) = RobotModel::inverse_dynamics_derivatives(&robot, &q, &qd, &qdd);
        let (rq, rqd) = model.inverse_dynamics_derivatives(&q, &qd, &qdd);
        assert_close(&dq, &rq, FD_TOL, &at("∂τ/∂q"));
        assert_close(&dqd, &rqd, FD_TOL, &at("∂τ/∂q̇"));
        let tau = robot.inverse_dynamics(&q, &qd, &qdd);
        let (aq, aqd, minv) = RobotModel::forward_dynamics_derivatives(&robot, &q, &qd, &tau);
        let (bq, bqd, binv) = model.forward_dynamics_derivatives(&q, &qd, &tau);
        assert_close(&aq, &bq, FD_TOL, &at("∂q̈/∂q"));
        assert_close(&aqd, &bqd, FD_TOL, &at("∂q̈/∂q̇"));
        assert_close(&minv, &binv, 1e-9, &at("B⁻¹"));
    }
}

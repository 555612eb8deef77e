//! Identities of the generated functions, each against a reference the
//! generated code does not share: finite differences of the generated
//! functions themselves, and the structure of the dynamics.

use crate::common::{States, assert_close, spec};
use nalgebra::{SMatrix, SVector};
use symdyn::Euler;
use symdyn::analytic::euler_angles;
use symdyn::model::Spec;
use symdyn_robots::{General6, General7, Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};

const STATES: usize = 100;
/// Central differences with step `H` are accurate to about `H²`·(third derivative).
const H: f64 = 1e-5;
const FD_TOL: f64 = 1e-6;

/// `d/dt f(q + t q̇)` at `t = 0` by central differences.
fn along<const N: usize, const R: usize, const C: usize>(
    f: impl Fn(&SVector<f64, N>) -> SMatrix<f64, R, C>,
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> SMatrix<f64, R, C> {
    (f(&(q + qd * H)) - f(&(q - qd * H))) / (2.0 * H)
}

macro_rules! identities {
    ($test:ident, $robot:ty, $n:literal, $spec:expr) => {
        #[test]
        fn $test() {
            let spec: Spec = $spec;
            let armature = SVector::<f64, $n>::from_fn(|i, _| spec.joints[i].drive.armature);
            let mut states = States::<$n>::new(&spec);
            let mut analytic_checked = 0;
            for k in 0..STATES {
                let (q, qd, qdd) = states.next();
                let at = |f: &str| format!("{} {f}, state {k}: q = {q}", spec.name);

                // J̇ and Ḃ are the time derivatives of J and B along q̇.
                let jd_fd = along(|q| <$robot>::jacobian(q), &q, &qd);
                assert_close(
                    &<$robot>::jacobian_dot(&q, &qd),
                    &jd_fd,
                    FD_TOL,
                    &at("J̇ vs finite differences"),
                );
                let bd = <$robot>::mass_matrix_dot(&q, &qd);
                let bd_fd = along(|q| <$robot>::mass_matrix(q), &q, &qd);
                assert_close(&bd, &bd_fd, FD_TOL, &at("Ḃ vs finite differences"));

                // Ḃ − 2C is skew-symmetric (Christoffel form of C).
                let n = bd - <$robot>::coriolis(&q, &qd) * 2.0;
                assert_close(
                    &(n + n.transpose()),
                    &SMatrix::<f64, $n, $n>::zeros(),
                    1e-9 * bd.amax().max(1.0),
                    &at("Ḃ − 2C skew"),
                );

                // τ = B q̈ + C q̇ + g + τ_f, and the rigid part is Y π.
                let tau = <$robot>::inverse_dynamics(&q, &qd, &qdd);
                let lagrange = <$robot>::mass_matrix(&q) * qdd
                    + <$robot>::coriolis(&q, &qd) * qd
                    + <$robot>::gravity(&q)
                    + <$robot>::friction(&qd);
                assert_close(&tau, &lagrange, 1e-9, &at("τ = B q̈ + C q̇ + g + τ_f"));
                let rigid = tau - <$robot>::friction(&qd) - armature.component_mul(&qdd);
                assert_close(
                    &(<$robot>::regressor(&q, &qd, &qdd) * <$robot>::PARAMETERS),
                    &rigid,
                    1e-9,
                    &at("Y π = τ"),
                );

                // T = ½ q̇ᵀ B q̇ and g = ∂U/∂q.
                let t = 0.5 * (qd.transpose() * <$robot>::mass_matrix(&q) * qd)[0];
                assert!(
                    (<$robot>::kinetic_energy(&q, &qd) - t).abs() <= 1e-9 * t.abs().max(1.0),
                    "{}",
                    at("T")
                );
                let du = SVector::<f64, $n>::from_fn(|i, _| {
                    let mut e = SVector::<f64, $n>::zeros();
                    e[i] = H;
                    (<$robot>::potential_energy(&(q + e)) - <$robot>::potential_energy(&(q - e)))
                        / (2.0 * H)
                });
                assert_close(&<$robot>::gravity(&q), &du, FD_TOL, &at("g = ∂U/∂q"));

                // J_A q̇ = d/dt (p, φ) and J̇_A = d/dt J_A, where the angles exist.
                for euler in [Euler::Zyz, Euler::Rpy] {
                    let pose = |q: &SVector<f64, $n>| {
                        let t = <$robot>::fkine(q);
                        let r = t.fixed_view::<3, 3>(0, 0).into_owned();
                        let phi = euler_angles(&r, euler);
                        SVector::<f64, 6>::new(
                            t[(0, 3)],
                            t[(1, 3)],
                            t[(2, 3)],
                            phi[0],
                            phi[1],
                            phi[2],
                        )
                    };
                    let (Ok(ja), Ok(jad)) = (
                        <$robot>::analytic_jacobian(&q, euler),
                        <$robot>::analytic_jacobian_dot(&q, &qd, euler),
                    ) else {
                        continue;
                    };
                    // Stay away from the singularity and the ±π wrap of the angles.
                    let phi = pose(&q);
                    let near_wrap = (3..6).any(|i| std::f64::consts::PI - phi[i].abs() < 1e-2);
                    let singular_margin = match euler {
                        Euler::Zyz => phi[4].sin().abs(),
                        Euler::Rpy => phi[4].cos().abs(),
                    };
                    if near_wrap || singular_margin < 0.1 {
                        continue;
                    }
                    analytic_checked += 1;
                    let rate = (pose(&(q + qd * H)) - pose(&(q - qd * H))) / (2.0 * H);
                    assert_close(
                        &(ja * qd),
                        &rate,
                        FD_TOL / singular_margin,
                        &at(&format!("J_A q̇ ({euler:?})")),
                    );
                    let jad_fd = along(
                        |q| <$robot>::analytic_jacobian(q, euler).unwrap_or(ja),
                        &q,
                        &qd,
                    );
                    assert_close(
                        &jad,
                        &jad_fd,
                        FD_TOL / (singular_margin * singular_margin),
                        &at(&format!("J̇_A ({euler:?})")),
                    );
                }
            }
            assert!(
                analytic_checked > STATES / 2,
                "the analytical Jacobian was checked on only {analytic_checked} states"
            );
        }
    };
}

identities!(rpr_identities_hold, Rpr, 3, Spec::study_rpr());
identities!(pendulum_identities_hold, Pendulum, 1, spec("pendulum"));
identities!(puma560_identities_hold, Puma560, 6, spec("puma560"));
identities!(
    puma560_rigid_identities_hold,
    Puma560Rigid,
    6,
    spec("puma560_nodrive")
);
identities!(stanford_identities_hold, Stanford, 6, spec("stanford"));
identities!(panda_identities_hold, Panda, 7, spec("panda"));
identities!(general6_identities_hold, General6, 6, spec("general6"));
identities!(general7_identities_hold, General7, 7, spec("general7"));

#[test]
fn the_pendulum_is_the_one_link_model_of_the_report() {
    // I q̈ + G sin q = τ with G = m g₀ l_c and I = m (L² + w²)/12 + m l_c².
    let (m, g0, l, w) = (1.0, 9.81, 0.5, 0.02);
    let lc = l / 2.0;
    let big_g = m * g0 * lc;
    let inertia = m * (l * l + w * w) / 12.0 + m * lc * lc;
    for q in [-2.0, -0.3, 0.0, 0.7, 3.0] {
        let q = SVector::<f64, 1>::new(q);
        assert!((Pendulum::gravity(&q)[0] - big_g * q[0].sin()).abs() < 1e-12);
        assert!((Pendulum::mass_matrix(&q)[0] - inertia).abs() < 1e-12);
    }
}

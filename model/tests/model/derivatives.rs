//! Forward dynamics (ABA), `B⁻¹` and the analytical (dual-number)
//! derivatives of the numeric model against facts that do not use them:
//! central finite differences of `inverse_dynamics` and `forward_dynamics`,
//! `B B⁻¹ = 1`, `FD(q, q̇, ID(q, q̇, q̈)) = q̈`, `∂τ/∂q̇ = 2 C + ∂τ_f/∂q̇` for
//! the Christoffel `C` of the separate Coriolis algorithm, and the
//! Cholesky solve of the trait's default `forward_dynamics`.

use crate::common;

use nalgebra::{SMatrix, SVector};
use symdyn_model::{NumericModel, RobotModel, Spec, solve_spd, toml_spec};

fn robot(stem: &str) -> Spec {
    let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// `‖a − b‖_max ≤ tol · max(1, ‖b‖_max)`.
fn assert_close<const R: usize, const C: usize>(
    what: &str,
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    tol: f64,
) {
    let scale = common::max_abs(b).max(1.0);
    let err = common::max_abs(&(a - b));
    assert!(
        err <= tol * scale,
        "{what}: error {err:.3e} (scale {scale:.3e})\n{a}\n{b}"
    );
}

/// Central differences of `f` along each unit direction, step `h`.
fn central<const N: usize>(
    x: &SVector<f64, N>,
    h: f64,
    f: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    let mut d = SMatrix::<f64, N, N>::zeros();
    for j in 0..N {
        let mut step = SVector::<f64, N>::zeros();
        step[j] = h;
        d.set_column(j, &((f(&(x + step)) - f(&(x - step))) / (2.0 * h)));
    }
    d
}

/// Random states with every `|q̇_i| ≥ 0.2`, so that finite differences in
/// `q̇` never cross the Coulomb jump at `q̇_i = 0`.
fn states<const N: usize>(seed: u64, count: usize) -> Vec<[SVector<f64, N>; 3]> {
    let mut rng = common::rng(seed);
    (0..count)
        .map(|_| {
            let q = common::random_vector::<N>(&mut rng, 1.5);
            let qd = common::random_vector::<N>(&mut rng, 1.5).map(|v| {
                if v.abs() < 0.2 {
                    v.signum() * 0.2 + v
                } else {
                    v
                }
            });
            let qdd = common::random_vector::<N>(&mut rng, 3.0);
            [q, qd, qdd]
        })
        .collect()
}

fn check<const N: usize>(name: &str, spec: &Spec, seed: u64) {
    let model = NumericModel::<N>::new(spec).unwrap();
    let h = 1e-6;
    for (k, [q, qd, qdd]) in states::<N>(seed, 3).into_iter().enumerate() {
        let at = |what: &str| format!("{name} state {k}: {what}");
        let tau = model.inverse_dynamics(&q, &qd, &qdd);
        let b = model.mass_matrix(&q);
        let b_inv = model.mass_matrix_inverse(&q);

        // FD ∘ ID = identity, and ABA agrees with the Cholesky solve.
        let fd = model.forward_dynamics(&q, &qd, &tau).unwrap();
        assert_close(&at("FD(ID(q̈)) = q̈"), &fd, &qdd, 1e-9);
        let rhs = tau - model.coriolis_torque(&q, &qd) - model.gravity(&q) - model.friction(&qd);
        assert_close(
            &at("ABA = Cholesky"),
            &fd,
            &solve_spd(b, rhs).unwrap(),
            1e-9,
        );

        // B B⁻¹ = 1 and B⁻¹ symmetric.
        assert_close(&at("B B⁻¹ = 1"), &(b * b_inv), &SMatrix::identity(), 1e-10);
        assert_close(&at("B⁻¹ symmetric"), &b_inv, &b_inv.transpose(), 1e-12);

        // ∂τ/∂q, ∂τ/∂q̇ against central differences of inverse_dynamics.
        let (dtau_dq, dtau_dqd) = model.inverse_dynamics_derivatives(&q, &qd, &qdd);
        let fd_q = central(&q, h, |x| model.inverse_dynamics(x, &qd, &qdd));
        let fd_qd = central(&qd, h, |x| model.inverse_dynamics(&q, x, &qdd));
        assert_close(&at("∂τ/∂q vs finite differences"), &dtau_dq, &fd_q, 1e-6);
        assert_close(&at("∂τ/∂q̇ vs finite differences"), &dtau_dqd, &fd_qd, 1e-6);

        // ∂τ/∂q̇ = 2 C + ∂τ_f/∂q̇ (τ is quadratic in q̇ through C q̇, C of
        // Christoffel symbols symmetric in their last two indices).
        let viscous = SMatrix::<f64, N, N>::from_diagonal(&SVector::from_fn(|i, _| {
            spec.joints[i].drive.viscous
        }));
        let two_c = model.coriolis(&q, &qd) * 2.0 + viscous;
        assert_close(&at("∂τ/∂q̇ = 2C + F_v"), &dtau_dqd, &two_c, 1e-10);

        // Forward-dynamics derivatives against central differences of ABA.
        let (dqdd_dq, dqdd_dqd, dqdd_dtau) = model.forward_dynamics_derivatives(&q, &qd, &tau);
        let fd_dyn = |q: &SVector<f64, N>, qd: &SVector<f64, N>, tau: &SVector<f64, N>| {
            model.forward_dynamics(q, qd, tau).unwrap()
        };
        let fd_q = central(&q, h, |x| fd_dyn(x, &qd, &tau));
        let fd_qd = central(&qd, h, |x| fd_dyn(&q, x, &tau));
        let fd_tau = central(&tau, 1e-4, |x| fd_dyn(&q, &qd, x));
        assert_close(&at("∂q̈/∂q vs finite differences"), &dqdd_dq, &fd_q, 1e-6);
        assert_close(&at("∂q̈/∂q̇ vs finite differences"), &dqdd_dqd, &fd_qd, 1e-6);
        assert_close(
            &at("∂q̈/∂τ vs finite differences"),
            &dqdd_dtau,
            &fd_tau,
            1e-6,
        );
        // B ∂q̈/∂q = −∂τ/∂q at q̈ = FD(q, q̇, τ) (= q̈ here), with ∂τ/∂q by differences.
        let fd_dtau_dq = central(&q, h, |x| model.inverse_dynamics(x, &qd, &qdd));
        assert_close(
            &at("B ∂q̈/∂q = −∂τ/∂q"),
            &(b * dqdd_dq),
            &(-fd_dtau_dq),
            1e-6,
        );
    }
}

#[test]
fn puma_like_with_friction_and_armature() {
    check::<6>("puma_like", &common::puma_like(), 1);
}

#[test]
fn modified_dh_seven_with_a_prismatic_joint() {
    check::<7>("modified_seven", &common::modified_seven(), 2);
}

#[test]
fn urdf_style_general_axes() {
    check::<4>("urdf_style", &common::urdf_style(), 3);
}

#[test]
fn shipped_robots() {
    check::<6>("puma560", &robot("puma560"), 4);
    check::<6>("stanford", &robot("stanford"), 5);
    check::<7>("panda", &robot("panda"), 6);
    check::<3>("rpr", &robot("rpr"), 7);
    check::<1>("pendulum", &robot("pendulum"), 8);
}

/// A robot whose `B` is singular at every `q` (a joint that moves nothing):
/// the trait's forward dynamics says so instead of returning a number.
#[test]
fn singular_inertia_is_an_error() {
    let mut spec = common::puma_like();
    spec.allow_nonphysical = true;
    let last = spec.joints.len() - 1;
    spec.joints[last].link = symdyn_model::Link::point_mass(0.0, [0.0; 3]);
    spec.joints[last].drive.armature = 0.0;
    let model = NumericModel::<6>::new(&spec).unwrap();
    let q = SVector::<f64, 6>::repeat(0.3);
    let err = model
        .forward_dynamics(&q, &SVector::zeros(), &SVector::zeros())
        .unwrap_err();
    assert!(err.to_string().contains("joint 6"), "{err}");
}

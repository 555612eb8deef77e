//! The numeric model's forward dynamics, `B⁻¹` and derivatives against
//! Pinocchio 4.1 (`tests/fixtures/pinocchio_dynamics.json`, written by the
//! pinned script `tests/fixtures/pinocchio_dynamics.py`): `rnea`, `aba`,
//! `computeMinverse`, `computeRNEADerivatives`, `computeABADerivatives` on
//! every shipped robot, to 1e-9.
//!
//! Pinocchio has no joint friction; symdyn's `inverse_dynamics` includes the
//! spec's `τ_f(q̇)`. The fixture's torques are net of friction, so symdyn's are
//! compared as `τ − τ_f`, its `∂τ/∂q̇` as `∂τ/∂q̇ − F_v`, its forward dynamics
//! at `τ + τ_f` and its `∂q̈/∂q̇` as `∂q̈/∂q̇ + B⁻¹ F_v` (`F_v` the diagonal of
//! viscous coefficients: `q̈ = ABA(q, q̇, τ − τ_f(q̇))`).

use nalgebra::{SMatrix, SVector};
use serde_json::Value;
use std::path::PathBuf;
use symdyn_model::{NumericModel, RobotModel, toml_spec};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn matrix<const N: usize>(v: &Value) -> SMatrix<f64, N, N> {
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), N);
    SMatrix::from_fn(|r, c| rows[r][c].as_f64().unwrap())
}

fn vector<const N: usize>(v: &Value) -> SVector<f64, N> {
    let items = v.as_array().unwrap();
    assert_eq!(items.len(), N);
    SVector::from_fn(|r, _| items[r].as_f64().unwrap())
}

/// `‖ours − theirs‖_max ≤ 1e-9 · max(1, ‖theirs‖_max)`.
fn close<const R: usize, const C: usize>(
    what: &str,
    ours: &SMatrix<f64, R, C>,
    theirs: &SMatrix<f64, R, C>,
) {
    let scale = theirs.abs().max().max(1.0);
    let err = (ours - theirs).abs().max();
    assert!(
        err <= 1e-9 * scale,
        "{what}: error {err:.3e} (scale {scale:.3e})\nsymdyn {ours}\npinocchio {theirs}"
    );
}

fn compare<const N: usize>(stem: &str, fixture: &Value) {
    let text = std::fs::read_to_string(root().join(format!("robots/{stem}.toml"))).unwrap();
    let spec = toml_spec::from_str(&text).unwrap();
    let model = NumericModel::<N>::new(&spec).unwrap();
    let entry = &fixture["robots"][stem];
    assert_eq!(entry["dof"].as_u64(), Some(N as u64), "{stem}");
    let states = entry["states"].as_array().unwrap();
    assert!(states.len() >= 4, "{stem}: {} states", states.len());
    let viscous =
        SMatrix::<f64, N, N>::from_diagonal(&SVector::from_fn(|i, _| spec.joints[i].drive.viscous));
    for (k, s) in states.iter().enumerate() {
        let at = |what: &str| format!("{stem} state {k}: {what}");
        let (q, qd, qdd, tau) = (
            vector::<N>(&s["q"]),
            vector::<N>(&s["qd"]),
            vector::<N>(&s["qdd"]),
            vector::<N>(&s["tau"]),
        );
        let friction = model.friction(&qd);

        let rigid = model.inverse_dynamics(&q, &qd, &qdd) - friction;
        close(&at("rnea (τ − τ_f)"), &rigid, &vector(&s["rnea"]));
        close(&at("aba"), &model.aba(&q, &qd, &tau), &vector(&s["aba"]));
        let fd = model.forward_dynamics(&q, &qd, &(tau + friction)).unwrap();
        close(&at("forward_dynamics(τ + τ_f)"), &fd, &vector(&s["aba"]));
        let b_inv = model.mass_matrix_inverse(&q);
        close(&at("computeMinverse"), &b_inv, &matrix(&s["minv"]));

        let (dq, dqd) = model.inverse_dynamics_derivatives(&q, &qd, &qdd);
        close(&at("RNEA ∂τ/∂q"), &dq, &matrix(&s["rnea_dq"]));
        close(
            &at("RNEA ∂τ/∂q̇ − F_v"),
            &(dqd - viscous),
            &matrix(&s["rnea_dqd"]),
        );

        let (dq, dqd, dtau) = model.forward_dynamics_derivatives(&q, &qd, &(tau + friction));
        close(&at("ABA ∂q̈/∂q"), &dq, &matrix(&s["aba_dq"]));
        close(
            &at("ABA ∂q̈/∂q̇ + B⁻¹ F_v"),
            &(dqd + b_inv * viscous),
            &matrix(&s["aba_dqd"]),
        );
        close(&at("ABA ∂q̈/∂τ"), &dtau, &matrix(&s["aba_dtau"]));
    }
}

#[test]
fn against_pinocchio() {
    let text = std::fs::read_to_string(root().join("tests/fixtures/pinocchio_dynamics.json"))
        .expect("tests/fixtures/pinocchio_dynamics.json");
    let fixture: Value = serde_json::from_str(&text).unwrap();
    let robots: Vec<&str> = fixture["robots"]
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    for stem in [
        "rpr",
        "pendulum",
        "puma560",
        "puma560_nodrive",
        "stanford",
        "panda",
    ] {
        assert!(robots.contains(&stem), "no {stem} in the fixture");
    }
    compare::<3>("rpr", &fixture);
    compare::<1>("pendulum", &fixture);
    compare::<6>("puma560", &fixture);
    compare::<6>("puma560_nodrive", &fixture);
    compare::<6>("stanford", &fixture);
    compare::<7>("panda", &fixture);
}

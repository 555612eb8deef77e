//! Generated functions against the Robotics Toolbox for Python
//! (`tests/fixtures/*.json`, an independent implementation).

use crate::common::assert_close;
use nalgebra::{SMatrix, SVector};
use serde_json::Value;
use symdyn_robots::{Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};

/// The toolbox works in double precision too; its B, C, g and τ come from
/// its own RNE, so agreement is to rounding.
const TOL: f64 = 1e-9;

fn fixture(stem: &str) -> Value {
    let path = format!(
        "{}/../tests/fixtures/{stem}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn vector<const N: usize>(v: &Value) -> SVector<f64, N> {
    SVector::from_fn(|i, _| v[i].as_f64().expect("a number"))
}

/// Nested row-major lists.
fn matrix<const R: usize, const C: usize>(v: &Value) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|i, j| v[i][j].as_f64().expect("a number"))
}

macro_rules! against_toolbox {
    ($test:ident, $robot:ty, $n:literal, $stem:literal) => {
        #[test]
        fn $test() {
            let data = fixture($stem);
            let states = data["states"].as_array().expect("states");
            assert!(!states.is_empty());
            for (k, s) in states.iter().enumerate() {
                let (q, qd, qdd) = (
                    vector::<$n>(&s["q"]),
                    vector::<$n>(&s["qd"]),
                    vector::<$n>(&s["qdd"]),
                );
                let at = |f: &str| format!("{} {f}, fixture state {k}", $stem);
                assert_close(
                    &<$robot>::fkine(&q),
                    &matrix::<4, 4>(&s["fkine"]),
                    TOL,
                    &at("fkine"),
                );
                assert_close(
                    &<$robot>::jacobian(&q),
                    &matrix::<6, $n>(&s["jacob0"]),
                    TOL,
                    &at("jacob0"),
                );
                assert_close(
                    &<$robot>::mass_matrix(&q),
                    &matrix::<$n, $n>(&s["inertia"]),
                    TOL,
                    &at("inertia"),
                );
                assert_close(
                    &<$robot>::coriolis(&q, &qd),
                    &matrix::<$n, $n>(&s["coriolis"]),
                    TOL,
                    &at("coriolis"),
                );
                assert_close(
                    &<$robot>::gravity(&q),
                    &vector::<$n>(&s["gravload"]),
                    TOL,
                    &at("gravload"),
                );
                assert_close(
                    &<$robot>::inverse_dynamics(&q, &qd, &qdd),
                    &vector::<$n>(&s["rne"]),
                    TOL,
                    &at("rne"),
                );
            }
        }
    };
}

against_toolbox!(rpr_matches_the_toolbox, Rpr, 3, "rpr");
against_toolbox!(pendulum_matches_the_toolbox, Pendulum, 1, "pendulum");
against_toolbox!(puma560_matches_the_toolbox, Puma560, 6, "puma560");
against_toolbox!(
    puma560_rigid_matches_the_toolbox,
    Puma560Rigid,
    6,
    "puma560_nodrive"
);
against_toolbox!(stanford_matches_the_toolbox, Stanford, 6, "stanford");
against_toolbox!(panda_matches_the_toolbox, Panda, 7, "panda");

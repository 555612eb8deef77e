//! The robot spec files (`robots/*.toml`) against the Robotics Toolbox for
//! Python fixtures (`tests/fixtures/*.json`): fkine, jacob0, inertia,
//! coriolis, gravload and rne on seeded states, with and without the Puma's
//! drive terms.

use nalgebra::{SMatrix, SVector};
use serde_json::Value;
use std::path::PathBuf;
use symdyn_model::{NumericModel, RobotModel, toml_spec};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn matrix<const R: usize, const C: usize>(v: &Value) -> SMatrix<f64, R, C> {
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), R);
    SMatrix::from_fn(|r, c| rows[r][c].as_f64().unwrap())
}

fn vector<const N: usize>(v: &Value) -> SVector<f64, N> {
    let items = v.as_array().unwrap();
    assert_eq!(items.len(), N);
    SVector::from_fn(|r, _| items[r].as_f64().unwrap())
}

fn compare<const N: usize>(stem: &str) {
    let text = std::fs::read_to_string(root().join(format!("robots/{stem}.toml"))).unwrap();
    let spec = toml_spec::from_str(&text).unwrap_or_else(|e| panic!("{stem}.toml: {e}"));
    let model = NumericModel::<N>::new(&spec).unwrap();
    let json: Value = serde_json::from_str(
        &std::fs::read_to_string(root().join(format!("tests/fixtures/{stem}.json"))).unwrap(),
    )
    .unwrap();
    let states = json["states"].as_array().unwrap();
    assert!(states.len() >= 20, "{stem}: {} states", states.len());
    let close = |what: &str, ours: f64, theirs: f64, k: usize| {
        assert!(
            (ours - theirs).abs() <= 1e-9 * (1.0 + theirs.abs()),
            "{stem} state {k} {what}: {ours} vs toolbox {theirs}"
        );
    };
    for (k, s) in states.iter().enumerate() {
        let (q, qd, qdd) = (
            vector::<N>(&s["q"]),
            vector::<N>(&s["qd"]),
            vector::<N>(&s["qdd"]),
        );
        let pairs: [(&str, Vec<f64>, Vec<f64>); 6] = [
            (
                "fkine",
                model.fkine(&q).as_slice().to_vec(),
                matrix::<4, 4>(&s["fkine"]).as_slice().to_vec(),
            ),
            (
                "jacob0",
                model.jacobian(&q).as_slice().to_vec(),
                matrix::<6, N>(&s["jacob0"]).as_slice().to_vec(),
            ),
            (
                "inertia",
                model.mass_matrix(&q).as_slice().to_vec(),
                matrix::<N, N>(&s["inertia"]).as_slice().to_vec(),
            ),
            (
                "coriolis",
                model.coriolis(&q, &qd).as_slice().to_vec(),
                matrix::<N, N>(&s["coriolis"]).as_slice().to_vec(),
            ),
            (
                "gravload",
                model.gravity(&q).as_slice().to_vec(),
                vector::<N>(&s["gravload"]).as_slice().to_vec(),
            ),
            (
                "rne",
                model.inverse_dynamics(&q, &qd, &qdd).as_slice().to_vec(),
                vector::<N>(&s["rne"]).as_slice().to_vec(),
            ),
        ];
        for (what, ours, theirs) in pairs {
            for (a, b) in ours.iter().zip(&theirs) {
                close(what, *a, *b, k);
            }
        }
    }
}

#[test]
fn rpr() {
    compare::<3>("rpr");
}

#[test]
fn puma560_with_drives() {
    compare::<6>("puma560");
}

#[test]
fn puma560_without_drives() {
    compare::<6>("puma560_nodrive");
}

#[test]
fn stanford() {
    compare::<6>("stanford");
}

#[test]
fn panda() {
    compare::<7>("panda");
}

#[test]
fn pendulum() {
    compare::<1>("pendulum");
}

#[test]
fn published_nonphysical_data_needs_the_opt_out() {
    for (stem, needle) in [("puma560", "link 1 `mass`: is 0"), ("stanford", "`com`")] {
        let text = std::fs::read_to_string(root().join(format!("robots/{stem}.toml"))).unwrap();
        let text = text.replace("allow_nonphysical = true", "allow_nonphysical = false");
        let err = toml_spec::from_str(&text).unwrap_err().to_string();
        assert!(
            err.contains(needle) && err.contains("line"),
            "{stem}: {err}"
        );
    }
}

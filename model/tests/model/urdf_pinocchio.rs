//! Real URDFs of example-robot-data against Pinocchio (pin 4.1.0, fixtures
//! written by `tests/fixtures/pinocchio_urdf.py`): the chain read by symdyn,
//! with the joints off it locked and their links merged, gives Pinocchio's
//! `buildReducedModel` values of fkine, J, B, C, g and τ to 1e-9 on seeded
//! states. Pinocchio's `rnea` has no joint friction, so τ − τ_f is compared.

use nalgebra::{SMatrix, SVector};
use serde_json::Value;
use std::path::PathBuf;
use symdyn_model::{LockSource, NumericModel, Reduction, RobotModel, urdf};

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures")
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

/// Reads the fixture's URDF with its locks and compares every state.
fn compare<const N: usize>(stem: &str) -> symdyn_model::Spec {
    let json: Value = serde_json::from_str(
        &std::fs::read_to_string(fixtures().join(format!("pinocchio_{stem}.json"))).unwrap(),
    )
    .unwrap();
    let mut options = urdf::Options::new(
        json["base_link"].as_str().unwrap(),
        json["tip_link"].as_str().unwrap(),
    );
    for (name, value) in json["given_locks"].as_object().unwrap() {
        options.locks.push((name.clone(), value.as_f64().unwrap()));
    }
    let path = fixtures().join(json["urdf"].as_str().unwrap());
    let spec = urdf::read_file(&path, &options).unwrap_or_else(|e| panic!("{stem}: {e}"));
    let names: Vec<String> = (0..spec.dof()).map(|i| spec.joint_name(i)).collect();
    let expected: Vec<String> = json["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap().to_string())
        .collect();
    assert_eq!(names, expected, "{stem}: the chain's joints");
    for (joint, value) in json["locked"].as_object().unwrap() {
        let ours = spec.reductions.iter().find_map(|r| match r {
            Reduction::Locked {
                joint: j, value, ..
            } if j == joint => Some(*value),
            _ => None,
        });
        assert_eq!(ours, value.as_f64(), "{stem}: lock of {joint}");
    }
    let model = NumericModel::<N>::new(&spec).unwrap();
    let states = json["states"].as_array().unwrap();
    assert!(states.len() >= 10, "{stem}: {} states", states.len());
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
                "jacobian",
                model.jacobian(&q).as_slice().to_vec(),
                matrix::<6, N>(&s["jacobian"]).as_slice().to_vec(),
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
                "gravity",
                model.gravity(&q).as_slice().to_vec(),
                vector::<N>(&s["gravity"]).as_slice().to_vec(),
            ),
            (
                "rnea (τ − τ_f)",
                (model.inverse_dynamics(&q, &qd, &qdd) - model.friction(&qd))
                    .as_slice()
                    .to_vec(),
                vector::<N>(&s["rnea"]).as_slice().to_vec(),
            ),
        ];
        for (what, ours, theirs) in pairs {
            for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
                assert!(
                    (a - b).abs() <= 1e-9 * (1.0 + b.abs()),
                    "{stem} state {k} {what}[{i}]: {a} vs Pinocchio {b}"
                );
            }
        }
    }
    spec
}

#[test]
fn panda_with_its_hand_and_fingers_locked_closed() {
    let spec = compare::<7>("panda_hand");
    let lines = spec.reduction_lines();
    for needle in [
        "locked joint `panda_finger_joint1` at 0 (its zero clamped into its limits)",
        "locked joint `panda_finger_joint2` at 0 (mimic of its master)",
        "merged link `panda_leftfinger`",
        "merged link `panda_rightfinger`",
        "merged link `panda_hand`",
    ] {
        assert!(
            lines.iter().any(|l| l.contains(needle)),
            "{needle} not in {lines:?}"
        );
    }
}

#[test]
fn panda_with_its_fingers_locked_open_by_the_user() {
    let spec = compare::<7>("panda_hand_open");
    assert!(spec.reductions.contains(&Reduction::Locked {
        joint: "panda_finger_joint1".into(),
        value: 0.04,
        source: LockSource::User,
    }));
}

#[test]
fn z1_with_its_gripper_joint_off_the_chain() {
    let spec = compare::<6>("z1");
    assert!(
        spec.reduction_lines()
            .iter()
            .any(|l| l.contains("merged link `gripperMover`"))
    );
}

#[test]
fn ur5_to_its_tool_flange() {
    compare::<6>("ur5");
}

#[test]
fn kinova_with_continuous_joints_and_fixed_fingers() {
    compare::<6>("kinova");
}

/// The hip's three joints with two massless virtual links (no `<inertial>`)
/// between them, and one between the ankle's two: read as massless frames.
#[test]
fn human_leg_with_massless_links_between_the_hip_joints() {
    let spec = compare::<6>("human_leg");
    let massless: Vec<usize> = (0..spec.dof())
        .filter(|&i| spec.joints[i].link.mass == 0.0)
        .collect();
    assert_eq!(
        massless,
        [0, 1, 4],
        "the hip's and the ankle's virtual links"
    );
}

/// Talos's fixed gripper joints keep `<mimic>` tags: they cannot move, and
/// are listed.
#[test]
fn talos_arm_with_fixed_joints_that_keep_their_mimic_tags() {
    let spec = compare::<6>("talos_left_arm");
    let fixed_mimics = spec
        .reductions
        .iter()
        .filter(
            |r| matches!(r, Reduction::FixedMimic { master, .. } if master == "gripper_left_joint"),
        )
        .count();
    assert_eq!(fixed_mimics, 6, "{:?}", spec.reduction_lines());
}

/// Romeo's materials have `<texture/>` without a filename, which urdf-rs
/// refuses; appearance is not read.
#[test]
fn romeo_arm_whose_materials_urdf_rs_alone_refuses() {
    let text = std::fs::read_to_string(fixtures().join("urdf/romeo_laas_small.urdf")).unwrap();
    assert!(urdf_rs::read_from_string(&text).is_err());
    compare::<8>("romeo_right_arm");
}

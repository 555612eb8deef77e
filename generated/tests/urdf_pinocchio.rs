//! Robots derived from real URDFs (example-robot-data copies in
//! `tests/fixtures/urdf/`) against Pinocchio 4.1's reduced models
//! (`tests/fixtures/pinocchio_*.json`, written by `pinocchio_urdf.py`): the
//! Panda with its hand, fingers locked closed and open, the Unitree Z1
//! with its gripper joint off the chain, and a human leg whose hip has
//! massless links between its joints. Pinocchio's `rnea` has no joint
//! friction: the generated τ − τ_f is compared with it.

use nalgebra::{SMatrix, SVector};
use serde_json::Value;
use symdyn::Robot;

/// The Panda to its hand's TCP; the fingers locked at their default (closed).
#[derive(Robot)]
#[robot(
    urdf = "../tests/fixtures/urdf/panda.urdf",
    base_link = "panda_link0",
    tip_link = "panda_hand_tcp"
)]
pub struct PandaHand;

/// The same, with the fingers locked open (the mimic finger follows).
#[derive(Robot)]
#[robot(
    urdf = "../tests/fixtures/urdf/panda.urdf",
    base_link = "panda_link0",
    tip_link = "panda_hand_tcp",
    lock(panda_finger_joint1 = 0.04)
)]
pub struct PandaHandOpen;

/// The Z1 to its gripper's stator; the gripper joint locked at 0.
#[derive(Robot)]
#[robot(
    urdf = "../tests/fixtures/urdf/z1.urdf",
    base_link = "link00",
    tip_link = "gripperStator"
)]
pub struct Z1;

/// A human leg from the pelvis: three hip joints with massless virtual
/// links between them (the generated code's zero-mass links).
#[derive(Robot)]
#[robot(
    urdf = "../tests/fixtures/urdf/human.urdf",
    base_link = "middle_pelvis",
    tip_link = "left_foot"
)]
pub struct HumanLeg;

const TOL: f64 = 1e-9;

fn fixture(stem: &str) -> Value {
    let path = format!(
        "{}/../tests/fixtures/pinocchio_{stem}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn vector<const N: usize>(v: &Value) -> SVector<f64, N> {
    SVector::from_fn(|i, _| v[i].as_f64().expect("a number"))
}

fn matrix<const R: usize, const C: usize>(v: &Value) -> SMatrix<f64, R, C> {
    SMatrix::from_fn(|i, j| v[i][j].as_f64().expect("a number"))
}

fn close<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    what: &str,
) {
    let err = (a - b).amax();
    assert!(
        err <= TOL * b.amax().max(1.0),
        "{what}: off by {err:.3e}\ngenerated: {a}\nPinocchio: {b}"
    );
}

macro_rules! against_pinocchio {
    ($test:ident, $robot:ty, $n:literal, $stem:literal) => {
        #[test]
        fn $test() {
            let data = fixture($stem);
            let names: Vec<&str> = data["joints"]
                .as_array()
                .expect("joints")
                .iter()
                .map(|j| j.as_str().expect("a name"))
                .collect();
            assert_eq!(<$robot>::JOINT_NAMES.as_slice(), names.as_slice());
            let states = data["states"].as_array().expect("states");
            assert!(states.len() >= 10);
            for (k, s) in states.iter().enumerate() {
                let (q, qd, qdd) = (
                    vector::<$n>(&s["q"]),
                    vector::<$n>(&s["qd"]),
                    vector::<$n>(&s["qdd"]),
                );
                let at = |f: &str| format!("{} {f}, state {k}", $stem);
                close(
                    &<$robot>::fkine(&q),
                    &matrix::<4, 4>(&s["fkine"]),
                    &at("fkine"),
                );
                close(
                    &<$robot>::jacobian(&q),
                    &matrix::<6, $n>(&s["jacobian"]),
                    &at("jacobian"),
                );
                close(
                    &<$robot>::mass_matrix(&q),
                    &matrix::<$n, $n>(&s["inertia"]),
                    &at("inertia"),
                );
                close(
                    &<$robot>::coriolis(&q, &qd),
                    &matrix::<$n, $n>(&s["coriolis"]),
                    &at("coriolis"),
                );
                close(
                    &<$robot>::gravity(&q),
                    &vector::<$n>(&s["gravity"]),
                    &at("gravity"),
                );
                close(
                    &(<$robot>::inverse_dynamics(&q, &qd, &qdd) - <$robot>::friction(&qd)),
                    &vector::<$n>(&s["rnea"]),
                    &at("rnea = τ − τ_f"),
                );
            }
        }
    };
}

against_pinocchio!(panda_hand_matches_pinocchio, PandaHand, 7, "panda_hand");
against_pinocchio!(
    panda_hand_open_matches_pinocchio,
    PandaHandOpen,
    7,
    "panda_hand_open"
);
against_pinocchio!(z1_matches_pinocchio, Z1, 6, "z1");
against_pinocchio!(human_leg_matches_pinocchio, HumanLeg, 6, "human_leg");

/// The generated code says what reading the URDF locked and merged: both
/// fingers (the mimic one at its master's value) and the links they carry.
#[test]
fn the_generated_code_lists_the_locked_joints_and_merged_links() {
    let open = PandaHandOpen::REDUCTIONS;
    for expected in [
        "locked joint `panda_finger_joint1` at 0.04 (given)",
        "locked joint `panda_finger_joint2` at 0.04 (mimic of its master)",
    ] {
        assert!(open.contains(&expected), "{expected} not in {open:?}");
    }
    for finger in ["panda_leftfinger", "panda_rightfinger"] {
        assert!(
            open.iter()
                .any(|l| l.starts_with(&format!("merged link `{finger}`"))),
            "{finger} not merged: {open:?}"
        );
    }
    assert!(
        PandaHand::REDUCTIONS
            .iter()
            .any(|l| l.starts_with("locked joint `panda_finger_joint1` at 0 ")),
        "{:?}",
        PandaHand::REDUCTIONS
    );
}

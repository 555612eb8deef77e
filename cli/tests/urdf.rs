//! URDF files on the command line: `--base-link`, `--tip-link` and `--lock`
//! on every URDF-reading subcommand, the reductions in `generate`'s header,
//! and each bad case an exit status 2 with one line naming what is wrong.

mod common;

use common::{scratch, symdyn, symdyn_in};

/// base → shoulder → arm → elbow → forearm, a finger (prismatic) and a
/// thumb (mimic of the finger) on the arm, a 5 kg pedestal on the base.
const ARM: &str = r#"<robot name="gripper_arm">
<link name="base"/>
<joint name="mount" type="fixed"><parent link="base"/><child link="pedestal"/></joint>
<link name="pedestal"><inertial><mass value="5"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="shoulder" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
<link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial></link>
<joint name="elbow" type="revolute"><parent link="arm"/><child link="forearm"/><origin xyz="0.4 0 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="2"/></joint>
<link name="forearm"><inertial><origin xyz="0.15 0 0"/><mass value="1"/><inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
<joint name="finger" type="prismatic"><parent link="arm"/><child link="finger_link"/><origin xyz="0.4 0.05 0"/><axis xyz="0 1 0"/><limit lower="0.01" upper="0.04" effort="10" velocity="0.2"/></joint>
<link name="finger_link"><inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
<joint name="thumb" type="prismatic"><parent link="arm"/><child link="thumb_link"/><origin xyz="0.4 -0.05 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.04" effort="10" velocity="0.2"/><mimic joint="finger"/></joint>
<link name="thumb_link"><inertial><mass value="0.1"/><inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/></inertial></link>
</robot>"#;

fn arm_dir(name: &str) -> std::path::PathBuf {
    let dir = scratch(name);
    std::fs::write(dir.join("arm.urdf"), ARM).expect("write");
    std::fs::write(dir.join("arm.xml"), ARM).expect("write");
    std::fs::write(dir.join("arm.xacro"), ARM).expect("write");
    dir
}

const CHAIN: [&str; 4] = ["--base-link", "base", "--tip-link", "forearm"];

#[test]
fn generate_lists_every_locked_joint_and_merged_link() {
    let dir = arm_dir("urdf-generate");
    let run = symdyn_in(&dir, &[&["generate", "arm.urdf"][..], &CHAIN].concat());
    let out = run.ok();
    for line in [
        "// - locked joint `finger` at 0.01 (its zero clamped into its limits)",
        "// - locked joint `thumb` at 0.01 (mimic of its master)",
        "// - merged link `finger_link` (0.1 kg) into `arm`",
        "// - merged link `thumb_link` (0.1 kg) into `arm`",
        "// - link `pedestal` (5 kg) is rigid with the fixed base: no dynamic effect",
    ] {
        assert!(
            out.contains(line),
            "no `{line}` in\n{}",
            &out[..out.len().min(1500)]
        );
    }
    let run = symdyn_in(
        &dir,
        &[
            &["generate", "arm.xml", "--lock", "finger=0.03"][..],
            &CHAIN,
        ]
        .concat(),
    );
    let out = run.ok();
    assert!(
        out.contains("locked joint `finger` at 0.03 (given)"),
        "{}",
        &out[..1000]
    );
    assert!(out.contains("locked joint `thumb` at 0.03 (mimic of its master)"));
}

#[test]
fn eval_and_report_take_the_chain_options() {
    let dir = arm_dir("urdf-eval");
    // Two leaves (forearm and the fingers): the tip must be chosen.
    let run = symdyn_in(&dir, &["eval", "arm.urdf", "--q", "0,0"]);
    let err = run.user_error();
    assert!(
        err.contains("--tip-link") && err.lines().count() == 1,
        "{err}"
    );
    let run = symdyn_in(
        &dir,
        &[
            &[
                "eval",
                "arm.urdf",
                "--q",
                "0.3,-0.2",
                "--json",
                "--lock",
                "finger=0.02",
            ][..],
            &CHAIN,
        ]
        .concat(),
    );
    let json: serde_json::Value = serde_json::from_str(run.ok()).expect("JSON");
    assert_eq!(json["robot"], "gripper_arm");
    let run = symdyn_in(
        &dir,
        &[&["report", "--robot", "arm.urdf", "--tip-link", "nope"][..]].concat(),
    );
    let err = run.user_error();
    assert!(
        err.contains("no link `nope`") && err.lines().count() == 1,
        "{err}"
    );
}

#[test]
fn locks_that_cannot_be_honoured_exit_2_with_one_line() {
    let dir = arm_dir("urdf-locks");
    for (lock, needle) in [
        (
            "nope=0",
            "`lock` names the joint `nope`, which the URDF does not define",
        ),
        ("elbow=0.1", "cannot lock joint `elbow`: it is on the chain"),
        ("finger=0.5", "outside its limits [0.01, 0.04]"),
        ("thumb=0.02", "lock its master instead"),
    ] {
        let run = symdyn_in(
            &dir,
            &[&["generate", "arm.urdf", "--lock", lock][..], &CHAIN].concat(),
        );
        let err = run.user_error();
        assert!(
            err.contains("--lock") && err.contains(needle),
            "{lock}: {err}"
        );
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    }
    let run = symdyn_in(
        &dir,
        &[&["generate", "arm.urdf", "--lock", "finger"][..], &CHAIN].concat(),
    );
    let err = run.user_error();
    assert!(err.contains("NAME=VALUE"), "{err}");
    let run = symdyn(&["eval", "rpr", "--q", "0,0,0", "--lock", "q1=0"]);
    let err = run.user_error();
    assert!(
        err.contains("--lock") && err.contains("only a URDF file"),
        "{err}"
    );
}

#[test]
fn an_unknown_extension_is_an_error_naming_the_file() {
    let dir = arm_dir("urdf-extension");
    let run = symdyn_in(&dir, &["generate", "arm.xacro"]);
    let err = run.user_error();
    assert!(
        err.contains("arm.xacro") && err.contains("unknown file extension `.xacro`"),
        "{err}"
    );
}

/// A point-mass link (zero inertia tensor) fails the plausibility checks,
/// naming the option that keeps it, and `--allow-nonphysical` reads it,
/// for a URDF and a TOML spec alike; a massless first link is a frame and
/// reads, a massless last link moves nothing and is refused.
#[test]
fn allow_nonphysical_keeps_a_point_mass() {
    let dir = scratch("urdf-nonphysical");
    let point_mass = ARM.replace(
        r#"<inertia ixx="0.005" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>"#,
        r#"<inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>"#,
    );
    assert_ne!(point_mass, ARM);
    std::fs::write(dir.join("arm.urdf"), &point_mass).expect("write");
    let eval = [&["eval", "arm.urdf", "--q", "0.3,0.2"][..], &CHAIN].concat();
    let run = symdyn_in(&dir, &eval);
    let err = run.user_error();
    assert!(
        err.contains("link 2 `inertia`: is not positive definite")
            && err.contains("pass `--allow-nonphysical` to keep it"),
        "{err}"
    );
    symdyn_in(&dir, &[&eval[..], &["--allow-nonphysical"]].concat()).ok();

    let toml = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/rpr.toml"))
        .expect("robots/rpr.toml");
    let eval = ["eval", "rpr.toml", "--q", "0.3,0.1,0.2"];
    // The box inertia scales with the mass: a massless first link is a
    // frame the other two links still hang from; a massless last one is not.
    let massless_first = toml.replace("mass = 3.5186", "mass = 0.0");
    assert_ne!(massless_first, toml);
    std::fs::write(dir.join("rpr.toml"), massless_first).expect("write");
    symdyn_in(&dir, &eval).ok();
    let massless_last = toml.replace("mass = 2.41", "mass = 0.0");
    assert_ne!(massless_last, toml);
    std::fs::write(dir.join("rpr.toml"), massless_last).expect("write");
    let err = symdyn_in(&dir, &eval).user_error().to_string();
    assert!(
        err.contains("`mass`: is 0, and so is every link beyond it"),
        "{err}"
    );
    let point_mass = toml.replace("box = [0.24, 0.05, 0.05]", "inertia = [0, 0, 0, 0, 0, 0]");
    assert_ne!(point_mass, toml);
    std::fs::write(dir.join("rpr.toml"), point_mass).expect("write");
    let err = symdyn_in(&dir, &eval).user_error().to_string();
    assert!(
        err.contains("is not positive definite")
            && err.contains(
                "set `allow_nonphysical = true` in the spec or pass `--allow-nonphysical`"
            ),
        "{err}"
    );
    symdyn_in(&dir, &[&eval[..], &["--allow-nonphysical"]].concat()).ok();
}

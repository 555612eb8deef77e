//! URDF trees reduced to a chain: a side branch on a movable joint is locked
//! and merged (checked against the same body hung on a fixed joint at the
//! locked pose, which goes through the fixed-joint merge instead), default
//! locks clamp into the limits, mimic joints follow their master, links on
//! the fixed base are listed, a fixed joint's `<mimic>` is listed and has
//! no effect, massless links between joints are read, appearance elements
//! are not read; every structural fault and every lock that cannot be
//! honoured is an error naming its element.

use crate::common;

use common::{max_abs, random_vector, rng};
use symdyn_model::{LockSource, NumericModel, Reduction, RobotModel, urdf};

const INERTIA: &str = r#"<inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.025"/>"#;

fn link(name: &str, mass: f64) -> String {
    format!(
        r#"<link name="{name}"><inertial><origin xyz="0.05 0.01 0.02" rpy="0.1 0.2 0.3"/><mass value="{mass}"/>{INERTIA}</inertial></link>"#
    )
}

fn joint(name: &str, kind: &str, parent: &str, child: &str, extra: &str) -> String {
    format!(
        r#"<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/><origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.1"/><axis xyz="0 0 1"/>{extra}</joint>"#
    )
}

const LIMIT: &str = r#"<limit lower="-2" upper="2" effort="10" velocity="2"/>"#;

/// base → j1 → l1 → j2 → l2 → (fixed) tip, with `side` XML added.
fn arm(side: &str) -> String {
    format!(
        "<robot name=\"arm\"><link name=\"base\"/>{}{}{}{}{}{}<link name=\"tip\"/>{side}</robot>",
        joint("j1", "revolute", "base", "l1", LIMIT),
        link("l1", 2.0),
        joint("j2", "revolute", "l1", "l2", LIMIT),
        link("l2", 1.5),
        joint("tool", "fixed", "l2", "tip", ""),
        "",
    )
}

/// A side link `heavy` (50 kg) on l1 through a joint of `kind`.
fn side(kind: &str, extra: &str, rpy: &str) -> String {
    format!(
        r#"<joint name="side" type="{kind}"><parent link="l1"/><child link="heavy"/><origin xyz="0.2 0 0.1" rpy="{rpy}"/><axis xyz="0 0 1"/>{extra}</joint>{}"#,
        link("heavy", 50.0)
    )
}

fn same_dynamics(a: &symdyn_model::Spec, b: &symdyn_model::Spec) {
    let (a, b) = (
        NumericModel::<2>::new(a).unwrap(),
        NumericModel::<2>::new(b).unwrap(),
    );
    let mut rng = rng(3);
    for _ in 0..5 {
        let q = random_vector::<2>(&mut rng, 1.5);
        let qd = random_vector::<2>(&mut rng, 2.0);
        let qdd = random_vector::<2>(&mut rng, 2.0);
        assert!(max_abs(&(a.fkine(&q) - b.fkine(&q))) < 1e-12);
        assert!(max_abs(&(a.mass_matrix(&q) - b.mass_matrix(&q))) < 1e-11);
        assert!(
            max_abs(&(a.inverse_dynamics(&q, &qd, &qdd) - b.inverse_dynamics(&q, &qd, &qdd)))
                < 1e-9
        );
    }
}

fn read(xml: &str, locks: &[(&str, f64)]) -> Result<symdyn_model::Spec, urdf::UrdfError> {
    let mut options = urdf::Options::new("base", "tip");
    options.locks = locks.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    urdf::read(xml, &options)
}

#[test]
fn a_side_link_on_a_movable_joint_is_merged_at_the_locked_pose() {
    let plain = read(&arm(""), &[]).unwrap();
    let locked = read(
        &arm(&side(
            "revolute",
            r#"<limit lower="-1" upper="1" effort="1" velocity="1"/>"#,
            "0 0 0",
        )),
        &[("side", 0.7)],
    )
    .unwrap();
    let fixed = read(&arm(&side("fixed", "", "0 0 0.7")), &[]).unwrap();
    same_dynamics(&locked, &fixed);
    let b = |s: &symdyn_model::Spec| {
        NumericModel::<2>::new(s)
            .unwrap()
            .mass_matrix(&nalgebra::Vector2::new(0.3, 0.4))
    };
    assert!(max_abs(&(b(&locked) - b(&plain))) > 1.0, "50 kg must count");
    assert_eq!(
        locked.reduction_lines(),
        [
            "locked joint `side` at 0.7 (given)",
            "merged link `heavy` (50 kg) into `l1`"
        ]
    );
}

#[test]
fn default_locks_are_zero_clamped_into_the_limits() {
    let limited = r#"<limit lower="0.2" upper="1" effort="1" velocity="1"/>"#;
    let locked = read(&arm(&side("revolute", limited, "0 0 0")), &[]).unwrap();
    let fixed = read(&arm(&side("fixed", "", "0 0 0.2")), &[]).unwrap();
    same_dynamics(&locked, &fixed);
    assert_eq!(
        locked.reductions[0],
        Reduction::Locked {
            joint: "side".into(),
            value: 0.2,
            source: LockSource::Default
        }
    );
    // Limits that hold a joint at one position lock it there; [0, 0] is
    // "unlimited" (a URDF 1.0 <limit> without bounds, and files'): zero.
    let held = r#"<limit lower="0.3" upper="0.3" effort="1" velocity="1"/>"#;
    same_dynamics(
        &read(&arm(&side("revolute", held, "0 0 0")), &[]).unwrap(),
        &read(&arm(&side("fixed", "", "0 0 0.3")), &[]).unwrap(),
    );
    let zero = r#"<limit lower="0" upper="0" effort="1" velocity="1"/>"#;
    same_dynamics(
        &read(&arm(&side("revolute", zero, "0 0 0")), &[]).unwrap(),
        &read(&arm(&side("fixed", "", "0 0 0")), &[]).unwrap(),
    );
    // A lock elsewhere is outside them.
    let err = read(&arm(&side("revolute", held, "0 0 0")), &[("side", 0.5)])
        .unwrap_err()
        .to_string();
    assert!(err.contains("outside its limits [0.3, 0.3]"), "{err}");
    // On the chain such a joint cannot move: an error naming it.
    let err = read(&arm("").replacen(LIMIT, held, 1), &[])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("joint `j1` on the chain has the limits [0.3, 0.3]"),
        "{err}"
    );
    // A continuous joint has no limits: zero.
    let continuous = read(&arm(&side("continuous", "", "0 0 0")), &[]).unwrap();
    same_dynamics(
        &continuous,
        &read(&arm(&side("fixed", "", "0 0 0")), &[]).unwrap(),
    );
}

#[test]
fn an_off_chain_mimic_joint_follows_its_master() {
    let mimic = format!(
        r#"{}<joint name="copy" type="prismatic"><parent link="l1"/><child link="twin"/><origin xyz="0 0.1 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="side" multiplier="0.5" offset="0.1"/></joint>{}"#,
        side("revolute", LIMIT, "0 0 0"),
        link("twin", 3.0)
    );
    let spec = read(&arm(&mimic), &[("side", 0.6)]).unwrap();
    assert!(spec.reductions.contains(&Reduction::Locked {
        joint: "copy".into(),
        value: 0.5 * 0.6 + 0.1,
        source: LockSource::Mimic
    }));
    let fixed_twin = format!(
        r#"{}<joint name="copy" type="fixed"><parent link="l1"/><child link="twin"/><origin xyz="0.4 0.1 0"/></joint>{}"#,
        side("fixed", "", "0 0 0.6"),
        link("twin", 3.0)
    );
    same_dynamics(&spec, &read(&arm(&fixed_twin), &[]).unwrap());
    let err = read(&arm(&mimic), &[("copy", 0.2)]).unwrap_err();
    assert!(err.to_string().contains("lock its master instead"), "{err}");
}

#[test]
fn a_mimic_joint_on_the_chain_is_an_error_with_the_fix() {
    let xml = arm("").replacen(
        &format!("{LIMIT}</joint>{}", link("l2", 1.5)),
        &format!("{LIMIT}<mimic joint=\"j1\"/></joint>{}", link("l2", 1.5)),
        1,
    );
    let err = read(&xml, &[]).unwrap_err();
    assert_eq!(err.joint(), Some("j2"));
    assert!(
        err.to_string()
            .contains("joint `j2` on the chain mimics `j1`")
            && err.to_string().contains("delete its <mimic>"),
        "{err}"
    );
    let master_on_chain = arm(&format!(
        r#"<joint name="m" type="revolute"><parent link="l1"/><child link="x"/><axis xyz="0 0 1"/>{LIMIT}<mimic joint="j2"/></joint><link name="x"/>"#
    ));
    let err = read(&master_on_chain, &[]).unwrap_err();
    assert!(
        err.to_string().contains("mimics `j2` on the chain"),
        "{err}"
    );
}

/// Talos's published URDFs keep `<mimic>` tags on the gripper joints they
/// made fixed: they cannot move, so the chain reads as if they were not
/// there, and each is listed.
#[test]
fn a_fixed_joint_with_a_mimic_stays_at_its_origin_and_is_listed() {
    let fixed_mimic = format!(
        r#"<joint name="finger" type="fixed"><parent link="l1"/><child link="f"/><origin xyz="0.2 0 0"/><mimic joint="nobody" multiplier="3"/></joint>{}"#,
        link("f", 4.0)
    );
    let plain = format!(
        r#"<joint name="finger" type="fixed"><parent link="l1"/><child link="f"/><origin xyz="0.2 0 0"/></joint>{}"#,
        link("f", 4.0)
    );
    let spec = read(&arm(&fixed_mimic), &[]).unwrap();
    same_dynamics(&spec, &read(&arm(&plain), &[]).unwrap());
    assert_eq!(
        spec.reductions[0],
        Reduction::FixedMimic {
            joint: "finger".into(),
            master: "nobody".into()
        }
    );
    // On the chain too: the fixed tool joint carries a mimic of j1.
    let tool_mimic = arm("").replace(
        r#"<axis xyz="0 0 1"/></joint><link name="tip"/>"#,
        r#"<axis xyz="0 0 1"/><mimic joint="j1"/></joint><link name="tip"/>"#,
    );
    assert_ne!(tool_mimic, arm(""));
    same_dynamics(
        &read(&tool_mimic, &[]).unwrap(),
        &read(&arm(""), &[]).unwrap(),
    );
}

/// A movable joint mimicking a fixed one follows the fixed joint's zero:
/// it is locked at the offset.
#[test]
fn a_mimic_of_a_fixed_joint_is_locked_at_its_offset() {
    let mimic = format!(
        r#"<joint name="stop" type="fixed"><parent link="l1"/><child link="s"/></joint><link name="s"/><joint name="copy" type="revolute"><parent link="s"/><child link="twin"/><origin xyz="0 0.1 0"/><axis xyz="1 0 0"/>{LIMIT}<mimic joint="stop" multiplier="2" offset="0.3"/></joint>{}"#,
        link("twin", 3.0)
    );
    let spec = read(&arm(&mimic), &[]).unwrap();
    assert!(spec.reductions.contains(&Reduction::Locked {
        joint: "copy".into(),
        value: 0.3,
        source: LockSource::Mimic
    }));
    let fixed_twin = format!(
        r#"<joint name="stop" type="fixed"><parent link="l1"/><child link="s"/></joint><link name="s"/><joint name="copy" type="fixed"><parent link="s"/><child link="twin"/><origin xyz="0 0.1 0" rpy="0.3 0 0"/></joint>{}"#,
        link("twin", 3.0)
    );
    same_dynamics(&spec, &read(&arm(&fixed_twin), &[]).unwrap());
}

/// Links without `<inertial>` between two joints (how URDFs spell a
/// spherical hip, e.g. example-robot-data's human) are massless frames:
/// the chain reads, and its dynamics are the same chain with the two
/// joints' bodies where they are.
#[test]
fn massless_links_between_joints_are_read_and_a_massless_tip_is_an_error() {
    let virtual_link = format!(
        "<robot name=\"arm\"><link name=\"base\"/>{}<link name=\"v\"/>{}{}{}<link name=\"tip\"/></robot>",
        joint("j1", "revolute", "base", "v", LIMIT),
        joint("j2", "revolute", "v", "l2", LIMIT),
        link("l2", 1.5),
        joint("tool", "fixed", "l2", "tip", ""),
    );
    let spec = read(&virtual_link, &[]).unwrap();
    assert_eq!(spec.joints[0].link.mass, 0.0);
    let model = NumericModel::<2>::new(&spec).unwrap();
    let mut rng = rng(5);
    for _ in 0..5 {
        let q = random_vector::<2>(&mut rng, 1.5);
        let b = model.mass_matrix(&q);
        assert!(
            b.symmetric_eigenvalues().min() > 0.0,
            "B must stay positive definite: {b}"
        );
    }
    // The same two joints ending in a massless link: joint 2 moves nothing.
    let massless_tip = format!(
        "<robot name=\"arm\"><link name=\"base\"/>{}{}{}<link name=\"tip\"/></robot>",
        joint("j1", "revolute", "base", "l1", LIMIT),
        link("l1", 2.0),
        joint("j2", "revolute", "l1", "tip", LIMIT),
    );
    let err = read(&massless_tip, &[]).unwrap_err().to_string();
    assert!(
        err.contains("link 2 `mass`: is 0, and so is every link beyond it")
            && err.contains("B(q) is singular")
            && err.contains("`j2`"),
        "{err}"
    );
}

/// Appearance is not read: iCub's and Romeo's URDFs have `<texture/>`
/// without a `filename`, which urdf-rs alone refuses.
#[test]
fn visual_and_collision_elements_cannot_fail_a_file() {
    let looks = r#"<material name="metal"><texture/></material>"#;
    let with_looks = arm(looks).replace(
        r#"<link name="l1"><inertial>"#,
        r#"<link name="l1"><visual><geometry><mesh/></geometry><material name="m"><texture/></material></visual><collision><geometry><box/></geometry></collision><inertial>"#,
    );
    assert!(with_looks.contains("<visual>"));
    same_dynamics(
        &read(&with_looks, &[]).unwrap(),
        &read(&arm(""), &[]).unwrap(),
    );
}

#[test]
fn links_rigid_with_the_base_are_listed_without_effect() {
    let pedestal = format!(
        r#"<joint name="mount" type="fixed"><parent link="base"/><child link="pedestal"/></joint>{}"#,
        link("pedestal", 20.0)
    );
    let spec = read(&arm(&pedestal), &[]).unwrap();
    same_dynamics(&spec, &read(&arm(""), &[]).unwrap());
    assert_eq!(
        spec.reduction_lines(),
        ["link `pedestal` (20 kg) is rigid with the fixed base: no dynamic effect"]
    );
}

#[test]
fn structural_faults_name_their_element() {
    let base = arm("");
    let cases: Vec<(String, &str)> = vec![
        (arm(&link("l1", 1.0)), "link `l1` is defined twice"),
        (
            arm(&format!(
                "{}{}",
                joint("j1", "fixed", "l2", "x", ""),
                "<link name=\"x\"/>"
            )),
            "joint `j1` is defined twice",
        ),
        (
            arm(&joint("again", "fixed", "base", "l2", "")),
            "link `l2` is the child of two joints, `j2` and `again`",
        ),
        (
            arm(&joint("dangling", "fixed", "l2", "nowhere", "")),
            "joint `dangling` names the child link `nowhere`",
        ),
        (
            arm(&joint("orphan", "fixed", "ghost", "tip2", "")) + "",
            "joint `orphan` names the parent link `ghost`",
        ),
        (
            base.replacen(r#"lower="-2" upper="2""#, r#"lower="2" upper="-2""#, 1),
            "joint `j1`: the lower limit 2 is above the upper limit -2",
        ),
        (
            arm(&format!(
                "<link name=\"a\"/><link name=\"b\"/>{}{}",
                joint("ab", "fixed", "a", "b", ""),
                joint("ba", "fixed", "b", "a", "")
            )),
            "form a cycle",
        ),
        (
            "<robot name=\"x\"><link></robot>".to_string(),
            "cannot parse the URDF",
        ),
    ];
    for (xml, needle) in cases {
        let err = read(&xml, &[]).unwrap_err().to_string();
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }
}

/// What urdfdom refuses (and so Pinocchio and ROS) and urdf-rs would read
/// another way, and xacro source (both parsers skip `<xacro:…>` elements in
/// silence), is an error naming the element and its line: a version other
/// than 1.0–1.2 (urdf-rs: 1.0 or 1.2), a revolute or prismatic joint
/// without `<limit>` (urdf-rs: `[0, 0]`, which reads as unlimited), a
/// `<limit>` without `effort` (urdf-rs: 0) or `velocity`, and in URDF 1.2
/// one without `lower` or `upper` (urdf-rs: ±∞). A negative effort or
/// velocity limit (Pinocchio refuses it) is one too.
#[test]
fn what_urdfdom_refuses_is_an_error_naming_joint_and_line() {
    let two_lines = |xml: String| xml.replacen("<joint name=\"j2\"", "\n\n<joint name=\"j2\"", 1);
    let no_effort = r#"<limit lower="-2" upper="2" velocity="2"/>"#;
    let no_velocity = r#"<limit lower="-2" upper="2" effort="10"/>"#;
    let unbounded = r#"<limit effort="10" velocity="2"/>"#;
    let without_last_limit = |mut xml: String| {
        let k = xml.rfind(LIMIT).expect("j2 has a limit");
        xml.replace_range(k..k + LIMIT.len(), "");
        xml
    };
    let version_1_2 = |xml: String| {
        xml.replacen(
            "<robot name=\"arm\"",
            "<robot name=\"arm\" version=\"1.2\"",
            1,
        )
    };
    let cases: Vec<(String, &str)> = vec![
        (
            arm("").replacen(LIMIT, "", 1),
            "joint `j1` (line 1): a revolute joint needs a `<limit>`",
        ),
        (
            two_lines(arm("")).replace(LIMIT, ""),
            "joint `j1` (line 1): a revolute joint needs a `<limit>`",
        ),
        (
            without_last_limit(two_lines(arm(""))),
            "joint `j2` (line 3): a revolute joint needs a `<limit>`",
        ),
        (
            arm(&side("prismatic", "", "0 0 0")),
            "joint `side` (line 1): a prismatic joint needs a `<limit>`",
        ),
        (
            arm("").replacen(LIMIT, no_effort, 1),
            "joint `j1` (line 1): its `<limit>` has no `effort`",
        ),
        (
            arm("").replacen(LIMIT, no_velocity, 1),
            "joint `j1` (line 1): its `<limit>` has no `velocity`",
        ),
        (
            arm(&side("continuous", no_effort, "0 0 0")),
            "joint `side` (line 1): its `<limit>` has no `effort`",
        ),
        (
            arm("").replacen(
                "<robot name=\"arm\">",
                "<robot name=\"arm\" xmlns:xacro=\"http://www.ros.org/wiki/xacro\">\n<xacro:include filename=\"hand.xacro\"/>",
                1,
            ),
            "`<xacro:include>` (line 2) is xacro, not URDF: expand the file first",
        ),
        (
            arm("").replacen(r#"effort="10""#, r#"effort="${effort}""#, 1),
            "`effort=\"${effort}\"` (line 1) is xacro, not URDF",
        ),
        (
            arm("").replacen(
                "<robot name=\"arm\"",
                "<robot name=\"arm\" version=\"2.0\"",
                1,
            ),
            "<robot> (line 1): URDF version `2.0` is not one that urdfdom reads",
        ),
        (
            arm("").replacen(r#"effort="10""#, r#"effort="-1""#, 1),
            "joint `j1`: the effort limit -1 is not a number ≥ 0",
        ),
        (
            arm("").replacen(r#"velocity="2""#, r#"velocity="-2""#, 1),
            "joint `j1`: the velocity limit -2 is not a number ≥ 0",
        ),
        (
            version_1_2(arm("").replacen(LIMIT, unbounded, 1)),
            "joint `j1` (line 1): its `<limit>` has no `lower`, which URDF 1.2 requires",
        ),
    ];
    for (xml, needle) in cases {
        let err = read(&xml, &[]).unwrap_err().to_string();
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }
    // Before 1.2 a <limit> without bounds is [0, 0], read as unlimited; in
    // 1.2 a continuous joint needs no bounds; a complete 1.2 file reads as 1.0.
    let reference = read(&arm(""), &[]).unwrap();
    let unlimited = read(&arm("").replace(LIMIT, unbounded), &[]).unwrap();
    assert!(unlimited.joints.iter().all(|j| j.limits.position.is_none()));
    assert_eq!(reference.joints[0].limits.position, Some([-2.0, 2.0]));
    read(
        &version_1_2(arm(&side("continuous", unbounded, "0 0 0"))),
        &[],
    )
    .unwrap();
    same_dynamics(&reference, &read(&version_1_2(arm("")), &[]).unwrap());
    // A long axis is a direction like any other (its squared norm overflows).
    let long = arm("").replacen("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 1e200\"/>", 1);
    assert_eq!(read(&long, &[]).unwrap(), reference);
    // A substitution left in a mesh path carries no dynamics: the file reads.
    let mesh = r#"<visual><geometry><mesh filename="$(find arm)/l1.stl"/></geometry></visual>"#;
    let with_mesh = arm("").replacen(
        "<link name=\"tip\"/>",
        &format!("<link name=\"tip\">{mesh}</link>"),
        1,
    );
    same_dynamics(&reference, &read(&with_mesh, &[]).unwrap());
}

/// A `<mimic>` naming a joint the file does not define (Alex's psyonic
/// hand writes `index_q1` for `Left_index_q1`) leaves the joint without a
/// value: an error where the chain needs one (off the chain, to lock it),
/// naming the fix; with a `lock` it is locked there like any joint; and a
/// chain that does not need it reads.
#[test]
fn a_mimic_of_an_undefined_joint_needs_a_lock() {
    let hand = |mimic: &str| {
        arm(&format!(
            "{}{}",
            joint("m", "revolute", "l2", "x", &format!("{LIMIT}{mimic}")),
            link("x", 3.0)
        ))
    };
    let broken = hand(r#"<mimic joint="nobody" multiplier="2"/>"#);
    let err = read(&broken, &[]).unwrap_err().to_string();
    assert!(
        err.contains("joint `m` mimics `nobody`, which the URDF does not define")
            && err.contains("--lock m=VALUE"),
        "{err}"
    );
    let locked = read(&broken, &[("m", 0.4)]).unwrap();
    same_dynamics(&locked, &read(&hand(""), &[("m", 0.4)]).unwrap());
    assert!(locked.reduction_lines()[0].contains("locked joint `m` at 0.4 (given)"));
    // The chain base → x runs through m: the mimic is on the chain.
    let err = urdf::read(&broken, &urdf::Options::new("base", "x"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("joint `m` on the chain mimics `nobody`"),
        "{err}"
    );
    // Hung from the base link, above the chain l1 → tip: no value needed.
    let above = broken.replacen(
        r#"<parent link="l2"/><child link="x"/>"#,
        r#"<parent link="base"/><child link="x"/>"#,
        1,
    );
    assert_ne!(above, broken);
    urdf::read(&above, &urdf::Options::new("l1", "tip")).unwrap();
}

#[test]
fn locks_that_cannot_be_honoured_are_errors() {
    let xml = arm(&side(
        "revolute",
        r#"<limit lower="-1" upper="1" effort="1" velocity="1"/>"#,
        "0 0 0",
    ));
    for (lock, needle) in [
        (
            ("nope", 0.0),
            "`lock` names the joint `nope`, which the URDF does not define",
        ),
        (("j1", 0.0), "cannot lock joint `j1`: it is on the chain"),
        (
            ("tool", 0.0),
            "cannot lock joint `tool`: it is a fixed joint",
        ),
        (("side", 1.5), "outside its limits [-1, 1]"),
        (("side", f64::NAN), "not a finite number"),
    ] {
        let err = read(&xml, &[lock]).unwrap_err();
        assert!(err.to_string().contains(needle), "`{err}` lacks `{needle}`");
        assert_eq!(err.joint(), Some(lock.0));
    }
    let err = read(&xml, &[("side", 0.1), ("side", 0.2)]).unwrap_err();
    assert!(err.to_string().contains("locked twice"), "{err}");
    let floating = arm(&side("floating", "", "0 0 0"));
    let err = read(&floating, &[]).unwrap_err();
    assert!(
        err.to_string()
            .contains("joint `side` off the chain is Floating"),
        "{err}"
    );
}

/// A side branch welded to the chain makes the robot longer where the
/// centre-of-mass plausibility check looks: a boom of five 0.6 m fixed
/// segments on the first link, its 50 kg at the end, puts that link's
/// merged centre of mass beyond twice the chain's own length and is read;
/// the same link's `<inertial>` 1000 times too far out (millimetres read
/// as metres) is still refused, naming the link.
#[test]
fn a_welded_branch_lengthens_the_chain_for_the_centre_of_mass_check() {
    let segment = |k: usize, parent: &str| {
        format!(
            r#"<joint name="boom{k}" type="fixed"><parent link="{parent}"/><child link="boom{k}"/><origin xyz="0.6 0 0"/></joint><link name="boom{k}"/>"#
        )
    };
    let mut boom = segment(1, "l1");
    for k in 2..=5 {
        boom += &segment(k, &format!("boom{}", k - 1));
    }
    let end = r#"<joint name="boom_end" type="fixed"><parent link="boom5"/><child link="boom_end"/><origin xyz="0 0 0"/></joint>"#;
    let read_boom = |end_link: &str| read(&arm(&format!("{boom}{end}{end_link}")), &[]);
    let spec = read_boom(&link("boom_end", 50.0)).unwrap();
    // Without the merged links' distances the chain alone is too short.
    let mut chain_only = spec.clone();
    chain_only.reductions.clear();
    let err = chain_only.validate().unwrap_err().to_string();
    assert!(err.contains("the centre of mass is"), "{err}");
    let typo = link("boom_end", 50.0).replace("xyz=\"0.05 0.01 0.02\"", "xyz=\"50 10 20\"");
    let err = read_boom(&typo).unwrap_err().to_string();
    assert!(
        err.contains("the centre of mass is") && err.contains("j1"),
        "{err}"
    );
}

//! What urdf-rs alone reads leniently or inexactly, and hostile input, is
//! handled on the document itself: an origin's `quat_xyzw` is its exact
//! rotation, a vector attribute is every token a number and exactly 3 (4),
//! XML that is not well-formed is an error at its line and column, a
//! document nested deeper than 256 levels is an error (not a stack
//! overflow), long chains of `<mimic>` joints and long lists of links read
//! in linear time, and a namespace-prefixed URDF element (which urdfdom
//! skips and urdf-rs would read) is an error naming it and its line.

use std::time::{Duration, Instant};

use nalgebra::{Matrix3, SVector};
use symdyn_model::{LockSource, NumericModel, Reduction, RobotModel, urdf};

const INERTIA: &str =
    r#"<mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/>"#;

/// base → j1 (revolute about z) → l1, URDF `version`, `origin` the joint's
/// `<origin>` attributes and `inertial` the l1 inertial `<origin>`'s.
fn one_joint(version: &str, origin: &str, inertial: &str) -> String {
    format!(
        r#"<robot name="q" version="{version}">
  <link name="base"/>
  <link name="l1"><inertial><origin {inertial}/>{INERTIA}</inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin {origin}/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
</robot>"#
    )
}

/// The rotation matrix of the unit quaternion `(x, y, z, w) / |q|`,
/// written out (Siciliano eq. 2.33).
fn quaternion(q: [f64; 4]) -> Matrix3<f64> {
    let n = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    let [x, y, z, w] = q.map(|v| v / n);
    Matrix3::new(
        1.0 - 2.0 * (y * y + z * z),
        2.0 * (x * y - z * w),
        2.0 * (x * z + y * w),
        2.0 * (x * y + z * w),
        1.0 - 2.0 * (x * x + z * z),
        2.0 * (y * z - x * w),
        2.0 * (x * z - y * w),
        2.0 * (y * z + x * w),
        1.0 - 2.0 * (x * x + y * y),
    )
}

fn rz(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

fn error(xml: &str) -> urdf::UrdfError {
    urdf::from_str(xml, "base", "l1").unwrap_err()
}

fn assert_error(xml: &str, needles: &[&str]) {
    let err = error(xml).to_string();
    for needle in needles {
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }
}

/// The audit's case: a pitch 0.2° short of 90° (sin p = 0.999996), which
/// urdf-rs's rpy conversion snaps to 90° (Pinocchio: R00 = 0.0038).
const NEAR_GIMBAL: [f64; 4] = [0.0, 0.705_763_303_921_341_3, 0.0, 0.708_447_710_729_615_1];

#[test]
fn a_quaternion_origin_is_its_exact_rotation() {
    let [x, y, z, w] = NEAR_GIMBAL;
    let q = format!("{x} {y} {z} {w}");
    let xml = one_joint(
        "1.1",
        &format!(r#"xyz="0 0 0" quat_xyzw="{q}""#),
        r#"xyz="0.3 0 0""#,
    );
    let spec = urdf::from_str(&xml, "base", "l1").unwrap();
    let model = NumericModel::<1>::new(&spec).unwrap();
    let r = quaternion(NEAR_GIMBAL);
    assert!((r[(0, 0)] - 0.0038).abs() < 1e-4, "{r}");
    for angle in [0.0, 0.7, -1.9] {
        let t = model.fkine(&SVector::<f64, 1>::new(angle));
        let got: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into();
        let err = (got - r * rz(angle)).abs().max();
        assert!(err < 1e-14, "rotation off by {err}");
    }

    // An inertial origin's quaternion rotates the inertia, `R I Rᵀ`, and a
    // quaternion need not be unit length.
    let scaled = NEAR_GIMBAL.map(|v| v * 3.0);
    let inertial = format!(
        r#"xyz="0.3 0 0" quat_xyzw="{} {} {} {}""#,
        scaled[0], scaled[1], scaled[2], scaled[3]
    );
    let xml = one_joint("1.2", r#"xyz="0 0 0.1""#, &inertial);
    let spec = urdf::from_str(&xml, "base", "l1").unwrap();
    let want =
        r * Matrix3::from_diagonal(&nalgebra::Vector3::new(0.01, 0.02, 0.03)) * r.transpose();
    let got = Matrix3::from_fn(|i, k| spec.joints[0].link.inertia[i][k]);
    assert!((got - want).abs().max() < 1e-15, "{got} vs {want}");
}

#[test]
fn a_quaternion_that_is_no_rotation_or_beside_rpy_is_an_error() {
    let cases = [
        (
            one_joint("1.1", r#"quat_xyzw="0 0 0 0""#, r#"xyz="0 0 0""#),
            vec!["joint `j1` (line 5)", "is not a rotation"],
        ),
        (
            one_joint("1.1", r#"quat_xyzw="0 0 nan 1""#, r#"xyz="0 0 0""#),
            vec!["joint `j1` (line 5)", "is not a rotation"],
        ),
        (
            one_joint(
                "1.1",
                r#"rpy="0 0 0" quat_xyzw="0 0 0 1""#,
                r#"xyz="0 0 0""#,
            ),
            vec!["joint `j1` (line 5)", "both `rpy` and `quat_xyzw`"],
        ),
        (
            one_joint("1.0", r#"xyz="0 0 0""#, r#"quat_xyzw="0 0 1 1""#),
            vec![
                "link `l1` (line 3)",
                "`quat_xyzw` is URDF 1.1",
                "version=\"1.1\"",
            ],
        ),
        (
            one_joint("1.1", r#"quat_xyzw="0 0 1""#, r#"xyz="0 0 0""#),
            vec![
                "joint `j1` (line 5)",
                "quat_xyzw=\"0 0 1\"",
                "is not 4 numbers",
            ],
        ),
    ];
    for (xml, needles) in cases {
        assert_error(&xml, &needles);
    }
    let err = error(&one_joint(
        "1.0",
        r#"xyz="0 0 0""#,
        r#"quat_xyzw="0 0 1 1""#,
    ));
    assert_eq!((err.link(), err.joint()), (Some("l1"), None));
}

#[test]
fn every_token_of_a_vector_is_a_number_and_the_count_is_exact() {
    let cases = [
        (
            one_joint("1.0", r#"xyz="0.1 junk 0 0.2""#, r#"xyz="0 0 0""#),
            vec![
                "joint `j1` (line 5)",
                "`<origin xyz=\"0.1 junk 0 0.2\">` is not 3 numbers: `junk` is not a number",
            ],
        ),
        (
            one_joint("1.0", r#"xyz="0 0 0.2 m""#, r#"xyz="0 0 0""#),
            vec!["joint `j1` (line 5)", "`m` is not a number"],
        ),
        (
            one_joint("1.0", r#"xyz="0x10 0 0 0.2""#, r#"xyz="0 0 0""#),
            vec!["joint `j1` (line 5)", "`0x10` is not a number"],
        ),
        (
            one_joint("1.0", r#"xyz="0 0 0 0.2""#, r#"xyz="0 0 0""#),
            vec!["joint `j1` (line 5)", "is not 3 numbers: it has 4"],
        ),
        (
            one_joint("1.0", r#"rpy="0 0""#, r#"xyz="0 0 0""#),
            vec![
                "joint `j1` (line 5)",
                "`<origin rpy=\"0 0\">` is not 3 numbers: it has 2",
            ],
        ),
        (
            one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0.3 0 0" rpy="0 0 0 rad""#),
            vec!["link `l1` (line 3)", "`rad` is not a number"],
        ),
        (
            one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#)
                .replace(r#"<axis xyz="0 0 1"/>"#, r#"<axis xyz="0 0 1e"/>"#),
            vec![
                "joint `j1` (line 6)",
                "`<axis xyz=\"0 0 1e\">`",
                "`1e` is not a number",
            ],
        ),
    ];
    for (xml, needles) in cases {
        assert_error(&xml, &needles);
    }
    let err = error(&one_joint(
        "1.0",
        r#"xyz="0.1 junk 0 0.2""#,
        r#"xyz="0 0 0""#,
    ));
    assert_eq!(err.joint(), Some("j1"));
    // Whitespace of any kind separates; exponents and signs are numbers.
    let fine = one_joint("1.0", "xyz=\" 1e-1\t+0 -2.5E-2 \"", r#"xyz="0 0 0""#);
    let spec = urdf::from_str(&fine, "base", "l1").unwrap();
    let symdyn_model::Geometry::Axis { origin, .. } = spec.joints[0].geometry else {
        unreachable!()
    };
    assert_eq!(origin.translation, [0.1, 0.0, -0.025]);
    // Appearance is not read, so not checked.
    let visual = one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#).replace(
        "</inertial>",
        r#"</inertial><visual><origin xyz="a b c"/><geometry><box size="1 1 1"/></geometry></visual>"#,
    );
    assert!(urdf::from_str(&visual, "base", "l1").is_ok());
}

#[test]
fn xml_that_is_not_well_formed_is_an_error_at_its_line() {
    let valid = one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#);
    assert!(urdf::from_str(&valid, "base", "l1").is_ok());
    // The audit's file: a `<` in an attribute value hid an unknown version,
    // a xacro macro and a missing `<limit>` from every check.
    let audit = r#"<robot name="m" version="7.0">
  <link name="base" note="a<b"/>
  <xacro:arm xmlns:xacro="http://www.ros.org/wiki/xacro" prefix="left"/>
  <link name="l1"><inertial><origin xyz="0.3 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
</robot>"#;
    assert_error(audit, &["not well-formed XML", "at 2:"]);
    let control = valid.replacen("name=\"q\"", "name=\"q\u{1}\"", 1);
    assert_error(&control, &["not well-formed XML", "at 1:"]);
    let unclosed = valid.replacen("<link name=\"base\"/>", "<link name=\"base\">", 1);
    assert_error(&unclosed, &["not well-formed XML", "at 7:1"]);
}

#[test]
fn a_document_nested_too_deep_is_an_error_not_a_crash() {
    let deep = |depth: usize| {
        one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#).replacen(
            "</robot>",
            &format!(
                "<gazebo>\n{}{}</gazebo></robot>",
                "<x>".repeat(depth),
                "</x>".repeat(depth)
            ),
            1,
        )
    };
    let start = Instant::now();
    assert_error(
        &deep(20_000),
        &["`<x>` (line 8) is nested more than 256 elements deep"],
    );
    assert!(
        start.elapsed() < Duration::from_secs(1),
        "{:?}",
        start.elapsed()
    );
    // Inside what is not read as much as anywhere.
    let visual = one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#).replacen(
        "</inertial>",
        &format!(
            "</inertial><visual>{}{}</visual>",
            "<x>".repeat(5_000),
            "</x>".repeat(5_000)
        ),
        1,
    );
    assert_error(&visual, &["(line 3) is nested more than 256"]);
    // At the limit (robot, gazebo, 254 levels) it reads, on a test thread's stack.
    assert!(urdf::from_str(&deep(254), "base", "l1").is_ok());
    assert_error(&deep(255), &["is nested more than 256"]);
}

#[test]
fn a_long_chain_of_mimic_joints_is_resolved_in_linear_time() {
    // base → j1 → l1, and off it m0 (continuous) → m1 → … each mimicking
    // the one before: m_k = m_(k-1) + 1e-4, m0 locked at 0.1.
    let n = 5_000;
    let mut xml = String::from(
        r#"<robot name="m"><link name="base"/><link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link><joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>"#,
    );
    // Listed last to first, so resolving the first joint walks the whole chain.
    for k in (0..n).rev() {
        let (parent, mimic) = if k == 0 {
            ("l1".to_string(), String::new())
        } else {
            (
                format!("s{}", k - 1),
                format!(
                    r#"<mimic joint="m{}" multiplier="1" offset="1e-4"/>"#,
                    k - 1
                ),
            )
        };
        xml += &format!(
            r#"<joint name="m{k}" type="continuous"><parent link="{parent}"/><child link="s{k}"/><origin xyz="0 0 0.01"/><axis xyz="0 0 1"/>{mimic}</joint><link name="s{k}"/>"#
        );
    }
    xml += "</robot>";
    let mut options = urdf::Options::new("base", "l1");
    options.locks.push(("m0".into(), 0.1));
    // On a quarter of a test thread's stack: a recursive walk of the chain
    // would overflow it.
    let start = Instant::now();
    let spec = std::thread::scope(|s| {
        std::thread::Builder::new()
            .stack_size(512 << 10)
            .spawn_scoped(s, || urdf::read(&xml, &options))
            .unwrap()
            .join()
            .unwrap()
    })
    .unwrap();
    let took = start.elapsed();
    assert!(took < Duration::from_secs(10), "took {took:?}");
    let locked: Vec<(&str, f64, LockSource)> = spec
        .reductions
        .iter()
        .filter_map(|r| match r {
            Reduction::Locked {
                joint,
                value,
                source,
            } => Some((joint.as_str(), *value, *source)),
            _ => None,
        })
        .collect();
    assert_eq!(locked.len(), n);
    for (joint, value, source) in locked {
        let k: usize = joint[1..].parse().unwrap();
        let want = 0.1 + 1e-4 * k as f64;
        assert!((value - want).abs() < 1e-12, "{joint}: {value} vs {want}");
        let expected = if k == 0 {
            LockSource::User
        } else {
            LockSource::Mimic
        };
        assert_eq!(source, expected, "{joint}");
    }

    // A cycle of mimics is still an error, naming a joint in it.
    let cycle = xml.replacen(
        r#"<joint name="m0" type="continuous"><parent link="l1"/><child link="s0"/><origin xyz="0 0 0.01"/><axis xyz="0 0 1"/>"#,
        &format!(
            r#"<joint name="m0" type="continuous"><parent link="l1"/><child link="s0"/><origin xyz="0 0 0.01"/><axis xyz="0 0 1"/><mimic joint="m{}"/>"#,
            n - 1
        ),
        1,
    );
    let err = urdf::from_str(&cycle, "base", "l1").unwrap_err();
    assert!(err.to_string().contains("form a cycle"), "{err}");
    assert!(err.joint().is_some_and(|j| j.starts_with('m')), "{err:?}");
}

#[test]
fn many_links_read_in_linear_time() {
    // 10 000 fixed links in one chain below the tip: each check that
    // reported a line computed it for every element (quadratic), and the
    // cycle check walked from every link to the root.
    let n = 10_000;
    let mut xml = one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#).replace("</robot>", "");
    let mut parent = "l1".to_string();
    for k in 0..n {
        xml += &format!(
            r#"<joint name="f{k}" type="fixed"><parent link="{parent}"/><child link="f{k}"/><origin xyz="0 0 0.001"/></joint><link name="f{k}"/>"#
        );
        parent = format!("f{k}");
    }
    xml += "</robot>";
    let start = Instant::now();
    let (roots, leaves) = urdf::ends(&xml).unwrap();
    assert_eq!(
        (roots, leaves),
        (vec!["base".to_string()], vec![parent.clone()])
    );
    let spec = urdf::from_str(&xml, "base", &parent).unwrap();
    assert!((spec.tool.translation[2] - 0.001 * n as f64).abs() < 1e-9);
    let took = start.elapsed();
    // urdf-rs itself takes about a second per read on a debug build.
    assert!(took < Duration::from_secs(20), "took {took:?}");
}

#[test]
fn a_namespace_prefixed_urdf_element_is_an_error_naming_it() {
    let valid = one_joint("1.0", r#"xyz="0 0 0""#, r#"xyz="0 0 0""#);
    let with_ns = |xml: &str| {
        xml.replacen(
            "<robot name=\"q\"",
            "<robot name=\"q\" xmlns:u=\"http://example.com/u\"",
            1,
        )
    };
    let extra_joint = r#"<link name="l2"/>
<u:joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><axis xyz="1 0 0"/></u:joint>
</robot>"#;
    let cases = [
        (
            with_ns(&valid.replacen("</robot>", extra_joint, 1)),
            vec![
                "`<u:joint>` (line 8) has a namespace prefix",
                "urdfdom skips it",
            ],
        ),
        (
            with_ns(&valid.replacen("</robot>", "<u:link name=\"x\"/></robot>", 1)),
            vec!["`<u:link>` (line 7)"],
        ),
        (
            with_ns(&valid.replacen(
                "<origin xyz=\"0 0 0\"/>\n",
                "<u:origin xyz=\"0 0 1\"/>\n",
                1,
            )),
            vec!["`<u:origin>` (line 5)"],
        ),
        (
            with_ns(&valid.replacen("<axis xyz=", "<axis u:xyz=", 1)),
            vec!["the attribute `u:xyz` of `<axis>` (line 6)"],
        ),
        (
            with_ns(&valid)
                .replacen("<robot ", "<u:robot ", 1)
                .replacen("</robot>", "</u:robot>", 1),
            vec!["the root element `<u:robot>` (line 1)"],
        ),
        (
            valid
                .replacen("<robot ", "<model ", 1)
                .replacen("</robot>", "</model>", 1),
            vec!["the root element is `<model>` (line 1), not `<robot>`"],
        ),
    ];
    for (xml, needles) in cases {
        assert_error(&xml, &needles);
    }

    // Extensions inside `<gazebo>`, a default namespace, a prefixed element
    // URDF does not define inside a joint, and a top-level one other than a
    // link or joint (Drake's) are left alone.
    let fine = [
        with_ns(&valid.replacen(
            "</robot>",
            "<gazebo reference=\"l1\"><u:plugin><u:joint name=\"x\"/></u:plugin></gazebo></robot>",
            1,
        )),
        valid.replacen(
            "<robot name=\"q\"",
            "<robot name=\"q\" xmlns=\"http://www.ros.org\"",
            1,
        ),
        with_ns(&valid.replacen("<axis ", "<u:rotor_inertia value=\"0.1\"/><axis ", 1)),
        with_ns(&valid.replacen(
            "</robot>",
            "<u:collision_filter_group name=\"g\"><u:member link=\"l1\"/></u:collision_filter_group></robot>",
            1,
        )),
    ];
    let reference = urdf::from_str(&valid, "base", "l1").unwrap();
    for xml in fine {
        let spec = urdf::from_str(&xml, "base", "l1").unwrap_or_else(|e| panic!("{e}\n{xml}"));
        assert_eq!(spec.joints, reference.joints);
    }
}

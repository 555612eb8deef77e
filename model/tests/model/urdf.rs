//! URDF reading: a URDF written from a DH table describes the same robot
//! (with a link split in two across a fixed joint, which must merge back
//! exactly), and every reader error is an `Err` naming what is wrong.

use crate::common;

use common::{max_abs, random_vector, rng};
use nalgebra::{Matrix3, Matrix4, Rotation3, Vector3};
use std::fmt::Write;
use symdyn_model::{Geometry, JointKind, NumericModel, RobotModel, Spec, urdf};

fn rpy(r: &Matrix3<f64>) -> [f64; 3] {
    let (roll, pitch, yaw) = Rotation3::from_matrix_unchecked(*r).euler_angles();
    [roll, pitch, yaw]
}

fn origin(t: &Matrix4<f64>) -> String {
    let r: Matrix3<f64> = t.fixed_view::<3, 3>(0, 0).into();
    let [a, b, c] = rpy(&r);
    format!(
        "<origin xyz=\"{} {} {}\" rpy=\"{a} {b} {c}\"/>",
        t[(0, 3)],
        t[(1, 3)],
        t[(2, 3)]
    )
}

fn inertial(mass: f64, com: Vector3<f64>, r: &Matrix3<f64>, i: &Matrix3<f64>) -> String {
    // Inertial frame rotated by r, so the tensor in it is rᵀ I r.
    let local = r.transpose() * i * r;
    let [a, b, c] = rpy(r);
    format!(
        "<inertial><origin xyz=\"{} {} {}\" rpy=\"{a} {b} {c}\"/><mass value=\"{mass}\"/>\
         <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/></inertial>",
        com.x,
        com.y,
        com.z,
        local[(0, 0)],
        local[(0, 1)],
        local[(0, 2)],
        local[(1, 1)],
        local[(1, 2)],
        local[(2, 2)]
    )
}

fn rz(theta: f64) -> Matrix4<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), theta).to_homogeneous()
}

fn translation(x: f64, y: f64, z: f64) -> Matrix4<f64> {
    Matrix4::new_translation(&Vector3::new(x, y, z))
}

/// A standard-DH spec written as URDF: link frame `L_i` is the frame right
/// after the joint motion; the rest of the DH row goes into the next origin.
/// Link `split` is written as two half-mass bodies joined by a fixed joint;
/// when it is the last link, the tip hangs off the first half (the second
/// is a side branch) or, with `tip_on_second_half`, off the second.
fn dh_to_urdf(spec: &Spec, split: usize, tip_on_second_half: bool) -> String {
    let mut xml = String::from("<robot name=\"from_dh\"><link name=\"base\"/>");
    let homogeneous = |t: &symdyn_model::Transform| {
        let mut m = Matrix4::identity();
        for r in 0..3 {
            for c in 0..3 {
                m[(r, c)] = t.rotation[r][c];
            }
            m[(r, 3)] = t.translation[r];
        }
        m
    };
    let base = homogeneous(&spec.base);
    let mut before = base;
    let mut parent = "base".to_string();
    for (i, joint) in spec.joints.iter().enumerate() {
        let Geometry::Dh { theta, d, a, alpha } = joint.geometry else {
            unreachable!()
        };
        let (theta, alpha) = (theta.value(), alpha.value());
        let (to_joint, kind) = match joint.kind {
            JointKind::Revolute => (before * rz(theta), "revolute"),
            JointKind::Prismatic => (before * rz(theta) * translation(0.0, 0.0, d), "prismatic"),
        };
        // L_i → DH frame i.
        let dz = if joint.kind == JointKind::Revolute {
            d
        } else {
            0.0
        };
        let rest = translation(a, 0.0, dz)
            * Rotation3::from_axis_angle(&Vector3::x_axis(), alpha).to_homogeneous();
        let r_rest: Matrix3<f64> = rest.fixed_view::<3, 3>(0, 0).into();
        let link = &joint.link;
        let i_c = Matrix3::from_fn(|r, c| link.inertia[r][c]);
        let com = |c: Vector3<f64>| (rest * c.push(1.0)).xyz();
        let name = format!("l{i}");
        let _ = write!(
            xml,
            "<joint name=\"j{i}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{name}\"/>{}<axis xyz=\"0 0 1\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"10\" velocity=\"2\"/></joint>",
            origin(&to_joint)
        );
        let c = Vector3::from(link.com);
        if i == split {
            // Two halves along the DH x axis; together the original solid box.
            let half = link.mass / 2.0;
            let dx = Vector3::new(link.inertia_box_x(), 0.0, 0.0);
            let i_half = Matrix3::from_diagonal(&Vector3::new(
                i_c[(0, 0)] / 2.0,
                (i_c[(1, 1)] - link.mass * dx.x * dx.x) / 2.0,
                (i_c[(2, 2)] - link.mass * dx.x * dx.x) / 2.0,
            ));
            let _ = write!(
                xml,
                "<link name=\"{name}\">{}</link>",
                inertial(
                    half,
                    com(c - dx),
                    &r_rest,
                    &(r_rest * i_half * r_rest.transpose())
                )
            );
            let _ = write!(
                xml,
                "<joint name=\"fix{i}\" type=\"fixed\"><parent link=\"{name}\"/><child link=\"{name}b\"/>{}</joint>\
                 <link name=\"{name}b\">{}</link>",
                origin(&translation(0.0, 0.0, 0.01)),
                inertial(
                    half,
                    com(c + dx) - Vector3::new(0.0, 0.0, 0.01),
                    &r_rest,
                    &(r_rest * i_half * r_rest.transpose())
                )
            );
        } else {
            let _ = write!(
                xml,
                "<link name=\"{name}\">{}</link>",
                inertial(
                    link.mass,
                    com(c),
                    &r_rest,
                    &(r_rest * i_c * r_rest.transpose())
                )
            );
        }
        before = rest;
        parent = name.clone();
        if i == split && tip_on_second_half {
            parent = format!("{name}b");
            before = translation(0.0, 0.0, -0.01) * rest;
        }
    }
    let _ = write!(
        xml,
        "<joint name=\"tool\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"tip\"/>{}</joint><link name=\"tip\"/></robot>",
        origin(&(before * homogeneous(&spec.tool)))
    );
    xml
}

trait BoxHalf {
    fn inertia_box_x(&self) -> f64;
}

impl BoxHalf for symdyn_model::Link {
    /// A quarter of the box's length along x, recovered from Iyy − Izz + …:
    /// for a solid box `Iyy = m(x² + z²)/12`, `Ixx = m(y² + z²)/12`; for a
    /// box with y = z (the study's first and last links), `x² = 12 Iyy/m − z²`
    /// with `z² = 6 Ixx/m`. Zero for a box long in y (the prismatic link),
    /// whose halves then share the centre of mass.
    fn inertia_box_x(&self) -> f64 {
        let z2 = 6.0 * self.inertia[0][0] / self.mass;
        let x2 = 12.0 * self.inertia[1][1] / self.mass - z2;
        x2.max(0.0).sqrt() / 4.0
    }
}

#[test]
fn urdf_and_dh_descriptions_agree() {
    for on_chain in [false, true] {
        agree(dh_to_urdf(&Spec::study_rpr(), 2, on_chain));
    }
}

#[test]
fn urdf_and_dh_descriptions_of_a_six_dof_arm_agree() {
    // URDF has no armature: compare the rigid bodies.
    let mut dh = common::puma_like();
    for joint in &mut dh.joints {
        joint.drive = symdyn_model::Drive::default();
    }
    let from_urdf = urdf::from_str(&dh_to_urdf(&dh, usize::MAX, false), "base", "tip").unwrap();
    let (a, b) = (
        NumericModel::<6>::new(&dh).unwrap(),
        NumericModel::<6>::new(&from_urdf).unwrap(),
    );
    let mut rng = rng(9);
    for _ in 0..10 {
        let q = random_vector::<6>(&mut rng, 1.5);
        let qd = random_vector::<6>(&mut rng, 2.0);
        assert!(max_abs(&(a.fkine(&q) - b.fkine(&q))) < 1e-12);
        assert!(max_abs(&(a.mass_matrix(&q) - b.mass_matrix(&q))) < 1e-11);
        assert!(max_abs(&(a.coriolis(&q, &qd) - b.coriolis(&q, &qd))) < 1e-10);
        assert!(max_abs(&(a.gravity(&q) - b.gravity(&q))) < 1e-10);
    }
}

fn agree(xml: String) {
    let dh = Spec::study_rpr();
    let from_urdf = urdf::from_str(&xml, "base", "tip").unwrap_or_else(|e| panic!("{e}\n{xml}"));
    assert_eq!(from_urdf.dof(), 3);
    assert_eq!(from_urdf.joints[1].limits.position, Some([-3.0, 3.0]));
    let (a, b) = (
        NumericModel::<3>::new(&dh).unwrap(),
        NumericModel::<3>::new(&from_urdf).unwrap(),
    );
    let mut rng = rng(7);
    for _ in 0..10 {
        let q = random_vector::<3>(&mut rng, 1.5);
        let qd = random_vector::<3>(&mut rng, 2.0);
        let qdd = random_vector::<3>(&mut rng, 2.0);
        assert!(max_abs(&(a.fkine(&q) - b.fkine(&q))) < 1e-12);
        assert!(max_abs(&(a.jacobian(&q) - b.jacobian(&q))) < 1e-12);
        assert!(max_abs(&(a.mass_matrix(&q) - b.mass_matrix(&q))) < 1e-12);
        assert!(
            max_abs(&(a.inverse_dynamics(&q, &qd, &qdd) - b.inverse_dynamics(&q, &qd, &qdd)))
                < 1e-10
        );
        assert!((a.potential_energy(&q) - b.potential_energy(&q)).abs() < 1e-10);
    }
}

#[test]
fn reader_errors() {
    let xml = dh_to_urdf(&Spec::study_rpr(), 1, false);
    let err = urdf::from_str(&xml, "base", "nowhere").unwrap_err();
    assert_eq!(err.link(), Some("nowhere"));
    assert!(err.to_string().contains("no link `nowhere`"), "{err}");
    let err = urdf::from_str(&xml, "l1", "l0").unwrap_err();
    assert_eq!(err.link(), Some("l0"));
    assert!(
        err.to_string().contains("not a descendant of `l1`"),
        "{err}"
    );
    let err = urdf::from_str(&xml, "l1b", "l1b").unwrap_err();
    assert!(err.to_string().contains("no movable joint"), "{err}");
    let err = urdf::from_str("<robot", "a", "b").unwrap_err();
    assert!(err.to_string().contains("cannot parse the URDF"), "{err}");
    let floating = xml.replacen("type=\"revolute\"", "type=\"floating\"", 1);
    let err = urdf::from_str(&floating, "base", "tip").unwrap_err();
    assert!(err.to_string().contains("joint `j0` is Floating"), "{err}");
    let no_axis = xml.replacen("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>", 1);
    let err = urdf::from_str(&no_axis, "base", "tip").unwrap_err();
    assert!(err.to_string().contains("no direction"), "{err}");
    let infinite = xml.replacen("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 inf 1\"/>", 1);
    let err = urdf::from_str(&infinite, "base", "tip").unwrap_err();
    assert!(err.to_string().contains("is not a finite vector"), "{err}");

    assert!(urdf::from_str(&xml, "base", "tip").is_ok());
    // A fault in a merged link is placed on the URDF joint and links.
    let half = xml.replacen("<mass value=\"1.08\"/>", "<mass value=\"NaN\"/>", 1);
    let err = urdf::from_str(&half, "base", "tip").unwrap_err();
    assert_eq!((err.joint(), err.link()), (Some("j1"), Some("l1")));
    assert!(
        err.to_string().contains("link 2 `mass`")
            && err
                .to_string()
                .contains("the URDF link `l1` with `l1b` merged into it"),
        "{err}"
    );
    let massless = xml.replacen("<mass value=\"3.5186\"/>", "<mass value=\"0\"/>", 1);
    let err = urdf::from_str(&massless, "base", "tip").unwrap_err();
    assert!(err.to_string().contains("link 1 `mass`: is 0"), "{err}");
}

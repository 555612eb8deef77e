use super::*;
use crate::spec::{Angle, Drive, Joint, JointKind, Limits, Link};

fn rpr() -> Spec {
    Spec::study_rpr()
}

fn expect(spec: &Spec, location: Location, field: Field, needle: &str) {
    let errors = spec.validation_errors();
    let hit = errors
        .iter()
        .find(|e| e.location() == location && e.field() == field)
        .unwrap_or_else(|| panic!("no {field:?} error at {location:?} in {errors:?}"));
    let text = hit.to_string();
    assert!(text.contains(needle), "`{text}` lacks `{needle}`");
}

#[test]
fn study_arm_is_valid() {
    assert_eq!(rpr().validate(), Ok(()));
}

#[test]
fn empty_name_and_dof_out_of_range() {
    let mut spec = rpr();
    spec.name = " ".into();
    spec.joints.clear();
    expect(
        &spec,
        Location::Robot,
        Field::Name,
        "robot `name`: the robot name is empty",
    );
    expect(
        &spec,
        Location::Robot,
        Field::Dof,
        "1 to 12 joints, this one has 0",
    );
    let mut spec = rpr();
    let joint = spec.joints[0].clone();
    spec.joints = vec![joint; 13];
    expect(&spec, Location::Robot, Field::Dof, "this one has 13");
}

#[test]
fn non_finite_gravity_base_tool() {
    let mut spec = rpr();
    spec.gravity[2] = f64::NAN;
    spec.base.translation[1] = f64::INFINITY;
    spec.tool.rotation[0][0] = f64::NAN;
    expect(&spec, Location::Robot, Field::Gravity, "entry 3 is NaN");
    expect(
        &spec,
        Location::Base,
        Field::Translation,
        "translation entry 2 is inf",
    );
    expect(
        &spec,
        Location::Tool,
        Field::Rotation,
        "rotation entry 1 is NaN",
    );
}

#[test]
fn improper_rotation() {
    let mut spec = rpr();
    spec.base.rotation[2][2] = -1.0;
    expect(
        &spec,
        Location::Base,
        Field::Rotation,
        "not a rotation matrix",
    );
    let mut spec = rpr();
    spec.tool.rotation[0][1] = 0.5;
    expect(
        &spec,
        Location::Tool,
        Field::Rotation,
        "not a rotation matrix",
    );
}

#[test]
fn joint_names_doubled_or_empty() {
    let mut spec = rpr();
    spec.joints[0].name = Some("shoulder".into());
    spec.joints[2].name = Some("shoulder".into());
    spec.joints[1].name = Some("".into());
    expect(
        &spec,
        Location::Joint(2),
        Field::Name,
        "`shoulder` is doubled: joint 1",
    );
    expect(
        &spec,
        Location::Joint(1),
        Field::Name,
        "joint 2 `name`: the joint name is empty",
    );
}

#[test]
fn an_explicit_name_doubling_a_default_one() {
    let mut spec = rpr();
    for joint in &mut spec.joints {
        joint.name = None;
    }
    spec.joints[1].name = Some("q1".into());
    expect(
        &spec,
        Location::Joint(1),
        Field::Name,
        "`q1` is doubled: joint 1 (the default name of joint 1, which has no `name`)",
    );
}

#[test]
fn non_finite_dh_parameters() {
    for (field, geometry) in [
        (Field::Theta, (f64::NAN, 0.0, 0.0, 0.0)),
        (Field::D, (0.0, f64::INFINITY, 0.0, 0.0)),
        (Field::A, (0.0, 0.0, f64::NAN, 0.0)),
        (Field::Alpha, (0.0, 0.0, 0.0, f64::NEG_INFINITY)),
    ] {
        let mut spec = rpr();
        let (theta, d, a, alpha) = geometry;
        spec.joints[1].geometry = Geometry::Dh {
            theta: Angle::radians(theta),
            d,
            a,
            alpha: Angle::radians(alpha),
        };
        expect(&spec, Location::Joint(1), field, "is not a finite number");
    }
}

#[test]
fn urdf_axis_and_origin() {
    let mut spec = rpr();
    spec.joints[0].geometry = Geometry::Axis {
        origin: Transform::IDENTITY,
        axis: [0.0, 0.0, 2.0],
    };
    expect(
        &spec,
        Location::Joint(0),
        Field::Axis,
        "unit vector, its norm is 2",
    );
    spec.joints[0].geometry = Geometry::Axis {
        origin: Transform::translation([f64::NAN, 0.0, 0.0]),
        axis: [0.0, f64::NAN, 1.0],
    };
    expect(&spec, Location::Joint(0), Field::Axis, "entry 2 is NaN");
    expect(
        &spec,
        Location::Joint(0),
        Field::Origin,
        "translation entry 1 is NaN",
    );
}

#[test]
fn limits() {
    let mut spec = rpr();
    spec.joints[0].limits = Limits {
        position: Some([1.0, -1.0]),
        velocity: Some(0.0),
        effort: Some(f64::NAN),
    };
    spec.joints[1].limits.position = Some([f64::NAN, 1.0]);
    expect(
        &spec,
        Location::Joint(0),
        Field::PositionLimit,
        "lower limit 1 is not below",
    );
    expect(
        &spec,
        Location::Joint(0),
        Field::VelocityLimit,
        "positive finite number, found 0",
    );
    expect(&spec, Location::Joint(0), Field::EffortLimit, "found NaN");
    expect(
        &spec,
        Location::Joint(1),
        Field::PositionLimit,
        "entry 1 is NaN",
    );
}

#[test]
fn drive() {
    let mut spec = rpr();
    spec.joints[2].drive = Drive {
        armature: -1.0,
        viscous: f64::NAN,
        coulomb: [-0.1, 0.2],
    };
    expect(&spec, Location::Joint(2), Field::Armature, "≥ 0, found -1");
    expect(&spec, Location::Joint(2), Field::Viscous, "found NaN");
    expect(&spec, Location::Joint(2), Field::Coulomb, "τc+ ≥ 0 ≥ τc-");
    spec.joints[2].drive.coulomb = [f64::INFINITY, 0.0];
    expect(&spec, Location::Joint(2), Field::Coulomb, "entry 1 is inf");
}

#[test]
fn mass() {
    let mut spec = rpr();
    spec.joints[0].link.mass = 0.0;
    spec.joints[1].link.mass = -2.0;
    expect(
        &spec,
        Location::Joint(0),
        Field::Mass,
        "link 1 `mass`: is 0",
    );
    expect(
        &spec,
        Location::Joint(1),
        Field::Mass,
        "finite number > 0, found -2",
    );
    spec.allow_nonphysical = true;
    assert_eq!(
        spec.validation_errors().len(),
        1,
        "only the negative mass remains"
    );
}

#[test]
fn com() {
    let mut spec = rpr();
    spec.joints[0].link.com = [0.0, 0.0, 6.4];
    spec.joints[1].link.com = [0.0, f64::NAN, 0.0];
    expect(
        &spec,
        Location::Joint(0),
        Field::Com,
        "6.400 m from the link frame",
    );
    expect(&spec, Location::Joint(1), Field::Com, "entry 2 is NaN");
    spec.joints[1].link.com = [0.0; 3];
    spec.allow_nonphysical = true;
    assert_eq!(spec.validate(), Ok(()));
}

#[test]
fn inertia() {
    let mut spec = rpr();
    spec.joints[0].link.inertia[0][1] = 0.01;
    expect(
        &spec,
        Location::Joint(0),
        Field::Inertia,
        "is not symmetric",
    );
    spec.joints[0].link.inertia[0][1] = f64::NAN;
    expect(&spec, Location::Joint(0), Field::Inertia, "entry 2 is NaN");
    // The Robotics Toolbox's Puma 560 link 1: zero mass, only Izz.
    spec.joints[0].link = Link::new(0.0, [0.0; 3], [0.0, 0.35, 0.0, 0.0, 0.0, 0.0]);
    expect(
        &spec,
        Location::Joint(0),
        Field::Inertia,
        "not positive definite",
    );
    // The Stanford arm's link 2-like inertia: 1 + 1 < 3.
    spec.joints[1].link = Link::new(1.0, [0.0; 3], [1.0, 1.0, 3.0, 0.0, 0.0, 0.0]);
    expect(
        &spec,
        Location::Joint(1),
        Field::Inertia,
        "triangle inequality",
    );
    spec.allow_nonphysical = true;
    assert_eq!(spec.validate(), Ok(()));
}

#[test]
fn folded_products_that_overflow_are_errors() {
    let mut spec = rpr();
    spec.joints[0].geometry = Geometry::Dh {
        theta: Angle::ZERO,
        d: 0.0,
        a: 1e155,
        alpha: Angle::ZERO,
    };
    spec.allow_nonphysical = true;
    expect(
        &spec,
        Location::Joint(0),
        Field::A,
        "a² of link 1 overflows f64",
    );
    let mut spec = rpr();
    spec.joints[2].link.mass = 1e305;
    spec.joints[2].link.inertia = [[1e300, 0.0, 0.0], [0.0, 1e300, 0.0], [0.0, 0.0, 1e300]];
    expect(
        &spec,
        Location::Joint(2),
        Field::A,
        "a·m·g of link 3 overflows f64",
    );
    // Each link is fine on its own; the chain's length squared is not.
    let mut spec = rpr();
    for joint in &mut spec.joints {
        joint.link.com = [0.0; 3];
        joint.link.mass = 1e-200;
        if let Geometry::Dh { a, .. } = &mut joint.geometry {
            *a = 4e152;
        }
    }
    spec.allow_nonphysical = true;
    expect(
        &spec,
        Location::Robot,
        Field::Scale,
        "(Σ lengths)² overflows f64",
    );
    assert_eq!(spec.validation_errors().len(), 1);
    // Tiny values underflow to exact zeros, which is not an overflow.
    let mut spec = rpr();
    spec.joints[0].link = Link::solid_box(1e-300, [1e-300, 0.0, 0.0], [1e-100, 1e-100, 1e-100]);
    spec.allow_nonphysical = true;
    assert_eq!(spec.validate(), Ok(()));
}

#[test]
fn shape_constructors_are_physical() {
    let m = 2.0;
    for link in [
        Link::solid_box(m, [0.0; 3], [0.3, 0.05, 0.05]),
        Link::cylinder(m, [0.0; 3], 0.05, 0.4, crate::spec::BodyAxis::X),
        Link::sphere(m, [0.0; 3], 0.1),
    ] {
        let mut spec = rpr();
        spec.joints[0].link = link;
        assert_eq!(spec.validate(), Ok(()), "{link:?}");
    }
    // ERRATA item 3: a cylinder along x has m r²/2 about x.
    let c = Link::cylinder(m, [0.0; 3], 0.1, 1.0, crate::spec::BodyAxis::X);
    assert!((c.inertia[0][0] - m * 0.01 / 2.0).abs() < 1e-15);
    assert!((c.inertia[1][1] - m * (0.03 + 1.0) / 12.0).abs() < 1e-15);
    assert_eq!(c.inertia[1][1], c.inertia[2][2]);
    let mut spec = rpr();
    spec.joints[0].link = Link::rod(m, [0.0; 3], 0.4, crate::spec::BodyAxis::Z);
    expect(
        &spec,
        Location::Joint(0),
        Field::Inertia,
        "not positive definite",
    );
    let _ = Joint::dh(
        JointKind::Revolute,
        Angle::ZERO,
        0.0,
        0.0,
        Angle::ZERO,
        Link::point_mass(1.0, [0.0; 3]),
    );
}

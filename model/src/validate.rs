//! Validation of a [`Spec`]: every number finite, physical inertial data,
//! ordered limits, a sane structure.
//!
//! Each error is a [`ValidationError`] value naming *where* (robot, base,
//! tool, or joint/link index) and *which field*, so front ends can point at
//! the offending attribute or line. Physical plausibility (positive mass,
//! positive-definite inertia obeying the triangle inequalities, a centre of
//! mass within reach) is waived by [`Spec::allow_nonphysical`]; finiteness and
//! structure never are.

use std::collections::HashMap;
use std::fmt;

use nalgebra::Matrix3;

use crate::spec::{Geometry, Joint, MAX_DOF, Spec, Transform};

/// Where in the spec an error is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// The robot as a whole (name, DOF, gravity).
    Robot,
    /// The base transform.
    Base,
    /// The tool transform.
    Tool,
    /// Joint `i` (0-based) or the link it moves.
    Joint(usize),
}

/// Which field of the spec an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// Robot or joint name.
    Name,
    /// Number of joints.
    Dof,
    /// Gravity vector.
    Gravity,
    /// Rotation of the base or tool transform.
    Rotation,
    /// Translation of the base or tool transform.
    Translation,
    /// DH `theta`.
    Theta,
    /// DH `d`.
    D,
    /// DH `a`.
    A,
    /// DH `alpha`.
    Alpha,
    /// URDF-style joint origin.
    Origin,
    /// URDF-style joint axis.
    Axis,
    /// Position limits.
    PositionLimit,
    /// Velocity limit.
    VelocityLimit,
    /// Effort limit.
    EffortLimit,
    /// Drive armature.
    Armature,
    /// Drive viscous friction.
    Viscous,
    /// Drive Coulomb friction.
    Coulomb,
    /// Link mass.
    Mass,
    /// Link centre of mass.
    Com,
    /// Link inertia.
    Inertia,
    /// The chain as a whole: products of its masses, lengths and gravity.
    Scale,
}

impl Field {
    /// The field's name as written in a TOML spec file.
    pub fn key(self) -> &'static str {
        match self {
            Field::Name => "name",
            Field::Dof => "joint",
            Field::Gravity => "gravity",
            Field::Rotation => "rotation",
            Field::Translation => "translation",
            Field::Theta => "theta",
            Field::D => "d",
            Field::A => "a",
            Field::Alpha => "alpha",
            Field::Origin => "origin",
            Field::Axis => "axis",
            Field::PositionLimit => "limits.position",
            Field::VelocityLimit => "limits.velocity",
            Field::EffortLimit => "limits.effort",
            Field::Armature => "drive.armature",
            Field::Viscous => "drive.viscous",
            Field::Coulomb => "drive.coulomb",
            Field::Mass => "mass",
            Field::Com => "com",
            Field::Inertia => "inertia",
            Field::Scale => "scale",
        }
    }
}

/// One validation failure.
#[derive(Clone, Debug, PartialEq)]
pub struct ValidationError {
    location: Location,
    field: Field,
    message: String,
}

impl ValidationError {
    fn new(location: Location, field: Field, message: impl Into<String>) -> Self {
        ValidationError {
            location,
            field,
            message: message.into(),
        }
    }

    /// Where the error is.
    pub fn location(&self) -> Location {
        self.location
    }

    /// The 0-based joint (= link) index, when the error is in a joint or link.
    pub fn joint(&self) -> Option<usize> {
        match self.location {
            Location::Joint(i) => Some(i),
            _ => None,
        }
    }

    /// The field at fault.
    pub fn field(&self) -> Field {
        self.field
    }

    /// What is wrong, without the location.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for ValidationError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let part = match self.field {
            Field::Mass | Field::Com | Field::Inertia => "link",
            _ => "joint",
        };
        match self.location {
            Location::Robot => write!(f, "robot `{}`", self.field.key())?,
            Location::Base => write!(f, "base `{}`", self.field.key())?,
            Location::Tool => write!(f, "tool `{}`", self.field.key())?,
            Location::Joint(i) => write!(f, "{part} {} `{}`", i + 1, self.field.key())?,
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for ValidationError {}

impl Spec {
    /// The first validation error, if any. See [`Spec::validation_errors`].
    pub fn validate(&self) -> Result<(), ValidationError> {
        match self.validation_errors().into_iter().next() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Every validation error, in spec order.
    pub fn validation_errors(&self) -> Vec<ValidationError> {
        let mut errors = Vec::new();
        let robot = |field, msg: String| ValidationError::new(Location::Robot, field, msg);
        if self.name.trim().is_empty() {
            errors.push(robot(Field::Name, "the robot name is empty".into()));
        }
        if self.joints.is_empty() || self.joints.len() > MAX_DOF {
            errors.push(robot(
                Field::Dof,
                format!(
                    "a chain has 1 to {MAX_DOF} joints, this one has {}",
                    self.joints.len()
                ),
            ));
        }
        if let Some(msg) = non_finite(&self.gravity) {
            errors.push(robot(Field::Gravity, msg));
        }
        check_transform(&self.base, Location::Base, Field::Rotation, &mut errors);
        check_transform(&self.tool, Location::Tool, Field::Rotation, &mut errors);
        let reach = reach(self);
        let mut names: HashMap<&str, usize> = HashMap::new();
        for (i, joint) in self.joints.iter().enumerate() {
            let at = Location::Joint(i);
            if let Some(name) = &joint.name {
                if name.trim().is_empty() {
                    errors.push(ValidationError::new(
                        at,
                        Field::Name,
                        "the joint name is empty",
                    ));
                } else if let Some(first) = names.insert(name, i) {
                    errors.push(ValidationError::new(
                        at,
                        Field::Name,
                        format!(
                            "joint variable `{name}` is doubled: joint {} has the same name",
                            first + 1
                        ),
                    ));
                }
            }
            check_geometry(joint, at, &mut errors);
            check_limits(joint, at, &mut errors);
            check_drive(joint, at, &mut errors);
            check_link(joint, at, reach, self.allow_nonphysical, &mut errors);
        }
        if errors.is_empty() {
            check_scale(self, &mut errors);
        }
        errors
    }
}

/// A bound on a plausible centre-of-mass distance: twice the chain's length
/// (Σ |a| + |d| + translations + prismatic travel), at least 1 m.
fn reach(spec: &Spec) -> f64 {
    let norm = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let mut length = norm(&spec.tool.translation);
    for joint in &spec.joints {
        length += match &joint.geometry {
            Geometry::Dh { d, a, .. } => d.abs() + a.abs(),
            Geometry::Axis { origin, .. } => norm(&origin.translation),
        };
        if let (crate::spec::JointKind::Prismatic, Some([lo, hi])) =
            (joint.kind, joint.limits.position)
        {
            length += lo.abs().max(hi.abs());
        }
    }
    (2.0 * length).max(1.0)
}

/// Headroom for the small integer factors and sums the derivation applies to
/// the products [`check_scale`] bounds (`2 m a d`, sums over links).
const HEADROOM: f64 = 1024.0;

/// Every constant the symbolic derivation folds is a product of at most one
/// mass or inertia, two lengths and gravity (`m a²`, `m g a`, `I + m d²`):
/// each such product, per link and for the whole chain, must stay finite
/// with [`HEADROOM`] to spare. Runs on a spec whose numbers are all finite.
fn check_scale(spec: &Spec, errors: &mut Vec<ValidationError>) {
    let finite = |x: f64| (x * HEADROOM).is_finite();
    let g = spec.gravity.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let norm = |v: &[f64; 3]| v.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let mut length = norm(&spec.base.translation) + norm(&spec.tool.translation);
    let mut mass = 0.0;
    let mut inertia: f64 = 0.0;
    for (i, joint) in spec.joints.iter().enumerate() {
        let m = joint.link.mass;
        let mut lengths: Vec<(Field, &str, f64)> = match &joint.geometry {
            Geometry::Dh { d, a, .. } => vec![(Field::A, "a", *a), (Field::D, "d", *d)],
            Geometry::Axis { origin, .. } => {
                vec![(Field::Origin, "origin", norm(&origin.translation))]
            }
        };
        lengths.push((Field::Com, "com", norm(&joint.link.com)));
        if let (crate::spec::JointKind::Prismatic, Some([lo, hi])) =
            (joint.kind, joint.limits.position)
        {
            lengths.push((Field::PositionLimit, "travel", lo.abs().max(hi.abs())));
        }
        for (field, name, x) in lengths {
            let x = x.abs();
            let products = [
                (format!("{name}²"), x * x),
                (format!("{name}·m"), x * m),
                (format!("{name}²·m"), x * x * m),
                (format!("{name}·m·g"), x * m * g),
            ];
            if let Some((what, _)) = products.iter().find(|(_, v)| !finite(*v)) {
                errors.push(ValidationError::new(
                    Location::Joint(i),
                    field,
                    format!(
                        "{what} of link {} overflows f64 ({name} = {x:e}, m = {m:e}, |g| = {g:e})",
                        i + 1
                    ),
                ));
                return;
            }
            length += x;
        }
        mass += m;
        inertia = inertia.max(
            joint
                .link
                .inertia
                .iter()
                .flatten()
                .map(|v| v.abs())
                .fold(0.0, f64::max),
        );
        inertia += joint.drive.armature;
    }
    let products = [
        ("(Σ lengths)²", length * length),
        ("Σ masses·(Σ lengths)²", mass * length * length),
        ("Σ masses·|g|·Σ lengths", mass * g * length),
        (
            "inertia + Σ masses·(Σ lengths)²",
            inertia + mass * length * length,
        ),
    ];
    if let Some((what, _)) = products.iter().find(|(_, v)| !finite(*v)) {
        errors.push(ValidationError::new(
            Location::Robot,
            Field::Scale,
            format!(
                "{what} overflows f64 (Σ lengths = {length:e} m, Σ masses = {mass:e} kg, |g| = {g:e}): rescale the units"
            ),
        ));
    }
}

fn non_finite(values: &[f64]) -> Option<String> {
    values
        .iter()
        .position(|v| !v.is_finite())
        .map(|k| format!("entry {} is {}, not a finite number", k + 1, values[k]))
}

fn check_transform(t: &Transform, at: Location, field: Field, errors: &mut Vec<ValidationError>) {
    let flat: Vec<f64> = t.rotation.iter().flatten().copied().collect();
    if let Some(msg) = non_finite(&flat) {
        errors.push(ValidationError::new(at, field, format!("rotation {msg}")));
    } else {
        let r = Matrix3::from_row_slice(&flat);
        let orthogonality = (r.transpose() * r - Matrix3::identity()).abs().max();
        if orthogonality > 1e-6 || r.determinant() < 0.0 {
            errors.push(ValidationError::new(
                at,
                field,
                format!(
                    "not a rotation matrix (|RᵀR − I| = {orthogonality:.3e}, det = {:.6})",
                    r.determinant()
                ),
            ));
        }
    }
    if let Some(msg) = non_finite(&t.translation) {
        let translation = if field == Field::Origin {
            Field::Origin
        } else {
            Field::Translation
        };
        errors.push(ValidationError::new(
            at,
            translation,
            format!("translation {msg}"),
        ));
    }
}

fn check_geometry(joint: &Joint, at: Location, errors: &mut Vec<ValidationError>) {
    match &joint.geometry {
        Geometry::Dh { theta, d, a, alpha } => {
            for (field, value) in [
                (Field::Theta, theta.value()),
                (Field::D, *d),
                (Field::A, *a),
                (Field::Alpha, alpha.value()),
            ] {
                if !value.is_finite() {
                    errors.push(ValidationError::new(
                        at,
                        field,
                        format!("{value} is not a finite number"),
                    ));
                }
            }
        }
        Geometry::Axis { origin, axis } => {
            check_transform(origin, at, Field::Origin, errors);
            if let Some(msg) = non_finite(axis) {
                errors.push(ValidationError::new(at, Field::Axis, msg));
            } else {
                let norm = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
                if (norm - 1.0).abs() > 1e-9 {
                    errors.push(ValidationError::new(
                        at,
                        Field::Axis,
                        format!("the joint axis must be a unit vector, its norm is {norm}"),
                    ));
                }
            }
        }
    }
}

fn check_limits(joint: &Joint, at: Location, errors: &mut Vec<ValidationError>) {
    let limits = &joint.limits;
    if let Some([lo, hi]) = limits.position {
        if let Some(msg) = non_finite(&[lo, hi]) {
            errors.push(ValidationError::new(at, Field::PositionLimit, msg));
        } else if lo >= hi {
            errors.push(ValidationError::new(
                at,
                Field::PositionLimit,
                format!("the lower limit {lo} is not below the upper limit {hi}"),
            ));
        }
    }
    for (field, value) in [
        (Field::VelocityLimit, limits.velocity),
        (Field::EffortLimit, limits.effort),
    ] {
        if let Some(v) = value
            && !(v.is_finite() && v > 0.0)
        {
            errors.push(ValidationError::new(
                at,
                field,
                format!("must be a positive finite number, found {v}"),
            ));
        }
    }
}

fn check_drive(joint: &Joint, at: Location, errors: &mut Vec<ValidationError>) {
    let drive = &joint.drive;
    for (field, value) in [
        (Field::Armature, drive.armature),
        (Field::Viscous, drive.viscous),
    ] {
        if !(value.is_finite() && value >= 0.0) {
            errors.push(ValidationError::new(
                at,
                field,
                format!("must be a finite number ≥ 0, found {value}"),
            ));
        }
    }
    let [positive, negative] = drive.coulomb;
    if let Some(msg) = non_finite(&drive.coulomb) {
        errors.push(ValidationError::new(at, Field::Coulomb, msg));
    } else if positive < 0.0 || negative > 0.0 {
        errors.push(ValidationError::new(
            at,
            Field::Coulomb,
            format!(
                "[τc+, τc-] must satisfy τc+ ≥ 0 ≥ τc- (friction opposes motion), found [{positive}, {negative}]"
            ),
        ));
    }
}

fn check_link(
    joint: &Joint,
    at: Location,
    reach: f64,
    allow_nonphysical: bool,
    errors: &mut Vec<ValidationError>,
) {
    let link = &joint.link;
    let err = |field, msg: String| ValidationError::new(at, field, msg);
    if !link.mass.is_finite() || link.mass < 0.0 {
        errors.push(err(
            Field::Mass,
            format!("must be a finite number > 0, found {}", link.mass),
        ));
    } else if link.mass == 0.0 && !allow_nonphysical {
        errors.push(err(
            Field::Mass,
            "is 0: a link needs a positive mass (set `allow_nonphysical` to reproduce published data as is)".into(),
        ));
    }
    if let Some(msg) = non_finite(&link.com) {
        errors.push(err(Field::Com, msg));
    } else {
        let distance = link.com.iter().map(|x| x * x).sum::<f64>().sqrt();
        if distance > reach && !allow_nonphysical {
            errors.push(err(
                Field::Com,
                format!(
                    "the centre of mass is {distance:.3} m from the link frame, more than twice the robot's length ({reach:.3} m); set `allow_nonphysical` to keep it"
                ),
            ));
        }
    }
    let flat: Vec<f64> = link.inertia.iter().flatten().copied().collect();
    if let Some(msg) = non_finite(&flat) {
        errors.push(err(Field::Inertia, msg));
        return;
    }
    let i = Matrix3::from_row_slice(&flat);
    let scale = i.abs().max().max(f64::MIN_POSITIVE);
    let asymmetry = (i - i.transpose()).abs().max();
    if asymmetry > 1e-9 * scale {
        errors.push(err(
            Field::Inertia,
            format!("is not symmetric (largest |I_jk − I_kj| = {asymmetry:.3e})"),
        ));
        return;
    }
    if allow_nonphysical {
        return;
    }
    let mut moments = i.symmetric_eigenvalues();
    moments.as_mut_slice().sort_by(f64::total_cmp);
    let [i1, i2, i3] = [moments[0], moments[1], moments[2]];
    if i1 <= 0.0 {
        errors.push(err(
            Field::Inertia,
            format!(
                "is not positive definite (principal moments {i1:.6e}, {i2:.6e}, {i3:.6e}); set `allow_nonphysical` to keep it"
            ),
        ));
    } else if i1 + i2 < i3 * (1.0 - 1e-9) {
        errors.push(err(
            Field::Inertia,
            format!(
                "violates the triangle inequality: principal moments {i1:.6e} + {i2:.6e} < {i3:.6e}; set `allow_nonphysical` to keep it"
            ),
        ));
    }
}

#[cfg(test)]
mod tests {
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
}

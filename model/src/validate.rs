//! Validation of a [`Spec`]: every number finite, physical inertial data,
//! ordered limits, a sane structure.
//!
//! Each error is a [`ValidationError`] value naming *where* (robot, base,
//! tool, or joint/link index) and *which field*, so front ends can point at
//! the offending attribute or line. Physical plausibility (positive mass,
//! positive-definite inertia obeying the triangle inequalities, a centre of
//! mass within reach) is waived by [`Spec::allow_nonphysical`]; finiteness and
//! structure never are. A massless link (mass and inertia 0, as a URDF's
//! virtual link between two joints) is physical while the joints moving it
//! still move inertia beyond it.

use std::collections::{BTreeMap, HashMap};

use nalgebra::Matrix3;

use crate::spec::{Geometry, Joint, MAX_DOF, Reduction, Spec, Transform};

mod error;

pub use error::{Field, Location, ValidationError};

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
        // Unnamed joints are `q1`, `q2`, … (`Spec::joint_name`), which an
        // explicit name elsewhere can double as well.
        let mut names: HashMap<String, usize> = HashMap::new();
        for (i, joint) in self.joints.iter().enumerate() {
            let at = Location::Joint(i);
            if joint.name.as_deref().is_some_and(|n| n.trim().is_empty()) {
                errors.push(ValidationError::new(
                    at,
                    Field::Name,
                    "the joint name is empty",
                ));
            } else if let Some(first) = names.insert(self.joint_name(i), i) {
                let default = |k: usize| {
                    if self.joints[k].name.is_none() {
                        format!(
                            " (the default name of joint {}, which has no `name`)",
                            k + 1
                        )
                    } else {
                        String::new()
                    }
                };
                errors.push(ValidationError::new(
                    at,
                    Field::Name,
                    format!(
                        "joint variable `{}`{} is doubled: joint {}{} has the same name",
                        self.joint_name(i),
                        default(i),
                        first + 1,
                        default(first)
                    ),
                ));
            }
            check_geometry(joint, at, &mut errors);
            check_limits(joint, at, &mut errors);
            check_drive(joint, at, &mut errors);
            let moved = &self.joints[i..];
            let moves_inertia = moved.iter().any(|j| j.link.mass > 0.0)
                || moved.iter().all(|j| j.drive.armature > 0.0);
            check_link(
                joint,
                at,
                reach,
                moves_inertia,
                self.allow_nonphysical,
                &mut errors,
            );
        }
        if errors.is_empty() {
            check_scale(self, &mut errors);
        }
        errors
    }
}

/// How a plausibility message says to keep the data (the spec key, the
/// derive's attribute and [`crate::urdf::Options`]'s field); a front end
/// with another spelling (the CLI's `--allow-nonphysical`) replaces it.
pub const KEEP_NONPHYSICAL: &str = "set `allow_nonphysical`";

/// A bound on a plausible centre-of-mass distance: twice the chain's length
/// (Σ |a| + |d| + translations + prismatic travel, and for each chain link
/// the farthest frame merged into it: a URDF's locked branches), at least 1 m.
fn reach(spec: &Spec) -> f64 {
    let norm = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    // Ordered, so that the sum rounds the same way every run.
    let mut merged: BTreeMap<&str, f64> = BTreeMap::new();
    for reduction in &spec.reductions {
        if let Reduction::Merged { into, distance, .. } = reduction {
            let farthest = merged.entry(into.as_str()).or_insert(0.0);
            *farthest = farthest.max(*distance);
        }
    }
    let mut length = norm(&spec.tool.translation) + merged.values().sum::<f64>();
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

/// A link's mass, centre and inertia. A massless link (mass and inertia
/// exactly 0: a frame between two joints, as a URDF's virtual links) is
/// physical while the joints it hangs from still move inertia: a link with
/// mass beyond it, or armature on every joint from it to the tip
/// (`moves_inertia`); otherwise `B(q)` is singular at every `q`.
fn check_link(
    joint: &Joint,
    at: Location,
    reach: f64,
    moves_inertia: bool,
    allow_nonphysical: bool,
    errors: &mut Vec<ValidationError>,
) {
    let link = &joint.link;
    let err = |field, msg: String| ValidationError::new(at, field, msg);
    let massless = link.mass == 0.0 && link.inertia.iter().flatten().all(|x| *x == 0.0);
    if !link.mass.is_finite() || link.mass < 0.0 {
        errors.push(err(
            Field::Mass,
            format!("must be a finite number > 0, found {}", link.mass),
        ));
    } else if link.mass == 0.0 && !allow_nonphysical {
        if !massless {
            errors.push(err(
                Field::Mass,
                format!("is 0 with a nonzero inertia: a link with rotational inertia has mass ({KEEP_NONPHYSICAL} to reproduce published data as is)"),
            ));
        } else if !moves_inertia {
            errors.push(err(
                Field::Mass,
                format!("is 0, and so is every link beyond it, so this joint moves no mass: B(q) is singular at every q (end the chain at a link with mass, give the drives armature, or {KEEP_NONPHYSICAL})"),
            ));
        }
    }
    if let Some(msg) = non_finite(&link.com) {
        errors.push(err(Field::Com, msg));
    } else {
        let distance = link.com.iter().map(|x| x * x).sum::<f64>().sqrt();
        if distance > reach && !allow_nonphysical {
            errors.push(err(
                Field::Com,
                format!(
                    "the centre of mass is {distance:.3} m from the link frame, more than twice the robot's length ({reach:.3} m); {KEEP_NONPHYSICAL} to keep it"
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
    if allow_nonphysical || massless {
        return;
    }
    let mut moments = i.symmetric_eigenvalues();
    moments.as_mut_slice().sort_by(f64::total_cmp);
    let [i1, i2, i3] = [moments[0], moments[1], moments[2]];
    if i1 <= 0.0 {
        errors.push(err(
            Field::Inertia,
            format!(
                "is not positive definite (principal moments {i1:.6e}, {i2:.6e}, {i3:.6e}); {KEEP_NONPHYSICAL} to keep it"
            ),
        ));
    } else if i1 + i2 < i3 * (1.0 - 1e-9) {
        errors.push(err(
            Field::Inertia,
            format!(
                "violates the triangle inequality: principal moments {i1:.6e} + {i2:.6e} < {i3:.6e}; {KEEP_NONPHYSICAL} to keep it"
            ),
        ));
    }
}

#[cfg(test)]
mod tests;

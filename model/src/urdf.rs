//! URDF (via `urdf-rs`): the serial chain from a base link to a tip link.
//!
//! Revolute, continuous and prismatic joints become [`Geometry::Axis`]
//! joints (origin and unit axis; the child link's frame is the moved joint
//! frame). A fixed joint merges its child's mass, centre of mass and inertia
//! into the nearest movable ancestor link (masses before the first movable
//! joint belong to the fixed base and are dropped), and its origin is folded
//! into the next joint's origin or, after the last one, into the tool
//! transform. `<dynamics damping friction>` become the joint's viscous and
//! symmetric Coulomb friction.

use std::collections::{HashMap, HashSet};
use std::fmt;

use nalgebra::{Matrix3, Vector3};

use crate::error::ModelError;
use crate::spec::{Drive, Geometry, Joint, JointKind, Limits, Link, Spec, Transform};

/// A URDF reading error, naming the link it is about when there is one.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfError {
    link: Option<String>,
    message: String,
}

impl UrdfError {
    fn new(link: Option<&str>, message: impl Into<String>) -> Self {
        UrdfError {
            link: link.map(str::to_owned),
            message: message.into(),
        }
    }

    /// The link the error is about (the base or tip link when they are not
    /// found or not connected).
    pub fn link(&self) -> Option<&str> {
        self.link.as_deref()
    }

    /// What is wrong.
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for UrdfError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for UrdfError {}

impl From<UrdfError> for ModelError {
    fn from(e: UrdfError) -> Self {
        ModelError::Urdf(e.message)
    }
}

/// Inertial data in some frame: mass, centre of mass, inertia about it.
#[derive(Clone, Copy)]
struct Body {
    mass: f64,
    com: Vector3<f64>,
    inertia: Matrix3<f64>,
}

impl Body {
    fn from_urdf(inertial: &urdf_rs::Inertial) -> Self {
        let origin = pose(&inertial.origin);
        let r = rotation(&origin);
        let i = &inertial.inertia;
        let local = Matrix3::new(
            i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
        );
        Body {
            mass: inertial.mass.value,
            com: Vector3::from(origin.translation),
            inertia: r * local * r.transpose(),
        }
    }

    /// This body seen from a frame in which its own frame has pose `t`.
    fn moved(&self, t: &Transform) -> Body {
        let r = rotation(t);
        Body {
            mass: self.mass,
            com: r * self.com + Vector3::from(t.translation),
            inertia: r * self.inertia * r.transpose(),
        }
    }

    /// The union of two bodies (parallel-axis theorem about the joint centre of mass).
    fn merged(&self, other: &Body) -> Body {
        let mass = self.mass + other.mass;
        if mass == 0.0 {
            return Body {
                mass,
                com: self.com,
                inertia: self.inertia + other.inertia,
            };
        }
        let com = (self.com * self.mass + other.com * other.mass) / mass;
        let shift = |b: &Body| {
            let d = b.com - com;
            (Matrix3::identity() * d.dot(&d) - d * d.transpose()) * b.mass
        };
        Body {
            mass,
            com,
            inertia: self.inertia + shift(self) + other.inertia + shift(other),
        }
    }

    fn link(&self) -> Link {
        Link {
            mass: self.mass,
            com: self.com.into(),
            inertia: std::array::from_fn(|r| std::array::from_fn(|c| self.inertia[(r, c)])),
        }
    }
}

fn pose(p: &urdf_rs::Pose) -> Transform {
    Transform::from_rpy(p.rpy.0, p.xyz.0)
}

fn rotation(t: &Transform) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| t.rotation[r][c])
}

/// Read the chain `base_link → tip_link` of a URDF document and validate it.
pub fn from_str(text: &str, base_link: &str, tip_link: &str) -> Result<Spec, UrdfError> {
    let robot = urdf_rs::read_from_string(text)
        .map_err(|e| UrdfError::new(None, format!("cannot parse the URDF: {e}")))?;
    let spec = chain(&robot, base_link, tip_link)?;
    spec.validate().map_err(|e| {
        UrdfError::new(
            None,
            format!("{e} (joint numbers count movable joints from `{base_link}`)"),
        )
    })?;
    Ok(spec)
}

/// Read a URDF file; see [`from_str`].
pub fn from_file(
    path: &std::path::Path,
    base_link: &str,
    tip_link: &str,
) -> Result<Spec, UrdfError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| UrdfError::new(None, format!("cannot read `{}`: {e}", path.display())))?;
    from_str(&text, base_link, tip_link)
}

fn chain(robot: &urdf_rs::Robot, base_link: &str, tip_link: &str) -> Result<Spec, UrdfError> {
    let links: HashMap<&str, &urdf_rs::Link> =
        robot.links.iter().map(|l| (l.name.as_str(), l)).collect();
    for end in [base_link, tip_link] {
        if !links.contains_key(end) {
            return Err(UrdfError::new(
                Some(end),
                format!("the URDF has no link `{end}`"),
            ));
        }
    }
    let parent_joint: HashMap<&str, &urdf_rs::Joint> = robot
        .joints
        .iter()
        .map(|j| (j.child.link.as_str(), j))
        .collect();
    let mut path = Vec::new();
    let mut at = tip_link;
    while at != base_link {
        let joint = parent_joint.get(at).ok_or_else(|| {
            UrdfError::new(
                Some(tip_link),
                format!(
                    "`{tip_link}` is not a descendant of `{base_link}` (reached the root `{at}`)"
                ),
            )
        })?;
        if path.len() > robot.joints.len() {
            return Err(UrdfError::new(
                Some(tip_link),
                "the URDF's joints form a cycle",
            ));
        }
        path.push(*joint);
        at = joint.parent.link.as_str();
    }
    path.reverse();
    let on_path: HashSet<&str> = path.iter().map(|j| j.name.as_str()).collect();
    let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
    for j in &robot.joints {
        children.entry(j.parent.link.as_str()).or_default().push(j);
    }
    // A link with everything fixed to it off the chain (sensors, flanges).
    let rigid_body = |name: &str| -> Result<Body, UrdfError> {
        let link = links.get(name).ok_or_else(|| {
            UrdfError::new(
                Some(name),
                format!("a joint names the child link `{name}`, which the URDF does not define"),
            )
        })?;
        let mut body = Body::from_urdf(&link.inertial);
        let mut stack = vec![(name, Transform::IDENTITY)];
        let mut visits = 0;
        while let Some((at, pose_at)) = stack.pop() {
            visits += 1;
            if visits > robot.joints.len() + 1 {
                break;
            }
            for j in children.get(at).into_iter().flatten() {
                if j.joint_type != urdf_rs::JointType::Fixed || on_path.contains(j.name.as_str()) {
                    continue;
                }
                let Some(child) = links.get(j.child.link.as_str()) else {
                    continue;
                };
                let pose_child = pose_at.compose(&pose(&j.origin));
                body = body.merged(&Body::from_urdf(&child.inertial).moved(&pose_child));
                stack.push((j.child.link.as_str(), pose_child));
            }
        }
        Ok(body)
    };

    let mut spec = Spec::new(robot.name.clone());
    let mut pending = Transform::IDENTITY;
    let mut bodies: Vec<Body> = Vec::new();
    for joint in path {
        let origin = pending.compose(&pose(&joint.origin));
        let child = rigid_body(joint.child.link.as_str())?;
        let kind = match joint.joint_type {
            urdf_rs::JointType::Fixed => {
                if let Some(last) = bodies.last_mut() {
                    *last = last.merged(&child.moved(&origin));
                }
                pending = origin;
                continue;
            }
            urdf_rs::JointType::Revolute | urdf_rs::JointType::Continuous => JointKind::Revolute,
            urdf_rs::JointType::Prismatic => JointKind::Prismatic,
            ref other => {
                return Err(UrdfError::new(
                    Some(&joint.child.link),
                    format!(
                        "joint `{}` is {other:?}: a serial chain has revolute, continuous, prismatic and fixed joints only",
                        joint.name
                    ),
                ));
            }
        };
        let axis = Vector3::from(joint.axis.xyz.0);
        let norm = axis.norm();
        if !(norm.is_finite() && norm > 1e-12) {
            return Err(UrdfError::new(
                Some(&joint.child.link),
                format!(
                    "joint `{}` has the axis {axis:?}, which has no direction",
                    joint.name
                ),
            ));
        }
        let limit = &joint.limit;
        let bounded =
            joint.joint_type != urdf_rs::JointType::Continuous && limit.lower < limit.upper;
        let positive = |v: f64| (v > 0.0).then_some(v);
        let dynamics = joint.dynamics.as_ref();
        let friction = dynamics.map_or(0.0, |d| d.friction);
        spec.joints.push(Joint {
            name: Some(joint.name.clone()),
            kind,
            geometry: Geometry::Axis {
                origin,
                axis: (axis / norm).into(),
            },
            limits: Limits {
                position: bounded.then_some([limit.lower, limit.upper]),
                velocity: positive(limit.velocity),
                effort: positive(limit.effort),
            },
            drive: Drive {
                armature: 0.0,
                viscous: dynamics.map_or(0.0, |d| d.damping),
                coulomb: [friction, -friction],
            },
            link: Link::point_mass(0.0, [0.0; 3]),
        });
        bodies.push(child);
        pending = Transform::IDENTITY;
    }
    if spec.joints.is_empty() {
        return Err(UrdfError::new(
            Some(tip_link),
            format!("no movable joint between `{base_link}` and `{tip_link}`"),
        ));
    }
    for (joint, body) in spec.joints.iter_mut().zip(&bodies) {
        joint.link = body.link();
    }
    spec.tool = pending;
    Ok(spec)
}

//! The URDF as a checked kinematic tree: unique link and joint names, every
//! referenced link defined, one parent per link, no cycles, ordered limits,
//! finite mimic multipliers and offsets (a fixed master is at its zero; a
//! fixed joint's `<mimic>` cannot move it and is only listed; an undefined
//! master is the reduction's to report, where the value is needed).
//! Each error names its element.

use std::collections::{HashMap, HashSet};

use super::UrdfError;
use super::body::{Body, pose};
use super::origins::Rotations;
use crate::spec::Transform;

/// Index of a URDF's links and joints, built only from a well-formed tree.
pub(crate) struct Tree<'a> {
    pub robot: &'a urdf_rs::Robot,
    pub links: HashMap<&'a str, &'a urdf_rs::Link>,
    pub joints: HashMap<&'a str, &'a urdf_rs::Joint>,
    /// The joint whose child a link is (none for a root).
    pub parent: HashMap<&'a str, &'a urdf_rs::Joint>,
    /// The joints whose parent a link is, in file order.
    pub children: HashMap<&'a str, Vec<&'a urdf_rs::Joint>>,
    /// The origin rotations given as quaternions, read from the document.
    rotations: Rotations,
}

/// Whether a joint moves (has a coordinate).
pub(crate) fn is_movable(joint: &urdf_rs::Joint) -> bool {
    joint.joint_type != urdf_rs::JointType::Fixed
}

impl<'a> Tree<'a> {
    /// Checks the structure and indexes it, with the `rotations` of the
    /// origins urdf-rs reads inexactly.
    pub fn new(robot: &'a urdf_rs::Robot, rotations: Rotations) -> Result<Self, UrdfError> {
        let mut links = HashMap::new();
        for link in &robot.links {
            if links.insert(link.name.as_str(), link).is_some() {
                return Err(UrdfError::at_link(
                    &link.name,
                    format!(
                        "link `{}` is defined twice: link names must be unique",
                        link.name
                    ),
                ));
            }
        }
        let mut joints = HashMap::new();
        let mut parent: HashMap<&str, &urdf_rs::Joint> = HashMap::new();
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        for joint in &robot.joints {
            let name = joint.name.as_str();
            if joints.insert(name, joint).is_some() {
                return Err(UrdfError::at_joint(
                    name,
                    format!("joint `{name}` is defined twice: joint names must be unique"),
                ));
            }
            for (role, link) in [("parent", &joint.parent.link), ("child", &joint.child.link)] {
                if !links.contains_key(link.as_str()) {
                    return Err(UrdfError::at_joint(
                        name,
                        format!(
                            "joint `{name}` names the {role} link `{link}`, which the URDF does not define"
                        ),
                    ));
                }
            }
            if let Some(first) = parent.insert(joint.child.link.as_str(), joint) {
                return Err(UrdfError::at_link(
                    &joint.child.link,
                    format!(
                        "link `{}` is the child of two joints, `{}` and `{name}`: a URDF is a tree, each link has one parent",
                        joint.child.link, first.name
                    ),
                ));
            }
            children
                .entry(joint.parent.link.as_str())
                .or_default()
                .push(joint);
            check_limits(joint)?;
        }
        let tree = Tree {
            robot,
            links,
            joints,
            parent,
            children,
            rotations,
        };
        tree.check_acyclic()?;
        tree.check_mimics()?;
        Ok(tree)
    }

    /// Every link reaches a root. Each walk up stops at a link an earlier
    /// walk found rooted, so a long chain costs one walk, not one per link.
    fn check_acyclic(&self) -> Result<(), UrdfError> {
        let mut rooted: HashSet<&str> = HashSet::new();
        for link in &self.robot.links {
            let mut walk: HashSet<&str> = HashSet::new();
            let mut at = link.name.as_str();
            while !rooted.contains(at) {
                if !walk.insert(at) {
                    return Err(UrdfError::at_link(
                        &link.name,
                        format!(
                            "the joints above link `{}` form a cycle: a URDF is a tree",
                            link.name
                        ),
                    ));
                }
                match self.parent.get(at) {
                    Some(j) => at = j.parent.link.as_str(),
                    None => break,
                }
            }
            rooted.extend(walk);
        }
        Ok(())
    }

    fn check_mimics(&self) -> Result<(), UrdfError> {
        for joint in &self.robot.joints {
            // A fixed joint's <mimic> cannot move it: listed, not checked.
            let Some(mimic) = joint.mimic.as_ref().filter(|_| is_movable(joint)) else {
                continue;
            };
            // An undefined master matters only where the joint's value is
            // needed: the reduction asks for a `lock` then.
            let name = &joint.name;
            for (what, v) in [("multiplier", mimic.multiplier), ("offset", mimic.offset)] {
                if let Some(v) = v
                    && !v.is_finite()
                {
                    return Err(UrdfError::at_joint(
                        name,
                        format!("joint `{name}`: the mimic {what} {v} is not a finite number"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// A joint's `<origin>`: its frame's pose in its parent link's frame.
    pub fn origin(&self, joint: &urdf_rs::Joint) -> Transform {
        pose(&joint.origin, self.rotations.joint(&joint.name))
    }

    /// Link `name`'s `<inertial>`, in the link's frame.
    pub fn body(&self, name: &str) -> Body {
        Body::from_urdf(&self.links[name].inertial, self.rotations.inertial(name))
    }

    /// The links without a parent joint, in file order.
    pub fn roots(&self) -> Vec<String> {
        self.robot
            .links
            .iter()
            .filter(|l| !self.parent.contains_key(l.name.as_str()))
            .map(|l| l.name.clone())
            .collect()
    }

    /// The links without child joints, in file order.
    pub fn leaves(&self) -> Vec<String> {
        self.robot
            .links
            .iter()
            .filter(|l| !self.children.contains_key(l.name.as_str()))
            .map(|l| l.name.clone())
            .collect()
    }

    /// The joints from `base` down to `tip`, base first.
    pub fn path(&self, base: &str, tip: &str) -> Result<Vec<&'a urdf_rs::Joint>, UrdfError> {
        for end in [base, tip] {
            if !self.links.contains_key(end) {
                return Err(UrdfError::at_link(
                    end,
                    format!("the URDF has no link `{end}`"),
                ));
            }
        }
        let mut path = Vec::new();
        let mut at = tip;
        while at != base {
            let joint = self.parent.get(at).ok_or_else(|| {
                UrdfError::at_link(
                    tip,
                    format!("`{tip}` is not a descendant of `{base}` (reached the root `{at}`)"),
                )
            })?;
            path.push(*joint);
            at = joint.parent.link.as_str();
        }
        path.reverse();
        Ok(path)
    }
}

/// `lower ≤ upper` for a limited joint (a continuous joint's position
/// limits are ignored, as URDF says), and for every movable joint an
/// `effort` and a `velocity` that are not negative (Pinocchio refuses those
/// too; 0 is what files write for "not given" and reads as no limit).
fn check_limits(joint: &urdf_rs::Joint) -> Result<(), UrdfError> {
    use urdf_rs::JointType::{Continuous, Prismatic, Revolute};
    let l = &joint.limit;
    if matches!(joint.joint_type, Revolute | Prismatic | Continuous) {
        for (what, value) in [("effort", l.effort), ("velocity", l.velocity)] {
            if value.is_nan() || value < 0.0 {
                return Err(UrdfError::at_joint(
                    &joint.name,
                    format!(
                        "joint `{}`: the {what} limit {value} is not a number ≥ 0",
                        joint.name
                    ),
                ));
            }
        }
    }
    if matches!(joint.joint_type, Revolute | Prismatic) {
        if !(l.lower.is_finite() && l.upper.is_finite()) {
            return Err(UrdfError::at_joint(
                &joint.name,
                format!(
                    "joint `{}`: the limits [{}, {}] are not finite numbers",
                    joint.name, l.lower, l.upper
                ),
            ));
        }
        if l.lower > l.upper {
            return Err(UrdfError::at_joint(
                &joint.name,
                format!(
                    "joint `{}`: the lower limit {} is above the upper limit {}",
                    joint.name, l.lower, l.upper
                ),
            ));
        }
    }
    Ok(())
}

//! URDF (via `urdf-rs`): the serial chain from a base link to a tip link,
//! the rest of the tree reduced into it.
//!
//! Stages: `nesting` refuses elements nested more than 256 deep (the XML
//! parsers recurse and would overflow the stack); the document must be
//! well-formed XML (roxmltree's error, with its line and column,
//! otherwise); `ignored` blanks the elements without dynamics (visual,
//! collision, materials), which urdf-rs would otherwise check; `required`
//! refuses what urdfdom refuses and urdf-rs would read another way (xacro
//! source, namespace-prefixed URDF elements, an unknown version; a revolute
//! or prismatic joint without `<limit>`, a `<limit>` without `effort` or
//! `velocity`, in URDF 1.2 without `lower` or `upper`); `origins` checks
//! that every `xyz`, `rpy` and `quat_xyzw` is exactly 3 (or 4) numbers and
//! reads the quaternions exactly; `tree` checks the document's structure
//! (unique names, defined links, one parent per link, no cycle, ordered
//! limits, valid mimics);
//! `reduce` reads the path `base → tip` and reduces everything else as
//! Pinocchio's `buildReducedModel` does:
//!
//! - revolute, continuous and prismatic path joints become
//!   [`Geometry::Axis`](crate::Geometry::Axis) joints (origin and unit axis;
//!   the child link's frame is the moved joint frame); a `<mimic>` joint on
//!   the path is an error (symdyn has one coordinate per chain joint);
//! - a fixed path joint merges its child into the nearest moving link, and its
//!   origin is folded into the next joint's origin or, after the last
//!   movable joint, into the tool transform;
//! - every movable joint off the path is **locked**: at a value the caller
//!   gives ([`Options::locks`]), at `multiplier · master + offset` for a
//!   `<mimic>` joint, or else at its zero clamped into its limits; the links
//!   beyond it are merged, at that pose, into the path link they hang from;
//! - links rigid with the fixed base (before the first movable joint, or
//!   outside the base link's subtree) have no dynamic effect and are listed.
//!
//! What was locked and merged is recorded in [`Spec::reductions`].
//! `<dynamics damping friction>` become the joint's viscous and symmetric
//! Coulomb friction; a URDF has no armature.

mod body;
mod ignored;
mod nesting;
mod origins;
mod reduce;
mod required;
mod tree;

use std::fmt;

use crate::error::ModelError;
use crate::spec::{Reduction, Spec};

/// Which chain to read from a URDF and how to lock the rest.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Options {
    /// The chain's base link (its frame is the world frame).
    pub base_link: String,
    /// The chain's tip link (the end effector's frame).
    pub tip_link: String,
    /// Lock values for joints off the chain, `(joint name, rad or m)`.
    pub locks: Vec<(String, f64)>,
    /// Keep inertial data that fails the plausibility checks
    /// ([`Spec::allow_nonphysical`]): published URDFs with a triangle
    /// inequality broken by rounding, or massless tips.
    pub allow_nonphysical: bool,
}

impl Options {
    /// The chain `base_link → tip_link`, everything off it at its default lock.
    pub fn new(base_link: impl Into<String>, tip_link: impl Into<String>) -> Self {
        Options {
            base_link: base_link.into(),
            tip_link: tip_link.into(),
            locks: Vec::new(),
            allow_nonphysical: false,
        }
    }
}

/// A URDF reading error, naming the link or joint it is about when there is one.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfError {
    link: Option<String>,
    joint: Option<String>,
    message: String,
}

impl UrdfError {
    fn new(message: impl Into<String>) -> Self {
        UrdfError {
            link: None,
            joint: None,
            message: message.into(),
        }
    }

    fn at_link(name: &str, message: impl Into<String>) -> Self {
        UrdfError {
            link: Some(name.to_owned()),
            ..UrdfError::new(message)
        }
    }

    fn at_joint(name: &str, message: impl Into<String>) -> Self {
        UrdfError {
            joint: Some(name.to_owned()),
            ..UrdfError::new(message)
        }
    }

    /// The link the error is about (the base or tip link when they are not
    /// found or not connected).
    pub fn link(&self) -> Option<&str> {
        self.link.as_deref()
    }

    /// The joint the error is about (a lock that cannot be honoured, a mimic).
    pub fn joint(&self) -> Option<&str> {
        self.joint.as_deref()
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

/// The robot as urdf-rs reads it, with the origin rotations it would read
/// inexactly, after the checks on the document (which must be well-formed:
/// urdf-rs's lenient parser would read what the checks cannot see).
fn parse(text: &str) -> Result<(urdf_rs::Robot, origins::Rotations), UrdfError> {
    let document = ignored::document(text)?;
    required::check(&document)?;
    let rotations = origins::read(&document)?;
    let robot = urdf_rs::read_from_string(&ignored::blank(text, &document))
        .map_err(|e| UrdfError::new(format!("cannot parse the URDF: {e}")))?;
    Ok((robot, rotations))
}

/// Reads the chain [`Options`] choose and reduces the rest, without
/// validating the result (the derive validates it to place each error).
pub fn read_unvalidated(text: &str, options: &Options) -> Result<Spec, UrdfError> {
    let (robot, rotations) = parse(text)?;
    let tree = tree::Tree::new(&robot, rotations)?;
    let mut spec = reduce::chain(&tree, &options.base_link, &options.tip_link, &options.locks)?;
    spec.allow_nonphysical = options.allow_nonphysical;
    Ok(spec)
}

/// Reads the chain [`Options`] choose, reduces the rest, and validates. An
/// error of the chain's joint or link `i` names the URDF joint and the URDF
/// links it was made of (the joint's child and any link merged into it).
pub fn read(text: &str, options: &Options) -> Result<Spec, UrdfError> {
    let spec = read_unvalidated(text, options)?;
    spec.validate().map_err(|e| {
        let Some(i) = e.joint() else {
            return UrdfError::new(e.to_string());
        };
        let joint = spec.joint_name(i);
        let owner = parse(text).ok().and_then(|(robot, _)| {
            robot
                .joints
                .iter()
                .find(|j| j.name == joint)
                .map(|j| j.child.link.clone())
        });
        let Some(owner) = owner else {
            return UrdfError::at_joint(&joint, format!("{e} (the URDF joint `{joint}`)"));
        };
        let merged: Vec<String> = spec
            .reductions
            .iter()
            .filter_map(|r| match r {
                Reduction::Merged { link, into, .. } if *into == owner => Some(format!("`{link}`")),
                _ => None,
            })
            .collect();
        let with = if merged.is_empty() {
            String::new()
        } else {
            format!(" with {} merged into it", merged.join(", "))
        };
        UrdfError {
            link: Some(owner.clone()),
            joint: Some(joint.clone()),
            message: format!(
                "{e} (joint {} is the URDF joint `{joint}`, its link the URDF link `{owner}`{with}; numbers count movable joints from `{}`)",
                i + 1,
                options.base_link
            ),
        }
    })?;
    Ok(spec)
}

/// Read the chain `base_link → tip_link` of a URDF document and validate it;
/// joints off the chain are locked at their defaults (see [`read`]).
pub fn from_str(text: &str, base_link: &str, tip_link: &str) -> Result<Spec, UrdfError> {
    read(text, &Options::new(base_link, tip_link))
}

/// Read a URDF file; see [`read`].
pub fn read_file(path: &std::path::Path, options: &Options) -> Result<Spec, UrdfError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| UrdfError::new(format!("cannot read `{}`: {e}", path.display())))?;
    read(&text, options)
}

/// Read a URDF file; see [`from_str`].
pub fn from_file(
    path: &std::path::Path,
    base_link: &str,
    tip_link: &str,
) -> Result<Spec, UrdfError> {
    read_file(path, &Options::new(base_link, tip_link))
}

/// The root links (no parent joint) and leaf links (no child joint) of a
/// well-formed URDF, in file order: the candidate chain ends.
pub fn ends(text: &str) -> Result<(Vec<String>, Vec<String>), UrdfError> {
    let (robot, rotations) = parse(text)?;
    let tree = tree::Tree::new(&robot, rotations)?;
    Ok((tree.roots(), tree.leaves()))
}

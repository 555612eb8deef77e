//! What urdfdom (the parser ROS and Pinocchio read URDF with) requires of a
//! document and urdf-rs would read another way, checked on the document
//! itself, each fault naming its joint and line:
//!
//! - the document is URDF, not xacro source: urdfdom and urdf-rs both skip
//!   `<xacro:…>` elements, so an unexpanded macro's links would be missing
//!   without a word, and a `${…}` value fails as a malformed number;
//! - the root is `<robot>` (urdfdom finds no robot in another), and no
//!   element or attribute URDF reads has a namespace prefix: urdfdom
//!   matches names with their prefix and skips `<u:joint>`, urdf-rs matches
//!   local names and reads it as a joint. Every prefixed child of `<robot>`
//!   is refused; a prefixed element URDF does not define inside a link or
//!   joint (Drake's `<drake:rotor_inertia>`) is skipped by both and left
//!   alone, as is everything inside `<gazebo>` and other extensions;
//! - the `version` is 1.0, 1.1 or 1.2 when given (urdf-rs reads any other
//!   as 1.0, or a later one as 1.2);
//! - a revolute or prismatic joint has a `<limit>` (urdf-rs reads none as
//!   the limits `[0, 0]`, which symdyn takes for "unlimited");
//! - a `<limit>` has `effort` (urdf-rs: 0) and `velocity`;
//! - from URDF 1.2 on, a revolute or prismatic `<limit>` has both `lower`
//!   and `upper` (urdf-rs: ±∞).

use super::{UrdfError, ignored};

/// The joint types whose `<limit>` symdyn reads (a fixed joint's has no
/// meaning here, and floating or planar joints are refused later).
const MOVABLE: [&str; 3] = ["revolute", "prismatic", "continuous"];

/// The URDF versions urdfdom reads.
const VERSIONS: [&str; 3] = ["1.0", "1.1", "1.2"];

/// The elements URDF defines inside a `<link>` or `<joint>`: urdf-rs reads
/// `<p:origin>` as `<origin>`.
const ELEMENTS: [&str; 14] = [
    "inertial",
    "visual",
    "collision",
    "origin",
    "mass",
    "inertia",
    "parent",
    "child",
    "axis",
    "limit",
    "dynamics",
    "mimic",
    "calibration",
    "safety_controller",
];

/// The attributes URDF defines: urdf-rs reads `p:xyz` as `xyz`.
const ATTRIBUTES: [&str; 30] = [
    "name",
    "type",
    "version",
    "link",
    "xyz",
    "rpy",
    "quat_xyzw",
    "value",
    "ixx",
    "ixy",
    "ixz",
    "iyy",
    "iyz",
    "izz",
    "lower",
    "upper",
    "effort",
    "velocity",
    "acceleration",
    "deceleration",
    "jerk",
    "damping",
    "friction",
    "joint",
    "multiplier",
    "offset",
    "rising",
    "falling",
    "k_position",
    "k_velocity",
];

/// The line `node` starts on (computed only to report it: each call scans
/// the text from its start).
pub(crate) fn line_of(document: &roxmltree::Document, node: roxmltree::Node) -> u32 {
    document.text_pos_at(node.range().start).row
}

/// The first of the faults above in `document`, as urdfdom would refuse it.
pub(crate) fn check(document: &roxmltree::Document) -> Result<(), UrdfError> {
    let line = |node: roxmltree::Node| line_of(document, node);
    let robot = document.root_element();
    // The walks up the ancestors below are short: `nesting` bounds the depth.
    check_not_xacro(document)?;
    check_no_prefixes(document)?;
    let version = robot.attribute("version").unwrap_or("1.0");
    if !VERSIONS.contains(&version) {
        return Err(UrdfError::new(format!(
            "<robot> (line {}): URDF version `{version}` is not one that urdfdom reads (1.0, 1.1 or 1.2)",
            line(robot)
        )));
    }
    let version_1_2 = version == "1.2";
    for joint in robot.children().filter(|n| n.has_tag_name("joint")) {
        let kind = joint.attribute("type").unwrap_or_default();
        if !MOVABLE.contains(&kind) {
            continue;
        }
        let name = joint.attribute("name").unwrap_or_default();
        let fault = |node: roxmltree::Node, what: String| {
            UrdfError::at_joint(
                name,
                format!("joint `{name}` (line {}): {what}", line(node)),
            )
        };
        let Some(limit) = joint.children().find(|n| n.has_tag_name("limit")) else {
            if kind == "continuous" {
                continue;
            }
            let hint = if kind == "revolute" {
                "; a rotation without bounds is a `continuous` joint"
            } else {
                ""
            };
            return Err(fault(
                joint,
                format!(
                    "a {kind} joint needs a `<limit>` with `effort` and `velocity`, as URDF requires{hint}"
                ),
            ));
        };
        for attribute in ["effort", "velocity"] {
            if limit.attribute(attribute).is_none() {
                return Err(fault(
                    limit,
                    format!("its `<limit>` has no `{attribute}`, which URDF requires"),
                ));
            }
        }
        let bounded = kind != "continuous";
        if bounded && version_1_2 {
            for attribute in ["lower", "upper"] {
                if limit.attribute(attribute).is_none() {
                    return Err(fault(
                        limit,
                        format!(
                            "its `<limit>` has no `{attribute}`, which URDF 1.2 requires of a {kind} joint"
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// The first xacro element or `${…}` / `$(…)` substitution in the document
/// outside the elements without dynamics (a `$(find pkg)` left in a mesh
/// path does not fail the file), with the command that expands it.
fn check_not_xacro(document: &roxmltree::Document) -> Result<(), UrdfError> {
    let elements = document
        .descendants()
        .filter(|n| n.is_element() && !n.ancestors().any(ignored::is_ignored_element));
    for node in elements {
        let is_xacro = node
            .tag_name()
            .namespace()
            .is_some_and(|ns| ns.contains("xacro"));
        let substitution = node
            .attributes()
            .find(|a| a.value().contains("${") || a.value().contains("$("));
        let what = match (is_xacro, substitution) {
            (true, _) => format!("`<xacro:{}>`", node.tag_name().name()),
            (false, Some(a)) => format!("`{}=\"{}\"`", a.name(), a.value()),
            (false, None) => continue,
        };
        return Err(UrdfError::new(format!(
            "{what} (line {}) is xacro, not URDF: expand the file first \
             (`xacro robot.urdf.xacro > robot.urdf`)",
            line_of(document, node)
        )));
    }
    Ok(())
}

/// An element's name as the file writes it, prefix included (roxmltree
/// gives the namespace it stands for, which a default `xmlns` also sets,
/// while urdfdom matches the written name).
fn written_name<'a>(document: &roxmltree::Document<'a>, node: roxmltree::Node) -> &'a str {
    let text = document.input_text();
    let start = node.range().start + 1;
    let rest = text.get(start..).unwrap_or_default();
    let end = rest
        .find(|c: char| c.is_whitespace() || c == '/' || c == '>')
        .unwrap_or(rest.len());
    &rest[..end]
}

/// The first element or attribute urdf-rs would read by its local name and
/// urdfdom skips for its namespace prefix (see the module's list).
fn check_no_prefixes(document: &roxmltree::Document) -> Result<(), UrdfError> {
    let robot = document.root_element();
    let fault = |node: roxmltree::Node, what: String, why: &str| {
        UrdfError::new(format!(
            "{what} (line {}) has a namespace prefix: {why}",
            line_of(document, node)
        ))
    };
    let name = written_name(document, robot);
    if name.contains(':') {
        return Err(fault(
            robot,
            format!("the root element `<{name}>`"),
            "a URDF's root is `<robot>`, without one (urdfdom finds no robot in this file)",
        ));
    }
    if name != "robot" {
        return Err(UrdfError::new(format!(
            "the root element is `<{name}>` (line {}), not `<robot>`: this is not a URDF",
            line_of(document, robot)
        )));
    }
    let skipped = "urdfdom skips it and urdf-rs would read it by its local name; write it without the prefix, or delete it";
    let prefixed_attribute = |node: roxmltree::Node| {
        node.attributes()
            .find(|a| a.namespace().is_some() && ATTRIBUTES.contains(&a.name()))
            .map(|a| {
                let prefix = a
                    .namespace()
                    .and_then(|ns| node.lookup_prefix(ns))
                    .unwrap_or_default();
                format!("`{prefix}:{}`", a.name())
            })
    };
    for top in robot
        .children()
        .filter(|n| n.is_element() && !ignored::is_ignored_element(*n))
    {
        let name = written_name(document, top);
        // A prefixed `<link>` or `<joint>` would add a body or a joint that
        // urdfdom does not see; other extensions (Drake's
        // `<drake:collision_filter_group>`) carry no dynamics, as for urdfdom.
        if name.contains(':') && matches!(top.tag_name().name(), "link" | "joint") {
            return Err(fault(top, format!("`<{name}>`"), skipped));
        }
        if !matches!(name, "link" | "joint") {
            continue;
        }
        let read = top
            .descendants()
            .filter(|n| n.is_element() && !n.ancestors().any(ignored::is_ignored_element));
        for node in read {
            let name = written_name(document, node);
            if name.contains(':') && ELEMENTS.contains(&node.tag_name().name()) {
                return Err(fault(node, format!("`<{name}>`"), skipped));
            }
            if let Some(attribute) = prefixed_attribute(node) {
                return Err(fault(
                    node,
                    format!("the attribute {attribute} of `<{name}>`"),
                    skipped,
                ));
            }
        }
    }
    if let Some(attribute) = prefixed_attribute(robot) {
        return Err(fault(
            robot,
            format!("the attribute {attribute} of `<robot>`"),
            skipped,
        ));
    }
    Ok(())
}

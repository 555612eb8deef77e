//! What urdfdom (the parser ROS and Pinocchio read URDF with) requires of a
//! document and urdf-rs would read another way, checked on the document
//! itself, each fault naming its joint and line:
//!
//! - the document is URDF, not xacro source: urdfdom and urdf-rs both skip
//!   `<xacro:…>` elements, so an unexpanded macro's links would be missing
//!   without a word, and a `${…}` value fails as a malformed number;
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

/// The first of the faults above in `document`, as urdfdom would refuse it.
pub(crate) fn check(document: &roxmltree::Document) -> Result<(), UrdfError> {
    let line = |node: roxmltree::Node| document.text_pos_at(node.range().start).row;
    let robot = document.root_element();
    check_not_xacro(document)?;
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
        let line = document.text_pos_at(node.range().start).row;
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
            "{what} (line {line}) is xacro, not URDF: expand the file first \
             (`xacro robot.urdf.xacro > robot.urdf`)"
        )));
    }
    Ok(())
}

//! What URDF requires of a joint's `<limit>` and urdf-rs would fill in
//! instead: urdfdom (the parser ROS and Pinocchio read URDF with) refuses a
//! revolute or prismatic joint without `<limit>`, a `<limit>` without
//! `effort` or `velocity`, and, from URDF 1.2 on, a revolute or prismatic
//! `<limit>` without both `lower` and `upper`. urdf-rs reads the first as
//! the limits `[0, 0]` (which symdyn takes for "unlimited"), a missing
//! `effort` as 0 and, in 1.2, missing bounds as ±∞, so these are checked on
//! the document itself, each naming the joint and its line.

use super::UrdfError;

/// The joint types whose `<limit>` symdyn reads (a fixed joint's has no
/// meaning here, and floating or planar joints are refused later).
const MOVABLE: [&str; 3] = ["revolute", "prismatic", "continuous"];

/// The first `<limit>` fault of `text`'s movable joints, as urdfdom would
/// report it. A document this reader cannot parse passes, so that urdf-rs
/// reports what is wrong with it.
pub(crate) fn check_limits(text: &str) -> Result<(), UrdfError> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    let Ok(document) = roxmltree::Document::parse_with_options(text, options) else {
        return Ok(());
    };
    let robot = document.root_element();
    // urdf-rs (like urdfdom) reads a missing or malformed version as 1.0.
    let version_1_2 = robot
        .attribute("version")
        .and_then(|v| {
            let (major, minor) = v.trim().split_once('.')?;
            Some((major.parse::<u32>().ok()?, minor.parse::<u32>().ok()?))
        })
        .is_some_and(|v| v >= (1, 2));
    for joint in robot.children().filter(|n| n.has_tag_name("joint")) {
        let kind = joint.attribute("type").unwrap_or_default();
        if !MOVABLE.contains(&kind) {
            continue;
        }
        let name = joint.attribute("name").unwrap_or_default();
        let line = |node: roxmltree::Node| document.text_pos_at(node.range().start).row;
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
            return Err(fault(
                joint,
                format!(
                    "a {kind} joint needs a `<limit>` with `effort` and `velocity` (and `lower` and `upper`); \
                     a rotation without bounds is a `continuous` joint"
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

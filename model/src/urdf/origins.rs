//! The vectors of the links and joints (`xyz`, `rpy`, `quat_xyzw`), checked
//! and the quaternions read on the document itself, where urdf-rs is
//! lenient or inexact:
//!
//! - every whitespace-separated token is a number and there are exactly 3
//!   (4 for `quat_xyzw`), as urdfdom requires: urdf-rs drops tokens that do
//!   not parse and counts the rest, so `xyz="0.1 junk 0 0.2"` would read as
//!   `(0.1, 0, 0.2)`;
//! - a joint's or inertial's `<origin quat_xyzw>` (URDF 1.1) is the
//!   rotation matrix of the normalised quaternion: urdf-rs converts it to
//!   roll–pitch–yaw snapping a pitch within 0.99999 of ±90° to exactly ±90°
//!   (4.5 mrad off). A zero or non-finite quaternion, one beside `rpy`
//!   (urdfdom refuses both), and one in a URDF 1.0 file (where urdfdom and
//!   urdf-rs skip it, so the rotation would be lost without a word) are
//!   errors.
//!
//! Elements without dynamics ([`ignored`]) are not read, so not checked,
//! and neither is anything outside the `<link>`s and `<joint>`s (a
//! `<gazebo>` plugin's settings).

use std::collections::HashMap;

use super::required::line_of;
use super::{UrdfError, ignored};

/// A rotation matrix, row-major.
pub(crate) type Rotation = [[f64; 3]; 3];

/// The rotations of the origins that give a `quat_xyzw`, by the name of
/// their joint or (for an `<inertial>`'s origin) link; an origin not listed
/// is urdf-rs's `rpy`, exact as given.
#[derive(Clone, Debug, Default)]
pub(crate) struct Rotations {
    joints: HashMap<String, Rotation>,
    inertials: HashMap<String, Rotation>,
}

impl Rotations {
    /// The rotation of joint `name`'s `<origin>`, when a quaternion gives it.
    pub fn joint(&self, name: &str) -> Option<&Rotation> {
        self.joints.get(name)
    }

    /// The rotation of link `name`'s `<inertial><origin>`, when a
    /// quaternion gives it.
    pub fn inertial(&self, name: &str) -> Option<&Rotation> {
        self.inertials.get(name)
    }
}

/// The attributes checked, with how many numbers each holds.
const VECTORS: [(&str, usize); 3] = [("xyz", 3), ("rpy", 3), ("quat_xyzw", 4)];

/// Checks the vectors of every link and joint and reads the quaternions
/// (see the module's list); the first fault names its element, link or
/// joint, attribute and line.
pub(crate) fn read(document: &roxmltree::Document) -> Result<Rotations, UrdfError> {
    let robot = document.root_element();
    let version_1_0 = robot.attribute("version").unwrap_or("1.0") == "1.0";
    let mut rotations = Rotations::default();
    for owner in robot.children().filter(|n| n.is_element()) {
        let kind = owner.tag_name().name();
        if !matches!(kind, "link" | "joint") {
            continue;
        }
        let name = owner.attribute("name").unwrap_or_default();
        let fault = |node: roxmltree::Node, what: String| {
            let message = format!("{kind} `{name}` (line {}): {what}", line_of(document, node));
            if kind == "link" {
                UrdfError::at_link(name, message)
            } else {
                UrdfError::at_joint(name, message)
            }
        };
        // Depth is bounded (`required`), so the walk up is short.
        let read = owner
            .descendants()
            .filter(|n| n.is_element() && !n.ancestors().any(ignored::is_ignored_element));
        for node in read {
            let element = node.tag_name().name();
            for (attribute, count) in VECTORS {
                if let Some(value) = node.attribute(attribute) {
                    numbers(value, count).map_err(|why| {
                        fault(
                            node,
                            format!(
                                "`<{element} {attribute}=\"{value}\">` is not {count} numbers: {why}"
                            ),
                        )
                    })?;
                }
            }
            let Some(quat) = node.attribute("quat_xyzw") else {
                continue;
            };
            let parent = node.parent_element();
            let is_read = element == "origin"
                && match kind {
                    "joint" => parent == Some(owner),
                    _ => parent.is_some_and(|p| {
                        p.has_tag_name("inertial") && p.parent_element() == Some(owner)
                    }),
                };
            if !is_read {
                continue;
            }
            if version_1_0 {
                return Err(fault(
                    node,
                    "`quat_xyzw` is URDF 1.1, and this file is URDF 1.0 (`<robot>` has no `version`, or 1.0), where urdfdom and urdf-rs skip it and the rotation would be lost: add `version=\"1.1\"` to `<robot>`, or give the rotation as `rpy`".to_string(),
                ));
            }
            if node.attribute("rpy").is_some() {
                return Err(fault(
                    node,
                    "the `<origin>` has both `rpy` and `quat_xyzw`, which urdfdom refuses: give one".to_string(),
                ));
            }
            // Four numbers: checked above.
            let Ok(&[x, y, z, w]) = numbers(quat, 4).as_deref() else {
                continue;
            };
            let rotation = quaternion_matrix([x, y, z, w]).ok_or_else(|| {
                fault(
                    node,
                    format!("`quat_xyzw=\"{quat}\"` is not a rotation: it is zero or not finite"),
                )
            })?;
            let by_name = if kind == "joint" {
                &mut rotations.joints
            } else {
                &mut rotations.inertials
            };
            // A name given twice is the tree's to report.
            by_name.insert(name.to_string(), rotation);
        }
    }
    Ok(rotations)
}

/// The `count` numbers of a vector attribute, or why it is not that.
fn numbers(value: &str, count: usize) -> Result<Vec<f64>, String> {
    let mut numbers = Vec::with_capacity(count);
    for token in value.split_whitespace() {
        let number = token
            .parse::<f64>()
            .map_err(|_| format!("`{token}` is not a number"))?;
        numbers.push(number);
    }
    if numbers.len() != count {
        return Err(format!("it has {}", numbers.len()));
    }
    Ok(numbers)
}

/// The rotation matrix of the quaternion `(x, y, z, w)` normalised, or
/// `None` for a zero or non-finite one.
pub(crate) fn quaternion_matrix(q: [f64; 4]) -> Option<Rotation> {
    if !q.iter().all(|v| v.is_finite()) {
        return None;
    }
    // Scaled by its largest entry first: the norm of a huge or tiny
    // quaternion (a rotation like any other) would overflow or underflow.
    let largest = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if largest == 0.0 {
        return None;
    }
    let scaled = q.map(|v| v / largest);
    let norm = scaled.iter().map(|v| v * v).sum::<f64>().sqrt();
    let [x, y, z, w] = scaled.map(|v| v / norm);
    Some([
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - z * w),
            2.0 * (x * z + y * w),
        ],
        [
            2.0 * (x * y + z * w),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - x * w),
        ],
        [
            2.0 * (x * z - y * w),
            2.0 * (y * z + x * w),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ])
}

#[cfg(test)]
mod tests {
    use super::{numbers, quaternion_matrix};

    #[test]
    fn vectors_need_every_token_a_number_and_the_exact_count() {
        assert_eq!(numbers(" 0.1\t2e-3  -4 ", 3), Ok(vec![0.1, 2e-3, -4.0]));
        assert_eq!(
            numbers("0.1 junk 0 0.2", 3),
            Err("`junk` is not a number".to_string())
        );
        assert_eq!(
            numbers("0 0 0.2 m", 3),
            Err("`m` is not a number".to_string())
        );
        assert_eq!(
            numbers("0x10 0 0", 3),
            Err("`0x10` is not a number".to_string())
        );
        assert_eq!(numbers("0 0", 3), Err("it has 2".to_string()));
        assert_eq!(numbers("", 4), Err("it has 0".to_string()));
    }

    #[test]
    fn quaternions_are_normalised_rotations() {
        let half = std::f64::consts::FRAC_1_SQRT_2;
        // 90° about z, given at twice its length and tiny.
        for scale in [2.0, 1e-300, 1e300] {
            let r = quaternion_matrix([0.0, 0.0, half * scale, half * scale]).unwrap();
            let rz = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
            for (row, want) in r.iter().zip(rz) {
                for (v, w) in row.iter().zip(want) {
                    assert!((v - w).abs() < 1e-15, "{r:?}");
                }
            }
        }
        assert_eq!(quaternion_matrix([0.0; 4]), None);
        assert_eq!(quaternion_matrix([0.0, 0.0, f64::NAN, 1.0]), None);
        assert_eq!(quaternion_matrix([0.0, 0.0, f64::INFINITY, 1.0]), None);
    }
}

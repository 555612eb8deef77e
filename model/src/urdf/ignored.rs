//! The URDF elements that carry no dynamics, blanked out before urdf-rs
//! reads the file: a link's `<visual>` and `<collision>`, the robot's
//! `<material>`s, a joint's `<calibration>` and `<safety_controller>`.
//! urdf-rs checks them as strictly as the rest (a `<texture/>` without a
//! `filename`, which iCub's and Romeo's published URDFs have, fails the
//! whole file), so a file Pinocchio reads would be refused for its
//! appearance. Blanking keeps every byte offset and line of the rest, so
//! urdf-rs's own messages still point into the user's file.

use std::borrow::Cow;

use super::{UrdfError, nesting};

/// Whether a `child` element of a `parent` element carries no dynamics.
fn is_ignored(parent: &str, child: &str) -> bool {
    matches!(
        (parent, child),
        ("robot", "material")
            | ("link", "visual" | "collision")
            | ("joint", "calibration" | "safety_controller")
    )
}

/// The document as roxmltree reads it (a DTD allowed), or what is wrong
/// with it, at its line and column. A file roxmltree refuses is not
/// well-formed XML (a `<` in an attribute value, a control character),
/// which urdfdom's parser refuses too; urdf-rs's more lenient one would read
/// it without the checks that need the document.
pub(crate) fn document(text: &str) -> Result<roxmltree::Document<'_>, UrdfError> {
    // Before roxmltree, which reads nested elements recursively.
    nesting::check(text)?;
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..roxmltree::ParsingOptions::default()
    };
    // roxmltree's messages end in the position, `at line:column`.
    roxmltree::Document::parse_with_options(text, options).map_err(|e| {
        UrdfError::new(format!(
            "cannot parse the URDF, which is not well-formed XML: {e} (line:column)"
        ))
    })
}

/// Whether `node` is an element without dynamics: a child of `<robot>` or
/// of one of its children that [`is_ignored`] names.
pub(crate) fn is_ignored_element(node: roxmltree::Node) -> bool {
    let Some(parent) = node.parent_element() else {
        return false;
    };
    let level = if parent.parent_element().is_none() {
        "robot"
    } else if parent
        .parent_element()
        .and_then(|p| p.parent_element())
        .is_none()
    {
        parent.tag_name().name()
    } else {
        return false;
    };
    node.is_element() && is_ignored(level, node.tag_name().name())
}

/// `text` with every ignored element of its `document` replaced by spaces
/// (newlines kept).
pub(crate) fn blank<'t>(text: &'t str, document: &roxmltree::Document) -> Cow<'t, str> {
    let ranges: Vec<_> = document
        .descendants()
        .filter(|n| is_ignored_element(*n))
        .map(|n| n.range())
        .collect();
    if ranges.is_empty() {
        return Cow::Borrowed(text);
    }
    let mut bytes = text.as_bytes().to_vec();
    for range in ranges {
        for b in &mut bytes[range] {
            if *b != b'\n' && *b != b'\r' {
                *b = b' ';
            }
        }
    }
    // A blanked range's bytes are all ASCII now and the rest is untouched,
    // so this is UTF-8; were it not, the file is read as it is.
    String::from_utf8(bytes).map_or(Cow::Borrowed(text), Cow::Owned)
}

#[cfg(test)]
mod tests {
    use super::{blank, document};

    fn blank_ignored(text: &str) -> std::borrow::Cow<'_, str> {
        blank(text, &document(text).expect("well-formed"))
    }

    const ARM: &str = r#"<robot name="a">
  <material name="m"><texture/></material>
  <link name="base"><visual><geometry><mesh/></geometry><material name="x"><texture/></material></visual></link>
  <link name="l1">
    <inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    <collision><geometry><box/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><safety_controller k_velocity="x"/>
  </joint>
</robot>"#;

    #[test]
    fn blanks_appearance_and_keeps_lines_and_dynamics() {
        let blanked = blank_ignored(ARM);
        assert_eq!(blanked.len(), ARM.len());
        assert_eq!(blanked.lines().count(), ARM.lines().count());
        for gone in [
            "texture",
            "visual",
            "collision",
            "safety_controller",
            "mesh",
        ] {
            assert!(!blanked.contains(gone), "{gone} is still there:\n{blanked}");
        }
        for kept in [
            "<inertial>",
            "<mass value=\"1\"/>",
            "<limit lower=\"-1\"",
            "<axis",
        ] {
            assert!(blanked.contains(kept), "{kept} is gone:\n{blanked}");
        }
        // urdf-rs refuses the original (a texture without a filename) and reads the rest.
        assert!(urdf_rs::read_from_string(ARM).is_err());
        let robot = urdf_rs::read_from_string(&blanked).expect("the blanked file parses");
        assert_eq!(robot.links[1].inertial.mass.value, 1.0);
    }

    #[test]
    fn refuses_unparsable_and_leaves_plain_documents_alone() {
        let broken = "<robot name=\"a\">\n<link name=\"l\"></robot>";
        let err = document(broken).unwrap_err().to_string();
        assert!(err.contains("at 2:16 (line:column)"), "{err}");
        let plain = "<robot name=\"a\"><link name=\"l\"/></robot>";
        assert!(matches!(
            blank_ignored(plain),
            std::borrow::Cow::Borrowed(_)
        ));
    }
}

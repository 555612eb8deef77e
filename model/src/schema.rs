//! The one schema every front end reads (the derive's attributes, TOML spec
//! files): which keys a joint and a link must give, which DH conventions
//! exist, and the error texts for what is missing or unknown, so the two
//! front ends refuse the same input with the same words.

use crate::spec::Convention;

/// The DH parameters every DH joint gives (none defaults to zero).
pub const DH_KEYS: [&str; 4] = ["theta", "d", "a", "alpha"];

/// The inertial keys every link gives (`inertia` may be a shape).
pub const LINK_KEYS: [&str; 3] = ["mass", "com", "inertia"];

/// The conventions' names as written in a spec.
pub const CONVENTIONS: [&str; 2] = ["standard", "modified"];

/// A joint (1-based `joint`) lacks the DH parameter `key`.
pub fn missing_dh(joint: usize, key: &str) -> String {
    format!(
        "joint {joint} has no `{key}`: every joint gives theta, d, a and alpha (write `{key} = 0` if it is zero)"
    )
}

/// A link (1-based `link`) lacks the inertial key `key`.
pub fn missing_link(link: usize, key: &str) -> String {
    format!("link {link} has no `{key}`: every link gives mass, com and inertia")
}

/// The convention named `name`, or the error text.
pub fn convention(name: &str) -> Result<Convention, String> {
    match name {
        "standard" => Ok(Convention::Standard),
        "modified" => Ok(Convention::Modified),
        other => Err(format!(
            "unknown convention `{other}`: write `standard` (DH, T = Rz Tz Tx Rx) or `modified` (Craig, T = Rx Tx Rz Tz)"
        )),
    }
}

/// How to write an inertia, for errors about one.
pub const INERTIA_HELP: &str = "write `inertia = [ixx, iyy, izz, ixy, ixz, iyz]` (about the centre of mass), a 3×3 tensor, or a solid shape: `box(x, y, z)`, `cylinder(radius, length, x|y|z)`, `sphere(radius)` or `rod(length, x|y|z)` (TOML: `box = [x, y, z]`)";

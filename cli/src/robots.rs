//! The robots symdyn knows by name, and loading a robot named on the command
//! line: a known name or a spec file (`.toml`, `.urdf`).
//!
//! The known robots' spec files (`robots/*.toml`) and their Robotics Toolbox
//! fixtures (`tests/fixtures/*.json`) are embedded in the binary, so the
//! command works from any directory.

use std::path::{Path, PathBuf};

use symdyn_model::Spec;

use crate::error::CliError;
use crate::fixture::Fixture;

/// A robot shipped with symdyn.
pub struct KnownRobot {
    /// Its name, the spec file's stem.
    pub name: &'static str,
    /// One line about it.
    pub about: &'static str,
    /// The spec file's text.
    toml: &'static str,
    /// The fixture file's text.
    fixture: &'static str,
}

macro_rules! known {
    ($name:literal, $about:literal) => {
        KnownRobot {
            name: $name,
            about: $about,
            toml: include_str!(concat!("../../robots/", $name, ".toml")),
            fixture: include_str!(concat!("../../tests/fixtures/", $name, ".json")),
        }
    };
}

/// Every known robot; the study's arm first.
pub static KNOWN: [KnownRobot; 6] = [
    known!(
        "rpr",
        "the study's revolute-prismatic-revolute arm (ERRATA parameters)"
    ),
    known!(
        "puma560",
        "Puma 560 as the Robotics Toolbox ships it, with motor inertia and friction"
    ),
    known!("puma560_nodrive", "Puma 560 links without the drive terms"),
    known!("stanford", "Stanford arm as the Robotics Toolbox ships it"),
    known!(
        "panda",
        "Franka Panda, modified DH, Gaz et al. 2019 identified parameters"
    ),
    known!("pendulum", "a 1-DoF link under gravity (adaptive control)"),
];

/// The names of the known robots.
pub fn known_names() -> Vec<String> {
    KNOWN.iter().map(|r| r.name.to_string()).collect()
}

/// A robot ready to use: its spec, where it came from, and the toolbox
/// fixture when it is a known robot.
pub struct Robot {
    /// The validated spec.
    pub spec: Spec,
    /// `robots/rpr.toml` for a known robot (embedded), the file's path otherwise.
    pub origin: String,
    /// The Robotics Toolbox reference values, for known robots.
    pub fixture: Option<Fixture>,
}

/// Loads `arg`: an existing file or a name ending in `.toml`/`.urdf` is read
/// as a file; anything else must be a known robot's name.
pub fn load(arg: &str) -> Result<Robot, CliError> {
    load_chain(arg, None, None)
}

/// [`load`], with `base_link` and `tip_link` choosing the chain of a URDF
/// (an error for a TOML spec or a known robot, which have no links).
pub fn load_chain(
    arg: &str,
    base_link: Option<&str>,
    tip_link: Option<&str>,
) -> Result<Robot, CliError> {
    let path = Path::new(arg);
    let is_file_name = matches!(
        path.extension().and_then(|e| e.to_str()),
        Some("toml" | "urdf")
    );
    if is_file_name || path.is_file() {
        return load_file(path, base_link, tip_link);
    }
    if base_link.is_some() || tip_link.is_some() {
        return Err(CliError::invalid(
            "--base-link/--tip-link",
            format!("only a URDF file has links to choose; '{arg}' is not a .urdf file"),
        ));
    }
    let known = KNOWN
        .iter()
        .find(|r| r.name == arg)
        .ok_or_else(|| CliError::UnknownName {
            kind: "robot",
            name: arg.to_string(),
            valid: known_names(),
        })?;
    let origin = PathBuf::from(format!("robots/{}.toml", known.name));
    let spec = parse_toml(known.toml, &origin)?;
    let fixture = Fixture::parse(known.fixture, known.name).map_err(CliError::Model)?;
    Ok(Robot {
        spec,
        origin: origin.display().to_string(),
        fixture: Some(fixture),
    })
}

/// Reads a spec (`.toml`) or URDF (`.urdf`) file; for a URDF, `base_link`
/// and `tip_link` pick the chain.
pub fn load_file(
    path: &Path,
    base_link: Option<&str>,
    tip_link: Option<&str>,
) -> Result<Robot, CliError> {
    let text = std::fs::read_to_string(path).map_err(|e| CliError::Spec {
        path: path.to_path_buf(),
        message: format!("cannot read the file: {e}"),
    })?;
    let is_urdf = path.extension().and_then(|e| e.to_str()) == Some("urdf");
    let spec = if is_urdf {
        parse_urdf(&text, path, base_link, tip_link)?
    } else {
        if base_link.is_some() || tip_link.is_some() {
            return Err(CliError::invalid(
                "--base-link/--tip-link",
                "only a URDF file has links to choose; this is a TOML spec",
            ));
        }
        parse_toml(&text, path)?
    };
    Ok(Robot {
        spec,
        origin: path.display().to_string(),
        fixture: None,
    })
}

/// Parses and validates a TOML spec; errors carry the file and the line,
/// column and field the reader names.
fn parse_toml(text: &str, path: &Path) -> Result<Spec, CliError> {
    symdyn_model::toml_spec::from_str(text).map_err(|e| CliError::Spec {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Parses a URDF and reads the chain from `base_link` (default: the root
/// link) to `tip_link` (default: the only leaf link).
fn parse_urdf(
    text: &str,
    path: &Path,
    base_link: Option<&str>,
    tip_link: Option<&str>,
) -> Result<Spec, CliError> {
    let spec_error = |message: String| CliError::Spec {
        path: path.to_path_buf(),
        message,
    };
    let (base, tip) = match (base_link, tip_link) {
        (Some(b), Some(t)) => (b.to_string(), t.to_string()),
        _ => {
            let robot = urdf_rs::read_from_string(text)
                .map_err(|e| spec_error(format!("cannot parse the URDF: {e}")))?;
            let is_child = |l: &str| robot.joints.iter().any(|j| j.child.link == l);
            let is_parent = |l: &str| robot.joints.iter().any(|j| j.parent.link == l);
            let names = |pick: &dyn Fn(&str) -> bool| -> Vec<String> {
                robot
                    .links
                    .iter()
                    .map(|l| l.name.clone())
                    .filter(|l| pick(l))
                    .collect()
            };
            let base = match base_link {
                Some(b) => b.to_string(),
                None => {
                    only(names(&|l| !is_child(l)), "root", "--base-link").map_err(spec_error)?
                }
            };
            let tip = match tip_link {
                Some(t) => t.to_string(),
                None => {
                    only(names(&|l| !is_parent(l)), "leaf", "--tip-link").map_err(spec_error)?
                }
            };
            (base, tip)
        }
    };
    symdyn_model::urdf::from_str(text, &base, &tip).map_err(|e| spec_error(e.to_string()))
}

/// The one element of `links`, or an error that lists them and names the
/// option that picks one.
fn only(mut links: Vec<String>, what: &str, option: &str) -> Result<String, String> {
    match links.len() {
        1 => Ok(links.remove(0)),
        0 => Err(format!("the URDF has no {what} link")),
        _ => Err(format!(
            "the URDF has several {what} links ({}); choose one with {option}",
            links.join(", ")
        )),
    }
}

//! The robots symdyn knows by name, and loading a robot named on the command
//! line: a known name or a spec file (`.toml`, `.urdf`).
//!
//! The known robots' spec files (`robots/*.toml`) and their Robotics Toolbox
//! fixtures (`tests/fixtures/*.json`) are embedded in the binary, so the
//! command works from any directory.

use std::path::{Path, PathBuf};

use symdyn_model::{KEEP_NONPHYSICAL, Spec, urdf};

use crate::cli::ChainArgs;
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

/// Loads `arg`: an existing file or a name ending in `.toml`/`.urdf`/`.xml`
/// is read as a file; anything else must be a known robot's name.
pub fn load(arg: &str) -> Result<Robot, CliError> {
    load_with(arg, &ChainArgs::default())
}

/// [`load`], with the URDF chain and locks the command line gives (an error
/// for anything but a URDF file).
pub fn load_with(arg: &str, chain: &ChainArgs) -> Result<Robot, CliError> {
    let path = Path::new(arg);
    let is_file_name = matches!(
        path.extension().and_then(|e| e.to_str()),
        Some("toml" | "urdf" | "xml")
    );
    if is_file_name || path.is_file() {
        return load_file(path, chain);
    }
    if path.is_dir() && KNOWN.iter().all(|r| r.name != arg) {
        return Err(CliError::Spec {
            path: path.to_path_buf(),
            message: "is a directory: give a robot name, a TOML spec or a URDF file".into(),
        });
    }
    let known = KNOWN
        .iter()
        .find(|r| r.name == arg)
        .ok_or_else(|| CliError::UnknownName {
            kind: "robot",
            name: arg.to_string(),
            valid: known_names(),
        })?;
    no_chain_options(chain, "a known robot is a TOML spec")?;
    let origin = PathBuf::from(format!("robots/{}.toml", known.name));
    let spec = parse_toml(known.toml, &origin, chain.allow_nonphysical)?;
    let fixture = Fixture::parse(known.fixture, known.name).map_err(CliError::Model)?;
    Ok(Robot {
        spec,
        origin: origin.display().to_string(),
        fixture: Some(fixture),
    })
}

/// The chain options apply to URDF files only.
fn no_chain_options(chain: &ChainArgs, what: &str) -> Result<(), CliError> {
    let given = [
        ("--base-link", chain.base_link.is_some()),
        ("--tip-link", chain.tip_link.is_some()),
        ("--lock", !chain.locks.is_empty()),
    ];
    match given.iter().find(|(_, g)| *g) {
        Some((option, _)) => Err(CliError::invalid(
            option,
            format!("only a URDF file has links to choose and joints to lock; {what}"),
        )),
        None => Ok(()),
    }
}

/// Reads a spec (`.toml`) or URDF (`.urdf`, `.xml`) file; for a URDF,
/// `chain` picks the chain and the locks.
pub fn load_file(path: &Path, chain: &ChainArgs) -> Result<Robot, CliError> {
    let spec_error = |message: String| CliError::Spec {
        path: path.to_path_buf(),
        message,
    };
    let extension = path.extension().and_then(|e| e.to_str());
    if !matches!(extension, Some("toml" | "urdf" | "xml")) {
        return Err(spec_error(format!(
            "unknown file extension {}: symdyn reads `.toml` spec files and `.urdf` (or `.xml`) URDF files",
            extension.map_or("(none)".to_string(), |e| format!("`.{e}`"))
        )));
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| spec_error(format!("cannot read the file: {e}")))?;
    let spec = if extension == Some("toml") {
        no_chain_options(chain, "this is a TOML spec")?;
        parse_toml(&text, path, chain.allow_nonphysical)?
    } else {
        parse_urdf(&text, path, chain)?
    };
    Ok(Robot {
        spec,
        origin: path.display().to_string(),
        fixture: None,
    })
}

/// Parses and validates a TOML spec; errors carry the file and the line,
/// column and field the reader names.
fn parse_toml(text: &str, path: &Path, allow_nonphysical: bool) -> Result<Spec, CliError> {
    symdyn_model::toml_spec::read(text, allow_nonphysical).map_err(|e| CliError::Spec {
        path: path.to_path_buf(),
        message: e.to_string().replace(
            KEEP_NONPHYSICAL,
            "set `allow_nonphysical = true` in the spec or pass `--allow-nonphysical`",
        ),
    })
}

/// Parses a URDF and reads the chain from `--base-link` (default: the root
/// link) to `--tip-link` (default: the only leaf link), locking the joints
/// off it.
fn parse_urdf(text: &str, path: &Path, chain: &ChainArgs) -> Result<Spec, CliError> {
    let spec_error = |message: String| CliError::Spec {
        path: path.to_path_buf(),
        message,
    };
    let (roots, leaves) = match (&chain.base_link, &chain.tip_link) {
        (Some(_), Some(_)) => (Vec::new(), Vec::new()),
        _ => urdf::ends(text).map_err(|e| spec_error(e.to_string()))?,
    };
    let base = match &chain.base_link {
        Some(b) => b.clone(),
        None => only(roots, "root", "--base-link").map_err(spec_error)?,
    };
    let tip = match &chain.tip_link {
        Some(t) => t.clone(),
        None => only(leaves, "leaf", "--tip-link").map_err(spec_error)?,
    };
    let options = urdf::Options {
        base_link: base,
        tip_link: tip,
        locks: chain.locks.clone(),
        allow_nonphysical: chain.allow_nonphysical,
    };
    urdf::read(text, &options).map_err(|e| match e.joint() {
        Some(j) if chain.locks.iter().any(|(n, _)| n == j) => {
            CliError::invalid("--lock", format!("{}: {e}", path.display()))
        }
        // A URDF has no key to set: the flag is the only way.
        _ => spec_error(
            e.to_string()
                .replace(KEEP_NONPHYSICAL, "pass `--allow-nonphysical`"),
        ),
    })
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

//! `#[robot(spec = "…")]` and `#[robot(urdf = "…")]`: a robot read at compile
//! time from a file relative to the crate's manifest directory.

use proc_macro2::Span;
use std::path::{Path, PathBuf};
use symdyn_model::Spec;
use symdyn_model::urdf::Options;

use crate::check::UrdfKeys;

/// The absolute path of `path` (relative to `CARGO_MANIFEST_DIR`) and its
/// text; the extension must be one of `extensions`.
fn read(
    path: &Path,
    span: Span,
    what: &str,
    extensions: &[&str],
) -> Result<(String, PathBuf), syn::Error> {
    let extension = path.extension().and_then(|e| e.to_str()).unwrap_or("");
    if !extensions.contains(&extension) {
        let other = if what == "spec" {
            "for a URDF write `urdf = \"….urdf\"`"
        } else {
            "for a TOML spec write `spec = \"….toml\"`"
        };
        return Err(syn::Error::new(
            span,
            format!(
                "`{}`: a {what} file ends in {}; {other}",
                path.display(),
                extensions
                    .iter()
                    .map(|e| format!("`.{e}`"))
                    .collect::<Vec<_>>()
                    .join(" or ")
            ),
        ));
    }
    let base = std::env::var_os("CARGO_MANIFEST_DIR")
        .map(PathBuf::from)
        .unwrap_or_default();
    let full = base.join(path);
    match std::fs::read_to_string(&full) {
        Ok(text) => Ok((text, full)),
        Err(e) => Err(syn::Error::new(
            span,
            format!(
                "cannot read the {what} file `{}`: {e}; the path is relative to the directory of the crate's Cargo.toml",
                path.display()
            ),
        )),
    }
}

/// Loads a TOML spec (validated later, by the derive).
pub fn load_toml(path: &Path, span: Span) -> Result<(Spec, PathBuf), syn::Error> {
    let (text, full) = read(path, span, "spec", &["toml"])?;
    let spec = symdyn_model::toml_spec::parse_unvalidated(&text)
        .map_err(|e| syn::Error::new(span, format!("in `{}`: {e}", path.display())))?;
    Ok((spec, full))
}

/// Loads the chain `base_link → tip_link` of a URDF with its locks
/// (validated later, by the derive); an error about a chain end or a lock
/// points at that key.
pub fn load_urdf(path: &Path, span: Span, keys: &UrdfKeys) -> Result<(Spec, PathBuf), syn::Error> {
    let missing = |key: &str| {
        syn::Error::new(
            span,
            format!(
                "a URDF robot needs the chain's ends: add `base_link = \"…\"` and `tip_link = \"…\"` ({key} is missing)"
            ),
        )
    };
    let (base, base_span) = keys.base_link.clone().ok_or_else(|| missing("base_link"))?;
    let (tip, tip_span) = keys.tip_link.clone().ok_or_else(|| missing("tip_link"))?;
    let (text, full) = read(path, span, "URDF", &["urdf", "xml"])?;
    let options = Options {
        base_link: base.clone(),
        tip_link: tip.clone(),
        locks: keys.locks.iter().map(|(n, v, _)| (n.clone(), *v)).collect(),
        // The attribute's own `allow_nonphysical` key is laid over the spec.
        allow_nonphysical: false,
    };
    let spec = symdyn_model::urdf::read_unvalidated(&text, &options).map_err(|e| {
        let lock = e
            .joint()
            .and_then(|j| keys.locks.iter().find(|(n, _, _)| n == j));
        let at = match (e.link(), lock) {
            (_, Some((_, _, lock_span))) => *lock_span,
            (Some(l), _) if l == base => base_span,
            (Some(l), _) if l == tip => tip_span,
            _ => span,
        };
        syn::Error::new(at, format!("in `{}`: {e}", path.display()))
    })?;
    Ok((spec, full))
}

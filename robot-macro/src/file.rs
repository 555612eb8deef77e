//! `#[robot(spec = "…")]` and `#[robot(urdf = "…")]`: a robot read at compile
//! time from a file relative to the crate's manifest directory.

use proc_macro2::Span;
use std::path::{Path, PathBuf};
use symdyn_model::Spec;

/// The absolute path of `path` (relative to `CARGO_MANIFEST_DIR`) and its text.
fn read(path: &Path, span: Span, what: &str) -> Result<(String, PathBuf), syn::Error> {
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

/// Loads a TOML spec.
pub fn load_toml(path: &Path, span: Span) -> Result<(Spec, PathBuf), syn::Error> {
    let (text, full) = read(path, span, "spec")?;
    let spec = symdyn_model::toml_spec::parse_unvalidated(&text)
        .map_err(|e| syn::Error::new(span, format!("in `{}`: {e}", path.display())))?;
    Ok((spec, full))
}

/// Loads the chain `base_link → tip_link` of a URDF.
pub fn load_urdf(
    path: &Path,
    span: Span,
    base_link: Option<(String, Span)>,
    tip_link: Option<(String, Span)>,
) -> Result<(Spec, PathBuf), syn::Error> {
    let missing = |key: &str| {
        syn::Error::new(
            span,
            format!(
                "a URDF robot needs the chain's ends: add `base_link = \"…\"` and `tip_link = \"…\"` ({key} is missing)"
            ),
        )
    };
    let (base, base_span) = base_link.ok_or_else(|| missing("base_link"))?;
    let (tip, tip_span) = tip_link.ok_or_else(|| missing("tip_link"))?;
    let (text, full) = read(path, span, "URDF")?;
    let spec = symdyn_model::urdf::from_str(&text, &base, &tip).map_err(|e| {
        let at = match e.link() {
            Some(l) if l == base => base_span,
            Some(l) if l == tip => tip_span,
            _ => span,
        };
        syn::Error::new(at, format!("in `{}`: {e}", path.display()))
    })?;
    Ok((spec, full))
}

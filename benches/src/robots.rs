//! The benchmarked robots: their spec files and numeric models.

use std::path::PathBuf;

use symdyn_model::{NumericModel, Spec, toml_spec};

/// Benchmark ids of the robots (`<robot>/<quantity>/<variant>`), with the
/// spec file each numeric model is built from (`robots/<file>.toml`).
pub const ROBOTS: [(&str, &str); 6] = [
    ("rpr", "rpr"),
    ("puma560", "puma560"),
    ("stanford", "stanford"),
    ("panda", "panda"),
    ("general6", "general6"),
    ("general7", "general7"),
];

/// `robots/<file>.toml` in the workspace.
pub fn spec_path(file: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("robots")
        .join(format!("{file}.toml"))
}

/// The validated spec of `robots/<file>.toml`.
pub fn load_spec(file: &str) -> Result<Spec, String> {
    let path = spec_path(file);
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    toml_spec::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// The numeric reference model of `robots/<file>.toml`, built once.
pub fn numeric<const N: usize>(file: &str) -> Result<NumericModel<N>, String> {
    let spec = load_spec(file)?;
    NumericModel::new(&spec).map_err(|e| format!("robots/{file}.toml: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_benchmarked_spec_loads_with_its_dof() {
        for ((_, file), dof) in ROBOTS.iter().zip([3, 6, 6, 7, 6, 7]) {
            assert_eq!(load_spec(file).unwrap().dof(), dof, "{file}");
        }
        assert!(
            load_spec("no_such_robot")
                .unwrap_err()
                .contains("no_such_robot.toml")
        );
    }
}

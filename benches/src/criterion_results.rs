//! Reading criterion's results back: the median time of each benchmark by
//! its full id, from `<criterion dir>/**/new/{benchmark,estimates}.json`
//! (the files `benches/pinocchio/compare.py` reads too).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

/// Median point estimate (ns) of every benchmark under `dir`, by full id.
pub fn medians(dir: &Path) -> Result<BTreeMap<String, f64>, String> {
    let mut out = BTreeMap::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(d) = pending.pop() {
        let entries =
            std::fs::read_dir(&d).map_err(|e| format!("cannot read {}: {e}", d.display()))?;
        for entry in entries {
            let path = entry.map_err(|e| format!("{}: {e}", d.display()))?.path();
            if path.is_dir() {
                if path.file_name().is_some_and(|n| n == "new") {
                    if let Some((id, ns)) = result(&path)? {
                        out.insert(id, ns);
                    }
                } else {
                    pending.push(path);
                }
            }
        }
    }
    Ok(out)
}

/// `(full id, median ns)` of one `new/` directory, `None` if it holds no
/// benchmark result.
fn result(new: &Path) -> Result<Option<(String, f64)>, String> {
    let (benchmark, estimates) = (new.join("benchmark.json"), new.join("estimates.json"));
    if !benchmark.is_file() || !estimates.is_file() {
        return Ok(None);
    }
    let id = json(&benchmark)?
        .get("full_id")
        .and_then(Value::as_str)
        .map(str::to_owned)
        .ok_or_else(|| format!("{}: no `full_id`", benchmark.display()))?;
    let median = json(&estimates)?
        .pointer("/median/point_estimate")
        .and_then(Value::as_f64)
        .ok_or_else(|| format!("{}: no `median.point_estimate`", estimates.display()))?;
    Ok(Some((id, median)))
}

fn json(path: &Path) -> Result<Value, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// `$CARGO_TARGET_DIR/criterion`, or the workspace's `target/criterion`.
pub fn default_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map_or_else(
            || PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"),
            PathBuf::from,
        )
        .join("criterion")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn medians_are_found_by_full_id_at_any_depth() {
        let dir =
            std::env::temp_dir().join(format!("symdyn-benches-criterion-{}", std::process::id()));
        let new = dir.join("rpr_rnea_generated").join("new");
        std::fs::create_dir_all(&new).unwrap();
        std::fs::create_dir_all(dir.join("rpr_rnea_generated").join("base")).unwrap();
        std::fs::write(
            new.join("benchmark.json"),
            r#"{"full_id":"rpr/rnea/generated"}"#,
        )
        .unwrap();
        std::fs::write(
            new.join("estimates.json"),
            r#"{"median":{"point_estimate":41.5}}"#,
        )
        .unwrap();
        let found = medians(&dir).unwrap();
        std::fs::write(new.join("estimates.json"), r#"{"mean":{}}"#).unwrap();
        let err = medians(&dir).unwrap_err();
        std::fs::remove_dir_all(&dir).unwrap();
        assert_eq!(found.len(), 1);
        assert_eq!(found["rpr/rnea/generated"], 41.5);
        assert!(err.contains("median.point_estimate"), "{err}");
    }
}

//! The report's operation counts of the generated functions (what the
//! `*_OPS` constants of a generated robot hold).

use symdyn_model::Spec;

use crate::document::Document;
use crate::error::CliError;
use crate::generate::type_name;

/// The section's blocks for `spec`. Runs code generation, which resets this
/// thread's expression graph.
pub fn section(spec: &Spec) -> Result<Document, CliError> {
    let options = symdyn_codegen::Options::new(type_name(&spec.name));
    let counts = symdyn_codegen::op_counts(spec, &options)
        .map_err(|e| CliError::Model(format!("code generation for the op counts: {e}")))?;
    let mut doc = Document::default();
    doc.paragraph(format!(
        "Arithmetic operations of each function `symdyn generate` emits for '{}' (straight-line code: shared subexpressions computed once, `sin_cos` of each joint once and counted once, exact zeros and ones folded away).",
        spec.name
    ));
    let rows = counts
        .iter()
        .map(|(name, ops)| {
            vec![
                format!("`{name}`"),
                ops.add.to_string(),
                ops.mul.to_string(),
                ops.div.to_string(),
                ops.trig.to_string(),
                ops.sqrt.to_string(),
                ops.atan2.to_string(),
            ]
        })
        .collect();
    doc.table(
        ["function", "add", "mul", "div", "sin/cos", "sqrt", "atan2"]
            .map(String::from)
            .to_vec(),
        rows,
    );
    Ok(doc)
}

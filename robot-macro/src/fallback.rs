//! On error: a stub beside the `compile_error!`s (thiserror's pattern), so
//! code that uses the robot type reports only the real errors.

use proc_macro2::TokenStream;
use syn::DeriveInput;

/// The joint count the `#[dh]` rows give, if there are any.
pub fn rows(input: &DeriveInput) -> Option<usize> {
    let n = input
        .attrs
        .iter()
        .filter(|a| a.path().is_ident(crate::symbol::DH.as_str()))
        .count();
    (n > 0).then_some(n)
}

/// The stub for a failed derive: codegen's stub with the robot's joint
/// count when the rows or the file gave it, else one whose functions are
/// generic over the joint count, so no use of the type adds an error.
pub fn stub(input: &DeriveInput, dof: Option<usize>) -> TokenStream {
    if !input.generics.params.is_empty() {
        return TokenStream::new();
    }
    match dof.or_else(|| rows(input)) {
        Some(n) if (1..=symdyn_model::MAX_DOF).contains(&n) => {
            symdyn_codegen::stub(&input.ident.to_string(), n)
        }
        _ => symdyn_codegen::generic_stub(&input.ident.to_string()),
    }
}

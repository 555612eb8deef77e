//! On error: a stub beside the `compile_error!`s (thiserror's pattern), so
//! code that uses the robot type reports only the real errors.

use proc_macro2::TokenStream;
use syn::DeriveInput;

/// The stub for a failed derive: the robot's associated items with the
/// number of joints its `#[dh]` rows give. A robot from a file whose joint
/// count is unknown gets none.
pub fn stub(input: &DeriveInput) -> TokenStream {
    let dof = input
        .attrs
        .iter()
        .filter(|a| a.path().is_ident("dh"))
        .count();
    if dof == 0 || !input.generics.params.is_empty() {
        return TokenStream::new();
    }
    symdyn_codegen::stub(&input.ident.to_string(), dof)
}

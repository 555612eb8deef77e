//! On error: a stub beside the `compile_error!`s (thiserror's pattern), so
//! code that uses the robot type reports only the real errors.

use proc_macro2::TokenStream;
use quote::quote;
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
        _ => generic_stub(&input.ident),
    }
}

/// The stub of a robot whose joint count is unknown (its file did not
/// parse): the same functions as codegen's stub, generic over `N`.
fn generic_stub(ty: &syn::Ident) -> TokenStream {
    let v = quote!(&::symdyn::nalgebra::SVector<f64, N>);
    let j = quote!(::symdyn::nalgebra::SMatrix<f64, 6, N>);
    let b = quote!(::symdyn::nalgebra::SMatrix<f64, N, N>);
    let tau = quote!(::symdyn::nalgebra::SMatrix<f64, N, 1>);
    let t = quote!(::symdyn::nalgebra::Matrix4<f64>);
    let never = quote! { ::core::unreachable!("the robot derive failed: see the error above") };
    quote! {
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl #ty {
            /// Number of joints (unknown: the derive failed).
            pub const DOF: usize = 0;
            /// Stub (the derive failed).
            pub fn fkine<const N: usize>(q: #v) -> #t { #never }
            /// Stub (the derive failed).
            pub fn frames<const N: usize>(q: #v) -> [#t; N] { #never }
            /// Stub (the derive failed).
            pub fn jacobian<const N: usize>(q: #v) -> #j { #never }
            /// Stub (the derive failed).
            pub fn jacobian_dot<const N: usize>(q: #v, qd: #v) -> #j { #never }
            /// Stub (the derive failed).
            pub fn analytic_jacobian<const N: usize>(q: #v, euler: ::symdyn::Euler) -> ::core::result::Result<#j, ::symdyn::Singularity> { #never }
            /// Stub (the derive failed).
            pub fn analytic_jacobian_dot<const N: usize>(q: #v, qd: #v, euler: ::symdyn::Euler) -> ::core::result::Result<#j, ::symdyn::Singularity> { #never }
            /// Stub (the derive failed).
            pub fn mass_matrix<const N: usize>(q: #v) -> #b { #never }
            /// Stub (the derive failed).
            pub fn mass_matrix_dot<const N: usize>(q: #v, qd: #v) -> #b { #never }
            /// Stub (the derive failed).
            pub fn coriolis<const N: usize>(q: #v, qd: #v) -> #b { #never }
            /// Stub (the derive failed).
            pub fn gravity<const N: usize>(q: #v) -> #tau { #never }
            /// Stub (the derive failed).
            pub fn friction<const N: usize>(qd: #v) -> #tau { #never }
            /// Stub (the derive failed).
            pub fn regressor<const N: usize, const P: usize>(q: #v, qd: #v, qdd: #v) -> ::symdyn::nalgebra::SMatrix<f64, N, P> { #never }
            /// Stub (the derive failed).
            pub fn inverse_dynamics<const N: usize>(q: #v, qd: #v, qdd: #v) -> #tau { #never }
            /// Stub (the derive failed).
            pub fn kinetic_energy<const N: usize>(q: #v, qd: #v) -> f64 { #never }
            /// Stub (the derive failed).
            pub fn potential_energy<const N: usize>(q: #v) -> f64 { #never }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn functions(tokens: TokenStream) -> Vec<String> {
        let item: syn::ItemImpl = syn::parse2(tokens).unwrap();
        item.items
            .iter()
            .filter_map(|i| match i {
                syn::ImplItem::Fn(f) => Some(f.sig.ident.to_string()),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn the_generic_stub_has_codegens_functions() {
        let ty: syn::Ident = syn::parse_quote!(Arm);
        assert_eq!(
            functions(generic_stub(&ty)),
            functions(symdyn_codegen::stub("Arm", 2))
        );
    }
}

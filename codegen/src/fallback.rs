//! The stub emitted beside `compile_error!` when a derive fails: the same
//! associated items, read from the same table as emission, with bodies that
//! cannot run (the crate does not compile), so uses of the robot type do not
//! add a cascade of "no function named …" errors to the real one.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::table::{FUNCTIONS, Shape, parameters, return_type};

/// Stub items for `type_name` with `dof` joints.
pub fn stub(type_name: &str, dof: usize) -> TokenStream {
    let ty = format_ident!("{}", type_name);
    let n = Literal::usize_unsuffixed(dof);
    let never = quote! { ::core::unreachable!("the robot derive failed: see the error above") };
    let functions = FUNCTIONS.iter().map(|d| {
        let name = format_ident!("{}", d.name);
        let params = parameters(d, dof, |_| true);
        let ret = return_type(d.shape, dof);
        quote! {
            /// Stub (the derive failed).
            pub fn #name(#params) -> #ret { #never }
        }
    });
    quote! {
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl #ty {
            /// Number of joints.
            pub const DOF: usize = #n;
            #(#functions)*
        }
    }
}

/// Stub items for a robot whose joint count is unknown (its file did not
/// parse): the same functions, from the same table, generic over the joint
/// count `N` (and the regressor's parameter count `P`), so that no use of
/// the type adds an error of its own.
pub fn generic_stub(type_name: &str) -> TokenStream {
    let ty = format_ident!("{}", type_name);
    let never = quote! { ::core::unreachable!("the robot derive failed: see the error above") };
    let functions = FUNCTIONS.iter().map(|d| {
        let name = format_ident!("{}", d.name);
        let inputs = d.inputs.iter().map(|input| {
            let x = format_ident!("{}", input.name());
            quote! { #x: &::symdyn::nalgebra::SVector<f64, N> }
        });
        let euler =
            matches!(d.shape, Shape::Analytic { .. }).then(|| quote! { euler: ::symdyn::Euler });
        let params = inputs.chain(euler);
        let (generics, ret) = generic_return_type(d.shape);
        quote! {
            /// Stub (the derive failed).
            pub fn #name<#generics>(#(#params),*) -> #ret { #never }
        }
    });
    quote! {
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl #ty {
            /// Number of joints (unknown: the derive failed).
            pub const DOF: usize = 0;
            #(#functions)*
        }
    }
}

/// The const generics and the return type of a function of shape `shape`
/// with the joint count as the const generic `N`.
fn generic_return_type(shape: Shape) -> (TokenStream, TokenStream) {
    let n = quote!(const N: usize);
    let square = quote!(::symdyn::nalgebra::SMatrix<f64, N, N>);
    let jacobian = quote!(::symdyn::nalgebra::SMatrix<f64, 6, N>);
    let pose = quote!(::symdyn::nalgebra::Matrix4<f64>);
    match shape {
        Shape::Scalar => (n, quote!(f64)),
        Shape::Vector => (n, quote!(::symdyn::nalgebra::SVector<f64, N>)),
        Shape::Jacobian => (n, jacobian),
        Shape::Square | Shape::Symmetric => (n, square),
        Shape::Pose => (n, pose),
        Shape::Frames => (n, quote!([#pose; N])),
        Shape::Analytic { .. } => (
            n,
            quote!(::core::result::Result<#jacobian, ::symdyn::Singularity>),
        ),
        Shape::Regressor => (
            quote!(const N: usize, const P: usize),
            quote!(::symdyn::nalgebra::SMatrix<f64, N, P>),
        ),
        Shape::Squares(k) => {
            let m = (0..k).map(|_| &square);
            (n, quote!((#(#m),*)))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symdyn_model::Spec;

    /// Every emitted function has a stub with the same signature.
    #[test]
    fn the_stub_declares_every_emitted_signature() {
        let signatures = |file: syn::File| -> Vec<String> {
            let mut out = Vec::new();
            for item in file.items {
                if let syn::Item::Impl(imp) = item {
                    for it in imp.items {
                        // The public API: a dispatched function's private
                        // body (`…_with`) is no part of it.
                        if let syn::ImplItem::Fn(mut f) = it
                            && matches!(f.vis, syn::Visibility::Public(_))
                        {
                            // `_qd` (unused) and `qd` are the same signature.
                            for arg in &mut f.sig.inputs {
                                if let syn::FnArg::Typed(t) = arg
                                    && let syn::Pat::Ident(p) = &mut *t.pat
                                {
                                    let name = p.ident.to_string();
                                    p.ident = format_ident!("{}", name.trim_start_matches('_'));
                                }
                            }
                            let sig = &f.sig;
                            out.push(quote!(#sig).to_string());
                        }
                    }
                }
            }
            out.sort();
            out
        };
        let generated = crate::generate(&Spec::study_rpr(), &crate::Options::new("Rpr")).unwrap();
        let emitted = signatures(syn::parse2(generated).unwrap());
        let stubbed = signatures(syn::parse2(stub("Rpr", 3)).unwrap());
        assert_eq!(emitted, stubbed);
    }

    /// The generic stub names every function the emitted code has.
    #[test]
    fn the_generic_stub_names_every_emitted_function() {
        let names = |tokens: TokenStream| -> Vec<String> {
            let file: syn::File = syn::parse2(tokens).unwrap();
            let mut out: Vec<String> = file
                .items
                .into_iter()
                .filter_map(|item| match item {
                    syn::Item::Impl(imp) => Some(imp.items),
                    _ => None,
                })
                .flatten()
                .filter_map(|it| match it {
                    syn::ImplItem::Fn(f) if matches!(f.vis, syn::Visibility::Public(_)) => {
                        Some(f.sig.ident.to_string())
                    }
                    _ => None,
                })
                .collect();
            out.sort();
            out
        };
        let generated = crate::generate(&Spec::study_rpr(), &crate::Options::new("Rpr")).unwrap();
        assert_eq!(names(generic_stub("Rpr")), names(generated));
    }
}

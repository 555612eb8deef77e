//! The stub emitted beside `compile_error!` when a derive fails: the same
//! associated items, read from the same table as emission, with bodies that
//! cannot run (the crate does not compile), so uses of the robot type do not
//! add a cascade of "no function named …" errors to the real one.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::table::{FUNCTIONS, parameters, return_type};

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
                        if let syn::ImplItem::Fn(mut f) = it {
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
}

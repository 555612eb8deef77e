//! Stage 3: validate the spec, map validation errors to spans, generate.

use proc_macro2::TokenStream;
use quote::quote;
use symdyn_model::Field;
use syn::DeriveInput;

use crate::check::{self, Checked};
use crate::errors::Errors;
use crate::{fallback, parse};

/// The whole derive: the generated impl, or the errors and a stub.
pub fn derive(input: &DeriveInput) -> TokenStream {
    match try_derive(input) {
        Ok(tokens) => tokens,
        Err(error) => {
            let errors = error.to_compile_error();
            let stub = fallback::stub(input);
            quote! { #errors #stub }
        }
    }
}

fn try_derive(input: &DeriveInput) -> Result<TokenStream, syn::Error> {
    let parsed = parse::parse(input)?;
    let Checked {
        spec,
        options,
        spans,
        files,
    } = check::check(&parsed)?;
    let mut errors = Errors::default();
    let all = spec.validation_errors();
    // An inertia from a shape scales with the mass: a bad mass is the one error.
    let bad_mass = |i: Option<usize>| {
        all.iter()
            .any(|e| e.field() == Field::Mass && e.joint() == i)
    };
    for e in &all {
        if e.field() == Field::Inertia && bad_mass(e.joint()) {
            continue;
        }
        errors.push(spans.of_error(e), e);
    }
    errors.finish(())?;
    let mut tokens = symdyn_codegen::generate(&spec, &options).map_err(|e| {
        syn::Error::new(
            input.ident.span(),
            format!("symdyn code generation failed: {e}"),
        )
    })?;
    // Rebuild when a spec file changes: the compiler tracks `include_bytes!`.
    for file in files {
        let path = file.to_string_lossy().into_owned();
        tokens.extend(quote! { const _: &[u8] = ::core::include_bytes!(#path); });
    }
    Ok(tokens)
}

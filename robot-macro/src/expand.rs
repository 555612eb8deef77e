//! Stage 3: validate the spec, map validation errors to spans, generate.

use proc_macro2::TokenStream;
use quote::quote;
use symdyn_model::Field;
use syn::DeriveInput;

use crate::check::{self, Checked, Failed};
use crate::errors::Errors;
use crate::{fallback, parse};

/// The whole derive: the generated impl, or the errors and a stub.
pub fn derive(input: &DeriveInput) -> TokenStream {
    match try_derive(input) {
        Ok(tokens) => tokens,
        Err(Failed { error, dof }) => {
            let errors = error.to_compile_error();
            let stub = fallback::stub(input, dof);
            quote! { #errors #stub }
        }
    }
}

fn try_derive(input: &DeriveInput) -> Result<TokenStream, Failed> {
    let parsed = parse::parse(input).map_err(|error| Failed {
        error,
        dof: fallback::rows(input),
    })?;
    let Checked {
        spec,
        options,
        spans,
        files,
    } = check::check(&parsed)?;
    let failed = |error| Failed {
        error,
        dof: Some(spec.dof()),
    };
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
        // A file's joints are best known by name.
        let named = match (files.is_empty(), e.joint()) {
            (false, Some(i)) => spec.joints[i]
                .name
                .as_ref()
                .map(|n| format!(" (joint `{n}`)")),
            _ => None,
        };
        errors.push(
            spans.of_error(e),
            format!("{e}{}", named.unwrap_or_default()),
        );
    }
    errors.finish(()).map_err(failed)?;
    let mut tokens = symdyn_codegen::generate(&spec, &options).map_err(|e| {
        failed(syn::Error::new(
            input.ident.span(),
            format!("symdyn code generation failed: {e}"),
        ))
    })?;
    // Rebuild when a spec file changes: the compiler tracks `include_bytes!`.
    for file in files {
        let path = file.to_string_lossy().into_owned();
        tokens.extend(quote! { const _: &[u8] = ::core::include_bytes!(#path); });
    }
    Ok(tokens)
}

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
    let text = symdyn_codegen::generate_text(&spec, &options).map_err(|e| {
        failed(syn::Error::new(
            input.ident.span(),
            format!("symdyn code generation failed: {e}"),
        ))
    })?;
    // Lexed by the compiler in one piece (`proc_macro2`'s `from_str` would
    // first check it with its own lexer, unoptimised in a dev build).
    let mut tokens = lex(&text).map_err(|e| {
        failed(syn::Error::new(
            input.ident.span(),
            format!("symdyn emitted code that does not lex ({e}); please report this robot"),
        ))
    })?;
    // Rebuild when a spec file changes: the compiler tracks `include_bytes!`.
    for file in files {
        let path = file.to_string_lossy().into_owned();
        tokens.extend(quote! { const _: &[u8] = ::core::include_bytes!(#path); });
    }
    Ok(tokens)
}

/// Rust source text as tokens: the compiler's lexer inside the macro, the
/// fallback's elsewhere (the crate's own unit tests).
fn lex(text: &str) -> Result<TokenStream, String> {
    if proc_macro::is_available() {
        text.parse::<proc_macro::TokenStream>()
            .map(TokenStream::from)
            .map_err(|e| e.to_string())
    } else {
        text.parse::<TokenStream>().map_err(|e| e.to_string())
    }
}

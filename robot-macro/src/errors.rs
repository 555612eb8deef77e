//! Collecting every diagnostic of a derive, so the user sees them all at once.

use proc_macro2::Span;

/// The diagnostics found so far, combined with `syn::Error::combine`.
#[derive(Default)]
pub struct Errors(Option<syn::Error>);

impl Errors {
    /// Records `message` at `span`.
    pub fn push(&mut self, span: Span, message: impl std::fmt::Display) {
        self.push_error(syn::Error::new(span, message));
    }

    /// Records `message` underlining all of `tokens` (a whole attribute).
    pub fn push_tokens(
        &mut self,
        tokens: &proc_macro2::TokenStream,
        message: impl std::fmt::Display,
    ) {
        self.push_error(syn::Error::new_spanned(tokens, message));
    }

    /// Records an existing error (possibly itself several).
    pub fn push_error(&mut self, error: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(error),
            None => self.0 = Some(error),
        }
    }

    /// `Err` with everything recorded, or `Ok(value)`.
    pub fn finish<T>(self, value: T) -> Result<T, syn::Error> {
        match self.0 {
            Some(e) => Err(e),
            None => Ok(value),
        }
    }
}

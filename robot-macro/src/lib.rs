//! `#[derive(Robot)]`: closed-form robot kinematics and dynamics at compile time.
//!
//! A thin entry: `parse` reads the attributes into syntax that keeps its
//! spans, `check` gives them meaning (a `symdyn_model::Spec` and codegen
//! options), `expand` validates the spec and runs `symdyn_codegen`, and on
//! any error `fallback` emits a stub beside the `compile_error!`s so the
//! user sees the real errors, not a cascade. The attribute grammar is in the
//! crate README ("Deriving a robot").

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod check;
mod constant;
mod errors;
mod expand;
mod fallback;
mod file;
#[cfg(test)]
mod fuzz;
mod parse;
mod rows;
mod spans;
mod symbol;
mod transform;

use proc_macro::TokenStream;

/// Derives closed-form kinematics and dynamics for a serial robot described by
/// `#[robot(…)]`, `#[dh(…)]` and `#[inertial(…)]` attributes (or a spec/URDF file).
#[proc_macro_derive(Robot, attributes(robot, dh, inertial))]
pub fn derive_robot(input: TokenStream) -> TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    expand::derive(&input).into()
}

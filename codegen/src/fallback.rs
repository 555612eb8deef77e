//! The stub emitted beside `compile_error!` when a derive fails: the same
//! associated items with bodies that cannot run (the crate does not
//! compile), so uses of the robot type do not add a cascade of "no function
//! named …" errors to the real one.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// Stub items for `type_name` with `dof` joints.
pub fn stub(type_name: &str, dof: usize) -> TokenStream {
    let ty = format_ident!("{}", type_name);
    let n = Literal::usize_unsuffixed(dof);
    let v = quote!(&::symdyn::nalgebra::SVector<f64, #n>);
    let m = |r: TokenStream, c: TokenStream| quote!(::symdyn::nalgebra::SMatrix<f64, #r, #c>);
    let six = quote!(6);
    let nn = quote!(#n);
    let (j, b) = (m(six.clone(), nn.clone()), m(nn.clone(), nn.clone()));
    let tau = m(nn.clone(), quote!(1));
    let p = Literal::usize_unsuffixed(10 * dof);
    let y = m(nn.clone(), quote!(#p));
    let t = quote!(::symdyn::nalgebra::Matrix4<f64>);
    let never = quote! { ::core::unreachable!("the robot derive failed: see the error above") };
    quote! {
        #[automatically_derived]
        #[allow(unused_variables, clippy::all)]
        impl #ty {
            /// Number of joints.
            pub const DOF: usize = #n;
            /// Stub (the derive failed).
            pub fn fkine(q: #v) -> #t { #never }
            /// Stub (the derive failed).
            pub fn frames(q: #v) -> [#t; #n] { #never }
            /// Stub (the derive failed).
            pub fn jacobian(q: #v) -> #j { #never }
            /// Stub (the derive failed).
            pub fn jacobian_dot(q: #v, qd: #v) -> #j { #never }
            /// Stub (the derive failed).
            pub fn analytic_jacobian(q: #v, euler: ::symdyn::Euler) -> ::core::result::Result<#j, ::symdyn::Singularity> { #never }
            /// Stub (the derive failed).
            pub fn analytic_jacobian_dot(q: #v, qd: #v, euler: ::symdyn::Euler) -> ::core::result::Result<#j, ::symdyn::Singularity> { #never }
            /// Stub (the derive failed).
            pub fn mass_matrix(q: #v) -> #b { #never }
            /// Stub (the derive failed).
            pub fn mass_matrix_dot(q: #v, qd: #v) -> #b { #never }
            /// Stub (the derive failed).
            pub fn coriolis(q: #v, qd: #v) -> #b { #never }
            /// Stub (the derive failed).
            pub fn gravity(q: #v) -> #tau { #never }
            /// Stub (the derive failed).
            pub fn friction(qd: #v) -> #tau { #never }
            /// Stub (the derive failed).
            pub fn regressor(q: #v, qd: #v, qdd: #v) -> #y { #never }
            /// Stub (the derive failed).
            pub fn inverse_dynamics(q: #v, qd: #v, qdd: #v) -> #tau { #never }
            /// Stub (the derive failed).
            pub fn kinetic_energy(q: #v, qd: #v) -> f64 { #never }
            /// Stub (the derive failed).
            pub fn potential_energy(q: #v) -> f64 { #never }
        }
    }
}

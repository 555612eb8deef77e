//! From a robot spec to closed-form Rust source.
//!
//! Stages, with plain data between them: [`derive`](mod@derive) runs the model's
//! symbolic derivation into [`Outputs`] (one expression per emitted value);
//! `lower` schedules each function's outputs into a straight-line
//! [`code::Body`] (shared subexpressions once, `sin_cos` paired, joint
//! trigonometry at the top); `emit` turns the bodies into tokens. The derive
//! macro, the CLI's `symdyn generate` and a user's `build.rs` all call
//! [`generate`] or [`generate_source`]:
//!
//! ```no_run
//! // build.rs
//! let spec = symdyn_model::Spec::study_rpr();
//! let source = symdyn_codegen::generate_source(&spec, &symdyn_codegen::Options::new("Rpr").with_struct()).unwrap();
//! std::fs::write(std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("rpr.rs"), source).unwrap();
//! ```
//!
//! and `include!(concat!(env!("OUT_DIR"), "/rpr.rs"));` in the crate.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod code;
pub mod derive;
mod emit;
#[cfg(test)]
mod eval;
pub use emit::{Compiled, FunctionOps};
mod fallback;
mod fuse;
mod lower;
pub mod names;
pub mod outputs;
pub mod pairs;
pub mod table;

use std::fmt;

use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use symdyn_model::Spec;

pub use fallback::{generic_stub, stub};
pub use outputs::{Friction, Mat, Outputs};

/// What to generate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Options {
    /// The type the impls are for.
    pub type_name: String,
    /// Emit `regressor`, `PARAMETERS` and the `RegressorModel` impl.
    pub regressor: bool,
    /// Emit `inverse_dynamics_derivatives` and `forward_dynamics_derivatives`
    /// (without them the `RobotModel` methods of those names are the
    /// trait's defaults: central differences of `inverse_dynamics`, and
    /// `−B⁻¹` times those).
    pub derivatives: bool,
    /// Also emit `pub struct TypeName;` with a doc comment (for `build.rs` and
    /// `symdyn generate`; the derive has the user's struct).
    pub emit_struct: bool,
}

impl Options {
    /// Everything, for the type `type_name`, without the struct.
    pub fn new(type_name: impl Into<String>) -> Self {
        Options {
            type_name: type_name.into(),
            regressor: true,
            derivatives: true,
            emit_struct: false,
        }
    }

    /// The same, also emitting the struct.
    pub fn with_struct(mut self) -> Self {
        self.emit_struct = true;
        self
    }
}

/// Why code generation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// The spec does not validate.
    Invalid(String),
    /// The type name is not a Rust identifier.
    TypeName(String),
    /// An output is undefined (a division by an exact zero in the
    /// derivation), in the function `function` when it is known.
    Undefined {
        /// The generated function.
        function: Option<&'static str>,
    },
    /// A constant folded from the spec's numbers is not finite (it
    /// overflowed `f64`), in the function `function` at the local `entry`.
    NonFinite {
        /// The generated function (or constant).
        function: String,
        /// The local or output holding the constant.
        entry: String,
    },
}

impl Error {
    /// An undefined output's error, naming `function` if it does not yet.
    pub(crate) fn in_function(self, name: &'static str) -> Error {
        match self {
            Error::Undefined { function: None } => Error::Undefined {
                function: Some(name),
            },
            other => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Invalid(e) => write!(f, "invalid robot spec: {e}"),
            Error::TypeName(n) => write!(f, "`{n}` is not a Rust type name"),
            Error::Undefined { function } => {
                if let Some(name) = function {
                    write!(f, "`{name}`: ")?;
                }
                write!(
                    f,
                    "an output of the derivation is undefined (a division by an exact zero; \
                     one cause is a B(q) singular at every q: a joint that moves no mass, or two \
                     joints that move the same bodies the same way, such as coaxial revolute \
                     joints with a massless link between them)"
                )
            }
            Error::NonFinite { function, entry } => write!(
                f,
                "`{function}`: a constant folded into `{entry}` is not finite (it overflows f64); \
                 the spec's lengths, masses or inertias are too large"
            ),
        }
    }
}

impl std::error::Error for Error {}

/// The tokens of a robot's impls (and struct, with [`Options::emit_struct`]).
///
/// Runs the symbolic derivation on this thread's expression graph, which it
/// resets first (every `symdyn_expr::Expr` made before is invalid after).
pub fn generate(spec: &Spec, options: &Options) -> Result<TokenStream, Error> {
    generate_with(spec, options, None)
}

/// [`generate`] as Rust source text (unformatted), for the derive: it hands
/// the compiler this one string to lex (`proc_macro::TokenStream::from_str`),
/// where building the function bodies as tokens, or as `proc_macro2` tokens
/// from strings, costs the unoptimised macro of a dev build far more.
pub fn generate_text(spec: &Spec, options: &Options) -> Result<String, Error> {
    let mut bodies = emit::Bodies::default();
    let tokens = generate_with(spec, options, Some(&mut bodies))?;
    match bodies.fill(&tokens.to_string()) {
        Some(text) => Ok(text),
        // A name in the spec holds the placeholders' prefix: the slow path.
        None => Ok(generate(spec, options)?.to_string()),
    }
}

fn generate_with(
    spec: &Spec,
    options: &Options,
    bodies: Option<&mut emit::Bodies>,
) -> Result<TokenStream, Error> {
    if syn::parse_str::<syn::Ident>(&options.type_name).is_err() {
        return Err(Error::TypeName(options.type_name.clone()));
    }
    spec.validate().map_err(|e| Error::Invalid(e.to_string()))?;
    let outputs = derive::outputs(spec, options.regressor, options.derivatives)?;
    let (items, _) = emit::robot(&options.type_name, &outputs, bodies)?;
    let ty = format_ident!("{}", options.type_name);
    let reductions = reductions(spec, &ty);
    if !options.emit_struct {
        return Ok(quote! { #items #reductions });
    }
    let doc = format!(
        "The {} robot ({} joints, {} DH), generated by symdyn from its spec.",
        doc_text(&spec.name),
        spec.dof(),
        match spec.convention {
            symdyn_model::Convention::Standard => "standard",
            symdyn_model::Convention::Modified => "modified",
        }
    );
    Ok(quote! {
        #[doc = #doc]
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
        pub struct #ty;
        #items
        #reductions
    })
}

/// What reading the description locked and merged (a URDF's joints off the
/// chain, the links they carry), as the doc comment of an impl holding the
/// same lines in `REDUCTIONS`; nothing when the description is a chain.
fn reductions(spec: &Spec, ty: &syn::Ident) -> TokenStream {
    let lines = spec.reduction_lines();
    if lines.is_empty() {
        return TokenStream::new();
    }
    let k = proc_macro2::Literal::usize_unsuffixed(lines.len());
    let docs = lines.iter().map(|line| format!(" - {}", doc_text(line)));
    let values = lines.iter().map(|line| proc_macro2::Literal::string(line));
    quote! {
        /// How the robot description was reduced to this chain (Pinocchio's
        /// `buildReducedModel`: joints off the chain locked, the links they
        /// carry merged into the chain link they hang from):
        ///
        #(#[doc = #docs])*
        #[automatically_derived]
        impl #ty {
            /// The reductions listed on this impl, one line each.
            pub const REDUCTIONS: [&'static str; #k] = [#(#values),*];
        }
    }
}

/// A string from the user's files as inert documentation text: quoted with
/// Rust escapes (no newline, carriage return or quote survives raw) and
/// with `*/` broken, so that however the doc attribute is printed (`///`,
/// `/** */` or `#[doc = "…"]`) it cannot end the comment or the string.
pub fn doc_text(s: &str) -> String {
    format!(
        "`{}`",
        s.escape_debug()
            .to_string()
            .replace("*/", "*\\/")
            .replace('`', "'")
    )
}

/// The operation count of every generated function, in emission order
/// (what the `*_OPS` constants hold).
pub fn op_counts(spec: &Spec, options: &Options) -> Result<Vec<emit::FunctionOps>, Error> {
    spec.validate().map_err(|e| Error::Invalid(e.to_string()))?;
    let outputs = derive::outputs(spec, options.regressor, options.derivatives)?;
    Ok(emit::robot(&options.type_name, &outputs, None)?.1)
}

/// The expressions every generated function computes, in emission order,
/// with the [`table::Shape`] their entries are laid out in (friction is not
/// an expression: it is added by the emitted code, see
/// [`Outputs::friction`]). Runs the derivation on this thread's graph,
/// which it resets first; the expressions stay valid until the next reset.
pub fn compiled(spec: &Spec) -> Result<Vec<Compiled>, Error> {
    let every: Vec<&str> = table::FUNCTIONS.iter().map(|d| d.name).collect();
    compiled_named(spec, &every)
}

/// [`compiled`] for the functions named in `names` only (in emission
/// order; a name no function has is an error). The others are not
/// scheduled, so one that cannot be emitted — `forward_dynamics` of a
/// robot kept with a joint that moves no mass, whose `B` is singular at
/// every `q` — does not stop the rest, and the derivatives are derived
/// only when one of them is named.
pub fn compiled_named(spec: &Spec, names: &[&str]) -> Result<Vec<Compiled>, Error> {
    if let Some(unknown) = names
        .iter()
        .find(|name| !table::FUNCTIONS.iter().any(|d| d.name == **name))
    {
        return Err(Error::Invalid(format!(
            "no generated function is named `{unknown}`"
        )));
    }
    spec.validate().map_err(|e| Error::Invalid(e.to_string()))?;
    let derivatives = table::FUNCTIONS
        .iter()
        .any(|d| d.group == table::Group::Derivatives && names.contains(&d.name));
    let outputs = derive::outputs(spec, false, derivatives)?;
    emit::compiled(&outputs, names)
}

/// [`generate`], formatted as a source file with prettyplease.
pub fn generate_source(spec: &Spec, options: &Options) -> Result<String, Error> {
    let tokens = generate(spec, options)?;
    Ok(format(tokens))
}

/// Formats generated tokens as a source file.
pub fn format(tokens: TokenStream) -> String {
    match syn::parse2::<syn::File>(tokens.clone()) {
        Ok(file) => prettyplease::unparse(&file),
        // Emission always produces items; keep the raw tokens if not.
        Err(_) => tokens.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skipping_the_regressor_drops_it_and_its_trait() {
        let mut options = Options::new("Rpr");
        options.regressor = false;
        let source = generate_source(&Spec::study_rpr(), &options).unwrap();
        assert!(!source.contains("fn regressor") && !source.contains("PARAMETERS"));
        assert!(source.contains("::symdyn::__impl_traits!(Rpr, 3);"));
        let full = generate_source(&Spec::study_rpr(), &Options::new("Rpr")).unwrap();
        assert!(
            full.contains("fn regressor") && full.contains("::symdyn::__impl_traits!(Rpr, 3, 30);")
        );
    }

    #[test]
    fn skipping_the_derivatives_drops_them_and_their_trait_methods() {
        let mut options = Options::new("Rpr");
        options.derivatives = false;
        let source = generate_source(&Spec::study_rpr(), &options).unwrap();
        assert!(
            !source.contains("fn inverse_dynamics_derivatives")
                && !source.contains("fn forward_dynamics_derivatives")
        );
        assert!(source.contains("fn forward_dynamics") && source.contains("fn regressor"));
        assert!(source.contains("::symdyn::__impl_traits!(Rpr, 3, 30; no_derivatives);"));
        options.regressor = false;
        let source = generate_source(&Spec::study_rpr(), &options).unwrap();
        assert!(source.contains("::symdyn::__impl_traits!(Rpr, 3; no_derivatives);"));
    }

    /// The derive's text path (bodies as source text, spliced into the
    /// printed tokens) lexes to exactly the tokens of [`generate`].
    #[test]
    fn the_text_path_is_the_token_path() {
        let spec = Spec::study_rpr();
        let options = Options::new("Rpr").with_struct();
        let text = generate_text(&spec, &options).unwrap();
        assert!(!text.contains("__symdyn_body"), "a placeholder was left");
        let lexed: TokenStream = text.parse().unwrap();
        assert_eq!(
            lexed.to_string(),
            generate(&spec, &options).unwrap().to_string()
        );
        // A joint named like a placeholder stays a name.
        let mut spec = Spec::study_rpr();
        spec.joints[0].name = Some("__symdyn_body_00000".into());
        let text = generate_text(&spec, &options).unwrap();
        let lexed: TokenStream = text.parse().unwrap();
        assert_eq!(
            lexed.to_string(),
            generate(&spec, &options).unwrap().to_string()
        );
    }

    /// `compiled_named` gives the named functions, in emission order, with
    /// the expressions `compiled` gives for them; an unknown name is an error.
    #[test]
    fn compiled_named_gives_those_functions_only() {
        let spec = Spec::study_rpr();
        let mut env = symdyn_expr::Env::new();
        for (i, x) in [0.3, -0.1, 0.7].iter().enumerate() {
            env.set(&format!("q{}", i + 1), *x);
        }
        // Each call resets the graph: evaluate before the next.
        let values = |functions: &[Compiled], name: &str| {
            let function = functions.iter().find(|c| c.name == name).unwrap();
            symdyn_expr::eval_many(&function.outputs, &env).unwrap()
        };
        let all = compiled(&spec).unwrap();
        let expected = [values(&all, "fkine"), values(&all, "gravity")];
        let some = compiled_named(&spec, &["gravity", "fkine"]).unwrap();
        let names: Vec<&str> = some.iter().map(|c| c.name).collect();
        assert_eq!(names, ["fkine", "gravity"]);
        assert_eq!([values(&some, "fkine"), values(&some, "gravity")], expected);
        let err = compiled_named(&spec, &["gravity", "no_such"]).unwrap_err();
        assert!(err.to_string().contains("`no_such`"), "{err}");
    }

    #[test]
    fn bad_type_names_and_specs_are_errors() {
        assert_eq!(
            generate(&Spec::study_rpr(), &Options::new("not a type")).unwrap_err(),
            Error::TypeName("not a type".into())
        );
        let mut spec = Spec::study_rpr();
        spec.joints[0].link.mass = -1.0;
        assert!(matches!(
            generate(&spec, &Options::new("Rpr")),
            Err(Error::Invalid(_))
        ));
    }

    /// Names from a user's file land in docs and strings of the generated
    /// code; none of them can add an item.
    #[test]
    fn user_strings_cannot_inject_code() {
        let evil = "*/ fn evil() {} /*\n\"); fn evil2() {} //\r\n#[doc = \"";
        let mut spec = Spec::study_rpr();
        spec.name = evil.into();
        for (k, j) in spec.joints.iter_mut().enumerate() {
            j.name = Some(format!("{evil}{k}"));
        }
        let source = generate_source(&spec, &Options::new("Rpr").with_struct()).unwrap();
        let file = syn::parse_file(&source).unwrap();
        let mut functions = Vec::new();
        for item in &file.items {
            match item {
                syn::Item::Fn(f) => functions.push(f.sig.ident.to_string()),
                syn::Item::Impl(imp) => {
                    for it in &imp.items {
                        if let syn::ImplItem::Fn(f) = it {
                            functions.push(f.sig.ident.to_string());
                        }
                    }
                }
                _ => {}
            }
        }
        assert!(
            !functions.iter().any(|f| f.starts_with("evil")),
            "{functions:?}"
        );
        // Each function of the table, its private body after it when dispatched.
        let public: Vec<&String> = functions.iter().filter(|f| !f.ends_with("_with")).collect();
        let expected: Vec<&str> = table::FUNCTIONS.iter().map(|d| d.name).collect();
        assert_eq!(public, expected);
        for (k, f) in functions.iter().enumerate() {
            if let Some(name) = f.strip_suffix("_with") {
                assert_eq!(functions[k - 1], name, "{functions:?}");
            }
        }
        // The names survive as data: the joint names are string constants.
        assert!(
            source.contains(&format!("{:?}", format!("{evil}0"))),
            "{source}"
        );
    }

    /// A constant that overflows `f64` is an error naming where, not a
    /// panic in the literal printer.
    #[test]
    fn overflowing_constants_are_errors() {
        symdyn_expr::reset();
        let spec = Spec::study_rpr();
        let mut out = derive::outputs(&spec, true, true).unwrap();
        out.gravity[1] += symdyn_expr::Expr::num(1e300) * 1e300;
        match emit::robot("Rpr", &out, None) {
            Err(Error::NonFinite { function, .. }) => assert_eq!(function, "gravity"),
            other => panic!("{:?}", other.map(|_| ())),
        }
        // Through the whole pipeline (validation may catch it first).
        let toml =
            std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/rpr.toml"))
                .unwrap()
                .replacen("a = 0.40", "a = 1e155", 1);
        match symdyn_model::toml_spec::from_str(&toml) {
            Err(e) => assert!(e.to_string().contains("overflows f64"), "{e}"),
            Ok(spec) => {
                let result = std::panic::catch_unwind(|| generate(&spec, &Options::new("Rpr")));
                assert!(matches!(result, Ok(Err(_))), "1e155 must be an error");
            }
        }
    }
}

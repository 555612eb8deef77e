//! Stage 1: the attributes of `#[derive(Robot)]` as plain syntax that keeps
//! its spans.
//!
//! Nothing here knows what a key means; `check.rs` interprets the values.
//! Values are parsed with a small grammar of their own (not `syn::Expr`)
//! because the textbook spelling uses keywords: `inertia = box(0.4, 0.05, 0.05)`.
//!
//! ```text
//! attribute := key [ '=' value | '(' value, … ')' ] , …
//! value     := term (('+' | '-') term)*
//! term      := unary (('*' | '/') unary)*
//! unary     := '-' unary | atom
//! atom      := number | string | ident [ '(' value, … ')' ] | '[' value, … ']' | '(' value ')'
//! ```

use crate::symbol::{DH, INERTIAL, ROBOT};
use proc_macro2::Span;
use syn::ext::IdentExt;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{
    Attribute, DeriveInput, Ident, LitFloat, LitInt, LitStr, Token, bracketed, parenthesized,
};

/// The derive input reduced to what the robot needs.
pub struct Input {
    /// The type the impl is for.
    pub ident: Ident,
    /// `#[robot(...)]` attributes, in order.
    pub robot: Vec<Attr>,
    /// `#[dh(...)]` rows, in order: one per joint.
    pub dh: Vec<Attr>,
    /// `#[inertial(...)]` rows, in order: one per joint.
    pub link: Vec<Attr>,
}

/// One attribute: its whole span (for errors about the row) and its entries.
pub struct Attr {
    /// Span of the whole attribute, `#[dh(...)]` (its first token on
    /// compilers that cannot join spans).
    pub span: Span,
    /// The attribute's tokens, for errors that underline all of it.
    pub tokens: proc_macro2::TokenStream,
    /// The `key = value` entries.
    pub entries: Vec<Entry>,
}

/// `key = value`, or `key(value, …)` (a flag list such as `skip(regressor)`),
/// or a bare `key`.
pub struct Entry {
    /// The key.
    pub key: Ident,
    /// What follows it.
    pub value: EntryValue,
}

/// What follows a key.
pub enum EntryValue {
    /// A bare key: `unchecked`.
    Flag,
    /// `key = value`.
    Value(Value),
    /// `key(…)`: its tokens, read by the key's meaning ([`list_values`] for
    /// `skip(regressor)`, [`assignments`] for `lock(joint = 0.04)`).
    List(proc_macro2::TokenStream, Span),
}

/// `name = value` inside a list, the name an identifier or a string (URDF
/// joint names need not be Rust identifiers).
pub struct Assignment {
    /// The name as written.
    pub name: String,
    /// Where the name is.
    pub name_span: Span,
    /// The value.
    pub value: Value,
}

impl Parse for Assignment {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let (name, name_span) = if input.peek(LitStr) {
            let lit: LitStr = input.parse()?;
            (lit.value(), lit.span())
        } else {
            let ident = Ident::parse_any(input)?;
            (ident.to_string(), ident.span())
        };
        input.parse::<Token![=]>()?;
        Ok(Assignment {
            name,
            name_span,
            value: input.parse()?,
        })
    }
}

/// The comma-separated values of a list entry.
pub fn list_values(tokens: &proc_macro2::TokenStream) -> syn::Result<Vec<Value>> {
    let items = syn::parse::Parser::parse2(
        Punctuated::<Value, Token![,]>::parse_terminated,
        tokens.clone(),
    )?;
    Ok(items.into_iter().collect())
}

/// The comma-separated `name = value` items of a list entry.
pub fn assignments(tokens: &proc_macro2::TokenStream) -> syn::Result<Vec<Assignment>> {
    let items = syn::parse::Parser::parse2(
        Punctuated::<Assignment, Token![,]>::parse_terminated,
        tokens.clone(),
    )?;
    Ok(items.into_iter().collect())
}

impl Entry {
    /// Span of the value (or of the key for a bare flag).
    pub fn value_span(&self) -> Span {
        match &self.value {
            EntryValue::Flag => self.key.span(),
            EntryValue::Value(v) => v.span,
            EntryValue::List(_, span) => *span,
        }
    }
}

/// A value as written, with its span.
#[derive(Clone, Debug)]
pub struct Value {
    /// The syntax.
    pub kind: ValueKind,
    /// Where it was written.
    pub span: Span,
}

/// The syntax of a value.
#[derive(Clone, Debug)]
pub enum ValueKind {
    /// A numeric literal.
    Number(f64),
    /// A string literal.
    Str(String),
    /// A bare identifier: `PI`, `q1`, `modified`.
    Ident(Ident),
    /// A path: `f64::NAN`, `std::f64::consts::PI`.
    Path(String),
    /// `name(args)`: `translate(0, 0, 0.15)`, `box(…)`.
    Call(Ident, Vec<Value>),
    /// `[a, b, c]`.
    List(Vec<Value>),
    /// `-value`.
    Neg(Box<Value>),
    /// `lhs op rhs` for `+ - * /`.
    Binary(Box<Value>, BinOp, Box<Value>),
}

/// A binary operator of the value grammar.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    /// `+`
    Add,
    /// `-`
    Sub,
    /// `*`
    Mul,
    /// `/`
    Div,
}

/// Splits the derive input into its robot attributes; syntax errors are
/// collected rather than returned at the first one.
pub fn parse(input: &DeriveInput) -> Result<Input, syn::Error> {
    let mut errors: Option<syn::Error> = None;
    let mut push = |e: syn::Error| match &mut errors {
        Some(all) => all.combine(e),
        None => errors = Some(e),
    };
    let mut out = Input {
        ident: input.ident.clone(),
        robot: Vec::new(),
        dh: Vec::new(),
        link: Vec::new(),
    };
    match &input.data {
        syn::Data::Struct(_) => {}
        syn::Data::Enum(e) => push(syn::Error::new(
            e.enum_token.span,
            "#[derive(Robot)] needs a struct, not an enum: declare `pub struct Name;`",
        )),
        syn::Data::Union(u) => push(syn::Error::new(
            u.union_token.span,
            "#[derive(Robot)] needs a struct, not a union: declare `pub struct Name;`",
        )),
    }
    if !input.generics.params.is_empty() {
        push(syn::Error::new_spanned(
            &input.generics,
            "#[derive(Robot)] needs a type without generic parameters: declare `pub struct Name;`",
        ));
    }
    for attr in &input.attrs {
        let list = if attr.path().is_ident(ROBOT.as_str()) {
            &mut out.robot
        } else if attr.path().is_ident(DH.as_str()) {
            &mut out.dh
        } else if attr.path().is_ident(INERTIAL.as_str()) {
            &mut out.link
        } else {
            continue;
        };
        match parse_attr(attr) {
            Ok(a) => list.push(a),
            Err(e) => push(e),
        }
    }
    match errors {
        Some(e) => Err(e),
        None => Ok(out),
    }
}

fn parse_attr(attr: &Attribute) -> Result<Attr, syn::Error> {
    let entries = attr.parse_args_with(Punctuated::<Entry, Token![,]>::parse_terminated)?;
    Ok(Attr {
        span: attr.span(),
        tokens: quote::ToTokens::to_token_stream(attr),
        entries: entries.into_iter().collect(),
    })
}

impl Parse for Entry {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let key = Ident::parse_any(input)?;
        let value = if input.peek(Token![=]) {
            input.parse::<Token![=]>()?;
            EntryValue::Value(input.parse()?)
        } else if input.peek(syn::token::Paren) {
            let content;
            let paren = parenthesized!(content in input);
            EntryValue::List(content.parse()?, paren.span.join())
        } else {
            EntryValue::Flag
        };
        Ok(Entry { key, value })
    }
}

impl Parse for Value {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let mut lhs = parse_term(input)?;
        loop {
            let op = if input.peek(Token![+]) {
                input.parse::<Token![+]>()?;
                BinOp::Add
            } else if input.peek(Token![-]) {
                input.parse::<Token![-]>()?;
                BinOp::Sub
            } else {
                return Ok(lhs);
            };
            let rhs = parse_term(input)?;
            lhs = binary(lhs, op, rhs);
        }
    }
}

fn binary(lhs: Value, op: BinOp, rhs: Value) -> Value {
    let span = lhs.span.join(rhs.span).unwrap_or(lhs.span);
    Value {
        kind: ValueKind::Binary(Box::new(lhs), op, Box::new(rhs)),
        span,
    }
}

fn parse_term(input: ParseStream) -> syn::Result<Value> {
    let mut lhs = parse_unary(input)?;
    loop {
        let op = if input.peek(Token![*]) {
            input.parse::<Token![*]>()?;
            BinOp::Mul
        } else if input.peek(Token![/]) {
            input.parse::<Token![/]>()?;
            BinOp::Div
        } else {
            return Ok(lhs);
        };
        let rhs = parse_unary(input)?;
        lhs = binary(lhs, op, rhs);
    }
}

fn parse_unary(input: ParseStream) -> syn::Result<Value> {
    if input.peek(Token![-]) {
        let minus = input.parse::<Token![-]>()?;
        let inner = parse_unary(input)?;
        let span = minus.span.join(inner.span).unwrap_or(inner.span);
        return Ok(Value {
            kind: ValueKind::Neg(Box::new(inner)),
            span,
        });
    }
    parse_atom(input)
}

fn parse_atom(input: ParseStream) -> syn::Result<Value> {
    let lookahead = input.lookahead1();
    if lookahead.peek(LitFloat) {
        let lit: LitFloat = input.parse()?;
        let value = lit.base10_parse::<f64>()?;
        Ok(Value {
            kind: ValueKind::Number(value),
            span: lit.span(),
        })
    } else if lookahead.peek(LitInt) {
        let lit: LitInt = input.parse()?;
        let value = lit.base10_parse::<f64>()?;
        Ok(Value {
            kind: ValueKind::Number(value),
            span: lit.span(),
        })
    } else if lookahead.peek(LitStr) {
        let lit: LitStr = input.parse()?;
        Ok(Value {
            kind: ValueKind::Str(lit.value()),
            span: lit.span(),
        })
    } else if lookahead.peek(syn::token::Bracket) {
        let content;
        let bracket = bracketed!(content in input);
        let items = Punctuated::<Value, Token![,]>::parse_terminated(&content)?;
        Ok(Value {
            kind: ValueKind::List(items.into_iter().collect()),
            span: bracket.span.join(),
        })
    } else if lookahead.peek(syn::token::Paren) {
        let content;
        parenthesized!(content in input);
        content.parse()
    } else if lookahead.peek(Ident::peek_any) {
        let ident = Ident::parse_any(input)?;
        if input.peek(Token![::]) {
            let mut path = ident.to_string();
            let mut span = ident.span();
            while input.peek(Token![::]) {
                input.parse::<Token![::]>()?;
                let segment = Ident::parse_any(input)?;
                span = span.join(segment.span()).unwrap_or(span);
                path = format!("{path}::{segment}");
            }
            return Ok(Value {
                kind: ValueKind::Path(path),
                span,
            });
        }
        if input.peek(syn::token::Paren) {
            let content;
            let paren = parenthesized!(content in input);
            let args = Punctuated::<Value, Token![,]>::parse_terminated(&content)?;
            let span = ident
                .span()
                .join(paren.span.close())
                .unwrap_or(ident.span());
            Ok(Value {
                kind: ValueKind::Call(ident, args.into_iter().collect()),
                span,
            })
        } else {
            Ok(Value {
                span: ident.span(),
                kind: ValueKind::Ident(ident),
            })
        }
    } else {
        Err(lookahead.error())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn value(src: &str) -> Value {
        syn::parse_str::<Value>(src).unwrap()
    }

    fn show(v: &Value) -> String {
        match &v.kind {
            ValueKind::Number(x) => format!("{x}"),
            ValueKind::Str(s) => format!("{s:?}"),
            ValueKind::Ident(i) => i.to_string(),
            ValueKind::Path(p) => p.clone(),
            ValueKind::Call(f, args) => {
                let args: Vec<_> = args.iter().map(show).collect();
                format!("{f}({})", args.join(", "))
            }
            ValueKind::List(items) => {
                let items: Vec<_> = items.iter().map(show).collect();
                format!("[{}]", items.join(", "))
            }
            ValueKind::Neg(inner) => format!("(-{})", show(inner)),
            ValueKind::Binary(l, op, r) => {
                let op = match op {
                    BinOp::Add => "+",
                    BinOp::Sub => "-",
                    BinOp::Mul => "*",
                    BinOp::Div => "/",
                };
                format!("({} {op} {})", show(l), show(r))
            }
        }
    }

    #[test]
    fn precedence_and_associativity_follow_arithmetic() {
        assert_eq!(show(&value("PI/2 + q3")), "((PI / 2) + q3)");
        assert_eq!(show(&value("1 - 2 - 3")), "((1 - 2) - 3)");
        assert_eq!(show(&value("-PI/3")), "((-PI) / 3)");
        assert_eq!(show(&value("2 * (0.3 + q2)")), "(2 * (0.3 + q2))");
    }

    #[test]
    fn keywords_calls_and_lists_are_values() {
        assert_eq!(
            show(&value("box(0.40, 0.05, 0.05)")),
            "box(0.4, 0.05, 0.05)"
        );
        assert_eq!(show(&value("[0, 0, -9.81]")), "[0, 0, (-9.81)]");
        assert_eq!(
            show(&value("translate(0, 0, 0.15) * rpy(0, 0, PI)")),
            "(translate(0, 0, 0.15) * rpy(0, 0, PI))"
        );
        assert_eq!(show(&value("\"robots/rpr.toml\"")), "\"robots/rpr.toml\"");
    }

    #[test]
    fn entries_are_keys_with_values_lists_or_flags() {
        let attr: syn::Attribute = syn::parse_quote!(#[robot(skip(regressor, coriolis), unchecked, gravity = [0, 0, -9.81])]);
        let parsed = parse_attr(&attr).unwrap();
        let keys: Vec<_> = parsed.entries.iter().map(|e| e.key.to_string()).collect();
        assert_eq!(keys, ["skip", "unchecked", "gravity"]);
        assert!(
            matches!(&parsed.entries[0].value, EntryValue::List(items, _) if list_values(items).unwrap().len() == 2)
        );
        assert!(matches!(parsed.entries[1].value, EntryValue::Flag));
        let attr: syn::Attribute =
            syn::parse_quote!(#[robot(lock(finger = 0.04, "odd-name" = -PI/2))]);
        let parsed = parse_attr(&attr).unwrap();
        let EntryValue::List(items, _) = &parsed.entries[0].value else {
            panic!()
        };
        let locks = assignments(items).unwrap();
        assert_eq!(locks[0].name, "finger");
        assert_eq!(locks[1].name, "odd-name");
        assert_eq!(show(&locks[1].value), "((-PI) / 2)");
        assert_eq!(show(&value("f64::NAN")), "f64::NAN");
    }

    #[test]
    fn syntax_errors_of_all_attributes_are_collected() {
        let input: DeriveInput = syn::parse_quote! {
            #[dh(theta = , d = 0)]
            #[inertial(mass = 1 2)]
            struct R;
        };
        let err = parse(&input).err().unwrap();
        assert_eq!(err.into_iter().count(), 2);
    }
}

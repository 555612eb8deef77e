//! The straight-line program of one generated function, as plain data close
//! to the Rust it becomes: named `let`s in topological order, then outputs.
//!
//! Built from an expression schedule by `lower.rs`; turned into tokens by
//! [`Code::tokens`] and counted by [`Body::op_count`] (the counts describe
//! exactly the code that is emitted).

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

use crate::pairs::Lanes;

/// A scalar expression of emitted code.
#[derive(Clone, Debug, PartialEq)]
pub enum Code {
    /// A numeric literal.
    Num(f64),
    /// A local: an input (`q1`), a temporary (`t4`) or a sine/cosine (`s1`).
    Var(String),
    /// `±a ± b ± …` (`true` = subtracted).
    Sum(Vec<(bool, Code)>),
    /// `a * b * …`.
    Product(Vec<Code>),
    /// `a / b`.
    Div(Box<Code>, Box<Code>),
    /// `a·b + c` as the body's `A: ::symdyn::simd::MulAdd` computes it,
    /// `A::mul_add(a, b, c)` (see `fuse.rs`).
    MulAdd(Box<Code>, Box<Code>, Box<Code>),
    /// `-a`.
    Neg(Box<Code>),
    /// `sqrt(a)`.
    Sqrt(Box<Code>),
    /// `sin(a)` not paired with a cosine.
    Sin(Box<Code>),
    /// `cos(a)` not paired with a sine.
    Cos(Box<Code>),
    /// `atan2(y, x)`.
    Atan2(Box<Code>, Box<Code>),
    /// `|a|`.
    Abs(Box<Code>),
    /// Coulomb friction of a joint speed: `pos` if `speed > 0`, `neg` if
    /// `speed < 0`, else 0.
    Coulomb {
        /// The joint speed's local.
        speed: String,
        /// Torque for positive speed.
        pos: f64,
        /// Torque for negative speed.
        neg: f64,
    },
}

/// One statement of a body.
#[derive(Clone, Debug, PartialEq)]
pub enum Let {
    /// `let name = value;`
    Value(String, Code),
    /// `let (sin, cos) = sin_cos(arg);`
    SinCos(String, String, Code),
    /// `let ([sin…], [cos…]) = sin_cos_array([arg…]);`: the joint angles'
    /// sines and cosines in one vectorised call (`_` for an unused one).
    SinCosArray {
        /// Each lane's sine, cosine and angle.
        lanes: Vec<(String, String, Code)>,
        /// In a body generic over `A: ::symdyn::simd::MulAdd`: the call is
        /// `sin_cos_array_with::<A, _>`, its polynomials formed by `A`.
        fused: bool,
    },
    /// `let vector = value; let [a, b] = vector.to_array();`: two values of
    /// one shape computed in the lanes of one `f64x2` (see `pairs.rs`).
    Pair {
        /// The vector's local, when a later pair reads it whole.
        vector: Option<String>,
        /// The lanes' scalar locals (`_` for one nothing reads as a scalar).
        names: [String; 2],
        /// The two-lane expression.
        value: Lanes,
        /// The scalar expression of each lane, as before pairing.
        lanes: [Code; 2],
    },
}

impl Let {
    /// The locals this statement defines.
    pub fn names(&self) -> Vec<&str> {
        match self {
            Let::Value(n, _) => vec![n.as_str()],
            Let::SinCos(s, c, _) => vec![s.as_str(), c.as_str()],
            Let::SinCosArray { lanes, .. } => lanes
                .iter()
                .flat_map(|(s, c, _)| [s.as_str(), c.as_str()])
                .collect(),
            Let::Pair { vector, names, .. } => names
                .iter()
                .map(String::as_str)
                .chain(vector.as_deref())
                .collect(),
        }
    }

    /// The locals this statement reads.
    pub fn reads(&self) -> Vec<&str> {
        let mut out = Vec::new();
        for v in self.values() {
            v.for_each_var(&mut |name| out.push(name));
        }
        out
    }

    /// The scalar expressions this statement computes.
    pub fn values(&self) -> Vec<&Code> {
        match self {
            Let::Value(_, c) | Let::SinCos(_, _, c) => vec![c],
            Let::SinCosArray { lanes, .. } => lanes.iter().map(|l| &l.2).collect(),
            Let::Pair { lanes, .. } => lanes.iter().collect(),
        }
    }
}

impl Code {
    /// Calls `f` with every local this expression reads.
    pub fn for_each_var<'a>(&'a self, f: &mut impl FnMut(&'a str)) {
        match self {
            Code::Num(_) => {}
            Code::Var(v) | Code::Coulomb { speed: v, .. } => f(v),
            Code::Sum(ts) => ts.iter().for_each(|t| t.1.for_each_var(f)),
            Code::Product(fs) => fs.iter().for_each(|c| c.for_each_var(f)),
            Code::Div(a, b) | Code::Atan2(a, b) => {
                a.for_each_var(f);
                b.for_each_var(f);
            }
            Code::MulAdd(a, b, c) => {
                a.for_each_var(f);
                b.for_each_var(f);
                c.for_each_var(f);
            }
            Code::Neg(a) | Code::Sqrt(a) | Code::Sin(a) | Code::Cos(a) | Code::Abs(a) => {
                a.for_each_var(f)
            }
        }
    }
}

/// A function body: statements, then the values the function returns.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Body {
    /// Statements in order.
    pub lets: Vec<Let>,
    /// One value per requested output, in request order.
    pub outputs: Vec<Code>,
}

/// Arithmetic operations of emitted code: the one operation count of the
/// project (a `sin_cos` pair counts once).
pub type Ops = symdyn_expr::OpCount;

/// The `::symdyn::OpCount { … }` literal of `ops`.
pub fn op_count_tokens(ops: &Ops) -> TokenStream {
    let Ops {
        add,
        mul,
        div,
        trig,
        sqrt,
        atan2,
    } = *ops;
    let [add, mul, div, trig, sqrt, atan2] =
        [add, mul, div, trig, sqrt, atan2].map(Literal::u32_unsuffixed);
    quote! {
        ::symdyn::OpCount { add: #add, mul: #mul, div: #div, trig: #trig, sqrt: #sqrt, atan2: #atan2 }
    }
}

impl Body {
    /// Operations of the statements and of the outputs.
    pub fn op_count(&self) -> Ops {
        let mut ops = Ops::default();
        for l in &self.lets {
            ops += match l {
                Let::Value(_, c) => c.op_count(),
                Let::SinCos(_, _, arg) => {
                    arg.op_count()
                        + Ops {
                            trig: 1,
                            ..Ops::default()
                        }
                }
                // One lane per angle: counted as that many `sin_cos`.
                Let::SinCosArray { lanes, .. } => lanes.iter().fold(Ops::default(), |acc, l| {
                    acc + l.2.op_count()
                        + Ops {
                            trig: 1,
                            ..Ops::default()
                        }
                }),
                // Each lane's operations, as the scalar statements had them.
                Let::Pair { lanes, .. } => lanes[0].op_count() + lanes[1].op_count(),
            };
        }
        for o in &self.outputs {
            ops += o.op_count();
        }
        ops
    }

    /// The name of the first `let` (or `output k`) holding a constant that
    /// is not finite (a folded constant that overflowed `f64`): such code
    /// cannot be emitted.
    pub fn first_non_finite(&self) -> Option<String> {
        for l in &self.lets {
            let values: Vec<(&String, &Code)> = match l {
                Let::Value(name, value) | Let::SinCos(name, _, value) => vec![(name, value)],
                Let::SinCosArray { lanes, .. } => lanes.iter().map(|l| (&l.0, &l.2)).collect(),
                Let::Pair { names, lanes, .. } => names.iter().zip(lanes).collect(),
            };
            if let Some((name, _)) = values.iter().find(|(_, v)| !v.is_finite()) {
                return Some((*name).clone());
            }
        }
        self.outputs
            .iter()
            .position(|o| !o.is_finite())
            .map(|k| format!("output {}", k + 1))
    }

    /// The statements as tokens.
    ///
    /// Each `let` opens a lexical scope inside the previous one, and
    /// rustc's debug info nests them: a function of about 2 500 `let`s
    /// crashes LLVM's DWARF writer in a debug build (SIGSEGV, its recursion
    /// over nested scopes; a 12-joint arm's `C` has 3 300). Beyond
    /// [`PLAIN_LETS`] statements the values are therefore declared
    /// [`DECLARED_TOGETHER`] at a time, `let (t1, t2, …);`, and assigned in
    /// order, which keeps the nesting to one scope per group.
    ///
    /// The statements are written as source text and parsed once: in a
    /// procedural macro every token built one at a time crosses the bridge
    /// to the compiler, which was a third of a 7-DoF derive. (The derive
    /// itself takes [`Body::let_source`]: `proc_macro2` checks a string
    /// with its own lexer before the compiler's, unoptimised in a dev build.)
    pub fn let_tokens(&self) -> TokenStream {
        parse(&self.let_source())
    }

    /// The statements of [`Body::let_tokens`] as source text.
    pub fn let_source(&self) -> String {
        let mut out = String::new();
        if self.lets.iter().any(|l| matches!(l, Let::Pair { .. })) {
            out.push_str("use ::symdyn::f64x2;\n");
        }
        if self.lets.len() <= PLAIN_LETS {
            for l in &self.lets {
                l.write(&mut out);
            }
            return out;
        }
        for group in self.lets.chunks(DECLARED_TOGETHER) {
            let names: Vec<&str> = group
                .iter()
                .filter_map(|l| match l {
                    Let::Value(name, _) => Some(name.as_str()),
                    Let::SinCos(..) | Let::SinCosArray { .. } | Let::Pair { .. } => None,
                })
                .collect();
            if !names.is_empty() {
                out.push_str("let (");
                for name in names {
                    out.push_str(name);
                    out.push_str(", ");
                }
                out.push_str(");\n");
            }
            for l in group {
                match l {
                    Let::Value(name, value) => {
                        out.push_str(name);
                        out.push_str(" = ");
                        value.write(&mut out);
                        out.push_str(";\n");
                    }
                    Let::SinCos(..) | Let::SinCosArray { .. } | Let::Pair { .. } => {
                        l.write(&mut out)
                    }
                }
            }
        }
        out
    }
}

/// Tokens of source text this module wrote (always valid Rust).
fn parse(source: &str) -> TokenStream {
    source
        .parse()
        .unwrap_or_else(|e| unreachable!("emitted code does not lex ({e}): {source}"))
}

/// Most statements a body emits as plain `let`s (see [`Body::let_tokens`]).
pub const PLAIN_LETS: usize = 1024;

/// Values declared by one `let (…);` in a longer body.
pub const DECLARED_TOGETHER: usize = 256;

impl Let {
    /// The statement as a `let`, in source text.
    fn write(&self, out: &mut String) {
        match self {
            Let::Value(name, value) => {
                out.push_str("let ");
                out.push_str(name);
                out.push_str(" = ");
                value.write(out);
            }
            Let::SinCos(s, c, arg) => {
                out.push_str(&format!("let ({s}, {c}) = ::symdyn::math::sin_cos("));
                arg.write(out);
                out.push(')');
            }
            Let::SinCosArray { lanes, fused } => {
                let names = |pick: fn(&(String, String, Code)) -> &String| {
                    lanes
                        .iter()
                        .map(pick)
                        .cloned()
                        .collect::<Vec<_>>()
                        .join(", ")
                };
                out.push_str(&format!(
                    "let ([{}], [{}]) = ::symdyn::math::{}([",
                    names(|l| &l.0),
                    names(|l| &l.1),
                    if *fused {
                        "sin_cos_array_with::<A, _>"
                    } else {
                        "sin_cos_array"
                    }
                ));
                for (i, lane) in lanes.iter().enumerate() {
                    if i > 0 {
                        out.push_str(", ");
                    }
                    lane.2.write(out);
                }
                out.push_str("])");
            }
            Let::Pair {
                vector,
                names: [a, b],
                value,
                ..
            } => {
                let unpack = |out: &mut String| out.push_str(&format!("let [{a}, {b}] = "));
                match vector {
                    Some(p) => {
                        out.push_str(&format!("let {p} = "));
                        value.write(out);
                        if a != "_" || b != "_" {
                            out.push_str(";\n");
                            unpack(out);
                            out.push_str(&format!("{p}.to_array()"));
                        }
                    }
                    None => {
                        unpack(out);
                        out.push('(');
                        value.write(out);
                        out.push_str(").to_array()");
                    }
                }
            }
        }
        out.push_str(";\n");
    }
}

/// A local variable's identifier.
pub fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

/// An `f64` literal (always with a decimal point or exponent). A value
/// that is not finite has no literal: emission checks for it first
/// ([`Body::first_non_finite`]) and reports an error; here it becomes the
/// `f64` constant, never a panic.
pub fn float(x: f64) -> TokenStream {
    let mut out = String::new();
    write_float(x, &mut out);
    parse(&out)
}

/// [`float`] in source text: `Display` of the magnitude (shortest
/// round-trip digits, never an exponent), `.0` appended to an integer.
fn write_float(x: f64, out: &mut String) {
    if x.is_nan() {
        out.push_str("f64::NAN");
        return;
    }
    if x.is_infinite() {
        out.push_str(if x > 0.0 {
            "f64::INFINITY"
        } else {
            "f64::NEG_INFINITY"
        });
        return;
    }
    if x.is_sign_negative() && x != 0.0 {
        out.push('-');
    }
    let digits = x.abs().to_string();
    out.push_str(&digits);
    if !digits.contains('.') {
        out.push_str(".0");
    }
}

/// Operator precedence of a node as printed (higher binds tighter).
fn precedence(c: &Code) -> u8 {
    match c {
        Code::Sum(terms) if terms.len() > 1 || terms.first().is_some_and(|t| t.0) => 1,
        Code::Sum(_) => 3,
        Code::Product(_) | Code::Div(..) => 2,
        Code::Neg(_) => 2,
        Code::Num(x) if *x < 0.0 => 2,
        _ => 3,
    }
}

impl Code {
    /// `false` when some constant in the expression is infinite or NaN.
    pub fn is_finite(&self) -> bool {
        match self {
            Code::Num(x) => x.is_finite(),
            Code::Var(_) => true,
            Code::Coulomb { pos, neg, .. } => pos.is_finite() && neg.is_finite(),
            Code::Sum(ts) => ts.iter().all(|t| t.1.is_finite()),
            Code::Product(fs) => fs.iter().all(Code::is_finite),
            Code::Div(a, b) | Code::Atan2(a, b) => a.is_finite() && b.is_finite(),
            Code::MulAdd(a, b, c) => a.is_finite() && b.is_finite() && c.is_finite(),
            Code::Neg(a) | Code::Sqrt(a) | Code::Sin(a) | Code::Cos(a) | Code::Abs(a) => {
                a.is_finite()
            }
        }
    }

    /// Operations to evaluate this expression once.
    pub fn op_count(&self) -> Ops {
        let one = |f: fn(&mut Ops)| {
            let mut o = Ops::default();
            f(&mut o);
            o
        };
        match self {
            Code::Num(_) | Code::Var(_) | Code::Coulomb { .. } => Ops::default(),
            Code::Sum(terms) => {
                let inner = terms
                    .iter()
                    .fold(Ops::default(), |acc, t| acc + t.1.op_count());
                inner
                    + Ops {
                        add: terms.len().saturating_sub(1) as u32,
                        ..Ops::default()
                    }
            }
            Code::Product(fs) => {
                let inner = fs.iter().fold(Ops::default(), |acc, f| acc + f.op_count());
                inner
                    + Ops {
                        mul: fs.len().saturating_sub(1) as u32,
                        ..Ops::default()
                    }
            }
            Code::Div(a, b) => a.op_count() + b.op_count() + one(|o| o.div = 1),
            // Counted as the multiplication and the addition it fuses, so
            // that fusing leaves a body's count as it was.
            Code::MulAdd(a, b, c) => {
                a.op_count()
                    + b.op_count()
                    + c.op_count()
                    + Ops {
                        mul: 1,
                        add: 1,
                        ..Ops::default()
                    }
            }
            Code::Neg(a) | Code::Abs(a) => a.op_count(),
            Code::Sqrt(a) => a.op_count() + one(|o| o.sqrt = 1),
            Code::Sin(a) | Code::Cos(a) => a.op_count() + one(|o| o.trig = 1),
            Code::Atan2(y, x) => y.op_count() + x.op_count() + one(|o| o.atan2 = 1),
        }
    }

    /// The expression as Rust tokens, parenthesised where precedence needs it.
    pub fn tokens(&self) -> TokenStream {
        let mut out = String::new();
        self.write(&mut out);
        parse(&out)
    }

    /// The expression as Rust source text, parenthesised where precedence
    /// needs it.
    pub fn write(&self, out: &mut String) {
        // `inner` wraps a sub-expression that binds looser than `level`.
        let inner = |c: &Code, level: u8, out: &mut String| {
            if precedence(c) < level {
                out.push('(');
                c.write(out);
                out.push(')');
            } else {
                c.write(out);
            }
        };
        let call = |function: &str, args: &[&Code], out: &mut String| {
            out.push_str("::symdyn::math::");
            out.push_str(function);
            out.push('(');
            for (i, a) in args.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                a.write(out);
            }
            out.push(')');
        };
        match self {
            Code::Num(x) => write_float(*x, out),
            Code::Var(name) => out.push_str(name),
            Code::Sum(terms) => {
                for (i, (negative, term)) in terms.iter().enumerate() {
                    match (i, negative) {
                        (0, false) => {}
                        (0, true) => out.push_str("- "),
                        (_, false) => out.push_str(" + "),
                        (_, true) => out.push_str(" - "),
                    }
                    // A term after `-` binds tighter than a sum: `a - (b + c)`;
                    // a sum after `+` is kept whole, `a + (b + c)`, as the
                    // fused bodies' trees of partial sums are built.
                    let level = if *negative || (i > 0 && matches!(term, Code::Sum(_))) {
                        2
                    } else {
                        1
                    };
                    inner(term, level, out);
                }
            }
            Code::Product(fs) => {
                for (i, f) in fs.iter().enumerate() {
                    if i > 0 {
                        out.push_str(" * ");
                    }
                    inner(f, 3, out);
                }
            }
            Code::Div(a, b) => {
                inner(a, 2, out);
                out.push_str(" / ");
                inner(b, 3, out);
            }
            Code::Neg(a) => {
                out.push_str("- ");
                inner(a, 3, out);
            }
            Code::Sqrt(a) => call("sqrt", &[a], out),
            Code::Sin(a) => call("sin", &[a], out),
            Code::Cos(a) => call("cos", &[a], out),
            Code::Atan2(y, x) => call("atan2", &[y, x], out),
            Code::MulAdd(a, b, c) => {
                out.push_str("A::mul_add(");
                for (i, x) in [a, b, c].into_iter().enumerate() {
                    if i > 0 {
                        out.push_str(", ");
                    }
                    x.write(out);
                }
                out.push(')');
            }
            Code::Abs(a) => call("abs", &[a], out),
            Code::Coulomb { speed, pos, neg } => {
                out.push_str(&format!("(if {speed} > 0.0 {{ "));
                write_float(*pos, out);
                out.push_str(&format!(" }} else if {speed} < 0.0 {{ "));
                write_float(*neg, out);
                out.push_str(" } else { 0.0 })");
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(s: &str) -> Code {
        Code::Var(s.into())
    }

    fn text(c: &Code) -> String {
        c.tokens().to_string()
    }

    #[test]
    fn sums_inside_products_are_parenthesised() {
        let c = Code::Product(vec![
            Code::Sum(vec![(false, var("a")), (false, var("b"))]),
            var("c"),
        ]);
        assert_eq!(text(&c), "(a + b) * c");
        let d = Code::Sum(vec![
            (false, var("a")),
            (true, Code::Sum(vec![(false, var("b")), (false, var("c"))])),
        ]);
        assert_eq!(text(&d), "a - (b + c)");
        let e = Code::Div(
            Box::new(var("a")),
            Box::new(Code::Product(vec![var("b"), var("c")])),
        );
        assert_eq!(text(&e), "a / (b * c)");
    }

    /// A long body's values are declared in groups, so its scopes nest
    /// one level per group, and each value is still computed in order.
    #[test]
    fn long_bodies_declare_their_values_in_groups() {
        let n = PLAIN_LETS + 300;
        let mut body = Body::default();
        body.lets.push(Let::Value("t0".into(), var("x")));
        for i in 1..n {
            let previous = var(&format!("t{}", i - 1));
            let value = Code::Sum(vec![(false, previous), (false, Code::Num(1.0))]);
            body.lets.push(Let::Value(format!("t{i}"), value));
        }
        let text = body.let_tokens().to_string();
        assert_eq!(text.matches("let").count(), n.div_ceil(DECLARED_TOGETHER));
        assert!(text.starts_with("let (t0 , t1 ,"), "{}", &text[..40]);
        assert!(text.contains("t1 = t0 + 1.0 ;"));
        let short = Body {
            lets: body.lets[..3].to_vec(),
            outputs: vec![],
        };
        assert_eq!(
            short.let_tokens().to_string(),
            "let t0 = x ; let t1 = t0 + 1.0 ; let t2 = t1 + 1.0 ;"
        );
    }

    #[test]
    fn negative_literals_keep_their_sign_outside_the_literal() {
        assert_eq!(text(&Code::Num(-0.5)), "- 0.5");
        let p = Code::Product(vec![Code::Num(-0.5), var("x")]);
        assert_eq!(text(&p), "(- 0.5) * x");
    }

    #[test]
    fn op_count_is_the_count_of_emitted_operators() {
        // t = 2*a*b - c/d + e  →  2 mul, 2 add/sub, 1 div
        let c = Code::Sum(vec![
            (
                false,
                Code::Product(vec![Code::Num(2.0), var("a"), var("b")]),
            ),
            (true, Code::Div(Box::new(var("c")), Box::new(var("d")))),
            (false, var("e")),
        ]);
        assert_eq!(
            c.op_count(),
            Ops {
                add: 2,
                mul: 2,
                div: 1,
                ..Ops::default()
            }
        );
        let body = Body {
            lets: vec![
                Let::SinCos("s1".into(), "c1".into(), var("q1")),
                Let::Value("t1".into(), c),
            ],
            outputs: vec![Code::Product(vec![var("s1"), var("t1")])],
        };
        let ops = body.op_count();
        assert_eq!((ops.trig, ops.mul, ops.add), (1, 3, 2));
    }
}

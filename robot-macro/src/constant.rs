//! Evaluating attribute values to numbers that stay exact where the user
//! wrote them exactly: `PI/2`, `-PI/3`, `2*PI/3` keep their fraction of pi,
//! so the symbolic run folds `cos(PI/2)` to exactly 0.
//!
//! A value is either a constant `c = k·π + r` (rational `k`, float `r`) or a
//! constant plus one joint variable with coefficient 1 (`0.30 + q2`).

use crate::parse::{BinOp, Value, ValueKind};
use proc_macro2::Span;
use syn::Ident;

/// A constant `pi · (num/den) + rest`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Const {
    /// Exact rational coefficient of pi, `(num, den)` with `den > 0`.
    pub pi: (i64, i64),
    /// Everything else, as a float.
    pub rest: f64,
}

impl Const {
    fn number(x: f64) -> Self {
        Const {
            pi: (0, 1),
            rest: x,
        }
    }

    /// The value in floating point.
    pub fn value(&self) -> f64 {
        std::f64::consts::PI * self.pi.0 as f64 / self.pi.1 as f64 + self.rest
    }

    /// `Some((p, q))` when the constant is exactly `p/q · pi`.
    pub fn pi_fraction(&self) -> Option<(i64, i64)> {
        (self.rest == 0.0).then_some(self.pi)
    }

    /// `(sin, cos)`, exact (0 or ±1) at multiples of pi/2.
    pub fn sin_cos(&self) -> (f64, f64) {
        if let Some((p, q)) = self.pi_fraction() {
            // p/q · pi = m · pi/2 exactly when 2p is a multiple of q.
            let (p, q) = (2 * i128::from(p), i128::from(q));
            if p % q == 0 {
                return match (p / q).rem_euclid(4) {
                    0 => (0.0, 1.0),
                    1 => (1.0, 0.0),
                    2 => (0.0, -1.0),
                    _ => (-1.0, 0.0),
                };
            }
        }
        self.value().sin_cos()
    }

    /// The value as an exact integer when it is one of moderate size.
    fn as_integer(&self) -> Option<i64> {
        let r = self.rest;
        (self.pi.0 == 0 && r.fract() == 0.0 && r.abs() < 1e9).then_some(r as i64)
    }
}

/// The joint variable and where it was written.
#[derive(Clone, Debug)]
pub struct Var {
    /// Its name, `q1`.
    pub ident: Ident,
}

/// A constant, possibly plus one joint variable.
#[derive(Clone, Debug)]
pub struct Affine {
    /// The constant part (the DH offset).
    pub offset: Const,
    /// The joint variables that appear, with coefficient 1 each (more than
    /// one is an error the caller reports).
    pub vars: Vec<Var>,
}

/// An evaluation error: where, and what to write instead.
pub struct ValueError {
    /// The offending (sub)value.
    pub span: Span,
    /// The message.
    pub message: String,
}

fn err<T>(span: Span, message: impl Into<String>) -> Result<T, ValueError> {
    Err(ValueError {
        span,
        message: message.into(),
    })
}

/// Evaluates a value that must be a constant.
pub fn constant(value: &Value) -> Result<Const, ValueError> {
    let a = affine(value)?;
    match a.vars.first() {
        None => Ok(a.offset),
        Some(v) => err(
            v.ident.span(),
            format!(
                "`{}` is not a constant: a joint variable can only appear in `theta` (revolute) or `d` (prismatic) of a `#[dh]` row",
                v.ident
            ),
        ),
    }
}

/// Evaluates a value that must be a constant, as a float.
pub fn number(value: &Value) -> Result<f64, ValueError> {
    constant(value).map(|c| c.value())
}

/// Evaluates `[x, y, z]` (or `[…; n]` entries in general) to floats.
pub fn numbers<const K: usize>(value: &Value, what: &str) -> Result<[f64; K], ValueError> {
    let ValueKind::List(items) = &value.kind else {
        return err(
            value.span,
            format!("expected {what}: a list of {K} numbers, `[{}]`", zeros(K)),
        );
    };
    if items.len() != K {
        return err(
            value.span,
            format!(
                "expected {what}: {K} numbers, found {}; write `[{}]`",
                items.len(),
                zeros(K)
            ),
        );
    }
    let mut out = [0.0; K];
    for (o, item) in out.iter_mut().zip(items) {
        *o = number(item)?;
    }
    Ok(out)
}

fn zeros(k: usize) -> String {
    vec!["0"; k].join(", ")
}

/// Evaluates a constant plus joint variables (`PI/2 + q3`, `0.30 + q2`, `q1`).
pub fn affine(value: &Value) -> Result<Affine, ValueError> {
    match &value.kind {
        ValueKind::Number(x) => Ok(Affine {
            offset: Const::number(*x),
            vars: Vec::new(),
        }),
        ValueKind::Ident(ident) if ident == "PI" => Ok(Affine {
            offset: Const {
                pi: (1, 1),
                rest: 0.0,
            },
            vars: Vec::new(),
        }),
        ValueKind::Ident(ident) if ident == "pi" => {
            err(ident.span(), "write `PI` (upper case) for pi")
        }
        ValueKind::Ident(ident) if ident == "true" || ident == "false" => err(
            ident.span(),
            format!(
                "expected a number, found the boolean `{ident}`: write a number such as `0.5` or `PI/2`"
            ),
        ),
        ValueKind::Path(path) => match path.as_str() {
            "PI" | "f64::consts::PI" | "std::f64::consts::PI" | "core::f64::consts::PI" => {
                Ok(Affine {
                    offset: Const {
                        pi: (1, 1),
                        rest: 0.0,
                    },
                    vars: Vec::new(),
                })
            }
            p if p.ends_with("NAN") || p.ends_with("INFINITY") => err(
                value.span,
                format!("`{p}` is not a finite number: every value of a robot is a finite number"),
            ),
            p => err(
                value.span,
                format!(
                    "expected a number, found the path `{p}`: write a number such as `0.5`, `PI/2` or `0.3 + q2`"
                ),
            ),
        },
        ValueKind::Ident(ident) => Ok(Affine {
            offset: Const::number(0.0),
            vars: vec![Var {
                ident: ident.clone(),
            }],
        }),
        ValueKind::Str(s) => err(
            value.span,
            format!(
                "expected a number, found the string {s:?}: write a number such as `0.5`, `PI/2` or `0.3 + q2`"
            ),
        ),
        ValueKind::List(_) => err(value.span, "expected a number, found a list"),
        ValueKind::Call(f, _) => err(
            value.span,
            format!("expected a number, found `{f}(…)`: write a number such as `0.5` or `PI/2`"),
        ),
        ValueKind::Neg(inner) => {
            let a = affine(inner)?;
            if let Some(v) = a.vars.first() {
                return err(
                    v.ident.span(),
                    format!(
                        "the joint variable enters with coefficient +1: write `… + {}` (flip the axis with `alpha` or `theta` instead)",
                        v.ident
                    ),
                );
            }
            Ok(Affine {
                offset: neg(a.offset),
                vars: a.vars,
            })
        }
        ValueKind::Binary(l, op, r) => {
            let (l, r) = (affine(l)?, affine(r)?);
            match op {
                BinOp::Add => Ok(Affine {
                    offset: add(l.offset, r.offset),
                    vars: [l.vars, r.vars].concat(),
                }),
                BinOp::Sub => {
                    if let Some(v) = r.vars.first() {
                        return err(
                            v.ident.span(),
                            format!(
                                "the joint variable enters with coefficient +1: write `… + {}`",
                                v.ident
                            ),
                        );
                    }
                    Ok(Affine {
                        offset: add(l.offset, neg(r.offset)),
                        vars: l.vars,
                    })
                }
                BinOp::Mul | BinOp::Div => {
                    if let Some(v) = l.vars.first().or(r.vars.first()) {
                        return err(
                            v.ident.span(),
                            format!(
                                "the joint variable enters with coefficient +1, not scaled: write `offset + {}`",
                                v.ident
                            ),
                        );
                    }
                    if *op == BinOp::Mul {
                        Ok(Affine {
                            offset: mul(l.offset, r.offset),
                            vars: Vec::new(),
                        })
                    } else if r.offset.value() == 0.0 {
                        err(value.span, "division by zero")
                    } else {
                        Ok(Affine {
                            offset: div(l.offset, r.offset),
                            vars: Vec::new(),
                        })
                    }
                }
            }
        }
    }
}

fn gcd(a: i128, b: i128) -> i128 {
    if b == 0 {
        a.abs().max(1)
    } else {
        gcd(b, a % b)
    }
}

/// The largest numerator or denominator kept exact: beyond it the fraction
/// no longer converts to `f64` exactly, and its products could overflow.
const EXACT_LIMIT: i128 = 1 << 53;

/// `p/q` in lowest terms with `q > 0`, or `None` when a term is too large to
/// keep exact (the caller then falls back to floating point).
fn ratio(p: i128, q: i128) -> Option<(i64, i64)> {
    let g = gcd(p, q) * q.signum();
    let (p, q) = (p / g, q / g);
    (p.abs() <= EXACT_LIMIT && q <= EXACT_LIMIT).then_some((p as i64, q as i64))
}

/// `pi · p/q`, exact when [`ratio`] keeps it, else `value` as a float.
fn pi_times(p: i128, q: i128, value: impl FnOnce() -> f64) -> Const {
    match ratio(p, q) {
        Some(pi) => Const { pi, rest: 0.0 },
        None => Const::number(value()),
    }
}

fn neg(c: Const) -> Const {
    Const {
        pi: (-c.pi.0, c.pi.1),
        rest: -c.rest,
    }
}

fn add(a: Const, b: Const) -> Const {
    let (ap, aq) = (i128::from(a.pi.0), i128::from(a.pi.1));
    let (bp, bq) = (i128::from(b.pi.0), i128::from(b.pi.1));
    match ratio(ap * bq + bp * aq, aq * bq) {
        Some(pi) => Const {
            pi,
            rest: a.rest + b.rest,
        },
        None => Const::number(a.value() + b.value()),
    }
}

fn mul(a: Const, b: Const) -> Const {
    // Exact when one side is an integer and the other a pure fraction of pi.
    let product = || a.value() * b.value();
    match (a.as_integer(), b.as_integer()) {
        (Some(k), _) if b.rest == 0.0 => pi_times(
            i128::from(k) * i128::from(b.pi.0),
            i128::from(b.pi.1),
            product,
        ),
        (_, Some(k)) if a.rest == 0.0 => pi_times(
            i128::from(k) * i128::from(a.pi.0),
            i128::from(a.pi.1),
            product,
        ),
        _ => Const::number(product()),
    }
}

fn div(a: Const, b: Const) -> Const {
    let quotient = || a.value() / b.value();
    match b.as_integer() {
        Some(k) if a.rest == 0.0 => pi_times(
            i128::from(a.pi.0),
            i128::from(a.pi.1) * i128::from(k),
            quotient,
        ),
        _ => Const::number(quotient()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(src: &str) -> Affine {
        affine(&syn::parse_str::<Value>(src).unwrap()).unwrap_or_else(|e| panic!("{}", e.message))
    }

    #[test]
    fn fractions_of_pi_stay_exact() {
        assert_eq!(eval("PI/2").offset.pi_fraction(), Some((1, 2)));
        assert_eq!(eval("-PI/3").offset.pi_fraction(), Some((-1, 3)));
        assert_eq!(eval("2*PI/3").offset.pi_fraction(), Some((2, 3)));
        assert_eq!(eval("PI/2 + PI/2").offset.pi_fraction(), Some((1, 1)));
        assert_eq!(eval("PI/2 + 0.1").offset.pi_fraction(), None);
        assert!(
            (eval("PI/2 + 0.1").offset.value() - (std::f64::consts::FRAC_PI_2 + 0.1)).abs() < 1e-15
        );
    }

    #[test]
    fn sines_of_quarter_turns_are_exact() {
        assert_eq!(eval("PI/2").offset.sin_cos(), (1.0, 0.0));
        assert_eq!(eval("-PI/2").offset.sin_cos(), (-1.0, 0.0));
        assert_eq!(eval("PI").offset.sin_cos(), (0.0, -1.0));
        let (s, c) = eval("PI/6").offset.sin_cos();
        assert!((s - 0.5).abs() < 1e-15 && (c - 0.75f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn fractions_too_large_to_keep_exact_become_floats_of_the_right_value() {
        use std::f64::consts::PI;
        let cases = [
            (
                "PI/999999937 + PI/999999929 + PI/999999893",
                PI / 999999937.0 + PI / 999999929.0 + PI / 999999893.0,
            ),
            (
                "PI/999999999/999999999/10",
                PI / 999999999.0 / 999999999.0 / 10.0,
            ),
            (
                "PI*999999999*999999999*10",
                PI * 999999999.0 * 999999999.0 * 10.0,
            ),
            (
                "PI*999999999*999999999*10/3",
                PI * 999999999.0 * 999999999.0 * 10.0 / 3.0,
            ),
        ];
        for (src, expected) in cases {
            let c = eval(src).offset;
            assert!(
                (c.value() - expected).abs() <= 1e-15 * expected.abs(),
                "{src}: {} instead of {expected}",
                c.value()
            );
            let (s, co) = c.sin_cos();
            assert!(
                (s - expected.sin()).abs() < 1e-6 && (co - expected.cos()).abs() < 1e-6,
                "{src}"
            );
        }
    }

    #[test]
    fn a_joint_variable_is_split_from_its_offset() {
        let a = eval("PI/2 + q3");
        assert_eq!(a.vars.len(), 1);
        assert_eq!(a.vars[0].ident, "q3");
        assert_eq!(a.offset.pi_fraction(), Some((1, 2)));
        let b = eval("0.30 + q2 - 0.1");
        assert!((b.offset.value() - 0.2).abs() < 1e-15);
        assert_eq!(eval("q1 + q2").vars.len(), 2);
    }

    #[test]
    fn scaled_or_negated_variables_and_strings_are_rejected() {
        for src in ["-q1", "2*q1", "0.3 - q2", "\"heavy\"", "[1, 2]", "1/0"] {
            let v = syn::parse_str::<Value>(src).unwrap();
            assert!(affine(&v).is_err(), "{src}");
        }
    }
}

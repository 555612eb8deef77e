//! Numeric constants: exact rationals with a floating-point fallback.

use std::cmp::Ordering;
use std::hash::{Hash, Hasher};
use std::ops::{Mul, Neg};

/// A numeric constant of the graph.
///
/// Exact rationals (`i64`/`i64`, lowest terms, positive denominator) are kept
/// as long as checked arithmetic allows; an overflow falls back to `f64`.
/// Floats whose value is an integer or a short binary fraction (`0.5`,
/// `0.25`, …) are stored as the equal rational, so `Expr::num(0.0)` is an
/// exact zero and `x * 1.0` folds to `x`.
#[derive(Clone, Copy, Debug)]
pub enum Num {
    /// `p / q` with `q > 0` and `gcd(p, q) = 1`.
    Rat(i64, i64),
    /// A floating-point value that is not a short exact fraction (never NaN).
    Float(f64),
}

/// How the printers write a constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Written {
    /// An integer.
    Int(i64),
    /// `p / q`, `q > 1`: a denominator that is a power of two (`x/2`) or a
    /// small one whose decimal does not terminate (`x/3`, `x/12`).
    Fraction(i64, i64),
    /// The shortest decimal that round-trips this `f64`: floats, and the
    /// rationals the spec's decimals make (`0.45`, not `9/20`).
    Decimal(f64),
}

/// Largest non-decimal denominator printed as a fraction rather than as a
/// decimal.
const MAX_PRINTED_DENOMINATOR: i64 = 1000;

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

impl Num {
    /// Exact zero.
    pub const ZERO: Num = Num::Rat(0, 1);
    /// Exact one.
    pub const ONE: Num = Num::Rat(1, 1);
    /// Exact minus one.
    pub const MINUS_ONE: Num = Num::Rat(-1, 1);

    /// The exact integer `n`.
    pub fn int(n: i64) -> Num {
        Num::Rat(n, 1)
    }

    /// `p / q` in lowest terms; `None` when `q == 0`.
    pub fn rational(p: i64, q: i64) -> Option<Num> {
        if q == 0 {
            return None;
        }
        Some(Num::from_i128(p as i128, q as i128))
    }

    /// `p / q` in lowest terms for a known non-zero `q`.
    pub(crate) fn from_parts(p: i64, q: i64) -> Num {
        Num::from_i128(p as i128, q as i128)
    }

    fn from_i128(p: i128, q: i128) -> Num {
        Num::exact(p, q).unwrap_or_else(|| Num::normalize_float(p as f64 / q as f64))
    }

    /// `p / q` (`q ≠ 0`) in lowest terms, `None` when that overflows `i64`.
    fn exact(p: i128, q: i128) -> Option<Num> {
        let g = gcd(p, q).max(1);
        let (mut p, mut q) = (p / g, q / g);
        if q < 0 {
            p = -p;
            q = -q;
        }
        Some(Num::Rat(i64::try_from(p).ok()?, i64::try_from(q).ok()?))
    }

    /// The constant for an `f64`, exact when `v` is an integer, a multiple
    /// of 1/1024 of moderate size, or a short decimal (its shortest
    /// round-trip decimal has at most `SHORT_DECIMAL_DIGITS` (15) significant
    /// digits and fits `p / 10ᵏ`), so that spec constants such as `0.15`
    /// add and multiply exactly. `None` for NaN and infinities.
    pub fn float(v: f64) -> Option<Num> {
        if !v.is_finite() {
            return None;
        }
        Some(
            short_binary(v)
                .or_else(|| short_decimal(v))
                .unwrap_or(Num::Float(v)),
        )
    }

    /// The value as `f64`.
    pub fn to_f64(self) -> f64 {
        match self {
            Num::Rat(p, q) => p as f64 / q as f64,
            Num::Float(v) => v,
        }
    }

    /// The printed form (see [`Written`]).
    pub fn written(self) -> Written {
        match self {
            Num::Rat(p, 1) => Written::Int(p),
            Num::Rat(p, q) => {
                let odd = q >> q.trailing_zeros();
                let mut rest = odd;
                while rest % 5 == 0 {
                    rest /= 5;
                }
                let decimal = odd > 1 && (rest == 1 || q > MAX_PRINTED_DENOMINATOR);
                if decimal {
                    Written::Decimal(self.to_f64())
                } else {
                    Written::Fraction(p, q)
                }
            }
            Num::Float(v) => Written::Decimal(v),
        }
    }

    /// `true` for a rational (exact) constant.
    pub fn is_exact(self) -> bool {
        matches!(self, Num::Rat(..))
    }

    /// `true` for the exact zero.
    pub fn is_zero(self) -> bool {
        matches!(self, Num::Rat(0, _))
    }

    /// `true` for the exact one.
    pub fn is_one(self) -> bool {
        matches!(self, Num::Rat(1, 1))
    }

    /// `true` for exactly `1` or `-1`.
    pub fn is_unit(self) -> bool {
        matches!(self, Num::Rat(1 | -1, 1))
    }

    /// `true` when the value is below zero.
    pub fn is_negative(self) -> bool {
        self.to_f64() < 0.0
    }

    /// The integer value, if exact and integral.
    pub fn as_int(self) -> Option<i64> {
        match self {
            Num::Rat(p, 1) => Some(p),
            _ => None,
        }
    }

    fn normalize_float(v: f64) -> Num {
        // A float result that happens to be a short binary fraction (0, ±1,
        // 1/2, …) is that fraction, so `x·(0.5·2.0)` folds to `x`. (Not the
        // decimal test: inexact results rarely are short decimals, and this
        // runs on every float operation of a derivation.)
        short_binary(v).unwrap_or(Num::Float(v))
    }

    /// Reciprocal; `None` for zero.
    pub fn recip(self) -> Option<Num> {
        match self {
            Num::Rat(0, _) => None,
            Num::Rat(p, q) => Some(Num::from_i128(q as i128, p as i128)),
            Num::Float(v) => Some(Num::Float(1.0 / v)),
        }
    }

    /// Integer power; `None` for `0^n` with `n < 0`.
    pub fn powi(self, n: i32) -> Option<Num> {
        if n < 0 {
            return self.recip()?.powi(n.checked_neg()?);
        }
        let mut acc = Num::ONE;
        let mut base = self;
        let mut e = n as u32;
        while e > 0 {
            if e & 1 == 1 {
                acc = acc.mul(base);
            }
            base = base.mul(base);
            e >>= 1;
        }
        Some(acc)
    }

    /// Absolute value.
    pub fn abs(self) -> Num {
        if self.is_negative() { self.neg() } else { self }
    }

    /// Exact square root of a rational that is a perfect square.
    pub fn exact_sqrt(self) -> Option<Num> {
        let Num::Rat(p, q) = self else { return None };
        let sp = isqrt(p)?;
        let sq = isqrt(q)?;
        Some(Num::Rat(sp, sq))
    }

    /// Floats within `tol` relative (exact numbers: equal).
    pub fn approx_eq(self, o: Num, tol: f64) -> bool {
        match (self, o) {
            (Num::Rat(..), Num::Rat(..)) => self == o,
            _ => {
                let (a, b) = (self.to_f64(), o.to_f64());
                (a - b).abs() <= tol * a.abs().max(b.abs())
            }
        }
    }
}

/// The most significant digits a float may have to be taken as the exact
/// decimal it prints as. Spec constants have far fewer; a float computed
/// by inexact arithmetic has 16 or 17.
const SHORT_DECIMAL_DIGITS: usize = 15;

/// `v` as an exact multiple of 1/1024 of moderate size.
fn short_binary(v: f64) -> Option<Num> {
    let scaled = v * 1024.0;
    (scaled.fract() == 0.0 && scaled.abs() < 9.0e15).then(|| Num::from_i128(scaled as i128, 1024))
}

/// `v` as the exact rational `p / 10ᵏ` of its shortest round-trip decimal,
/// when that decimal is short and the rational's nearest `f64` is `v`.
fn short_decimal(v: f64) -> Option<Num> {
    // `{:e}` prints the shortest decimal that round-trips: `4.5e-1`.
    let text = format!("{v:e}");
    let (mantissa, exponent) = text.split_once('e')?;
    let exponent: i32 = exponent.parse().ok()?;
    let (int_part, frac_part) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = int_part.trim_start_matches('-').len() + frac_part.len();
    if digits > SHORT_DECIMAL_DIGITS {
        return None;
    }
    let significand: i128 = format!("{int_part}{frac_part}").parse().ok()?;
    // v = significand · 10^(exponent − fraction digits)
    let power = exponent - frac_part.len() as i32;
    let ten = |k: i32| 10i128.checked_pow(u32::try_from(k).ok()?);
    let (p, q) = if power >= 0 {
        (significand.checked_mul(ten(power)?)?, 1)
    } else {
        (significand, ten(-power)?)
    };
    Num::exact(p, q).filter(|n| n.to_f64() == v)
}

fn isqrt(n: i64) -> Option<i64> {
    if n < 0 {
        return None;
    }
    let r = (n as f64).sqrt().round() as i64;
    (r.max(0)..=r + 1)
        .chain(r.saturating_sub(1).max(0)..r.max(0))
        .find(|&s| s.checked_mul(s) == Some(n))
}

impl std::ops::Add for Num {
    type Output = Num;
    fn add(self, o: Num) -> Num {
        match (self, o) {
            (Num::Rat(a, b), Num::Rat(c, d)) => Num::from_i128(
                a as i128 * d as i128 + c as i128 * b as i128,
                b as i128 * d as i128,
            ),
            _ => Num::normalize_float(self.to_f64() + o.to_f64()),
        }
    }
}

impl std::ops::Mul for Num {
    type Output = Num;
    fn mul(self, o: Num) -> Num {
        match (self, o) {
            (Num::Rat(a, b), Num::Rat(c, d)) => {
                Num::from_i128(a as i128 * c as i128, b as i128 * d as i128)
            }
            _ if self.is_zero() || o.is_zero() => Num::ZERO,
            _ => Num::normalize_float(self.to_f64() * o.to_f64()),
        }
    }
}

impl std::ops::Neg for Num {
    type Output = Num;
    fn neg(self) -> Num {
        match self {
            Num::Rat(p, q) => Num::from_i128(-(p as i128), q as i128),
            Num::Float(v) => Num::Float(-v),
        }
    }
}

impl std::ops::Sub for Num {
    type Output = Num;
    fn sub(self, o: Num) -> Num {
        self + -o
    }
}

impl PartialEq for Num {
    fn eq(&self, o: &Num) -> bool {
        match (self, o) {
            (Num::Rat(a, b), Num::Rat(c, d)) => a == c && b == d,
            (Num::Float(a), Num::Float(b)) => a.to_bits() == b.to_bits(),
            _ => false,
        }
    }
}
impl Eq for Num {}

impl Hash for Num {
    fn hash<H: Hasher>(&self, h: &mut H) {
        match self {
            Num::Rat(p, q) => {
                0u8.hash(h);
                p.hash(h);
                q.hash(h);
            }
            Num::Float(v) => {
                1u8.hash(h);
                v.to_bits().hash(h);
            }
        }
    }
}

impl PartialOrd for Num {
    fn partial_cmp(&self, o: &Num) -> Option<Ordering> {
        self.to_f64().partial_cmp(&o.to_f64())
    }
}

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.written() {
            Written::Int(p) => write!(f, "{p}"),
            Written::Fraction(p, q) => write!(f, "{p}/{q}"),
            Written::Decimal(v) => write!(f, "{v:?}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ops::{Add, Mul};

    #[test]
    fn rationals_reduce_and_fall_back_to_float_on_overflow() {
        assert_eq!(Num::rational(6, -4), Some(Num::Rat(-3, 2)));
        assert_eq!(Num::Rat(1, 3).add(Num::Rat(1, 6)), Num::Rat(1, 2));
        let big = Num::int(i64::MAX);
        assert!(matches!(big.mul(big), Num::Float(_)));
        assert_eq!(Num::rational(1, 0), None);
    }

    #[test]
    fn short_binary_floats_are_exact() {
        assert_eq!(Num::float(0.5), Some(Num::Rat(1, 2)));
        assert_eq!(Num::float(-3.0), Some(Num::int(-3)));
        assert_eq!(Num::float(0.0), Some(Num::ZERO));
        assert!(matches!(Num::float(0.1 + 0.2), Some(Num::Float(_))));
        assert_eq!(Num::float(f64::NAN), None);
    }

    #[test]
    fn short_decimals_are_exact_and_keep_their_value() {
        assert_eq!(Num::float(0.15), Some(Num::Rat(3, 20)));
        assert_eq!(Num::float(-0.0009), Some(Num::Rat(-9, 10_000)));
        assert_eq!(Num::float(1.5e-12), Some(Num::Rat(3, 2_000_000_000_000)));
        assert_eq!(Num::float(2.5e20), Some(Num::Float(2.5e20)));
        // 0.15 + 0.30 is 0.45 exactly, where the floats give 0.44999999999999996.
        let sum = Num::float(0.15).unwrap().add(Num::float(0.30).unwrap());
        assert_eq!(sum, Num::Rat(9, 20));
        assert_eq!(sum.to_f64().to_string(), "0.45");
        assert_ne!(0.15f64 + 0.30, 0.45);
        // Sixteen significant digits (π/4) stay a float.
        let quarter_pi = std::f64::consts::FRAC_PI_4;
        assert_eq!(Num::float(quarter_pi), Some(Num::Float(quarter_pi)));
        // Every short decimal keeps its f64 value.
        for v in [
            0.1,
            0.7,
            1.0e-7,
            123.456,
            4.71238898038469,
            9.87654321012345e-3,
        ] {
            let n = Num::float(v).unwrap();
            assert!(n.is_exact(), "{v}");
            assert_eq!(n.to_f64(), v);
        }
    }

    #[test]
    fn decimals_print_as_decimals_and_other_fractions_as_fractions() {
        assert_eq!(Num::Rat(9, 20).to_string(), "0.45");
        assert_eq!(Num::Rat(-3, 1000).to_string(), "-0.003");
        assert_eq!(Num::Rat(1, 2).to_string(), "1/2");
        assert_eq!(Num::Rat(-1, 12).to_string(), "-1/12");
        assert_eq!(Num::Rat(7, 30_000).to_string(), "0.00023333333333333333");
        assert_eq!(Num::int(-4).to_string(), "-4");
        assert_eq!(Num::Float(0.1 + 0.2).to_string(), "0.30000000000000004");
    }

    #[test]
    fn powers_and_square_roots() {
        assert_eq!(Num::Rat(2, 3).powi(-2), Some(Num::Rat(9, 4)));
        assert_eq!(Num::ZERO.powi(-1), None);
        assert_eq!(Num::Rat(9, 4).exact_sqrt(), Some(Num::Rat(3, 2)));
        assert_eq!(Num::int(2).exact_sqrt(), None);
    }
}

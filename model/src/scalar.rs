//! The scalar the model algorithms are generic over: `f64` (the numeric
//! reference) and `symdyn_expr::Expr` (the symbolic run that becomes
//! generated code).

use std::fmt::Debug;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use num_traits::{One, Zero};
use symdyn_expr::Expr;

use crate::spec::Angle;

/// A field-like scalar with the trigonometry the algorithms need.
///
/// `Copy` on purpose: both implementors are `Copy` (`Expr` is a handle into
/// a per-thread graph), and it keeps the algorithms free of `.clone()`.
pub trait Scalar:
    nalgebra::Scalar
    + Copy
    + Debug
    + Zero
    + One
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + symdyn_core::pair::Lanes
{
    /// A constant.
    fn from_f64(x: f64) -> Self;
    /// The exact constant `p/q · π` (symbolic: kept exact).
    fn pi_times(p: i64, q: i64) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// `(sin, cos)`; generated code pairs them.
    fn sin_cos(self) -> (Self, Self) {
        (self.sin(), self.cos())
    }
    /// Square root.
    fn sqrt(self) -> Self;
}

impl Scalar for f64 {
    fn from_f64(x: f64) -> Self {
        x
    }
    fn pi_times(p: i64, q: i64) -> Self {
        p as f64 * std::f64::consts::PI / q as f64
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
    fn sin_cos(self) -> (Self, Self) {
        f64::sin_cos(self)
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
}

/// The symbolic scalar: constants fold on construction, so a multiplication
/// by an exact 0 or 1 never reaches the generated code.
impl Scalar for Expr {
    fn from_f64(x: f64) -> Self {
        Expr::num(x)
    }
    fn pi_times(p: i64, q: i64) -> Self {
        Expr::rational(p, q) * Expr::pi()
    }
    fn sin(self) -> Self {
        Expr::sin(self)
    }
    fn cos(self) -> Self {
        Expr::cos(self)
    }
    fn sin_cos(self) -> (Self, Self) {
        Expr::sin_cos(self)
    }
    fn sqrt(self) -> Self {
        Expr::sqrt(self)
    }
}

/// `(sin, cos)` of a constant angle, exact (0, ±1) at multiples of π/2 so
/// that terms multiplied by them vanish in the symbolic run (and cost
/// nothing numerically: `cos(π/2)` is 0, not 6e-17).
pub fn angle_sin_cos<S: Scalar>(angle: Angle) -> (S, S) {
    let quarter_turns = match angle.pi_fraction() {
        // In i128: `2p` of a public `Angle::pi_times(p, q)` may overflow i64.
        Some((p, q)) if q != 0 && (2 * i128::from(p)) % i128::from(q) == 0 => {
            Some((2 * i128::from(p) / i128::from(q)).rem_euclid(4) as i64)
        }
        Some(_) => None,
        None => {
            let k = (angle.value() / std::f64::consts::FRAC_PI_2).round();
            let exact = (angle.value() - k * std::f64::consts::FRAC_PI_2).abs() < 1e-12;
            (exact && k.abs() < 1e9).then(|| (k as i64).rem_euclid(4))
        }
    };
    let (zero, one) = (S::zero(), S::one());
    match quarter_turns {
        Some(0) => (zero, one),
        Some(1) => (one, zero),
        Some(2) => (zero, -one),
        Some(3) => (-one, zero),
        _ => match angle.pi_fraction() {
            Some((p, q)) => S::pi_times(p, q).sin_cos(),
            None => S::from_f64(angle.value()).sin_cos(),
        },
    }
}

/// The constant `angle` as a scalar (exact when it is a fraction of π).
pub fn angle_value<S: Scalar>(angle: Angle) -> S {
    match angle.pi_fraction() {
        Some((0, _)) => S::zero(),
        Some((p, q)) => S::pi_times(p, q),
        None => S::from_f64(angle.value()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turns_are_exact() {
        for (angle, expected) in [
            (Angle::pi_times(1, 2), (1.0, 0.0)),
            (Angle::pi_times(-1, 2), (-1.0, 0.0)),
            (Angle::pi_times(3, 1), (0.0, -1.0)),
            (Angle::pi_times(i64::MAX - 1, 2), (0.0, -1.0)),
            (Angle::radians(std::f64::consts::FRAC_PI_2), (1.0, 0.0)),
            (Angle::radians(-std::f64::consts::PI), (0.0, -1.0)),
            (Angle::ZERO, (0.0, 1.0)),
        ] {
            assert_eq!(angle_sin_cos::<f64>(angle), expected, "{angle:?}");
        }
        let (s, c) = angle_sin_cos::<f64>(Angle::pi_times(1, 3));
        assert!((s - 3f64.sqrt() / 2.0).abs() < 1e-15 && (c - 0.5).abs() < 1e-15);
        assert_eq!(
            angle_value::<f64>(Angle::pi_times(1, 2)),
            std::f64::consts::FRAC_PI_2
        );
    }
}

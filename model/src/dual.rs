//! Forward-mode dual numbers: a value and `K` directional derivatives.
//!
//! Running a model algorithm (generic over [`Scalar`]) on [`Dual<K>`] with
//! `K` input directions seeded gives the algorithm's exact derivatives in
//! those directions, with no second implementation to keep in step: the chain
//! rule is applied operation by operation (`(a + a' ε)(b + b' ε) = ab + (a'b + ab') ε`,
//! `ε² = 0`). The numeric model seeds `K = N` directions per pass (the joint
//! positions, then the velocities), which costs less than `N` passes of a
//! one-direction dual: the value part and the trigonometry are shared.

use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use num_traits::{One, Zero};

use crate::scalar::Scalar;

/// `re + Σ_k eps[k] ε_k` with `ε_j ε_k = 0`.
///
/// Equality compares the value and every derivative, so an algorithm's
/// "is this constant exactly zero?" shortcuts stay exact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dual<const K: usize> {
    /// The value.
    pub re: f64,
    /// The derivatives in the `K` seeded directions.
    pub eps: [f64; K],
}

impl<const K: usize> Dual<K> {
    /// A constant (zero derivatives).
    #[inline]
    pub fn constant(re: f64) -> Self {
        Dual { re, eps: [0.0; K] }
    }

    /// The input variable of direction `k`: value `re`, derivative 1 in
    /// direction `k`, 0 in the others.
    #[inline]
    pub fn variable(re: f64, k: usize) -> Self {
        let mut eps = [0.0; K];
        eps[k] = 1.0;
        Dual { re, eps }
    }

    /// `f(self)` given `f(re)` and `f'(re)`: the chain rule.
    #[inline]
    fn chain(self, value: f64, slope: f64) -> Self {
        Dual {
            re: value,
            eps: self.eps.map(|e| e * slope),
        }
    }
}

impl<const K: usize> Add for Dual<K> {
    type Output = Self;
    #[inline]
    fn add(mut self, rhs: Self) -> Self {
        self += rhs;
        self
    }
}

impl<const K: usize> Sub for Dual<K> {
    type Output = Self;
    #[inline]
    fn sub(mut self, rhs: Self) -> Self {
        self -= rhs;
        self
    }
}

impl<const K: usize> Mul for Dual<K> {
    type Output = Self;
    #[inline]
    fn mul(self, rhs: Self) -> Self {
        // (a + a'ε)(b + b'ε) = ab + (a'b + ab')ε
        let mut eps = [0.0; K];
        for (k, e) in eps.iter_mut().enumerate() {
            *e = self.eps[k] * rhs.re + self.re * rhs.eps[k];
        }
        Dual {
            re: self.re * rhs.re,
            eps,
        }
    }
}

impl<const K: usize> Div for Dual<K> {
    type Output = Self;
    #[inline]
    fn div(self, rhs: Self) -> Self {
        // (a/b)' = (a' − (a/b) b') / b
        let re = self.re / rhs.re;
        let inv = 1.0 / rhs.re;
        let mut eps = [0.0; K];
        for (k, e) in eps.iter_mut().enumerate() {
            *e = (self.eps[k] - re * rhs.eps[k]) * inv;
        }
        Dual { re, eps }
    }
}

impl<const K: usize> Neg for Dual<K> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Dual {
            re: -self.re,
            eps: self.eps.map(|e| -e),
        }
    }
}

impl<const K: usize> AddAssign for Dual<K> {
    #[inline]
    fn add_assign(&mut self, rhs: Self) {
        self.re += rhs.re;
        for (e, r) in self.eps.iter_mut().zip(rhs.eps) {
            *e += r;
        }
    }
}

impl<const K: usize> SubAssign for Dual<K> {
    #[inline]
    fn sub_assign(&mut self, rhs: Self) {
        self.re -= rhs.re;
        for (e, r) in self.eps.iter_mut().zip(rhs.eps) {
            *e -= r;
        }
    }
}

impl<const K: usize> MulAssign for Dual<K> {
    #[inline]
    fn mul_assign(&mut self, rhs: Self) {
        *self = *self * rhs;
    }
}

impl<const K: usize> DivAssign for Dual<K> {
    #[inline]
    fn div_assign(&mut self, rhs: Self) {
        *self = *self / rhs;
    }
}

impl<const K: usize> Zero for Dual<K> {
    #[inline]
    fn zero() -> Self {
        Dual::constant(0.0)
    }
    #[inline]
    fn is_zero(&self) -> bool {
        self.re == 0.0 && self.eps.iter().all(|e| *e == 0.0)
    }
}

impl<const K: usize> One for Dual<K> {
    #[inline]
    fn one() -> Self {
        Dual::constant(1.0)
    }
}

/// Dual numbers take the generic two-lane type (see `symdyn_core::pair`).
impl<const K: usize> symdyn_core::pair::Lanes for Dual<K> {
    type Pair = symdyn_core::pair::Pair<Dual<K>>;
}

impl<const K: usize> Scalar for Dual<K> {
    fn from_f64(x: f64) -> Self {
        Dual::constant(x)
    }
    fn pi_times(p: i64, q: i64) -> Self {
        Dual::constant(f64::pi_times(p, q))
    }
    #[inline]
    fn sin(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(s, c)
    }
    #[inline]
    fn cos(self) -> Self {
        let (s, c) = self.re.sin_cos();
        self.chain(c, -s)
    }
    #[inline]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.re.sin_cos();
        (self.chain(s, c), self.chain(c, -s))
    }
    #[inline]
    fn sqrt(self) -> Self {
        let r = self.re.sqrt();
        self.chain(r, 0.5 / r)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each rule against a central difference of the `f64` function.
    #[test]
    fn rules_match_finite_differences() {
        let x0 = 0.7_f64;
        let y0 = -1.3_f64;
        type Case = (
            &'static str,
            fn(Dual<2>, Dual<2>) -> Dual<2>,
            fn(f64, f64) -> f64,
        );
        let cases: [Case; 6] = [
            ("mul", |x, y| x * y, |x, y| x * y),
            ("div", |x, y| x / y, |x, y| x / y),
            ("sub-neg", |x, y| -(x - y), |x, y| -(x - y)),
            ("sin", |x, y| (x * y).sin(), |x, y| (x * y).sin()),
            ("cos", |x, y| (x + y).cos(), |x, y| (x + y).cos()),
            ("sqrt", |x, y| (x * x + y * y).sqrt(), |x, y| x.hypot(y)),
        ];
        let h = 1e-6;
        for (name, dual, real) in cases {
            let out = dual(Dual::variable(x0, 0), Dual::variable(y0, 1));
            assert!((out.re - real(x0, y0)).abs() < 1e-15, "{name} value");
            let dx = (real(x0 + h, y0) - real(x0 - h, y0)) / (2.0 * h);
            let dy = (real(x0, y0 + h) - real(x0, y0 - h)) / (2.0 * h);
            assert!((out.eps[0] - dx).abs() < 1e-8, "{name} d/dx {}", out.eps[0]);
            assert!((out.eps[1] - dy).abs() < 1e-8, "{name} d/dy {}", out.eps[1]);
        }
    }

    #[test]
    fn equality_sees_derivatives() {
        assert_ne!(Dual::<1>::variable(0.0, 0), Dual::zero());
        assert!(Dual::<3>::constant(0.0).is_zero());
    }
}

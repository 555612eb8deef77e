//! Two values computed side by side: the lanes of one SIMD register.
//!
//! The analytical derivatives come in pairs that share every operand but
//! one: `∂τ_i/∂q_j` and `∂τ_i/∂q̇_j` are dot products of the same row with
//! `Ψ̈_j` and with `Ψ̇_j`, and the subtree terms apply one composite
//! inertia to `Ψ̈_i` and to `Ψ̇_i`. Written as lane-wise operations on a
//! [`Lanes::Pair`], they take one SIMD instruction per pair of operations
//! on `f64` (`wide::f64x2`: one SSE2 or NEON register) — the arithmetic
//! ports bound these loops — and stay two plain scalars on symbolic
//! expressions, so the symbolic derivation runs the same code. (Written on
//! `[f64; 2]`, LLVM leaves most of them scalar.)

use core::ops::{Add, Mul, Sub};

/// Two `f64` lanes, lane-wise arithmetic (`wide`'s, safe SIMD).
pub use wide::f64x2;

use crate::spatial::Field;

/// A scalar with a two-lane type.
pub trait Lanes: Field {
    /// Two of `Self`, lane-wise.
    type Pair: PairOf<Self>;
}

/// Two lanes of `T` with lane-wise arithmetic.
pub trait PairOf<T>: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> {
    /// `[a, b]`.
    fn new(a: T, b: T) -> Self;
    /// `[a, a]`.
    fn splat(a: T) -> Self;
    /// The two lanes.
    fn lanes(self) -> [T; 2];
    /// `a` added to the first lane, the second as it is.
    fn add_first(self, a: T) -> Self;
}

impl Lanes for f64 {
    type Pair = wide::f64x2;
}

impl PairOf<f64> for wide::f64x2 {
    #[inline(always)]
    fn new(a: f64, b: f64) -> Self {
        wide::f64x2::from([a, b])
    }

    #[inline(always)]
    fn splat(a: f64) -> Self {
        wide::f64x2::splat(a)
    }

    #[inline(always)]
    fn lanes(self) -> [f64; 2] {
        self.to_array()
    }

    /// Adding `−0.0` is the identity for every `f64` (`+0.0` would turn a
    /// `−0.0` lane into `+0.0`), so LLVM folds the second lane away and
    /// this is one scalar addition into the low lane; `[a, +0.0]` would be
    /// built with the register form of `vmovq` in AVX code, which
    /// valgrind 3.19 cannot run (`benches/call_instructions.py`).
    #[inline(always)]
    fn add_first(self, a: f64) -> Self {
        self + wide::f64x2::from([a, -0.0])
    }
}

/// Two scalars side by side, for scalars without a SIMD type (symbolic
/// expressions): `impl Lanes for E { type Pair = Pair<E>; }`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pair<T>(pub [T; 2]);

impl<T: Field> PairOf<T> for Pair<T> {
    #[inline(always)]
    fn new(a: T, b: T) -> Self {
        Pair([a, b])
    }

    #[inline(always)]
    fn splat(a: T) -> Self {
        Pair([a, a])
    }

    #[inline(always)]
    fn lanes(self) -> [T; 2] {
        self.0
    }

    #[inline(always)]
    fn add_first(self, a: T) -> Self {
        Pair([self.0[0] + a, self.0[1]])
    }
}

impl<T: Field> Add for Pair<T> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Pair([self.0[0] + o.0[0], self.0[1] + o.0[1]])
    }
}

impl<T: Field> Sub for Pair<T> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Pair([self.0[0] - o.0[0], self.0[1] - o.0[1]])
    }
}

impl<T: Field> Mul for Pair<T> {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Pair([self.0[0] * o.0[0], self.0[1] * o.0[1]])
    }
}

/// `Σ_k a_k ⊙ b_k` over equally long arrays of pairs.
#[inline(always)]
pub fn dot<T, P: PairOf<T>, const K: usize>(a: &[P; K], b: &[P; K]) -> P {
    let mut sum = a[0] * b[0];
    for k in 1..K {
        sum = sum + a[k] * b[k];
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Lane-wise arithmetic, in the SIMD type and in the plain pair alike.
    fn check<P: PairOf<f64>>() {
        let a = [P::new(1.0, 10.0), P::new(2.0, 20.0)];
        let b = [P::new(3.0, -1.0), P::splat(0.5)];
        assert_eq!(dot(&a, &b).lanes(), [4.0, 0.0]);
        assert_eq!((a[0] - b[0]).lanes(), [-2.0, 11.0]);
        assert_eq!((a[1] + b[1]).lanes(), [2.5, 20.5]);
        assert_eq!(a[0].add_first(0.5).lanes(), [1.5, 10.0]);
        let negative_zero = P::new(-0.0, -0.0).add_first(1.0).lanes()[1];
        assert!(negative_zero == 0.0 && negative_zero.is_sign_negative());
    }

    #[test]
    fn lanes_are_independent() {
        check::<wide::f64x2>();
        check::<Pair<f64>>();
    }
}

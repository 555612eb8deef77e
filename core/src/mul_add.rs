//! How a computation forms `a·b + c`: the choice the generated bodies and
//! the vectorised trigonometry ([`crate::math::sin_cos_array_with`]) are
//! generic over. [`Separate`] is here; the fused path (one rounding, one
//! instruction where FMA is compiled in) is the facade's `symdyn::simd::Fused`,
//! which needs `std`'s `f64::mul_add` to become that instruction.

/// How a body computes `a·b + c`.
pub trait MulAdd {
    /// Doubles in one SIMD register of the code this path runs in: the
    /// vectorised trigonometry pads its lanes to a multiple of it. By
    /// default the build's own width ([`crate::math::LANES`]).
    const LANES: usize = crate::math::LANES;

    /// `a·b + c`.
    fn mul_add(a: f64, b: f64, c: f64) -> f64;
}

/// `a·b + c` as a multiplication then an addition (two roundings): the
/// baseline path.
#[derive(Clone, Copy, Debug)]
pub enum Separate {}

impl MulAdd for Separate {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a * b + c
    }
}

//! All joint angles' sines and cosines in one call.
//!
//! A kinematic or dynamic function of an n-joint arm starts with n `sin_cos`
//! calls, and at about 9 ns each they are half of a forward kinematics. The
//! angles are independent, so [`sin_cos_array`] evaluates them side by side:
//! the same straight-line code for every lane of a block of [`LANES`], no
//! branches and no calls, which LLVM's SLP vectoriser packs into SIMD
//! registers (two lanes with the baseline x86-64 SSE2, four with AVX).
//!
//! The method is fdlibm's (Sun, 1993; also musl and the `libm` crate):
//!
//! 1. Cody–Waite reduction `r = x − n·π/2`, `n = round(2x/π)`, with π/2
//!    split into three parts of ≤ 33 bits and a tail; each subtraction's
//!    rounding error is recovered exactly, so `r` is carried as a
//!    double-double `(y₀, y₁)` good to ~118 bits even when `x` is the double
//!    nearest to a multiple of π/2. Every `n·part` is exact while `|n| < 2²⁰`,
//!    hence [`FAST_LIMIT`]. (fdlibm takes the second and third steps only
//!    when cancellation needs them; here every lane takes all, branch-free.)
//! 2. The fdlibm minimax polynomials for sin and cos on `[−π/4, π/4]`
//!    (degree 13 and 14, error < 2⁻⁵⁸), with the tail `y₁` folded in.
//! 3. The quadrant `n mod 4` swaps and negates them, as bit operations.
//!
//! A lane beyond [`FAST_LIMIT`] (or not finite) then takes `libm::sincos`
//! (Payne–Hanek reduction, correct for every double; NaN for NaN and ±∞).

/// Lanes evaluated side by side: 4 doubles, one AVX register or two SSE2 ones.
pub const LANES: usize = 4;

/// Largest `|x|` the vectorised reduction handles: `n = round(2x/π)` stays
/// below 2²⁰, so `n` times each 33-bit part of π/2 is exact. Beyond it (and for
/// NaN and ±∞) a lane takes the scalar `libm` path.
pub const FAST_LIMIT: f64 = 1.0e6;

/// `2/π`.
const INV_PIO2: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
// π/2 = P1 + P2 + P3 + P3T to ~150 bits; P1, P2 and P3 carry at most 33
// significant bits each.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1);
/// 1.5·2⁵²: adding and subtracting it rounds a double below 2⁵¹ to the nearest
/// integer (ties to even), and the integer's low bits are the sum's low bits.
const TO_INT: f64 = 6_755_399_441_055_744.0;

/// sin x ≈ x + x³·(S1 + x²·(S2 + … + x⁸·S6)) on [−π/4, π/4] (fdlibm
/// `__kernel_sin`; −1/6, 1/120, … perturbed to a minimax fit).
const S: [f64; 6] = [
    f64::from_bits(0xBFC5_5555_5555_5549),
    f64::from_bits(0x3F81_1111_1110_F8A6),
    f64::from_bits(0xBF2A_01A0_19C1_61D5),
    f64::from_bits(0x3EC7_1DE3_57B1_FE7D),
    f64::from_bits(0xBE5A_E5E6_8A2B_9CEB),
    f64::from_bits(0x3DE5_D93A_5ACF_D57C),
];
/// cos x ≈ 1 − x²/2 + x⁴·(C1 + x²·(C2 + … + x⁸·C6)) on [−π/4, π/4] (fdlibm
/// `__kernel_cos`; 1/24, −1/720, … perturbed to a minimax fit).
const C: [f64; 6] = [
    f64::from_bits(0x3FA5_5555_5555_554C),
    f64::from_bits(0xBF56_C16C_16C1_5177),
    f64::from_bits(0x3EFA_01A0_19CB_1590),
    f64::from_bits(0xBE92_7E4F_809C_52AD),
    f64::from_bits(0x3E21_EE9E_BDB4_B1C4),
    f64::from_bits(0xBDA8_FAE9_BE88_38D4),
];

/// `(sin xᵢ, cos xᵢ)` for every entry, each within 2 ulp of the correctly
/// rounded value; NaN for NaN and ±∞ (`sin(±0) = ±0`).
///
/// Entries with `|x| ≤` [`FAST_LIMIT`] are computed [`LANES`] at a time
/// without branches; the others take `libm::sincos`. Allocation-free,
/// `#![no_std]`.
///
/// ```
/// let (s, c) = symdyn_core::math::sin_cos_array([0.0, 1.0, -2.5]);
/// assert_eq!((s[0], c[0]), (0.0, 1.0));
/// assert!((s[2] - (-2.5f64).sin()).abs() <= 1e-15);
/// assert!((c[1] - 1.0f64.cos()).abs() <= 1e-15);
/// ```
#[inline]
#[must_use]
pub fn sin_cos_array<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    let mut start = 0;
    while start < N {
        let len = LANES.min(N - start);
        let mut block = [0.0; LANES];
        block[..len].copy_from_slice(&x[start..start + len]);
        let (s, c) = sin_cos_lanes(block);
        sin[start..start + len].copy_from_slice(&s[..len]);
        cos[start..start + len].copy_from_slice(&c[..len]);
        start += LANES;
    }
    for ((&xi, si), ci) in x.iter().zip(&mut sin).zip(&mut cos) {
        // NaN compares false, so it takes the slow path too.
        let fast = abs(xi) <= FAST_LIMIT;
        if !fast {
            (*si, *ci) = libm::sincos(xi);
        }
    }
    (sin, cos)
}

/// The branch-free path on one block; lanes beyond [`FAST_LIMIT`] come out
/// meaningless and are overwritten by the caller.
#[inline(always)]
fn sin_cos_lanes(x: [f64; LANES]) -> ([f64; LANES], [f64; LANES]) {
    let mut sin = [0.0; LANES];
    let mut cos = [0.0; LANES];
    for i in 0..LANES {
        (sin[i], cos[i]) = sin_cos_reduced(x[i]);
    }
    (sin, cos)
}

/// One lane: reduce, evaluate both kernels, rotate by the quadrant.
#[inline(always)]
fn sin_cos_reduced(x: f64) -> (f64, f64) {
    let shifted = x * INV_PIO2 + TO_INT;
    let quadrant = shifted.to_bits() & 3;
    let n = shifted - TO_INT;
    let (y0, y1) = reduce(x, n);
    let s = kernel_sin(y0, y1);
    let c = kernel_cos(y0, y1);
    let odd = quadrant & 1 == 1;
    // sin(r + nπ/2) is ±sin r for even n and ±cos r for odd n; the sign flips
    // in quadrants 2, 3 for sin and 1, 2 for cos.
    let sin = flip_sign(if odd { c } else { s }, quadrant & 2 != 0);
    let cos = flip_sign(if odd { s } else { c }, (quadrant + 1) & 2 != 0);
    (sin, cos)
}

/// `x − n·π/2` as a double-double `(y₀, y₁)`, good to ~118 bits even for the
/// double nearest a multiple of π/2: every product `n·Pᵢ` is exact, every
/// subtraction's rounding error is recovered ([`two_diff`]) and summed with
/// the last tail.
#[inline(always)]
fn reduce(x: f64, n: f64) -> (f64, f64) {
    // Exact: x is within a factor 2 of n·P1 (Sterbenz).
    let r1 = x - n * PIO2_1;
    let (r2, e2) = two_diff(r1, n * PIO2_2);
    let (r3, e3) = two_diff(r2, n * PIO2_3);
    let low = (e2 + e3) - n * PIO2_3T;
    let y0 = r3 + low;
    (y0, low - (y0 - r3))
}

/// `a − b` rounded and its exact rounding error (Knuth's TwoSum, no
/// precondition on the magnitudes).
#[inline(always)]
fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let d = a - b;
    let a_part = d + b;
    let b_part = a_part - d;
    (d, (a - a_part) - (b - b_part))
}

/// sin(x + y) for |x| ≤ π/4, |y| ≤ ulp(x)/2 (fdlibm `__kernel_sin` with the tail).
#[inline(always)]
fn kernel_sin(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S[1] + z * (S[2] + z * S[3]) + z * w * (S[4] + z * S[5]);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S[0])
}

/// cos(x + y) for |x| ≤ π/4, |y| ≤ ulp(x)/2 (fdlibm `__kernel_cos`): 1 − x²/2
/// is formed with its rounding error recovered.
#[inline(always)]
fn kernel_cos(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C[0] + z * (C[1] + z * C[2])) + w * w * (C[3] + z * (C[4] + z * C[5]));
    let hz = 0.5 * z;
    let one_minus_hz = 1.0 - hz;
    one_minus_hz + (((1.0 - one_minus_hz) - hz) + (z * r - x * y))
}

/// `v` negated when `negate` (a sign-bit flip, so `−0` stays signed).
#[inline(always)]
fn flip_sign(v: f64, negate: bool) -> f64 {
    f64::from_bits(v.to_bits() ^ (u64::from(negate) << 63))
}

/// `|x|` by clearing the sign bit (`f64::abs` is not in `core` on every
/// supported toolchain).
#[inline(always)]
fn abs(x: f64) -> f64 {
    f64::from_bits(x.to_bits() & !(1 << 63))
}

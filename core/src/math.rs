//! All joint angles' sines and cosines in one call.
//!
//! A kinematic or dynamic function of an n-joint arm starts with n `sin_cos`
//! calls, and at about 7–9 ns each they are half of a forward kinematics.
//! The angles are independent, so [`sin_cos_array`] evaluates them side by
//! side: each stage is one loop over all lanes, straight-line code with no
//! calls, which LLVM packs into SIMD registers (two lanes with the baseline
//! x86-64 SSE2, four or eight with AVX2/AVX-512).
//!
//! The method is fdlibm's (Sun, 1993; also musl and the `libm` crate):
//!
//! 1. Cody–Waite reduction `r = x − n·π/2`, `n = round(2x/π)`, as a
//!    double-double `(y₀, y₁)`. The common case takes fdlibm's first medium
//!    step, π/2 = P1 + P1T with a 33-bit P1, whose error is below
//!    `|n|·2⁻⁸⁴`; it is kept when `|y₀| ≥ |n|·2⁻²⁴` (error ≤ 2⁻⁶⁰ of the
//!    result). Otherwise — the double is within `|n|·2⁻²⁴` of a multiple
//!    of π/2 — the three-part reduction recovers every rounding error,
//!    good to ~118 bits even for the double nearest a multiple of π/2.
//!    Every `n·part` is exact while `|n| < 2²⁰`, hence [`FAST_LIMIT`].
//! 2. The fdlibm minimax polynomials for sin and cos on `[−π/4, π/4]`
//!    (degree 13 and 14, error < 2⁻⁵⁸), with the tail `y₁` folded in.
//! 3. The quadrant `n mod 4` swaps and negates them, as bit operations.
//!
//! A lane beyond [`FAST_LIMIT`] (or not finite) takes `libm::sincos`
//! (Payne–Hanek reduction, correct for every double; NaN for NaN and ±∞).

use crate::mul_add::{MulAdd, Separate};

/// Lanes evaluated side by side, one SIMD register of doubles: 2 with the
/// baseline x86-64 SSE2 (and on other targets), 4 with AVX (also with
/// AVX-512, where LLVM prefers 256-bit vectors). A call's lanes are padded
/// to a multiple of it, or of [`MulAdd::LANES`] where the path's registers
/// are wider (the fused path of a baseline build).
pub const LANES: usize = if cfg!(target_feature = "avx") { 4 } else { 2 };

/// Largest `|x|` the Cody–Waite reductions handle: `n = round(2x/π)` stays
/// below 2²⁰, so `n` times each 33-bit part of π/2 is exact. Beyond it (and for
/// NaN and ±∞) a lane takes the scalar `libm` path.
pub const FAST_LIMIT: f64 = 1.0e6;

/// Largest `|n| = |round(2x/π)|` of the vectorised path: `⌊FAST_LIMIT·2/π⌋`, so
/// its angles stay within [`FAST_LIMIT`] (to half a quadrant).
const FAST_QUADRANTS: f64 = 636_619.0;

/// `2/π`.
const INV_PIO2: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
// π/2 = P1 + P2 + P3 + P3T to ~150 bits; P1, P2 and P3 carry at most 33
// significant bits each.
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1);
/// π/2 − P1 rounded: P1 + P1T is π/2 to within 2⁻⁸⁶ (the short reduction).
const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
/// 2⁻²⁴: the short reduction is used when `|x − n·π/2| ≥ |n|·2⁻²⁴`.
const SHORT_MIN_RATIO: f64 = 1.0 / 16_777_216.0;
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
/// [`S`] negated, as [`kernel_sin`] sums it.
const MINUS_S: [f64; 6] = [-S[0], -S[1], -S[2], -S[3], -S[4], -S[5]];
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
/// The lanes go through in chunks (up to 16, one register with AVX-512),
/// each stage a loop over a chunk's lanes (struct of arrays),
/// straight-line and branch-free, so LLVM packs the lanes into SIMD
/// registers. A chunk's one branch is taken when one of its lanes is beyond
/// [`FAST_LIMIT`], not finite, or so close to a multiple of π/2 that the
/// short reduction is not exact enough: then each lane of the array is
/// computed on its own on the precise path (the whole array's, so
/// that the chunk's padding lanes need not be kept for it: 134 instead of
/// 153 instructions for the study arm's fkine).
/// Allocation-free, `#![no_std]`.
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
    sin_cos_array_with::<Separate, N>(x)
}

/// [`sin_cos_array`] with the polynomials' multiply–adds formed by `A`:
/// the fused bodies of the generated code call it with theirs, so that on
/// a CPU with FMA the polynomials are one fused instruction per step
/// (shorter chains: the call is latency-bound) and one rounding fewer per
/// step. Still within 2 ulp (the accuracy tests run both); with
/// [`Separate`], bit for bit [`sin_cos_array`]. The reduction and the rare
/// precise path are the same in both. Always inlined: called outside a
/// function compiled with FMA, a fused `mul_add` is a library call.
#[inline(always)]
#[must_use]
pub fn sin_cos_array_with<A: MulAdd, const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    // AVX registers hold four doubles (the fused path runs AVX code even
    // inside a baseline build), so the angles go through as a multiple of
    // four. Padded to the baseline build's two instead, 5 or 6 angles cost
    // the Puma's fkine 532 instructions per call against 319 (callgrind).
    // AVX-512 builds (one-register chunks, `MAX_UNROLLED == LANES`) keep
    // their own layout.
    if A::LANES >= 4 && MAX_UNROLLED > LANES && !N.is_multiple_of(A::LANES) && N <= MAX_PADDED {
        return match N.next_multiple_of(A::LANES) {
            4 => padded::<A, N, 4>(x),
            8 => padded::<A, N, 8>(x),
            12 => padded::<A, N, 12>(x),
            _ => padded::<A, N, 16>(x),
        };
    }
    sin_cos_chunks::<A, N>(x)
}

/// Most angles [`sin_cos_array_with`] pads for a wider path.
const MAX_PADDED: usize = 16;

/// `x` padded to `M` lanes (a multiple of the path's register, `M ≥ N`),
/// through [`sin_cos_chunks`]. Each padding lane is the last angle plus a
/// different multiple of ½, as [`pad`] does: zeros, or one value twice, let
/// LLVM narrow or merge the lanes, which cost 20–30 more instructions.
#[inline(always)]
fn padded<A: MulAdd, const N: usize, const M: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let wide: [f64; M] = core::array::from_fn(|i| {
        if i < N {
            x[i]
        } else {
            x[N - 1] + 0.5 * (i + 1 - N) as f64
        }
    });
    let (sin, cos) = sin_cos_chunks::<A, M>(wide);
    (
        core::array::from_fn(|i| sin[i]),
        core::array::from_fn(|i| cos[i]),
    )
}

/// [`sin_cos_array_with`] on the build's registers.
#[inline(always)]
fn sin_cos_chunks<A: MulAdd, const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for start in (0..N).step_by(MAX_UNROLLED) {
        // With one-register chunks, a last chunk of at least half a
        // register is moved back to end at the array's end: recomputing
        // lanes is cheaper than padding, as LLVM narrows a register's code
        // to its live lanes (but it also merges lanes computed twice, so a
        // short last chunk is padded).
        let start = if MAX_UNROLLED == LANES && N >= LANES && N % LANES >= LANES / 2 {
            start.min(N - LANES)
        } else {
            start
        };
        let len = MAX_UNROLLED.min(N - start);
        let chunk = core::array::from_fn(|i| pad(&x, start + i));
        let Some((s, c)) = sin_cos_lanes::<A>(&chunk, len.next_multiple_of(LANES)) else {
            return sin_cos_each(&x);
        };
        for i in 0..MAX_UNROLLED {
            if i < len {
                (sin[start + i], cos[start + i]) = (s[i], c[i]);
            }
        }
    }
    (sin, cos)
}

/// Lane `i` of `x`, or past its end a padding lane: with one-register
/// chunks (AVX-512) 0, which needs no reduction; with long chunks the
/// last lane plus ½ (finite where it is, so it takes that lane's path).
/// Not the last lane itself: LLVM then merges the two lanes and shuffles
/// the results apart, which cost an odd N more instructions than N + 1
/// (callgrind, 5 angles: 420 instructions against 407 for 6; 7: 536
/// against 520); padded so, an odd N costs what N + 1 does.
#[inline(always)]
fn pad<const N: usize>(x: &[f64; N], i: usize) -> f64 {
    if MAX_UNROLLED == LANES {
        if i < N { x[i] } else { 0.0 }
    } else if i < N {
        x[i]
    } else {
        x[N - 1] + 0.5
    }
}

/// Most lanes in one straight-line pass of [`sin_cos_lanes`]; longer
/// arrays are cut into chunks of this many. 16: several registers' stages
/// interleave, and a loop over one-register chunks would not be unrolled
/// beyond three. With AVX too (padded to a multiple of four, see
/// [`sin_cos_array_with`]): one-register chunks there made the native
/// build's Puma FK 1.8× and general6's 1.45× slower (side by side,
/// 2026-12-24, Zen 3). With AVX-512, one register: on the Xeon of the
/// earlier sessions LLVM packed a longer chunk's tests into 512-bit
/// operations, which slowed the 256-bit arithmetic around them.
const MAX_UNROLLED: usize = if cfg!(target_feature = "avx512f") {
    LANES
} else {
    16
};

/// The first `len` lanes of `x` (`len` a multiple of [`LANES`], a
/// constant once inlined): each stage is a loop over them, so that the
/// lanes pack into SIMD registers and the stages of different registers
/// interleave. `None` when a lane needs the precise path.
#[inline(always)]
fn sin_cos_lanes<A: MulAdd>(
    x: &[f64; MAX_UNROLLED],
    len: usize,
) -> Option<([f64; MAX_UNROLLED], [f64; MAX_UNROLLED])> {
    let mut n = [0.0; MAX_UNROLLED];
    let mut quadrant = [0u64; MAX_UNROLLED];
    for i in 0..len {
        let shifted = x[i] * INV_PIO2 + TO_INT;
        quadrant[i] = shifted.to_bits();
        n[i] = shifted - TO_INT;
    }
    let mut y0 = [0.0; MAX_UNROLLED];
    let mut minus_y1 = [0.0; MAX_UNROLLED];
    // A bit per lane rather than `&&`, so the test stays branch-free.
    let mut short_ok = true;
    for i in 0..len {
        let r = reduce_short(x[i], n[i]);
        (y0[i], minus_y1[i]) = r;
        // NaN compares false, so NaN and ±∞ (whose n is not finite) fail
        // here too; |n| bounds |x| with the absolute value the second test
        // needs anyway.
        let abs_n = abs(n[i]);
        short_ok &= (abs_n <= FAST_QUADRANTS) & (abs(r.0) >= abs_n * SHORT_MIN_RATIO);
    }
    if !short_ok {
        return None;
    }
    let mut sin = [0.0; MAX_UNROLLED];
    let mut cos = [0.0; MAX_UNROLLED];
    for i in 0..len {
        let s = kernel_sin::<A>(y0[i], minus_y1[i]);
        let c = kernel_cos::<A>(y0[i], minus_y1[i]);
        (sin[i], cos[i]) = rotate(s, c, quadrant[i]);
    }
    Some((sin, cos))
}

/// The rare path, taken when [`sin_cos_lanes`] declines a chunk: every lane
/// of the array on its own.
#[cold]
#[inline(never)]
fn sin_cos_each<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {
    let mut sin = [0.0; N];
    let mut cos = [0.0; N];
    for i in 0..N {
        (sin[i], cos[i]) = sin_cos_precise(x[i]);
    }
    (sin, cos)
}

/// One angle with the three-part reduction, or `libm::sincos` beyond
/// [`FAST_LIMIT`] and for NaN and ±∞.
fn sin_cos_precise(x: f64) -> (f64, f64) {
    // NaN compares false, so it takes libm's path.
    let fast = abs(x) <= FAST_LIMIT;
    if !fast {
        return libm::sincos(x);
    }
    let shifted = x * INV_PIO2 + TO_INT;
    let n = shifted - TO_INT;
    let (y0, minus_y1) = reduce(x, n);
    rotate(
        kernel_sin::<Separate>(y0, minus_y1),
        kernel_cos::<Separate>(y0, minus_y1),
        shifted.to_bits(),
    )
}

/// `(sin, cos)` of `r + n·π/2` from `(sin r, cos r)` and the low bits of `n`
/// (`quadrant`): sin is ±sin r for even `n` and ±cos r for odd `n`, its sign
/// flipped in quadrants 2, 3, and cos's in 1, 2. Bit operations, no
/// selects: the swap is `s ^ ((s ^ c) & odd)`, cos's sign bit 1 ^ bit 0 of `n`.
#[inline(always)]
fn rotate(s: f64, c: f64, quadrant: u64) -> (f64, f64) {
    let odd = 0u64.wrapping_sub(quadrant & 1);
    let (s, c) = (s.to_bits(), c.to_bits());
    let swap = (s ^ c) & odd;
    let sin_sign = (quadrant & 2) << 62;
    // cos changes sign in quadrants 1 and 2: bit 1 of n + 1 = bit 1 ^ bit 0 of n.
    let cos_sign = sin_sign ^ (quadrant << 63);
    (
        f64::from_bits(s ^ swap ^ sin_sign),
        f64::from_bits(c ^ swap ^ cos_sign),
    )
}

/// `x − n·π/2` as a double-double `y₀ + y₁`, returned as `(y₀, −y₁)` (see
/// [`kernel_sin`]), with the two-part constant
/// (fdlibm's first medium step): `x − n·P1` is exact and `n·P1T` is off by
/// at most `|n|·2⁻⁸⁵`, as is `P1 + P1T` from π/2, so the error is below
/// `|n|·2⁻⁸⁴`. Where `|y₀| ≥ |n|·`[`SHORT_MIN_RATIO`] that is at most 2⁻⁶⁰
/// of the result, far below an ulp; nearer a multiple of π/2 the caller
/// takes [`reduce`]. (`y₁` recovers `y₀`'s rounding where used: `r − y₀` is exact
/// (Sterbenz) while `|r| ≥ 2|n·P1T|`, and below that `|y₀| < 3·|n|·2⁻³²`.)
#[inline(always)]
fn reduce_short(x: f64, n: f64) -> (f64, f64) {
    // Exact: x is within a factor 2 of n·P1 (Sterbenz), or n = 0.
    let r = x - n * PIO2_1;
    let w = n * PIO2_1T;
    let y0 = r - w;
    (y0, w - (r - y0))
}

/// `x − n·π/2` as a double-double `y₀ + y₁`, returned as `(y₀, −y₁)`, good
/// to ~118 bits even for the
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
    (y0, (y0 - r3) - low)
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

/// sin(x + y) for |x| ≤ π/4, |y| ≤ ulp(x)/2, from `x` and `minus_y = −y`:
/// fdlibm's `__kernel_sin` polynomial `x + x³·(S1 + x²·P)` plus the tail's
/// first-order term `y` (fdlibm adds `y·(1 − x²/2)`; the dropped `x²y/2` is
/// below 0.16 ulp of the result). Summed as `x − (x³·(−S1 − x²·P) + (−y))`
/// so that the small terms are `+0` for `x = −0`, whose sine keeps its sign.
#[inline(always)]
fn kernel_sin<A: MulAdd>(x: f64, minus_y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let s = &MINUS_S;
    // s₀ + z·(s₁ + z·(s₂ + z·s₃) + z·w·(s₄ + z·s₅)), each step one multiply–add.
    let high = A::mul_add(z, s[5], s[4]);
    let low = A::mul_add(z, A::mul_add(z, s[3], s[2]), s[1]);
    let minus_p = A::mul_add(z, A::mul_add(z * w, high, low), s[0]);
    x - A::mul_add(z * x, minus_p, minus_y)
}

/// cos(x + y) for |x| ≤ π/4, |y| ≤ ulp(x)/2, from `x` and `minus_y = −y`:
/// fdlibm's `__kernel_cos` polynomial summed as `1 + ((x⁴·P − x·y) − x²/2)`,
/// the last addition the one rounding of size (fdlibm also recovers
/// `1 − x²/2`'s, a quarter ulp, at three more operations).
#[inline(always)]
fn kernel_cos<A: MulAdd>(x: f64, minus_y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    // z·(C₀ + z·(C₁ + z·C₂)) + w²·(C₃ + z·(C₄ + z·C₅)), each step one multiply–add.
    let low = A::mul_add(z, A::mul_add(z, C[2], C[1]), C[0]);
    let high = A::mul_add(z, A::mul_add(z, C[5], C[4]), C[3]);
    let r = A::mul_add(w * w, high, z * low);
    1.0 + A::mul_add(-0.5, z, A::mul_add(z, r, x * minus_y))
}

/// `|x|` by clearing the sign bit (`f64::abs` is not in `core` on every
/// supported toolchain).
#[inline(always)]
fn abs(x: f64) -> f64 {
    f64::from_bits(x.to_bits() & !(1 << 63))
}

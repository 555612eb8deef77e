//! `sin_cos_array` against the platform's libm (`f64::sin_cos`, glibc on
//! Linux): at most 2 ulp on more than 10⁶ points of |x| ≤ 1e5, the same on
//! the slow path beyond, exact special values; both forms of its
//! polynomials, separate (`sin_cos_array`) and fused
//! (`sin_cos_array_with::<Fma>`, as the generated code's fused bodies call it).

use symdyn_core::math::{FAST_LIMIT, sin_cos_array, sin_cos_array_with};
use symdyn_core::mul_add::MulAdd;

/// One rounding per multiply–add (`f64::mul_add`: the instruction where the
/// CPU has it, a correctly rounded library call elsewhere).
enum Fma {}

impl MulAdd for Fma {
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
    }
}

/// [`Fma`] on four-double registers, as the facade's fused path declares
/// itself inside a baseline build: its angles are padded to a multiple of
/// four (seven go through as eight), where [`Fma`] pads to the build's width.
enum WideFma {}

impl MulAdd for WideFma {
    const LANES: usize = 4;

    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        a.mul_add(b, c)
    }
}

/// Every form, side by side.
type Form<const N: usize> = fn([f64; N]) -> ([f64; N], [f64; N]);
const FORMS: [(&str, Form<7>); 3] = [
    ("separate", sin_cos_array::<7>),
    ("fused", sin_cos_array_with::<Fma, 7>),
    ("fused, four lanes", sin_cos_array_with::<WideFma, 7>),
];

/// The claim under test.
const MAX_ULP: u64 = 2;

/// Position of `x` on the line of doubles (±0 both at 0), so that the
/// distance of two positions is their distance in ulps.
fn ordinal(x: f64) -> i64 {
    let magnitude = (x.to_bits() & !(1 << 63)) as i64;
    if x.is_sign_negative() {
        -magnitude
    } else {
        magnitude
    }
}

fn ulps(a: f64, b: f64) -> u64 {
    ordinal(a).abs_diff(ordinal(b))
}

/// A deterministic uniform generator (splitmix64), enough for a sweep.
struct SplitMix(u64);

impl SplitMix {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The largest ulp distance of either form from `f64::sin_cos` over
/// `points`, evaluated seven at a time (a padded block and a full one),
/// with the form and the point where it is.
fn worst_ulps(points: &[f64]) -> (u64, &'static str, f64) {
    let mut worst = (0, "", 0.0);
    for (form, f) in FORMS {
        for chunk in points.chunks(7) {
            let mut x = [0.0; 7];
            x[..chunk.len()].copy_from_slice(chunk);
            let (s, c) = f(x);
            for i in 0..chunk.len() {
                let (rs, rc) = x[i].sin_cos();
                let d = ulps(s[i], rs).max(ulps(c[i], rc));
                if d > worst.0 {
                    worst = (d, form, x[i]);
                }
            }
        }
    }
    worst
}

#[test]
fn within_two_ulp_of_libm_up_to_1e5() {
    let mut rng = SplitMix(0x5EED);
    let mut points = Vec::with_capacity(1_400_000);
    // Uniform over [-1e5, 1e5].
    points.extend((0..600_000).map(|_| (2.0 * rng.unit() - 1.0) * 1e5));
    // Uniform over a few turns, where joint angles live.
    points.extend((0..200_000).map(|_| (2.0 * rng.unit() - 1.0) * 8.0));
    // Log-uniform magnitudes from 1e-300 to 1e5, both signs.
    points.extend((0..200_000).map(|i| {
        let m = 10f64.powf(-300.0 + 305.0 * rng.unit());
        if i % 2 == 0 { m } else { -m }
    }));
    // The doubles nearest k·π/2 and their neighbours, where the reduction
    // cancels most: up to 1e5 = 63 662·π/2.
    for k in 0..=63_662 {
        let x = k as f64 * core::f64::consts::FRAC_PI_2;
        for y in [
            x,
            f64::from_bits(x.to_bits() + 1),
            f64::from_bits(x.to_bits().max(1) - 1),
        ] {
            points.push(y);
            points.push(-y);
        }
    }
    assert!(points.len() >= 1_000_000);
    let (worst, form, at) = worst_ulps(&points);
    assert!(worst <= MAX_ULP, "{worst} ulp ({form}) at x = {at:e}");
}

#[test]
fn within_two_ulp_either_side_of_the_short_reductions_limit() {
    // The short reduction x − n·(P1 + P1T) is used while
    // |x − n·π/2| ≥ |n|·2⁻²⁴ and the three-part one nearer: points a few
    // thousandths either side of that distance from k·π/2, up to 1e5
    // (seven in a row per call, so whole calls take one path or the other).
    let mut points = Vec::new();
    for k in (1..=63_662).step_by(7) {
        let centre = k as f64 * core::f64::consts::FRAC_PI_2;
        let limit = k as f64 / 16_777_216.0;
        for factor in [0.995, 0.999, 1.001, 1.005, 1.02] {
            points.push(centre + factor * limit);
            points.push(centre - factor * limit);
            points.push(-centre - factor * limit);
        }
    }
    let (worst, form, at) = worst_ulps(&points);
    assert!(worst <= MAX_ULP, "{worst} ulp ({form}) at x = {at:e}");
}

#[test]
fn slow_path_beyond_the_fast_range_is_within_two_ulp() {
    let mut rng = SplitMix(0xB16);
    let mut points: Vec<f64> = (0..20_000)
        .map(|i| {
            let m = 10f64.powf(5.0 + 303.0 * rng.unit());
            if i % 2 == 0 { m } else { -m }
        })
        .collect();
    let edge = FAST_LIMIT;
    points.extend([
        edge,
        f64::from_bits(edge.to_bits() - 1),
        f64::from_bits(edge.to_bits() + 1),
        -edge,
        f64::MAX,
        f64::MIN,
        1e300,
        -1e300,
        // 2^20·π/2, where a fast reduction's n·π/2 stops being exact.
        1_647_099.324_344_387_7,
    ]);
    let (worst, form, at) = worst_ulps(&points);
    assert!(worst <= MAX_ULP, "{worst} ulp ({form}) at x = {at:e}");
}

#[test]
fn special_values() {
    special_values_of(sin_cos_array);
    special_values_of(sin_cos_array_with::<Fma, 8>);
    let (s, c) =
        sin_cos_array_with::<Fma, 4>([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::NAN]);
    assert!(s.iter().chain(&c).all(|v| v.is_nan()));
    // A padding lane made from a last lane that is NaN, ±∞ or beyond the
    // fast range takes the precise path without disturbing the others.
    for last in [f64::NAN, f64::INFINITY, 2.0 * FAST_LIMIT] {
        let (s, c) = sin_cos_array_with::<WideFma, 3>([0.5, -1.0e-300, last]);
        assert_eq!((s[0], c[0]), 0.5f64.sin_cos());
        assert_eq!((s[1], c[1]), (-1.0e-300, 1.0));
        assert_eq!(s[2].is_nan(), last.is_nan() || last.is_infinite());
    }
}

fn special_values_of(f: Form<8>) {
    let (s, c) = f([0.0, -0.0, 5e-324, -5e-324, 2.2e-308, 1e5, 1e-200, 1.0]);
    // sin(±0) = ±0 with its sign; cos 0 = 1.
    assert_eq!(s[0].to_bits(), 0.0f64.to_bits());
    assert_eq!(s[1].to_bits(), (-0.0f64).to_bits());
    assert_eq!((c[0], c[1]), (1.0, 1.0));
    // sin x = x and cos x = 1 exactly for subnormal and tiny x.
    for i in [2, 3, 4, 6] {
        assert_eq!(s[i], [0.0, 0.0, 5e-324, -5e-324, 2.2e-308, 0.0, 1e-200][i]);
        assert_eq!(c[i], 1.0);
    }
    assert!(ulps(s[5], 1e5f64.sin()) <= MAX_ULP && ulps(c[5], 1e5f64.cos()) <= MAX_ULP);

    let (s, c) = sin_cos_array([f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -f64::NAN]);
    assert!(s.iter().chain(&c).all(|v| v.is_nan()));
}

#[test]
fn quadrants_of_exact_multiples_of_a_right_angle() {
    use core::f64::consts::{FRAC_PI_2, PI};
    let (s, c) = sin_cos_array([FRAC_PI_2, PI, 3.0 * FRAC_PI_2, -FRAC_PI_2, 2.0 * PI]);
    // sin and cos of the doubles nearest kπ/2: ±1, or within ulp(kπ/2) of 0.
    let one = [
        (1.0, 0.0),
        (0.0, -1.0),
        (-1.0, 0.0),
        (-1.0, 0.0),
        (0.0, 1.0),
    ];
    for (i, (es, ec)) in one.into_iter().enumerate() {
        assert!(
            (s[i] - es).abs() <= 1e-15 && (c[i] - ec).abs() <= 1e-15,
            "lane {i}"
        );
    }
    // sin(fl(π)) = π − fl(π) ≈ 1.2246e-16, exactly what libm returns.
    assert_eq!(s[1], PI.sin());
}

#[test]
fn every_array_length_agrees_with_the_scalar_call() {
    fn check<const N: usize>() {
        let x: [f64; N] = core::array::from_fn(|i| 0.7 * i as f64 - 2.0);
        for (form, (s, c)) in [
            ("separate", sin_cos_array(x)),
            ("fused", sin_cos_array_with::<Fma, N>(x)),
            ("fused, four lanes", sin_cos_array_with::<WideFma, N>(x)),
        ] {
            for i in 0..N {
                let (rs, rc) = x[i].sin_cos();
                assert!(
                    ulps(s[i], rs) <= MAX_ULP && ulps(c[i], rc) <= MAX_ULP,
                    "N = {N}, lane {i} ({form})"
                );
            }
        }
    }
    check::<0>();
    check::<1>();
    check::<3>();
    check::<4>();
    check::<5>();
    check::<6>();
    check::<7>();
    check::<8>();
    check::<9>();
    // Chunk boundaries: 16 lanes per straight-line pass with SSE2, one
    // register (4) with AVX.
    check::<2>();
    check::<12>();
    check::<16>();
    check::<17>();
    check::<33>();
}

//! The instruction set generated code runs on, chosen when it runs.
//!
//! The workspace's release profile targets baseline x86-64 (SSE2: two-operand
//! instructions, no fused multiply–add), so that a binary runs on any x86-64
//! machine. A generated function of more than a few dozen operations is
//! therefore emitted twice from one body, generic over [`MulAdd`]: once with
//! every `a·b + c` of its sums as two operations ([`Separate`], the baseline
//! build's code, bit for bit what the body computes as written), once as
//! fused multiply–adds ([`Fused`], one rounding each), compiled for x86-64-v3
//! (AVX2, FMA, three-operand VEX forms). [`run`] takes the second on a CPU that
//! has those features (checked once, then two relaxed loads per call; on a
//! build for such a CPU, `-C target-cpu=native`, without a check), the first
//! otherwise, and always without `std` or off x86-64.
//!
//! The two paths agree to a few units in the last place of each rounding
//! (the generated crate's `simd` test: relative 1e-12 on every robot);
//! [`set_fused`] turns the fused path off for results that are the same bit
//! for bit on every machine.
//!
//! The runtime selection is [`pulp`](https://docs.rs/pulp)'s: its safe API
//! runs a closure-like value inside a function compiled with the target
//! features, so this crate keeps `#![forbid(unsafe_code)]`.

use core::sync::atomic::{AtomicBool, Ordering};

pub use symdyn_core::mul_add::{MulAdd, Separate};

/// `a·b + c` with one rounding: one instruction where the function is
/// compiled with FMA (inside [`run`]), a slow library call anywhere else.
#[derive(Clone, Copy, Debug)]
pub enum Fused {}

impl MulAdd for Fused {
    /// The fused path runs in x86-64-v3 code (inside [`run`]), whose AVX
    /// registers hold four doubles even where the build's baseline holds two.
    const LANES: usize = 4;

    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        #[cfg(feature = "std")]
        {
            a.mul_add(b, c)
        }
        #[cfg(not(feature = "std"))]
        {
            libm::fma(a, b, c)
        }
    }
}

/// One call of a generated function, on either path.
pub trait Kernel {
    /// The function's return type.
    type Output;
    /// The body with [`Separate`].
    fn separate(self) -> Self::Output;
    /// The body with [`Fused`] (only called where FMA is compiled in).
    fn fused(self) -> Self::Output;
}

/// Whether [`run`] may take the fused path (see [`set_fused`]).
static FUSED_ALLOWED: AtomicBool = AtomicBool::new(true);

/// Lets generated functions take the fused path on CPUs that have it
/// (`true`, the default) or keeps them on the baseline path (`false`: the
/// same bits on every machine, at the baseline's speed). Takes effect on
/// every thread from the next call.
pub fn set_fused(allowed: bool) {
    FUSED_ALLOWED.store(allowed, Ordering::Relaxed);
}

/// Whether generated functions take the fused path here: allowed by
/// [`set_fused`] and supported by this build and CPU.
#[must_use]
pub fn fused_active() -> bool {
    FUSED_ALLOWED.load(Ordering::Relaxed) && fused_supported()
}

/// Whether this build and CPU can run the fused path (x86-64 with AVX2 and
/// FMA, and `std` for the runtime check).
#[must_use]
pub fn fused_supported() -> bool {
    #[cfg(all(
        target_arch = "x86_64",
        target_feature = "avx2",
        target_feature = "fma"
    ))]
    {
        true
    }
    #[cfg(all(
        feature = "std",
        target_arch = "x86_64",
        not(all(target_feature = "avx2", target_feature = "fma"))
    ))]
    {
        pulp::x86::V3::try_new().is_some()
    }
    #[cfg(not(any(
        all(
            target_arch = "x86_64",
            target_feature = "avx2",
            target_feature = "fma"
        ),
        all(feature = "std", target_arch = "x86_64")
    )))]
    {
        false
    }
}

/// Runs `kernel` on the fused path where [`fused_active`], else on the
/// separate one.
#[inline(always)]
pub fn run<K: Kernel>(kernel: K) -> K::Output {
    #[cfg(all(
        target_arch = "x86_64",
        target_feature = "avx2",
        target_feature = "fma"
    ))]
    if FUSED_ALLOWED.load(Ordering::Relaxed) {
        return kernel.fused();
    }
    #[cfg(all(
        feature = "std",
        target_arch = "x86_64",
        not(all(target_feature = "avx2", target_feature = "fma"))
    ))]
    if FUSED_ALLOWED.load(Ordering::Relaxed)
        && let Some(v3) = pulp::x86::V3::try_new()
    {
        return v3.vectorize(FusedCall(kernel));
    }
    kernel.separate()
}

/// [`Kernel::fused`] as the value pulp runs inside its x86-64-v3 function:
/// `call` is inlined there, and with it the whole body (a closure's call
/// is not always inlined, and then the body would be compiled without the
/// features).
#[cfg(all(
    feature = "std",
    target_arch = "x86_64",
    not(all(target_feature = "avx2", target_feature = "fma"))
))]
struct FusedCall<K>(K);

#[cfg(all(
    feature = "std",
    target_arch = "x86_64",
    not(all(target_feature = "avx2", target_feature = "fma"))
))]
impl<K: Kernel> pulp::NullaryFnOnce for FusedCall<K> {
    type Output = K::Output;

    #[inline(always)]
    fn call(self) -> K::Output {
        self.0.fused()
    }
}

/// The body of a dispatched generated function of `n` joints:
/// `__dispatch!(n, Robot::name_with(q, qd) -> R)` calls
/// `Robot::name_with::<M>(q, qd)` through [`run`], `M` the path's
/// [`MulAdd`]; the arguments are `&SVector<f64, n>`, and one after a `;` is
/// an [`Euler`](crate::Euler).
#[doc(hidden)]
#[macro_export]
macro_rules! __dispatch {
    ($n:literal, $robot:ident :: $body:ident ( $($arg:ident),* ) -> $ret:ty) => {
        $crate::__dispatch!(@call $robot::$body(
            $($arg: &$crate::nalgebra::SVector<f64, $n>),*
        ) -> $ret)
    };
    ($n:literal, $robot:ident :: $body:ident ( $($arg:ident),* ; $euler:ident ) -> $ret:ty) => {
        $crate::__dispatch!(@call $robot::$body(
            $($arg: &$crate::nalgebra::SVector<f64, $n>,)* $euler: $crate::Euler
        ) -> $ret)
    };
    (@call $robot:ident :: $body:ident ( $($arg:ident : $ty:ty),* ) -> $ret:ty) => {{
        struct Call<T>(T);
        impl $crate::simd::Kernel for Call<($($ty,)*)> {
            type Output = $ret;
            #[inline(always)]
            fn separate(self) -> $ret {
                let ($($arg,)*) = self.0;
                $robot::$body::<$crate::simd::Separate>($($arg),*)
            }
            #[inline(always)]
            fn fused(self) -> $ret {
                let ($($arg,)*) = self.0;
                $robot::$body::<$crate::simd::Fused>($($arg),*)
            }
        }
        $crate::simd::run(Call(($($arg,)*)))
    }};
}

//! `sin_cos_array::<N>` against N calls of `f64::sin_cos` (the platform's
//! libm), N = 1…8 and 12, in thread CPU time , best of 25 interleaved
//! runs, so the figures are the least disturbed on a shared machine.
//!
//! ```sh
//! cargo run --release -p symdyn-core --example sin_cos_timing
//! RUSTFLAGS="-C target-cpu=native" cargo run --release -p symdyn-core \
//!     --example sin_cos_timing --target-dir target/native
//! ```
//!
//! Each call gets fresh angles in a few turns (through `black_box`), and
//! every output is consumed.

use std::hint::black_box;
use symdyn_core::math::sin_cos_array;
use symdyn_testkit::thread_cpu_time;

/// Calls per run.
const CALLS: usize = 20_000;
const RUNS: usize = 25;

fn angles<const N: usize>(k: usize) -> [f64; N] {
    core::array::from_fn(|i| {
        (0.37 + 0.91 * i as f64 + 1e-4 * k as f64) * if i % 2 == 0 { 1.0 } else { -1.0 }
    })
}

#[inline(never)]
fn array<const N: usize>(x: &[f64; N]) -> f64 {
    let (s, c) = sin_cos_array(*x);
    let mut sum = 0.0;
    for i in 0..N {
        sum += s[i] + c[i];
    }
    sum
}

#[inline(never)]
fn scalar<const N: usize>(x: &[f64; N]) -> f64 {
    let mut sum = 0.0;
    for &xi in x {
        let (s, c) = xi.sin_cos();
        sum += s + c;
    }
    sum
}

/// ns per call of `f` over `CALLS` fresh inputs.
fn run<const N: usize>(inputs: &[[f64; N]], f: fn(&[f64; N]) -> f64) -> f64 {
    let start = thread_cpu_time();
    let mut acc = 0.0;
    for x in inputs {
        acc += f(black_box(x));
    }
    black_box(acc);
    (thread_cpu_time() - start).as_nanos() as f64 / inputs.len() as f64
}

fn compare<const N: usize>() {
    let inputs: Vec<[f64; N]> = (0..CALLS).map(angles::<N>).collect();
    let (mut best_a, mut best_s) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..RUNS {
        best_a = best_a.min(run(&inputs, array::<N>));
        best_s = best_s.min(run(&inputs, scalar::<N>));
    }
    println!(
        "| {N} | {best_a:.1} | {best_s:.1} | {:.2}× |",
        best_a / best_s
    );
}

fn main() {
    println!("| N | `sin_cos_array` [ns] | N × `f64::sin_cos` [ns] | ratio |");
    println!("|---:|---:|---:|---:|");
    compare::<1>();
    compare::<2>();
    compare::<3>();
    compare::<4>();
    compare::<5>();
    compare::<6>();
    compare::<7>();
    compare::<8>();
    compare::<12>();
}

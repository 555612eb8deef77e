//! This core's scalar `f64` throughput: the "limit" the README sets beside
//! every benchmark figure (operations ÷ throughput).
//!
//! Eight independent dependency chains per loop (more than the FP latency
//! times the number of FP ports), so the loop is bound by how many scalar
//! multiplications or additions the core issues per nanosecond, not by
//! their latency; and `symdyn::math::sin_cos` (what the generated code
//! calls) on independent arguments. Thread CPU time, best of 15 runs of
//! ~20 ms each (the least disturbed by other processes on a shared machine).
//!
//! ```sh
//! cargo run --release -p symdyn-benches --bin core_throughput
//! ```
//!
//! Check the loops stayed scalar (no packed `mulpd`/`addpd`):
//! `objdump -d target/release/core_throughput | grep -c 'mulsd\|addsd'`.

use std::hint::black_box;

use symdyn_testkit::thread_cpu_time;

/// Loop iterations per run (each does 8 operations).
const ITERATIONS: u64 = 2_000_000;
const RUNS: usize = 15;

/// 8 chains of `x ← x · c`.
#[inline(never)]
fn muls(n: u64, c: f64) -> f64 {
    let mut x = [1.0f64, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7].map(black_box);
    for _ in 0..n {
        x[0] *= c;
        x[1] *= c;
        x[2] *= c;
        x[3] *= c;
        x[4] *= c;
        x[5] *= c;
        x[6] *= c;
        x[7] *= c;
    }
    x.iter().sum()
}

/// 8 chains of `x ← x + c`.
#[inline(never)]
fn adds(n: u64, c: f64) -> f64 {
    let mut x = [1.0f64, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7].map(black_box);
    for _ in 0..n {
        x[0] += c;
        x[1] += c;
        x[2] += c;
        x[3] += c;
        x[4] += c;
        x[5] += c;
        x[6] += c;
        x[7] += c;
    }
    x.iter().sum()
}

/// `sin_cos` of 8 independent arguments per iteration.
#[inline(never)]
fn sin_cos(n: u64, step: f64) -> f64 {
    let mut sum = 0.0;
    let mut t = black_box(0.3);
    for _ in 0..n {
        for k in 0..8 {
            let (s, c) = symdyn::math::sin_cos(t + k as f64);
            sum += s + c;
        }
        t += step;
    }
    sum
}

/// Best ns per operation of `f(n)` doing `ops_per_iteration · n` operations.
fn best_ns(f: impl Fn(u64) -> f64, n: u64, ops_per_iteration: f64) -> f64 {
    (0..RUNS)
        .map(|_| {
            let start = thread_cpu_time();
            black_box(f(black_box(n)));
            (thread_cpu_time() - start).as_secs_f64() * 1e9 / (n as f64 * ops_per_iteration)
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let mul = best_ns(|n| muls(n, 1.000_000_001), ITERATIONS, 8.0);
    let add = best_ns(|n| adds(n, 1e-9), ITERATIONS, 8.0);
    // A quarter of the iterations: each sin_cos is ~10–50× an add.
    let trig = best_ns(|n| sin_cos(n, 1e-3), ITERATIONS / 16, 8.0);
    println!("scalar f64 throughput of this core (thread CPU time, best of {RUNS} runs)\n");
    println!("| operation | ns per operation | operations per ns |");
    println!("|---|---:|---:|");
    println!(
        "| mul (8 independent chains) | {mul:.3} | {:.2} |",
        1.0 / mul
    );
    println!(
        "| add (8 independent chains) | {add:.3} | {:.2} |",
        1.0 / add
    );
    println!(
        "| `symdyn::math::sin_cos` (independent arguments) | {trig:.2} | {:.3} |",
        1.0 / trig
    );
}

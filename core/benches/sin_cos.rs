//! `sin_cos_array` against N calls of `f64::sin_cos` (the platform's libm)
//! for the joint counts of the benchmarked arms: 3, 6 and 7. Both sides get
//! fresh angles through `black_box` and every output is consumed.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use symdyn_core::math::sin_cos_array;

fn angles<const N: usize>() -> [f64; N] {
    core::array::from_fn(|i| 0.37 + 0.91 * i as f64)
}

fn sum<const N: usize>((s, c): ([f64; N], [f64; N])) -> f64 {
    s.iter().chain(&c).sum()
}

fn compare<const N: usize>(c: &mut Criterion) {
    let mut group = c.benchmark_group("sin_cos");
    let x = angles::<N>();
    group.bench_function(BenchmarkId::new("sin_cos_array", N), |b| {
        b.iter(|| sum(sin_cos_array(black_box(x))))
    });
    group.bench_function(BenchmarkId::new("f64::sin_cos x N", N), |b| {
        b.iter(|| {
            let x = black_box(x);
            let mut s = [0.0; N];
            let mut c = [0.0; N];
            for i in 0..N {
                (s[i], c[i]) = x[i].sin_cos();
            }
            sum((s, c))
        })
    });
    group.finish();
}

fn benches(c: &mut Criterion) {
    compare::<3>(c);
    compare::<6>(c);
    compare::<7>(c);
}

criterion_group!(sin_cos, benches);
criterion_main!(sin_cos);

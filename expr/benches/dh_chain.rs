//! The engine's own cost: graph building, simplification and scheduling of
//! the product of 20 symbolic Denavit–Hartenberg transforms (joint angles
//! `q1..q20`, lengths `a1.., d1..` and twists `alpha1..` all symbols).

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Matrix4;
use num_traits::{One, Zero};
use symdyn_expr::{Expr, Schedule, reset};

const LINKS: usize = 20;

/// `Rz(θ) Tz(d) Tx(a) Rx(α)`.
fn dh(i: usize) -> Matrix4<Expr> {
    let s = |n: &str| Expr::sym(&format!("{n}{i}"));
    let (st, ct) = s("q").sin_cos();
    let (sa, ca) = s("alpha").sin_cos();
    let (a, d) = (s("a"), s("d"));
    let (o, l) = (Expr::zero(), Expr::one());
    Matrix4::new(
        ct,
        -st * ca,
        st * sa,
        a * ct,
        st,
        ct * ca,
        -ct * sa,
        a * st,
        o,
        sa,
        ca,
        d,
        o,
        o,
        o,
        l,
    )
}

/// The chain's end pose: the 12 non-trivial entries.
fn chain() -> Vec<Expr> {
    reset();
    let t = (1..=LINKS).fold(Matrix4::identity(), |t, i| t * dh(i));
    (0..3)
        .flat_map(|r| (0..4).map(move |c| (r, c)))
        .map(|(r, c)| t[(r, c)])
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("dh20");
    g.sample_size(10);
    g.bench_function("build", |b| b.iter(chain));
    g.bench_function("build+schedule", |b| b.iter(|| Schedule::new(&chain())));
    g.bench_function("build+simplify+schedule", |b| {
        b.iter(|| {
            let simplified: Vec<Expr> = chain().into_iter().map(Expr::simplify).collect();
            Schedule::new(&simplified)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);

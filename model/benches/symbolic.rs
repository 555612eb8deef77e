//! The full symbolic derivation (every output of `symbolic::derive`) of the
//! 6-DoF Puma 560 and the 7-DoF Panda; it runs inside the compiler.

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn_model::{Spec, symbolic, toml_spec};

fn robot(stem: &str) -> Spec {
    let path = format!("{}/../robots/{stem}.toml", env!("CARGO_MANIFEST_DIR"));
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn derivation(c: &mut Criterion) {
    let mut group = c.benchmark_group("symbolic derive");
    group.sample_size(10);
    for (name, spec) in [
        ("puma560 (6 DoF)", robot("puma560")),
        ("panda (7 DoF)", robot("panda")),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| {
                symdyn_expr::reset();
                symbolic::derive(&spec).unwrap().dof
            })
        });
    }
    group.finish();
}

criterion_group!(benches, derivation);
criterion_main!(benches);

//! Numeric RNE and CRBA of the study's 3-DoF arm and the 6-DoF Puma 560.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::SVector;
use std::hint::black_box;
use symdyn_model::{NumericModel, RobotModel, Spec, toml_spec};

fn puma() -> Spec {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.toml");
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn bench<const N: usize>(c: &mut Criterion, name: &str, spec: &Spec) {
    let model = NumericModel::<N>::new(spec).unwrap();
    let q = SVector::<f64, N>::from_fn(|i, _| 0.3 + 0.1 * i as f64);
    let qd = SVector::<f64, N>::from_fn(|i, _| 0.5 - 0.2 * i as f64);
    let qdd = SVector::<f64, N>::from_fn(|i, _| -0.4 + 0.15 * i as f64);
    c.bench_function(&format!("rne {name}"), |b| {
        b.iter(|| model.rne(black_box(&q), black_box(&qd), black_box(&qdd)))
    });
    c.bench_function(&format!("crba {name}"), |b| {
        b.iter(|| model.mass_matrix(black_box(&q)))
    });
}

fn numeric(c: &mut Criterion) {
    bench::<3>(c, "rpr (3 DoF)", &Spec::study_rpr());
    bench::<6>(c, "puma560 (6 DoF)", &puma());
}

criterion_group!(benches, numeric);
criterion_main!(benches);

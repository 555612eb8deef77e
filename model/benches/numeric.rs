//! The numeric reference model's hot paths (the baseline the generated code
//! is compared against) on the study's 3-DoF arm, the Puma 560 and the Panda.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::SVector;
use std::hint::black_box;
use symdyn_model::{NumericModel, RobotModel, Spec, toml_spec};
use symdyn_testkit::ThreadCpuTime;

fn robot(file: &str) -> Spec {
    let path = format!("{}/../robots/{file}.toml", env!("CARGO_MANIFEST_DIR"));
    toml_spec::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn bench<const N: usize>(c: &mut Criterion<ThreadCpuTime>, name: &str, spec: &Spec) {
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
    c.bench_function(&format!("gravity {name}"), |b| {
        b.iter(|| model.gravity(black_box(&q)))
    });
    c.bench_function(&format!("coriolis {name}"), |b| {
        b.iter(|| model.coriolis(black_box(&q), black_box(&qd)))
    });
    c.bench_function(&format!("fkine {name}"), |b| {
        b.iter(|| model.fkine(black_box(&q)))
    });
    c.bench_function(&format!("jacobian {name}"), |b| {
        b.iter(|| model.jacobian(black_box(&q)))
    });
    c.bench_function(&format!("jacobian_dot {name}"), |b| {
        b.iter(|| model.jacobian_dot(black_box(&q), black_box(&qd)))
    });
}

fn numeric(c: &mut Criterion<ThreadCpuTime>) {
    bench::<3>(c, "rpr", &Spec::study_rpr());
    bench::<6>(c, "puma560", &robot("puma560"));
    bench::<7>(c, "panda", &robot("panda"));
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = numeric
}
criterion_main!(benches);

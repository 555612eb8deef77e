//! The numeric reference model's hot paths (the baseline the generated code
//! is compared against) on the study's 3-DoF arm, the Puma 560 and the Panda,
//! and `B`, `B⁻¹` on the Stanford arm and the general 6- and 7-DoF arms.

use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::SVector;
use std::hint::black_box;
use symdyn_model::{Chain, Dual, NumericModel, RobotModel, Spec, rne, toml_spec};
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
    let tau = model.rne(&q, &qd, &qdd);
    c.bench_function(&format!("aba {name}"), |b| {
        b.iter(|| model.aba(black_box(&q), black_box(&qd), black_box(&tau)))
    });
    c.bench_function(&format!("mass_matrix_inverse {name}"), |b| {
        b.iter(|| model.mass_matrix_inverse(black_box(&q)))
    });
    c.bench_function(&format!("inverse_dynamics_derivatives {name}"), |b| {
        b.iter(|| {
            model.inverse_dynamics_derivatives(black_box(&q), black_box(&qd), black_box(&qdd))
        })
    });
    c.bench_function(&format!("forward_dynamics_derivatives {name}"), |b| {
        b.iter(|| {
            model.forward_dynamics_derivatives(black_box(&q), black_box(&qd), black_box(&tau))
        })
    });
    // The independent check the analytical derivatives are tested against:
    // two RNE passes on dual numbers with N directions each.
    let dual = Chain::<Dual<N>, N>::from_spec(spec).unwrap();
    c.bench_function(
        &format!("rne derivatives by N-direction dual numbers {name}"),
        |b| {
            b.iter(|| {
                let (q, qd, qdd) = (black_box(&q), black_box(&qd), black_box(&qdd));
                let seeded = |x: &SVector<f64, N>| {
                    SVector::<Dual<N>, N>::from_fn(|i, _| Dual::variable(x[i], i))
                };
                let constant = |x: &SVector<f64, N>| x.map(Dual::constant);
                let by_q = rne::rne(&dual, &seeded(q), &constant(qd), &constant(qdd), true);
                let by_qd = rne::rne(&dual, &constant(q), &seeded(qd), &constant(qdd), true);
                (by_q, by_qd)
            })
        },
    );
    // The alternative to N directions per pass: 2N passes of a one-direction dual.
    let dual1 = Chain::<Dual<1>, N>::from_spec(spec).unwrap();
    c.bench_function(
        &format!("rne derivatives by 2N one-direction passes {name}"),
        |b| {
            b.iter(|| {
                let (q, qd, qdd) = (black_box(&q), black_box(&qd), black_box(&qdd));
                let mut out = [[[0.0; N]; N]; 2];
                for (w, seeded) in out.iter_mut().enumerate() {
                    for (j, column) in seeded.iter_mut().enumerate() {
                        let lift = |x: &SVector<f64, N>, k: usize| {
                            SVector::<Dual<1>, N>::from_fn(|i, _| {
                                if k == w && i == j {
                                    Dual::variable(x[i], 0)
                                } else {
                                    Dual::constant(x[i])
                                }
                            })
                        };
                        let tau = rne::rne(&dual1, &lift(q, 0), &lift(qd, 1), &lift(qdd, 2), true);
                        for (c, t) in column.iter_mut().zip(tau.iter()) {
                            *c = t.eps[0];
                        }
                    }
                }
                out
            })
        },
    );
}

/// `B` and `B⁻¹` only, on the arms whose other rows add nothing new: a
/// prismatic joint (Stanford), non-aligned twists and full inertias (the
/// general arms; general7 is modified DH).
fn mass_matrix_only<const N: usize>(c: &mut Criterion<ThreadCpuTime>, name: &str, spec: &Spec) {
    let model = NumericModel::<N>::new(spec).unwrap();
    let q = SVector::<f64, N>::from_fn(|i, _| 0.3 + 0.1 * i as f64);
    c.bench_function(&format!("crba {name}"), |b| {
        b.iter(|| model.mass_matrix(black_box(&q)))
    });
    c.bench_function(&format!("mass_matrix_inverse {name}"), |b| {
        b.iter(|| model.mass_matrix_inverse(black_box(&q)))
    });
}

fn numeric(c: &mut Criterion<ThreadCpuTime>) {
    bench::<3>(c, "rpr", &Spec::study_rpr());
    bench::<6>(c, "puma560", &robot("puma560"));
    bench::<7>(c, "panda", &robot("panda"));
    mass_matrix_only::<6>(c, "stanford", &robot("stanford"));
    mass_matrix_only::<6>(c, "general6", &robot("general6"));
    mass_matrix_only::<7>(c, "general7", &robot("general7"));
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = numeric
}
criterion_main!(benches);

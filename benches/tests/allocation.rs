//! The numeric reference and the generated code are allocation-free on
//! every benchmarked row, so neither side of a ratio pays for the heap.

use nalgebra::SVector;
use symdyn_benches::robots::numeric;
use symdyn_benches::rows;
use symdyn_benches::states::{SEED, State, states};
use symdyn_model::{NumericModel, RegressorModel, RobotModel};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};
use symdyn_testkit::{CountingAllocator, allocations_in as allocations_of};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Every benchmarked call of `model` on `s`, as the benchmark makes it.
fn every_row<R: RobotModel<N>, const N: usize>(model: &R, s: &State<N>) -> f64 {
    let mut sum = 0.0;
    sum += model.inverse_dynamics(&s.q, &s.qd, &s.qdd).sum();
    sum += model.mass_matrix(&s.q).sum();
    sum += model.gravity(&s.q).sum();
    sum += model.coriolis(&s.q, &s.qd).sum();
    sum += model.coriolis_torque(&s.q, &s.qd).sum();
    sum += rows::nle(model, &s.q, &s.qd).sum();
    sum += model.fkine(&s.q).sum();
    sum += model.jacobian(&s.q).sum();
    sum += model.jacobian_dot(&s.q, &s.qd).sum();
    sum += model
        .forward_dynamics(&s.q, &s.qd, &s.tau)
        .unwrap_or_else(|_| SVector::zeros())
        .sum();
    sum += model.mass_matrix_inverse(&s.q).sum();
    let (dq, dqd) = model.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd);
    sum += dq.sum() + dqd.sum();
    let (dq, dqd, dtau) = model.forward_dynamics_derivatives(&s.q, &s.qd, &s.tau);
    sum += dq.sum() + dqd.sum() + dtau.sum();
    sum
}

fn allocations_of_rows<R, const N: usize, const P: usize>(model: &R, states: &[State<N>]) -> usize
where
    R: RobotModel<N> + RegressorModel<N, P>,
{
    let mut sum = 0.0;
    let count = allocations_of(|| {
        for s in states {
            sum += every_row(model, s);
            sum += model.regressor(&s.q, &s.qd, &s.qdd).sum();
        }
    });
    assert!(sum.is_finite());
    count
}

fn check<G, const N: usize, const P: usize>(file: &str, generated: &G)
where
    G: RobotModel<N> + RegressorModel<N, P>,
    NumericModel<N>: RegressorModel<N, P>,
{
    let model: NumericModel<N> = numeric(file).unwrap();
    let kinds: Vec<_> = model.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    let count = allocations_of_rows::<_, N, P>(&model, &states[..8]);
    assert_eq!(
        count, 0,
        "{file}: the numeric model allocated {count} times"
    );
    // The numeric model's inherent M⁻¹ and derivatives, called directly as
    // the benchmark calls them.
    let count = allocations_of(|| {
        for s in &states[..8] {
            std::hint::black_box(model.mass_matrix_inverse(&s.q));
            std::hint::black_box(model.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd));
            std::hint::black_box(model.forward_dynamics_derivatives(&s.q, &s.qd, &s.tau));
        }
    });
    assert_eq!(
        count, 0,
        "{file}: the numeric model's derivatives allocated {count} times"
    );
    let count = allocations_of_rows::<_, N, P>(generated, &states[..8]);
    assert_eq!(
        count, 0,
        "{file}: the generated code allocated {count} times"
    );
}

#[test]
fn no_benchmarked_call_allocates() {
    // The counter itself works: a Vec is one allocation.
    assert_eq!(
        allocations_of(|| drop(std::hint::black_box(vec![1.0; 4]))),
        1
    );
    check::<_, 3, 30>("rpr", &Rpr);
    check::<_, 6, 60>("puma560", &Puma560);
    check::<_, 6, 60>("stanford", &Stanford);
    check::<_, 7, 70>("panda", &Panda);
    check::<_, 6, 60>("general6", &General6);
    check::<_, 7, 70>("general7", &General7);
}

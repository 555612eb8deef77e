//! A counting global allocator proves that no generated function allocates.

use std::hint::black_box;

use crate::common::States;
use crate::common::spec;
use symdyn::Euler;
use symdyn::model::Spec;
use symdyn_robots::{General6, General7, Panda, Pendulum, Puma560, Puma560Rigid, Rpr, Stanford};
use symdyn_testkit::{CountingAllocator, allocations_in as allocations};

#[global_allocator]
static COUNTING: CountingAllocator = CountingAllocator;

#[test]
fn the_counter_sees_an_allocation() {
    assert!(allocations(|| vec![1.0f64; 8]) >= 1);
}

macro_rules! no_allocation {
    ($test:ident, $robot:ty, $n:literal, $spec:expr) => {
        #[test]
        fn $test() {
            let spec: Spec = $spec;
            let mut states = States::<$n>::new(&spec);
            let (q, qd, qdd) = states.next();
            let (q, qd, qdd) = (black_box(q), black_box(qd), black_box(qdd));
            let counts = [
                ("fkine", allocations(|| <$robot>::fkine(&q))),
                ("frames", allocations(|| <$robot>::frames(&q))),
                ("jacobian", allocations(|| <$robot>::jacobian(&q))),
                (
                    "jacobian_dot",
                    allocations(|| <$robot>::jacobian_dot(&q, &qd)),
                ),
                (
                    "analytic_jacobian",
                    allocations(|| <$robot>::analytic_jacobian(&q, Euler::Zyz)),
                ),
                (
                    "analytic_jacobian_dot",
                    allocations(|| <$robot>::analytic_jacobian_dot(&q, &qd, Euler::Rpy)),
                ),
                ("mass_matrix", allocations(|| <$robot>::mass_matrix(&q))),
                (
                    "mass_matrix_dot",
                    allocations(|| <$robot>::mass_matrix_dot(&q, &qd)),
                ),
                ("coriolis", allocations(|| <$robot>::coriolis(&q, &qd))),
                ("gravity", allocations(|| <$robot>::gravity(&q))),
                ("friction", allocations(|| <$robot>::friction(&qd))),
                (
                    "inverse_dynamics",
                    allocations(|| <$robot>::inverse_dynamics(&q, &qd, &qdd)),
                ),
                (
                    "kinetic_energy",
                    allocations(|| <$robot>::kinetic_energy(&q, &qd)),
                ),
                (
                    "potential_energy",
                    allocations(|| <$robot>::potential_energy(&q)),
                ),
                (
                    "regressor",
                    allocations(|| <$robot>::regressor(&q, &qd, &qdd)),
                ),
                (
                    "coriolis_torque",
                    allocations(|| <$robot>::coriolis_torque(&q, &qd)),
                ),
                (
                    "forward_dynamics",
                    allocations(|| <$robot>::forward_dynamics(&q, &qd, &qdd)),
                ),
                (
                    "mass_matrix_inverse",
                    allocations(|| <$robot>::mass_matrix_inverse(&q)),
                ),
                (
                    "inverse_dynamics_derivatives",
                    allocations(|| <$robot>::inverse_dynamics_derivatives(&q, &qd, &qdd)),
                ),
                (
                    "forward_dynamics_derivatives",
                    allocations(|| <$robot>::forward_dynamics_derivatives(&q, &qd, &qdd)),
                ),
            ];
            for (name, count) in counts {
                assert_eq!(
                    count,
                    0,
                    "{}::{name} allocated {count} times",
                    stringify!($robot)
                );
            }
        }
    };
}

no_allocation!(rpr_never_allocates, Rpr, 3, Spec::study_rpr());
no_allocation!(pendulum_never_allocates, Pendulum, 1, spec("pendulum"));
no_allocation!(puma560_never_allocates, Puma560, 6, spec("puma560"));
no_allocation!(
    puma560_rigid_never_allocates,
    Puma560Rigid,
    6,
    spec("puma560_nodrive")
);
no_allocation!(stanford_never_allocates, Stanford, 6, spec("stanford"));
no_allocation!(panda_never_allocates, Panda, 7, spec("panda"));
no_allocation!(general6_never_allocates, General6, 6, spec("general6"));
no_allocation!(general7_never_allocates, General7, 7, spec("general7"));

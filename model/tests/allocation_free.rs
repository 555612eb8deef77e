//! The numeric model's hot paths do not allocate: a counting global
//! allocator (`symdyn-testkit`'s) sees no allocation on this thread while
//! every `RobotModel` method runs.

use nalgebra::SVector;
use symdyn_model::{NumericModel, RegressorModel, RobotModel, Spec};
use symdyn_testkit::{CountingAllocator, allocations};

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn numeric_model_does_not_allocate() {
    let spec = Spec::study_rpr();
    let model = NumericModel::<3>::new(&spec).unwrap();
    let q = SVector::<f64, 3>::new(0.3, -0.1, 0.7);
    let qd = SVector::<f64, 3>::new(1.0, 0.5, -0.2);
    let qdd = SVector::<f64, 3>::new(-0.3, 0.2, 0.9);
    let before = allocations();
    let mut sink = 0.0;
    sink += model.fkine(&q)[(0, 3)];
    sink += model.jacobian(&q)[(0, 0)];
    sink += model.jacobian_dot(&q, &qd)[(0, 0)];
    sink += model.mass_matrix(&q)[(0, 0)];
    sink += model.coriolis(&q, &qd)[(0, 0)];
    sink += model.gravity(&q)[1];
    sink += model.inverse_dynamics(&q, &qd, &qdd)[0];
    sink += model.kinetic_energy(&q, &qd) + model.potential_energy(&q);
    sink += model.forward_dynamics(&q, &qd, &qdd).unwrap()[0];
    sink += model.regressor(&q, &qd, &qdd)[(0, 0)];
    let after = allocations();
    assert!(sink.is_finite());
    assert_eq!(
        after - before,
        0,
        "the hot paths allocated {} times",
        after - before
    );
}

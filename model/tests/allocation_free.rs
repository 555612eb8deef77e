//! The numeric model's hot paths do not allocate: a counting global
//! allocator (the one place with `unsafe`, a test helper) sees no allocation
//! while every `RobotModel` method runs.

use nalgebra::SVector;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};
use symdyn_model::{NumericModel, RegressorModel, RobotModel, Spec};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator unchanged, only counting calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn numeric_model_does_not_allocate() {
    let spec = Spec::study_rpr();
    let model = NumericModel::<3>::new(&spec).unwrap();
    let q = SVector::<f64, 3>::new(0.3, -0.1, 0.7);
    let qd = SVector::<f64, 3>::new(1.0, 0.5, -0.2);
    let qdd = SVector::<f64, 3>::new(-0.3, 0.2, 0.9);
    let before = ALLOCATIONS.load(Ordering::SeqCst);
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
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert!(sink.is_finite());
    assert_eq!(
        after - before,
        0,
        "the hot paths allocated {} times",
        after - before
    );
}

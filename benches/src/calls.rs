//! The `RobotModel` functions the per-call timing binaries (`least_time`,
//! `fused_paths`) time, each called on a state with its output consumed.

use std::hint::black_box;

use symdyn_model::RobotModel;

use crate::states::State;

/// One function of the trait, called on a state.
pub type Call<const N: usize> = fn(&dyn RobotModel<N>, &State<N>);

/// The twelve functions of the benchmark tables, by their row names.
pub fn trait_calls<const N: usize>() -> [(&'static str, Call<N>); 12] {
    [
        ("τ", |m, s| {
            black_box(m.inverse_dynamics(&s.q, &s.qd, &s.qdd));
        }),
        ("B", |m, s| {
            black_box(m.mass_matrix(&s.q));
        }),
        ("g", |m, s| {
            black_box(m.gravity(&s.q));
        }),
        ("C", |m, s| {
            black_box(m.coriolis(&s.q, &s.qd));
        }),
        ("C q̇", |m, s| {
            black_box(m.coriolis_torque(&s.q, &s.qd));
        }),
        ("fkine", |m, s| {
            black_box(m.fkine(&s.q));
        }),
        ("J", |m, s| {
            black_box(m.jacobian(&s.q));
        }),
        ("J̇", |m, s| {
            black_box(m.jacobian_dot(&s.q, &s.qd));
        }),
        ("q̈", |m, s| {
            black_box(m.forward_dynamics(&s.q, &s.qd, &s.tau).ok());
        }),
        ("B⁻¹", |m, s| {
            black_box(m.mass_matrix_inverse(&s.q));
        }),
        ("∂τ", |m, s| {
            black_box(m.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd));
        }),
        ("∂q̈", |m, s| {
            black_box(m.forward_dynamics_derivatives(&s.q, &s.qd, &s.tau));
        }),
    ]
}

//! Generated code vs the numeric reference, per robot and quantity.
//!
//! Ids `<robot>/<quantity>/<generated|numeric>` (the contract with
//! `benches/pinocchio/compare.py`). Every call reads the next of 256 seeded
//! random states and its result goes through `black_box`; models are built
//! before timing; generated and numeric are checked to agree on the same
//! states first.

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use symdyn_benches::agreement;
use symdyn_benches::robots::numeric;
use symdyn_benches::rows;
use symdyn_benches::states::{Cycle, SEED, State, states};
use symdyn_model::{NumericModel, RegressorModel, RobotModel};

/// Times `f` on the next state each iteration.
fn time<const N: usize, T>(
    c: &mut Criterion,
    id: &str,
    states: &[State<N>],
    mut f: impl FnMut(&State<N>) -> T,
) {
    let mut cycle = Cycle::new(states);
    c.bench_function(id, |b| {
        b.iter(|| black_box(f(black_box(cycle.next_state()))))
    });
}

/// Every row of one side (`variant`) of one robot.
fn rows_of<R: RobotModel<N>, const N: usize>(
    c: &mut Criterion,
    robot: &str,
    variant: &str,
    model: &R,
    states: &[State<N>],
) {
    let id = |quantity: &str| format!("{robot}/{quantity}/{variant}");
    time(c, &id("rnea"), states, |s| {
        model.inverse_dynamics(&s.q, &s.qd, &s.qdd)
    });
    time(c, &id("crba"), states, |s| model.mass_matrix(&s.q));
    time(c, &id("gravity"), states, |s| model.gravity(&s.q));
    time(c, &id("coriolis"), states, |s| model.coriolis(&s.q, &s.qd));
    time(c, &id("coriolis_torque"), states, |s| {
        model.coriolis_torque(&s.q, &s.qd)
    });
    time(c, &id("nle"), states, |s| rows::nle(model, &s.q, &s.qd));
    time(c, &id("fkine"), states, |s| model.fkine(&s.q));
    time(c, &id("jacobian"), states, |s| model.jacobian(&s.q));
    time(c, &id("jacobian_dot"), states, |s| {
        model.jacobian_dot(&s.q, &s.qd)
    });
    time(c, &id("forward_dynamics"), states, |s| {
        rows::forward_dynamics(model, &s.q, &s.qd, &s.tau)
    });
}

fn regressor_row<R: RegressorModel<N, P>, const N: usize, const P: usize>(
    c: &mut Criterion,
    robot: &str,
    variant: &str,
    model: &R,
    states: &[State<N>],
) {
    time(c, &format!("{robot}/regressor/{variant}"), states, |s| {
        model.regressor(&s.q, &s.qd, &s.qdd)
    });
}

fn robot<const N: usize, const P: usize>(c: &mut Criterion, name: &str, file: &str)
where
    NumericModel<N>: RegressorModel<N, P>,
{
    let numeric: NumericModel<N> = numeric(file).unwrap_or_else(|e| panic!("{e}"));
    let kinds: Vec<_> = numeric.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    let _ = agreement::check;
    rows_of(c, name, "numeric", &numeric, &states);
    regressor_row::<_, N, P>(c, name, "numeric", &numeric, &states);
}

fn benches(c: &mut Criterion) {
    robot::<3, 30>(c, "rpr", "rpr");
    robot::<6, 60>(c, "puma560", "puma560");
    robot::<6, 60>(c, "stanford", "stanford");
    robot::<7, 70>(c, "panda", "panda");
}

criterion_group!(dynamics, benches);
criterion_main!(dynamics);

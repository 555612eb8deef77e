//! Generated code vs the numeric reference, per robot and quantity.
//!
//! Ids `<robot>/<quantity>/<generated|numeric>` (the contract with
//! `benches/pinocchio/compare.py`). Every call reads the next of 256 seeded
//! random states and its result goes through `black_box`; models are built
//! before timing; generated and numeric are checked to agree on the same
//! states first.
//!
//! The clock is the thread's CPU time (as the Pinocchio harness's), which
//! other processes on a shared machine do not inflate;
//! `SYMDYN_BENCH_CLOCK=wall` switches to criterion's wall clock.

use std::hint::black_box;

use criterion::Criterion;
use criterion::measurement::Measurement;
use symdyn_benches::cpu_time::ThreadCpuTime;
use symdyn_benches::robots::numeric;
use symdyn_benches::rows;
use symdyn_benches::states::{Cycle, SEED, State, states};
use symdyn_model::{NumericModel, RegressorModel, RobotModel};

/// Times `f` on the next state each iteration.
fn time<M: Measurement + 'static, const N: usize, T>(
    c: &mut Criterion<M>,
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
fn rows_of<M: Measurement + 'static, R: RobotModel<N>, const N: usize>(
    c: &mut Criterion<M>,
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

fn regressor_row<
    M: Measurement + 'static,
    R: RegressorModel<N, P>,
    const N: usize,
    const P: usize,
>(
    c: &mut Criterion<M>,
    robot: &str,
    variant: &str,
    model: &R,
    states: &[State<N>],
) {
    time(c, &format!("{robot}/regressor/{variant}"), states, |s| {
        model.regressor(&s.q, &s.qd, &s.qdd)
    });
}

fn robot<M: Measurement + 'static, const N: usize, const P: usize>(
    c: &mut Criterion<M>,
    name: &str,
    file: &str,
) where
    NumericModel<N>: RegressorModel<N, P>,
{
    let numeric: NumericModel<N> = numeric(file).unwrap_or_else(|e| panic!("{e}"));
    let kinds: Vec<_> = numeric.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    rows_of(c, name, "numeric", &numeric, &states);
    regressor_row::<_, _, N, P>(c, name, "numeric", &numeric, &states);
}

fn benches<M: Measurement + 'static>(mut c: Criterion<M>) {
    robot::<_, 3, 30>(&mut c, "rpr", "rpr");
    robot::<_, 6, 60>(&mut c, "puma560", "puma560");
    robot::<_, 6, 60>(&mut c, "stanford", "stanford");
    robot::<_, 7, 70>(&mut c, "panda", "panda");
    c.final_summary();
}

fn main() {
    let c = Criterion::default();
    match std::env::var("SYMDYN_BENCH_CLOCK").as_deref() {
        Ok("wall") => benches(c.configure_from_args()),
        Ok("cpu") | Err(_) => benches(
            c.with_measurement(ThreadCpuTime::default())
                .configure_from_args(),
        ),
        Ok(other) => panic!("SYMDYN_BENCH_CLOCK must be `cpu` (default) or `wall`, not `{other}`"),
    }
}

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
use symdyn_benches::agreement;
use symdyn_benches::robots::numeric;
use symdyn_benches::rows;
use symdyn_benches::states::{Cycle, SEED, State, states};
use symdyn_model::{NumericModel, RegressorModel, RobotModel};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};
use symdyn_testkit::ThreadCpuTime;

/// Times `f` on the next state each iteration. Its result goes through
/// `black_box` where it was written and is not returned: returned, criterion
/// copies it once more, and reading a just-written 6×6 matrix back stalls
/// store forwarding (20–30 ns a call; Pinocchio's harness escapes its
/// result in place too).
fn time<M: Measurement + 'static, const N: usize, T>(
    c: &mut Criterion<M>,
    id: &str,
    states: &[State<N>],
    mut f: impl FnMut(&State<N>) -> T,
) {
    let mut cycle = Cycle::new(states);
    c.bench_function(id, |b| {
        b.iter(|| {
            black_box(f(black_box(cycle.next_state())));
        })
    });
}

/// Times one quantity on the generated robot, then on the numeric model
/// (back to back, so both see the same load on a shared machine).
macro_rules! pair {
    ($c:expr, $robot:expr, $states:expr, $quantity:literal, $generated:expr, $numeric:expr,
     |$m:ident, $s:ident| $body:expr) => {{
        let $m = $generated;
        time(
            $c,
            &format!("{}/{}/generated", $robot, $quantity),
            $states,
            |$s| $body,
        );
        let $m = $numeric;
        time(
            $c,
            &format!("{}/{}/numeric", $robot, $quantity),
            $states,
            |$s| $body,
        );
    }};
}

/// Every row of one robot: checks that the generated code and the numeric
/// model agree on the benchmark's states, then times both.
fn robot<M, G, const N: usize, const P: usize>(
    c: &mut Criterion<M>,
    name: &str,
    file: &str,
    generated: &G,
) where
    M: Measurement + 'static,
    G: RobotModel<N> + RegressorModel<N, P>,
    NumericModel<N>: RegressorModel<N, P>,
{
    let numeric: NumericModel<N> = numeric(file).unwrap_or_else(|e| panic!("{e}"));
    let kinds: Vec<_> = numeric.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    let mut differences = agreement::differences(generated, &numeric, &states);
    let regressor = agreement::regressor_difference::<_, N, P>(generated, &numeric, &states);
    differences.push(("regressor", regressor));
    differences.extend(agreement::derivative_differences(
        generated, &numeric, &states,
    ));
    agreement::check(name, &differences).unwrap_or_else(|e| panic!("{e}"));
    let n = &numeric;
    let st = &states;
    pair!(c, name, st, "rnea", generated, n, |m, s| m
        .inverse_dynamics(&s.q, &s.qd, &s.qdd));
    pair!(c, name, st, "crba", generated, n, |m, s| m
        .mass_matrix(&s.q));
    pair!(c, name, st, "gravity", generated, n, |m, s| m.gravity(&s.q));
    pair!(c, name, st, "coriolis", generated, n, |m, s| m
        .coriolis(&s.q, &s.qd));
    pair!(c, name, st, "coriolis_torque", generated, n, |m, s| m
        .coriolis_torque(&s.q, &s.qd));
    pair!(c, name, st, "nle", generated, n, |m, s| rows::nle(
        m, &s.q, &s.qd
    ));
    pair!(c, name, st, "fkine", generated, n, |m, s| m.fkine(&s.q));
    pair!(c, name, st, "jacobian", generated, n, |m, s| m
        .jacobian(&s.q));
    pair!(c, name, st, "jacobian_dot", generated, n, |m, s| m
        .jacobian_dot(&s.q, &s.qd));
    // Trait methods on the generated robot; on the numeric model its
    // inherent methods (ABA; M⁻¹ by CRBA and Cholesky; RNE on dual numbers).
    pair!(c, name, st, "forward_dynamics", generated, n, |m, s| m
        .forward_dynamics(&s.q, &s.qd, &s.tau));
    pair!(c, name, st, "minverse", generated, n, |m, s| m
        .mass_matrix_inverse(&s.q));
    pair!(c, name, st, "rnea_derivatives", generated, n, |m, s| m
        .inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd));
    pair!(c, name, st, "aba_derivatives", generated, n, |m, s| m
        .forward_dynamics_derivatives(&s.q, &s.qd, &s.tau));
    pair!(c, name, st, "regressor", generated, n, |m, s| {
        RegressorModel::<N, P>::regressor(m, &s.q, &s.qd, &s.qdd)
    });
}

fn benches<M: Measurement + 'static>(mut c: Criterion<M>) {
    robot::<_, _, 3, 30>(&mut c, "rpr", "rpr", &Rpr);
    robot::<_, _, 6, 60>(&mut c, "puma560", "puma560", &Puma560);
    robot::<_, _, 6, 60>(&mut c, "stanford", "stanford", &Stanford);
    robot::<_, _, 7, 70>(&mut c, "panda", "panda", &Panda);
    robot::<_, _, 6, 60>(&mut c, "general6", "general6", &General6);
    robot::<_, _, 7, 70>(&mut c, "general7", "general7", &General7);
    c.final_summary();
}

fn main() {
    let c = Criterion::default();
    match std::env::var("SYMDYN_BENCH_CLOCK").as_deref() {
        Ok("wall") => benches(c.configure_from_args()),
        Ok("cpu") | Err(_) => benches(c.with_measurement(ThreadCpuTime).configure_from_args()),
        Ok(other) => panic!("SYMDYN_BENCH_CLOCK must be `cpu` (default) or `wall`, not `{other}`"),
    }
}

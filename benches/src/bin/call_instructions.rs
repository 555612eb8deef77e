//! Calls every benchmarked function of every generated robot on the
//! benchmark's 256 states, through `&dyn RobotModel` so that each call is a
//! call of its own: the program `benches/call_instructions.py` runs under
//! callgrind to count instructions per call. On a machine whose timings
//! swing by 1.5× within an hour, that count is the deterministic measure of
//! a change to the emitted code (it sees the register copies and spills an
//! operation count does not; it does not see latency).
//!
//! ```sh
//! python3 benches/call_instructions.py
//! ```
//!
//! With the argument `--separate` every function takes its separate
//! baseline path (`symdyn::simd::set_fused(false)`) instead of the fused
//! x86-64-v3 one this CPU would run.

use std::hint::black_box;

use symdyn_benches::robots::numeric;
use symdyn_benches::states::{SEED, states};
use symdyn_model::{NumericModel, RobotModel};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};

/// Passes over the states per function.
const PASSES: usize = 4;

fn calls<const N: usize>(file: &str, robot: &dyn RobotModel<N>) {
    let model: NumericModel<N> = numeric(file).unwrap_or_else(|e| panic!("{e}"));
    let kinds: Vec<_> = model.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    for _ in 0..PASSES {
        for s in &states {
            let m = black_box(robot);
            black_box(m.inverse_dynamics(&s.q, &s.qd, &s.qdd));
            black_box(m.mass_matrix(&s.q));
            black_box(m.gravity(&s.q));
            black_box(m.coriolis(&s.q, &s.qd));
            black_box(m.coriolis_torque(&s.q, &s.qd));
            black_box(m.fkine(&s.q));
            black_box(m.jacobian(&s.q));
            black_box(m.jacobian_dot(&s.q, &s.qd));
            black_box(m.forward_dynamics(&s.q, &s.qd, &s.tau).ok());
            black_box(m.mass_matrix_inverse(&s.q));
            black_box(m.inverse_dynamics_derivatives(&s.q, &s.qd, &s.qdd));
            black_box(m.forward_dynamics_derivatives(&s.q, &s.qd, &s.tau));
        }
    }
}

fn main() {
    if std::env::args().any(|a| a == "--separate") {
        symdyn::simd::set_fused(false);
    }
    calls::<3>("rpr", &Rpr);
    calls::<6>("puma560", &Puma560);
    calls::<6>("stanford", &Stanford);
    calls::<7>("panda", &Panda);
    calls::<6>("general6", &General6);
    calls::<7>("general7", &General7);
}

//! The two paths of every generated function (`symdyn::simd`) side by side
//! in one binary: the separate baseline path (`set_fused(false)`) and the
//! fused x86-64-v3 one, on the benchmark's 256 states, alternating run by
//! run so that both see the same stretch of this machine's changing speed.
//! Thread CPU time per call, least of 15 runs of 4 passes over the states.
//! Prints a Markdown table; a timing tool, not a test.
//!
//! ```sh
//! cargo run --release -p symdyn-benches --bin fused_paths
//! ```

use std::hint::black_box;

use symdyn::simd::{fused_supported, set_fused};
use symdyn_benches::calls::{Call, trait_calls};
use symdyn_benches::robots::numeric;
use symdyn_benches::states::{SEED, State, states};
use symdyn_model::{NumericModel, RobotModel};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};
use symdyn_testkit::thread_cpu_time;

const RUNS: usize = 15;
const PASSES: usize = 4;

/// Nanoseconds per call of `f` over `states`, least of the runs, on each
/// path: `[separate, fused]`.
fn both<const N: usize>(robot: &dyn RobotModel<N>, states: &[State<N>], f: Call<N>) -> [f64; 2] {
    let mut best = [f64::INFINITY; 2];
    for _ in 0..RUNS {
        for (path, fused) in [false, true].into_iter().enumerate() {
            set_fused(fused);
            let start = thread_cpu_time();
            for _ in 0..PASSES {
                for s in states {
                    f(black_box(robot), s);
                }
            }
            let ns = (thread_cpu_time() - start).as_secs_f64() * 1e9;
            best[path] = best[path].min(ns / (PASSES * states.len()) as f64);
        }
    }
    set_fused(true);
    best
}

fn robot<const N: usize>(file: &str, robot: &dyn RobotModel<N>) {
    let model: NumericModel<N> = numeric(file).unwrap_or_else(|e| panic!("{e}"));
    let kinds: Vec<_> = model.spec().joints.iter().map(|j| j.kind).collect();
    let states = states::<N>(&kinds, SEED);
    for (name, f) in trait_calls::<N>() {
        let [separate, fused] = both(robot, &states, f);
        println!(
            "| {file} | {name} | {separate:.1} | {fused:.1} | {:.2} |",
            fused / separate
        );
    }
}

fn main() {
    if !fused_supported() {
        eprintln!("this CPU has no AVX2 + FMA: both columns are the separate path");
    }
    println!("| robot | quantity | separate [ns] | fused [ns] | fused ÷ separate |");
    println!("|---|---|---:|---:|---:|");
    robot::<3>("rpr", &Rpr);
    robot::<6>("puma560", &Puma560);
    robot::<6>("stanford", &Stanford);
    robot::<7>("panda", &Panda);
    robot::<6>("general6", &General6);
    robot::<7>("general7", &General7);
}

//! The least time per call of every benchmarked function of every generated
//! robot: many short passes over the benchmark's 256 states, each pass
//! timed whole, the fastest pass kept, every robot in every pass. On a shared VM whose speed swings
//! by 2× between criterion runs of one binary, the fastest pass is the
//! comparison that holds between two builds run alternately (the pass
//! that no other tenant interrupted); criterion's medians remain the
//! figures the README reports.
//!
//! ```sh
//! cargo run --release -p symdyn-benches --bin least_time -- --passes 200
//! ```
//!
//! Prints a Markdown table, ns per call, one column per robot.

use std::hint::black_box;
use std::process::ExitCode;
use std::time::Instant;

use symdyn_benches::calls::trait_calls;
use symdyn_benches::robots::numeric;
use symdyn_benches::states::{SEED, State, states};
use symdyn_model::{NumericModel, RobotModel};
use symdyn_robots::{General6, General7, Panda, Puma560, Rpr, Stanford};

/// One robot's column: its states and the least ns per call of each row so far.
struct Column<const N: usize> {
    robot: &'static dyn RobotModel<N>,
    states: Vec<State<N>>,
    best: Vec<f64>,
}

/// A column of any size, passed over in turn with the others.
trait Pass {
    /// Times each row once over the states, keeping the least.
    fn pass(&mut self);
    /// The least ns per call of each row.
    fn best(&self) -> &[f64];
}

impl<const N: usize> Column<N> {
    fn new(file: &str, robot: &'static dyn RobotModel<N>) -> Self {
        let model: NumericModel<N> = numeric(file).unwrap_or_else(|e| panic!("{e}"));
        let kinds: Vec<_> = model.spec().joints.iter().map(|j| j.kind).collect();
        Column {
            robot,
            states: states::<N>(&kinds, SEED),
            best: vec![f64::INFINITY; trait_calls::<N>().len()],
        }
    }
}

impl<const N: usize> Pass for Column<N> {
    fn pass(&mut self) {
        for ((_, call), best) in trait_calls::<N>().iter().zip(&mut self.best) {
            let start = Instant::now();
            for s in &self.states {
                call(black_box(self.robot), s);
            }
            let per_call = start.elapsed().as_secs_f64() * 1e9 / self.states.len() as f64;
            *best = best.min(per_call);
        }
    }

    fn best(&self) -> &[f64] {
        &self.best
    }
}

fn main() -> ExitCode {
    let mut passes = 200;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        match (arg.as_str(), args.next().map(|v| v.parse::<usize>())) {
            ("--passes", Some(Ok(n))) if n > 0 => passes = n,
            _ => {
                eprintln!("usage: least_time [--passes N]  (N ≥ 1, default 200)");
                return ExitCode::FAILURE;
            }
        }
    }
    let mut columns: Vec<(&str, Box<dyn Pass>)> = vec![
        ("rpr", Box::new(Column::<3>::new("rpr", &Rpr))),
        ("puma560", Box::new(Column::<6>::new("puma560", &Puma560))),
        (
            "stanford",
            Box::new(Column::<6>::new("stanford", &Stanford)),
        ),
        ("panda", Box::new(Column::<7>::new("panda", &Panda))),
        (
            "general6",
            Box::new(Column::<6>::new("general6", &General6)),
        ),
        (
            "general7",
            Box::new(Column::<7>::new("general7", &General7)),
        ),
    ];
    // Every robot in every pass, so that a slow spell of the machine costs
    // each column the same passes.
    for _ in 0..passes {
        for (_, column) in &mut columns {
            column.pass();
        }
    }
    println!("least ns per call over {passes} passes of the benchmark states (generated code)\n");
    let names: Vec<&str> = columns.iter().map(|(n, _)| *n).collect();
    println!("| function | {} |", names.join(" | "));
    println!("|---|{}", "---:|".repeat(names.len()));
    for (r, (name, _)) in trait_calls::<3>().iter().enumerate() {
        let cells: Vec<String> = columns
            .iter()
            .map(|(_, c)| format_ns(c.best()[r]))
            .collect();
        println!("| {name} | {} |", cells.join(" | "));
    }
    ExitCode::SUCCESS
}

/// Three significant figures.
fn format_ns(ns: f64) -> String {
    if ns >= 100.0 {
        format!("{ns:.0}")
    } else if ns >= 10.0 {
        format!("{ns:.1}")
    } else {
        format!("{ns:.2}")
    }
}

//! How cost grows with the number of joints: prints the Markdown table of
//! the synthetic family (operation counts of τ, B, C, g, J from the
//! expression engine's schedules, the derive's time, the emitted code's
//! size) and optionally writes the figure.
//!
//! ```sh
//! cargo run -p symdyn-benches --bin scaling -- --times-out target/scaling-debug.csv
//! cargo run --release -p symdyn-benches --bin scaling -- \
//!     --other-times target/scaling-debug.csv --plot benches/scaling.png
//! ```
//!
//! Options: `--max-dof N` (1–12, default 12), `--seed S` (default
//! `synthetic::SEED`), `--budget-ms T` (time spent re-running each
//! derivation to keep the fastest run, default 300), `--times-out FILE`
//! (this build's derivation times, `dof,ms` lines), `--other-times FILE`
//! (the other build's, from its `--times-out`; adds a column and a line),
//! `--plot FILE.png`.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use symdyn_benches::growth::{self, Row};
use symdyn_benches::growth_plot;
use symdyn_benches::synthetic;

/// This binary's build profile: the derivation code is compiled with it.
const PROFILE: &str = if cfg!(debug_assertions) {
    "debug"
} else {
    "release"
};
const OTHER_PROFILE: &str = if cfg!(debug_assertions) {
    "release"
} else {
    "debug"
};

struct Args {
    max_dof: usize,
    seed: u64,
    budget: Duration,
    times_out: Option<PathBuf>,
    other_times: Option<PathBuf>,
    plot: Option<PathBuf>,
}

fn parse(mut argv: impl Iterator<Item = String>) -> Result<Args, String> {
    let mut args = Args {
        max_dof: symdyn_model::MAX_DOF,
        seed: synthetic::SEED,
        budget: Duration::from_millis(300),
        times_out: None,
        other_times: None,
        plot: None,
    };
    while let Some(flag) = argv.next() {
        let mut value = || argv.next().ok_or_else(|| format!("{flag} needs a value"));
        let number = |v: String| {
            v.parse::<u64>()
                .map_err(|_| format!("{flag}: `{v}` is not a number"))
        };
        match flag.as_str() {
            "--max-dof" => {
                let n = number(value()?)? as usize;
                if !(1..=symdyn_model::MAX_DOF).contains(&n) {
                    return Err(format!(
                        "--max-dof: {n} is not in 1..={}",
                        symdyn_model::MAX_DOF
                    ));
                }
                args.max_dof = n;
            }
            "--seed" => args.seed = number(value()?)?,
            "--budget-ms" => args.budget = Duration::from_millis(number(value()?)?),
            "--times-out" => args.times_out = Some(value()?.into()),
            "--other-times" => args.other_times = Some(value()?.into()),
            "--plot" => args.plot = Some(value()?.into()),
            other => {
                return Err(format!(
                    "unknown argument `{other}` (see the doc comment of src/bin/scaling.rs)"
                ));
            }
        }
    }
    Ok(args)
}

fn run(args: &Args) -> Result<(), String> {
    let other_times = match &args.other_times {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            Some(growth::parse_times_csv(&text).map_err(|e| format!("{}: {e}", path.display()))?)
        }
        None => None,
    };
    let mut rows = Vec::with_capacity(args.max_dof);
    for dof in 1..=args.max_dof {
        let spec = synthetic::arm(dof, args.seed);
        let generation = growth::generation(&spec, args.budget, 20)?;
        let counts = growth::counts(&spec)?;
        eprintln!(
            "{dof:>2} joints: τ {}, derive {} ms ({PROFILE})",
            growth::cell(&counts.tau),
            growth::milliseconds(generation.time)
        );
        rows.push(Row {
            dof,
            joints: growth::joint_letters(&spec),
            counts,
            generation,
        });
    }
    let other = other_times.as_deref().map(|t| (OTHER_PROFILE, t));
    println!("{}", growth::markdown(&rows, PROFILE, other));
    if let Some(path) = &args.times_out {
        std::fs::write(path, growth::times_csv(&rows))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    if let Some(path) = &args.plot {
        growth_plot::write_png(path, &rows, PROFILE, other)?;
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match parse(std::env::args().skip(1)).and_then(|args| run(&args)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("scaling: {e}");
            ExitCode::FAILURE
        }
    }
}

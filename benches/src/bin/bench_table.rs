//! Prints the Markdown table of the criterion results: generated and numeric
//! medians per robot and quantity, their ratio, and Pinocchio's figures
//! given for this machine with the generated/Pinocchio ratio.
//!
//! ```sh
//! cargo bench -p symdyn-benches -- --warm-up-time 1 --measurement-time 3
//! cargo run -p symdyn-benches --bin bench_table [-- CRITERION_DIR]
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use symdyn_benches::criterion_results::{default_dir, medians};
use symdyn_benches::references::PINOCCHIO_TOLD;
use symdyn_benches::robots::ROBOTS;

const QUANTITIES: [(&str, &str); 11] = [
    ("rnea", "τ(q, q̇, q̈)"),
    ("crba", "B(q)"),
    ("gravity", "g(q)"),
    ("coriolis", "C(q, q̇)"),
    ("coriolis_torque", "C(q, q̇) q̇"),
    ("nle", "C q̇ + g (+ τ_f)"),
    ("fkine", "fkine"),
    ("jacobian", "J(q)"),
    ("jacobian_dot", "J̇(q, q̇)"),
    ("forward_dynamics", "q̈ (B, n, Cholesky)"),
    ("regressor", "Y(q, q̇, q̈)"),
];

fn ns(x: Option<f64>) -> String {
    x.map_or("–".into(), |v| {
        if v >= 100.0 {
            format!("{v:.0}")
        } else {
            format!("{v:.1}")
        }
    })
}

fn ratio(a: Option<f64>, b: Option<f64>) -> String {
    match (a, b) {
        (Some(a), Some(b)) if b > 0.0 => format!("{:.2}", a / b),
        _ => "–".into(),
    }
}

fn main() -> ExitCode {
    let dir = std::env::args()
        .nth(1)
        .map_or_else(default_dir, PathBuf::from);
    let results = match medians(&dir) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("bench_table: {e}");
            return ExitCode::FAILURE;
        }
    };
    if results.is_empty() {
        eprintln!("bench_table: no criterion results under {}", dir.display());
        return ExitCode::FAILURE;
    }
    println!(
        "| robot | quantity | generated [ns] | numeric [ns] | generated/numeric | Pinocchio, given [ns] | generated/Pinocchio |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|");
    for (robot, _) in ROBOTS {
        for (quantity, label) in QUANTITIES {
            let get = |variant: &str| {
                results
                    .get(&format!("{robot}/{quantity}/{variant}"))
                    .copied()
            };
            let (generated, numeric) = (get("generated"), get("numeric"));
            if generated.is_none() && numeric.is_none() {
                continue;
            }
            let pinocchio = PINOCCHIO_TOLD
                .iter()
                .find(|(r, q, _)| *r == robot && *q == quantity)
                .map(|(_, _, ns)| *ns);
            println!(
                "| {robot} | {label} | {} | {} | {} | {} | {} |",
                ns(generated),
                ns(numeric),
                ratio(generated, numeric),
                ns(pinocchio),
                ratio(generated, pinocchio)
            );
        }
    }
    ExitCode::SUCCESS
}

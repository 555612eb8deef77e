//! Prints the Markdown tables of the criterion results: generated and
//! numeric medians per quantity and robot with their ratio, then the rows
//! Pinocchio's figures were given for (on this machine) with both ratios.
//! `benches/pinocchio/compare.py` prints the table against Pinocchio
//! measured in the same run.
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
    let get = |robot: &str, quantity: &str, variant: &str| {
        results
            .get(&format!("{robot}/{quantity}/{variant}"))
            .copied()
    };
    println!("generated / numeric [ns] (ratio)\n");
    let header: Vec<&str> = ROBOTS.iter().map(|(robot, _)| *robot).collect();
    println!("| quantity | {} |", header.join(" | "));
    println!("|---|{}", "---:|".repeat(ROBOTS.len()));
    for (quantity, label) in QUANTITIES {
        let cells: Vec<String> = ROBOTS
            .iter()
            .map(|(robot, _)| {
                let (g, n) = (
                    get(robot, quantity, "generated"),
                    get(robot, quantity, "numeric"),
                );
                format!("{} / {} ({})", ns(g), ns(n), ratio(g, n))
            })
            .collect();
        println!("| {label} | {} |", cells.join(" | "));
    }
    println!("\nagainst Pinocchio's figures given for this machine [ns]\n");
    println!(
        "| robot | quantity | generated | numeric | Pinocchio | generated/Pinocchio | numeric/Pinocchio |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|");
    for (robot, quantity, pinocchio) in PINOCCHIO_TOLD {
        let label = QUANTITIES
            .iter()
            .find(|(q, _)| *q == quantity)
            .map_or(quantity, |(_, l)| l);
        let (g, n, p) = (
            get(robot, quantity, "generated"),
            get(robot, quantity, "numeric"),
            Some(pinocchio),
        );
        println!(
            "| {robot} | {label} | {} | {} | {} | {} | {} |",
            ns(g),
            ns(n),
            ns(p),
            ratio(g, p),
            ratio(n, p)
        );
    }
    ExitCode::SUCCESS
}

//! Runs every scenario of the study at 1 kHz, prints its claim and the
//! measured quantities, and writes each log as CSV into the directory given
//! as the first argument (if any).
//!
//! `cargo run --release -p symdyn-control --example scenarios -- out/`

use std::time::Instant;
use symdyn_control::scenarios;

fn main() {
    let out = std::env::args().nth(1).map(std::path::PathBuf::from);
    if let Some(dir) = &out {
        std::fs::create_dir_all(dir).expect("create the output directory");
    }
    let mut failed = 0;
    for s in scenarios::all() {
        let start = Instant::now();
        match s.run() {
            Ok(log) => {
                let result = s.check(&log);
                let verdict = if result.passed() { "PASS" } else { "FAIL" };
                println!(
                    "{verdict} {} ({}, {:.2} s wall): {}\n  parameters: {}",
                    s.name(),
                    s.figure(),
                    start.elapsed().as_secs_f64(),
                    s.claim(),
                    s.parameters()
                );
                for q in &result.quantities {
                    println!("    {q}");
                }
                failed += usize::from(!result.passed());
                if let Some(dir) = &out {
                    let path = dir.join(format!("{}.csv", s.name()));
                    std::fs::write(&path, log.to_csv()).expect("write the CSV");
                }
            }
            Err(e) => {
                failed += 1;
                println!("FAIL {}: {e}", s.name());
            }
        }
    }
    if failed > 0 {
        eprintln!("{failed} scenario(s) failed");
        std::process::exit(1);
    }
}

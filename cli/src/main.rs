//! The `symdyn` command: the study as a report, simulations with plots, code
//! generation and evaluation from a robot file.
//!
//! Each subcommand is one module (`report`, `simulate`, `list`, `generate`,
//! `eval`); every failure is a [`error::CliError`] printed as one line on
//! stderr with a non-zero exit status.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod cli;
mod closed_form;
mod comparison;
mod document;
mod dof;
mod energy;
mod error;
mod eval;
mod experiments;
mod figures;
mod fixture;
mod generate;
mod hand_form;
mod html;
mod ik;
mod latex;
mod list;
mod notation;
mod op_counts;
mod plot;
mod report;
mod robots;
mod scenario;
mod simulate;
mod stdout;
mod study_terms;
mod theory;

use std::process::ExitCode;

use clap::Parser;

use crate::cli::{Cli, Command};
use crate::error::CliError;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

fn run(cli: &Cli) -> Result<(), CliError> {
    match &cli.command {
        Command::Report(args) => report::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::List => list::run(),
        Command::Generate(args) => generate::run(args),
        Command::Eval(args) => eval::run(args),
    }
}

//! `symdyn list`: the scenarios and the robots symdyn knows.

use std::fmt::Write;

use crate::error::CliError;
use crate::robots;
use crate::scenario;
use crate::simulate;

/// Runs `symdyn list`.
pub fn run() -> Result<(), CliError> {
    crate::stdout::print(&text()?)
}

/// The listing.
pub fn text() -> Result<String, CliError> {
    let mut out = String::new();
    let overridable = simulate::overridable();
    let _ = writeln!(
        out,
        "Scenarios (symdyn simulate NAME [--rate HZ]; * also takes --duration, and joint PD --kp/--kd/--target):"
    );
    for s in scenario::all() {
        let mark = if overridable.contains(&s.name()) {
            "*"
        } else {
            " "
        };
        let _ = writeln!(
            out,
            "  {mark} {:<34} {:<16} {}",
            s.name(),
            s.figure(),
            s.claim()
        );
    }
    let _ = writeln!(
        out,
        "\nRobots (symdyn report --robot NAME, symdyn eval NAME; or give a .toml/.urdf file):"
    );
    for known in &robots::KNOWN {
        let robot = robots::load(known.name)?;
        let _ = writeln!(
            out,
            "    {:<34} {} DoF  {}",
            known.name,
            robot.spec.dof(),
            known.about
        );
    }
    Ok(out)
}

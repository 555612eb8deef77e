//! The command line: subcommands, options and the parsing of numbers.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

/// symdyn: closed-form robot kinematics and dynamics, the study's control
/// scenarios, and the study itself as a reproducible report.
#[derive(Parser, Debug)]
#[command(name = "symdyn", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Write the study as a report: Markdown with LaTeX math, a
    /// self-contained HTML page (MathML), plots as PNG and SVG.
    Report(ReportArgs),
    /// Run one control scenario; write its log as CSV and its plots.
    Simulate(SimulateArgs),
    /// List the scenarios and the robots symdyn knows.
    List,
    /// Print (or write) the Rust source the derive emits for a robot file.
    Generate(GenerateArgs),
    /// Evaluate every model quantity of a robot at one state, from the
    /// symbolic graph and from the numeric model side by side.
    Eval(EvalArgs),
}

/// Options of `symdyn report`.
#[derive(Args, Debug)]
pub struct ReportArgs {
    /// A known robot's name (see `symdyn list`) or a spec file (.toml, .urdf).
    #[arg(long, default_value = "rpr")]
    pub robot: String,
    /// Directory the report is written into.
    #[arg(long, default_value = "out", value_parser = parse_directory)]
    pub out: PathBuf,
    /// Print the DH lengths as symbols (d1, d2, ...) in the formulas, as the
    /// study does, instead of their numbers.
    #[arg(long)]
    pub symbolic_lengths: bool,
    /// End-effector position [x, y, z] in metres for the inverse-kinematics
    /// section (study arm only); default: the position at the study's state.
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "X,Y,Z")]
    pub ik_target: Option<Numbers>,
    /// Leave out the control scenarios (for a quick look at the model).
    #[arg(long)]
    pub no_scenarios: bool,
    /// URDF only: which chain, and where the joints off it are locked.
    #[command(flatten)]
    pub chain: ChainArgs,
}

/// The chain of a URDF and the locks of the joints off it, and whether
/// nonphysical inertial data is kept (every file-reading subcommand takes
/// these).
#[derive(Args, Debug, Default, Clone)]
pub struct ChainArgs {
    /// URDF only: the chain's base link (default: the root link).
    #[arg(long)]
    pub base_link: Option<String>,
    /// URDF only: the chain's tip link (default: the only leaf link).
    #[arg(long)]
    pub tip_link: Option<String>,
    /// URDF only: lock a joint off the chain at VALUE (rad or m; `pi`
    /// fractions accepted) instead of its zero clamped into its limits;
    /// repeat for several joints.
    #[arg(long = "lock", value_parser = parse_lock, allow_hyphen_values = true, value_name = "NAME=VALUE")]
    pub locks: Vec<(String, f64)>,
    /// Keep inertial data that fails the plausibility checks (a zero mass
    /// with inertia, a massless tip, a broken triangle inequality), as the
    /// spec key `allow_nonphysical` does.
    #[arg(long)]
    pub allow_nonphysical: bool,
}

/// Parses `NAME=VALUE` (the last `=` splits; see [`parse_number`]).
pub fn parse_lock(text: &str) -> Result<(String, f64), String> {
    let (name, value) = text
        .rsplit_once('=')
        .ok_or_else(|| format!("'{text}' is not NAME=VALUE, e.g. panda_finger_joint1=0.04"))?;
    let name = name.trim();
    if name.is_empty() {
        return Err(format!("'{text}' names no joint: write NAME=VALUE"));
    }
    Ok((name.to_string(), parse_number(value)?))
}

/// Options of `symdyn simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// Scenario name (see `symdyn list`).
    pub scenario: String,
    /// Write the log as CSV to this file.
    #[arg(long)]
    pub csv: Option<PathBuf>,
    /// Write the plots to this file stem (FILE.png and FILE.svg for each
    /// figure, the figure's name appended).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Simulated duration in seconds (default: the scenario's).
    #[arg(long, value_parser = parse_number, allow_hyphen_values = true)]
    pub duration: Option<f64>,
    /// Controller rate in Hz (default: the scenario's).
    #[arg(long, value_parser = parse_number, allow_hyphen_values = true)]
    pub rate: Option<f64>,
    /// Proportional gain(s): one number for every joint/axis or one per
    /// joint/axis.
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "K,...")]
    pub kp: Option<Numbers>,
    /// Derivative gain(s), like `--kp`.
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "K,...")]
    pub kd: Option<Numbers>,
    /// Target: joint positions for joint-space scenarios, an end-effector
    /// position for operational-space ones.
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "V,...")]
    pub target: Option<Numbers>,
    /// The most samples a run with --duration keeps in memory for its check
    /// and plots (the CSV always gets every sample); a longer run keeps a
    /// decimated copy and skips the check.
    #[arg(long, default_value_t = crate::simulate::DEFAULT_MAX_SAMPLES, value_name = "N")]
    pub max_samples: usize,
}

/// Options of `symdyn generate`.
#[derive(Args, Debug)]
pub struct GenerateArgs {
    /// The robot: a spec file (.toml) or a URDF file (.urdf).
    pub spec: PathBuf,
    /// Write the source to this file instead of standard output.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Name of the emitted struct (default: from the robot's name).
    #[arg(long)]
    pub name: Option<String>,
    /// URDF only: which chain, and where the joints off it are locked.
    #[command(flatten)]
    pub chain: ChainArgs,
}

/// Options of `symdyn eval`.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// The robot: a spec file (.toml), a URDF file (.urdf) or a known name.
    pub spec: String,
    /// Joint positions (rad for revolute, m for prismatic joints), comma
    /// separated; `pi` fractions such as `pi/6` or `-2pi/3` are accepted.
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "Q1,...")]
    pub q: Numbers,
    /// Joint velocities (default zero).
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "QD1,...")]
    pub qd: Option<Numbers>,
    /// Joint accelerations (default zero).
    #[arg(long, value_parser = parse_vector, allow_hyphen_values = true, value_name = "QDD1,...")]
    pub qdd: Option<Numbers>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// URDF only: which chain, and where the joints off it are locked.
    #[command(flatten)]
    pub chain: ChainArgs,
}

/// Parses one finite number: a decimal, `pi`, or a multiple or fraction of
/// `pi` such as `pi/6`, `-2pi/3`, `2*pi/3`, `0.5*pi`.
pub fn parse_number(text: &str) -> Result<f64, String> {
    let s = text.trim();
    if s.is_empty() {
        return Err("empty number".into());
    }
    let (sign, body) = match s.strip_prefix('-') {
        Some(rest) => (-1.0, rest),
        None => (1.0, s.strip_prefix('+').unwrap_or(s)),
    };
    if body.starts_with(['-', '+']) {
        return Err(format!("'{s}' has more than one sign"));
    }
    let lower = body.to_ascii_lowercase();
    let value = match lower.find("pi") {
        None => lower
            .parse::<f64>()
            .map_err(|_| format!("'{s}' is not a number"))?,
        Some(at) => {
            // At most one `*` between the coefficient and pi (`2*pi`, `2pi`):
            // `2**pi` is Python's power, not a multiple.
            let before = lower[..at].trim_end();
            let coefficient = before.strip_suffix('*').unwrap_or(before).trim();
            let coefficient = if coefficient.is_empty() {
                1.0
            } else {
                coefficient
                    .parse::<f64>()
                    .map_err(|_| format!("'{s}' is not a number or a multiple of pi"))?
            };
            let rest = lower[at + 2..].trim();
            let denominator = match rest.strip_prefix('/') {
                Some(d) => d
                    .trim()
                    .parse::<f64>()
                    .map_err(|_| format!("'{s}': the divisor of pi must be a number"))?,
                None if rest.is_empty() => 1.0,
                None => return Err(format!("'{s}' is not a number or a fraction of pi")),
            };
            if denominator == 0.0 {
                return Err(format!("'{s}' divides by zero"));
            }
            coefficient * std::f64::consts::PI / denominator
        }
    };
    let value = sign * value;
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("'{s}' is not finite"))
    }
}

/// `v` for a table column: fixed-point with 6 decimals in [1e-4, 1e6),
/// otherwise scientific with up to 6 significant digits (`2.3e300`, not a
/// 301-digit number).
pub fn readable(v: f64) -> String {
    if in_fixed_range(v) {
        format!("{v:.6}")
    } else {
        scientific(v)
    }
}

/// `v` in a message: its shortest exact form in [1e-4, 1e6) (`0.1`, `5`),
/// otherwise scientific like [`readable`].
pub fn compact(v: f64) -> String {
    if in_fixed_range(v) {
        format!("{v}")
    } else {
        scientific(v)
    }
}

fn in_fixed_range(v: f64) -> bool {
    v == 0.0 || !v.is_finite() || (1e-4..1e6).contains(&v.abs())
}

/// Up to 6 significant digits, trailing zeros of the mantissa dropped.
fn scientific(v: f64) -> String {
    let text = format!("{v:.5e}");
    match text.split_once('e') {
        Some((mantissa, exponent)) if mantissa.contains('.') => {
            let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
            format!("{mantissa}e{exponent}")
        }
        _ => text,
    }
}

/// A directory to write into: it may not exist yet, but an existing path
/// must be a directory (`--out /dev/null` is refused here, not by a
/// "File exists" from deep inside the report).
pub fn parse_directory(text: &str) -> Result<PathBuf, String> {
    if text.trim().is_empty() {
        return Err("empty directory name".into());
    }
    let path = PathBuf::from(text);
    match std::fs::metadata(&path) {
        Ok(m) if !m.is_dir() => Err(format!("'{text}' exists and is not a directory")),
        _ => Ok(path),
    }
}

/// A comma-separated list of numbers given as one option value.
#[derive(Clone, Debug, PartialEq)]
pub struct Numbers(pub Vec<f64>);

/// Parses a comma-separated list of numbers (see [`parse_number`]).
pub fn parse_vector(text: &str) -> Result<Numbers, String> {
    text.split(',')
        .enumerate()
        .map(|(i, item)| parse_number(item).map_err(|e| format!("entry {}: {e}", i + 1)))
        .collect::<Result<Vec<f64>, String>>()
        .map(Numbers)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn numbers_and_fractions_of_pi() {
        assert_eq!(parse_number("0.25"), Ok(0.25));
        assert_eq!(parse_number("-3e-2"), Ok(-0.03));
        assert_eq!(parse_number("pi"), Ok(PI));
        assert_eq!(parse_number("pi/6"), Ok(PI / 6.0));
        assert_eq!(parse_number("-pi/3"), Ok(-PI / 3.0));
        assert_eq!(parse_number("2pi/3"), Ok(2.0 * PI / 3.0));
        assert_eq!(parse_number("2*pi/3"), Ok(2.0 * PI / 3.0));
        assert_eq!(parse_number(" PI / 2 "), Ok(PI / 2.0));
    }

    #[test]
    fn malformed_numbers_are_rejected_with_the_text() {
        for bad in [
            "", "abc", "pi/0", "pi/x", "3pie", "inf", "NaN", "1e400", "--1", "-+1", "+-1", "++1",
            "--pi", "2**pi", "2 * * pi",
        ] {
            let err = parse_number(bad).unwrap_err();
            assert!(err.contains(bad.trim()), "{bad}: {err}");
        }
    }

    #[test]
    fn vectors_name_the_bad_entry() {
        assert_eq!(
            parse_vector("pi/6,-0.15,-pi/3"),
            Ok(Numbers(vec![PI / 6.0, -0.15, -PI / 3.0]))
        );
        let err = parse_vector("1,2,x").unwrap_err();
        assert!(err.starts_with("entry 3:"), "{err}");
    }

    #[test]
    fn the_command_structure_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
        // Every option parses into its field's type.
        let cli = Cli::try_parse_from(["symdyn", "eval", "rpr", "--q", "0,pi/2,1", "--qd=-1,0,0"])
            .expect("parses");
        let Command::Eval(args) = cli.command else {
            panic!("eval")
        };
        assert_eq!(args.q.0, [0.0, PI / 2.0, 1.0]);
        assert_eq!(args.qd.map(|n| n.0), Some(vec![-1.0, 0.0, 0.0]));
        let cli = Cli::try_parse_from([
            "symdyn",
            "simulate",
            "x",
            "--kp",
            "1,2,3",
            "--target",
            "0.1,0.2,0.3",
            "--duration",
            "2",
        ])
        .expect("parses");
        let Command::Simulate(args) = cli.command else {
            panic!("simulate")
        };
        assert_eq!(args.kp.map(|n| n.0), Some(vec![1.0, 2.0, 3.0]));
        let cli =
            Cli::try_parse_from(["symdyn", "report", "--ik-target", "0.5,0,0.4"]).expect("parses");
        let Command::Report(args) = cli.command else {
            panic!("report")
        };
        assert_eq!(args.ik_target.map(|n| n.0), Some(vec![0.5, 0.0, 0.4]));
        // The HTML page is always written: there is no flag asking for it.
        assert!(Cli::try_parse_from(["symdyn", "report", "--html"]).is_err());
    }
}

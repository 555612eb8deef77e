//! `symdyn simulate`: one scenario, its check, its log as CSV and its plots.
//!
//! Overrides: `--rate` applies to every scenario (the control crate runs
//! any scenario at another sampling). The joint-space scenarios are rebuilt
//! here from the control crate's public parts with the scenario's own set-up
//! as defaults, so that `--duration` (joint PD and inverse dynamics) and
//! `--kp`, `--kd`, `--target` (joint PD) can change it; a test checks that
//! with the defaults the rebuilt run reproduces the registry's log exactly.
//! The other scenarios' set-up is internal to the control crate, so they
//! take `--rate` only and say so.

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::SVector;
use symdyn_control::controllers::{GravityCompensation, JointPd};
use symdyn_control::log::Log;
use symdyn_control::scenarios::{self, Sampling, Scenario};
use symdyn_control::trajectory::Constant;
use symdyn_model::{NumericModel, Spec};

use crate::cli::{Numbers, SimulateArgs};
use crate::error::CliError;
use crate::figures;
use crate::plot;
use crate::scenario::{self, Outcome};

type V3 = SVector<f64, 3>;

/// Runs `symdyn simulate`.
pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let entry = scenario::find(&args.scenario)?;
    let overrides = Overrides::from_args(args)?;
    let outcome = run_with(entry, &overrides)?;
    if let Some(path) = &args.csv {
        write_csv(path, &outcome.log)?;
        eprintln!("wrote {}", path.display());
    }
    if let Some(stem) = &args.plot {
        let base = stem.with_extension("");
        let name = base
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| entry.name().to_string());
        for fig in figures::figures(entry.name(), &outcome.log, &outcome.kinds) {
            let file = base.with_file_name(format!("{name}_{}", fig.key));
            let rendered = plot::render(&fig.figure, &file)?;
            eprintln!(
                "wrote {} and {}",
                rendered.png.display(),
                rendered.svg.display()
            );
        }
    }
    println!("scenario {} ({})", entry.name(), entry.figure());
    println!("claim: {}", entry.claim());
    println!("set-up: {}", overrides.describe(entry));
    println!(
        "{} samples, t = {} .. {} s",
        outcome.log.len(),
        outcome.log.t.first().copied().unwrap_or(0.0),
        outcome.log.t.last().copied().unwrap_or(0.0)
    );
    if overrides.changes_set_up() {
        println!(
            "check: not run; it is computed for the scenario's own gains and target, which --kp/--kd/--target changed"
        );
        return Ok(());
    }
    print!("{}", outcome.check);
    if outcome.check.passed() {
        println!("check passed");
        Ok(())
    } else {
        Err(CliError::Simulation {
            scenario: entry.name().to_string(),
            message: "its check failed (see above)".into(),
        })
    }
}

fn write_csv(path: &Path, log: &Log) -> Result<(), CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, e))?;
    }
    std::fs::write(path, log.to_csv()).map_err(|e| CliError::io(path, e))
}

/// What the command line changes in a scenario's set-up.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Overrides {
    /// Simulated duration [s].
    pub duration: Option<f64>,
    /// Controller rate [Hz].
    pub rate: Option<f64>,
    /// Proportional gains, per joint.
    pub kp: Option<V3>,
    /// Derivative gains, per joint.
    pub kd: Option<V3>,
    /// Joint target.
    pub target: Option<V3>,
}

/// The longest simulated duration accepted [s]: beyond it a run would take
/// minutes and its log gigabytes.
const MAX_DURATION: f64 = 600.0;
/// Controller rates accepted [Hz].
const RATE_RANGE: (f64, f64) = (10.0, 100_000.0);

impl Overrides {
    fn from_args(args: &SimulateArgs) -> Result<Overrides, CliError> {
        if let Some(d) = args.duration
            && (d <= 0.0 || d > MAX_DURATION)
        {
            return Err(CliError::invalid(
                "--duration",
                format!("{d} s is out of range; give a duration in (0, {MAX_DURATION}] s"),
            ));
        }
        if let Some(r) = args.rate
            && !(RATE_RANGE.0..=RATE_RANGE.1).contains(&r)
        {
            return Err(CliError::invalid(
                "--rate",
                format!(
                    "{r} Hz is out of range; give a rate in [{}, {}] Hz",
                    RATE_RANGE.0, RATE_RANGE.1
                ),
            ));
        }
        if let (Some(d), Some(r)) = (args.duration, args.rate)
            && d * r < 2.0
        {
            return Err(CliError::invalid(
                "--duration",
                format!("{d} s at {r} Hz is less than two control samples"),
            ));
        }
        let gains = |option: &str, v: &Option<Numbers>| -> Result<Option<V3>, CliError> {
            let Some(Numbers(v)) = v else { return Ok(None) };
            let g = three(option, v)?;
            if g.iter().any(|k| *k < 0.0) {
                return Err(CliError::invalid(option, "gains must not be negative"));
            }
            Ok(Some(g))
        };
        let target = match args.target.as_ref().map(|t| &t.0) {
            None => None,
            Some(v) if v.len() == 3 => Some(V3::from_column_slice(v)),
            Some(v) => {
                return Err(CliError::invalid(
                    "--target",
                    format!(
                        "the study's arm has 3 joints but {} values were given",
                        v.len()
                    ),
                ));
            }
        };
        Ok(Overrides {
            duration: args.duration,
            rate: args.rate,
            kp: gains("--kp", &args.kp)?,
            kd: gains("--kd", &args.kd)?,
            target,
        })
    }

    fn is_empty(&self) -> bool {
        *self == Overrides::default()
    }

    /// Whether gains or target changed, so the check's predictions (computed
    /// for the scenario's own set-up) no longer apply.
    fn changes_set_up(&self) -> bool {
        self.kp.is_some() || self.kd.is_some() || self.target.is_some()
    }

    fn describe(&self, entry: &Scenario) -> String {
        if self.is_empty() {
            return entry.parameters().to_string();
        }
        let mut changes = Vec::new();
        if let Some(d) = self.duration {
            changes.push(format!("duration {d} s"));
        }
        if let Some(r) = self.rate {
            changes.push(format!("controller rate {r} Hz"));
        }
        let v = |v: &V3| format!("({}, {}, {})", v[0], v[1], v[2]);
        if let Some(k) = &self.kp {
            changes.push(format!("K_P = diag{}", v(k)));
        }
        if let Some(k) = &self.kd {
            changes.push(format!("K_D = diag{}", v(k)));
        }
        if let Some(t) = &self.target {
            changes.push(format!("q_d = {}", v(t)));
        }
        format!("{} Overridden: {}.", entry.parameters(), changes.join(", "))
    }
}

/// One value for all three joints or one per joint.
fn three(option: &str, v: &[f64]) -> Result<V3, CliError> {
    match v.len() {
        1 => Ok(V3::repeat(v[0])),
        3 => Ok(V3::from_column_slice(v)),
        n => Err(CliError::invalid(
            option,
            format!("give 1 value or 3 (one per joint), not {n}"),
        )),
    }
}

/// The joint-PD scenarios' set-up (`control/src/scenarios/joint.rs`): from
/// q = 0 to q_d = (π/6, 0.1, π/3), K_P = diag(50, 200, 20),
/// K_D = diag(15, 60, 2), 5 s at 1 kHz.
fn pd_defaults() -> (V3, V3, V3, f64) {
    (
        V3::new(PI / 6.0, 0.1, PI / 3.0),
        V3::new(50.0, 200.0, 20.0),
        V3::new(15.0, 60.0, 2.0),
        5.0,
    )
}

/// The inverse-dynamics scenarios' set-up: (settling time [s], model
/// factor, duration [s]) at 1 kHz.
fn inverse_dynamics_defaults(name: &str) -> Option<(f64, f64, f64)> {
    match name {
        "joint-inverse-dynamics-exact" => Some((2.0, 1.0, 4.0)),
        "joint-inverse-dynamics-perturbed" => Some((2.0, 0.8, 8.0)),
        "joint-inverse-dynamics-fast" => Some((1.0, 1.0, 3.0)),
        _ => None,
    }
}

fn pd_gravity(name: &str) -> Option<GravityCompensation> {
    match name {
        "joint-pd-gravity" => Some(GravityCompensation::Measured),
        "joint-pd-no-gravity" => Some(GravityCompensation::Off),
        "joint-pd-constant-gravity" => Some(GravityCompensation::Desired),
        _ => None,
    }
}

/// Runs `entry` with `overrides` applied.
fn run_with(entry: &Scenario, o: &Overrides) -> Result<Outcome, CliError> {
    let name = entry.name();
    let sim_error = |e: symdyn_control::simulator::SimError| CliError::Simulation {
        scenario: name.to_string(),
        message: e.to_string(),
    };
    let mut sampling = Sampling::default();
    if let Some(rate) = o.rate {
        sampling.control_period = 1.0 / rate;
    }
    let rebuilt = o.duration.is_some() || o.changes_set_up();
    let log = if !rebuilt {
        entry.run_with(&sampling).map_err(sim_error)?
    } else if let Some(gravity) = pd_gravity(name) {
        let (target, kp, kd, duration) = pd_defaults();
        let spec = Spec::study_rpr();
        let plant = NumericModel::<3>::new(&spec).map_err(|e| CliError::Model(e.to_string()))?;
        let model = plant.clone();
        let trajectory = Constant {
            position: o.target.unwrap_or(target),
        };
        let mut controller = JointPd::new(
            &model,
            trajectory,
            o.kp.unwrap_or(kp),
            o.kd.unwrap_or(kd),
            gravity,
        );
        sampling
            .simulator(&plant)
            .run(
                &mut controller,
                V3::zeros(),
                V3::zeros(),
                o.duration.unwrap_or(duration),
            )
            .map_err(sim_error)?
    } else if let Some((t_settle, factor, duration)) = inverse_dynamics_defaults(name) {
        if o.changes_set_up() {
            return Err(CliError::invalid(
                "--kp/--kd/--target",
                format!(
                    "'{name}' takes --duration and --rate only (its gains follow from its settling time)"
                ),
            ));
        }
        scenarios::inverse_dynamics_with_settling_time(
            &sampling,
            t_settle,
            factor,
            o.duration.unwrap_or(duration),
        )
        .map_err(sim_error)?
    } else {
        return Err(CliError::invalid(
            "--duration/--kp/--kd/--target",
            format!(
                "'{name}' takes --rate only; the scenarios with more overrides are: {}",
                overridable().join(", ")
            ),
        ));
    };
    let check = entry.check(&log);
    let kinds = scenario::joint_kinds(log.q.width());
    Ok(Outcome { log, check, kinds })
}

/// The scenarios `simulate` takes `--duration` for (and, for joint PD,
/// `--kp`, `--kd`, `--target`).
pub fn overridable() -> Vec<&'static str> {
    scenario::all()
        .iter()
        .map(|s| s.name())
        .filter(|n| pd_gravity(n).is_some() || inverse_dynamics_defaults(n).is_some())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// With the defaults the rebuilt runs are the registry's runs, so the
    /// defaults above are the scenarios' own (at 100 Hz to keep it quick).
    #[test]
    fn rebuilt_runs_reproduce_the_registry() {
        let sampling = Sampling {
            control_period: 0.01,
            ..Sampling::default()
        };
        for name in ["joint-pd-no-gravity", "joint-inverse-dynamics-fast"] {
            let entry = scenario::find(name).expect("registered");
            let registry = entry.run_with(&sampling).expect("runs");
            // A duration equal to the default takes the rebuilt path.
            let o = Overrides {
                duration: Some(registry.t[registry.len() - 1]),
                rate: Some(100.0),
                ..Overrides::default()
            };
            let rebuilt = run_with(entry, &o).expect("runs").log;
            assert_eq!(rebuilt, registry, "{name}");
        }
        assert_eq!(overridable().len(), 6, "{:?}", overridable());
    }
}

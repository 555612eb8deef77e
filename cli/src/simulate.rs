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
//!
//! Memory: a rebuilt run streams every sample to the CSV as it is computed
//! and keeps at most `--max-samples` samples in memory for the check and the
//! plots: all of them when the run fits (the check then measures the
//! full-rate log), a decimated copy otherwise (every 2nd, 4th, ... sample;
//! the check, which needs every sample, is then not run, and says so). The
//! registry's runs keep their whole log; their durations are fixed (at most
//! 20 s, the adaptive ones: 2 000 001 samples at the highest rate).

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use nalgebra::SVector;
use symdyn_control::controllers::{
    Controller, GravityCompensation, InverseDynamics, JointPd, PerturbedModel,
};
use symdyn_control::log::{CsvWriter, Decimated, Log};
use symdyn_control::scenarios::{Sampling, Scenario};
use symdyn_control::simulator::SimError;
use symdyn_control::trajectory::Constant;
use symdyn_model::{NumericModel, Spec};
use symdyn_robots::Rpr;

use crate::cli::{Numbers, SimulateArgs, compact};
use crate::error::CliError;
use crate::figures;
use crate::plot;
use crate::scenario::{self, Outcome};

type V3 = SVector<f64, 3>;

/// Runs `symdyn simulate`.
pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let entry = scenario::find(&args.scenario)?;
    let overrides = Overrides::from_args(args)?;
    if let Some(stem) = &args.plot
        && stem.is_dir()
    {
        return Err(CliError::invalid(
            "--plot",
            format!(
                "`{}` is a directory; give a file stem in it, such as `{}`",
                stem.display(),
                stem.join(entry.name()).display()
            ),
        ));
    }
    let run = run_with(entry, &overrides, args.csv.as_deref())?;
    if let Some(path) = &args.csv {
        eprintln!("wrote {} ({} samples)", path.display(), run.samples);
    }
    let outcome = &run.outcome;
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
    let mut out = String::new();
    let _ = writeln!(out, "scenario {} ({})", entry.name(), entry.figure());
    let _ = writeln!(out, "claim: {}", entry.claim());
    let _ = writeln!(out, "set-up: {}", overrides.describe(entry));
    let _ = writeln!(
        out,
        "{} samples, t = {} .. {} s",
        run.samples,
        outcome.log.t.first().copied().unwrap_or(0.0),
        outcome.log.t.last().copied().unwrap_or(0.0)
    );
    if overrides.changes_set_up() {
        let _ = writeln!(
            out,
            "check: not run; it is computed for the scenario's own gains and target, which --kp/--kd/--target changed"
        );
        return crate::stdout::print(&out);
    }
    if run.stride > 1 {
        let _ = writeln!(
            out,
            "check: not run; it needs every sample and the run's {} exceed the {} kept in memory (raise --max-samples to {} to check it); the plots show every {}th sample{}",
            run.samples,
            overrides.max_samples,
            run.samples,
            run.stride,
            if args.csv.is_some() {
                ", the CSV has all of them"
            } else {
                ""
            }
        );
        return crate::stdout::print(&out);
    }
    if let (Some(d), Some(own)) = (overrides.duration, own_duration(entry.name()))
        && d < own
    {
        // The checks measure the settled state (or the decay down to it)
        // that the scenario's own duration reaches; a shorter run has not.
        let _ = writeln!(
            out,
            "check: not run; it measures the state the scenario reaches in its own {} s, longer than this run's {} s",
            compact(own),
            compact(d)
        );
        return crate::stdout::print(&out);
    }
    let _ = write!(out, "{}", outcome.check);
    if outcome.check.passed() {
        let _ = writeln!(out, "check passed");
        crate::stdout::print(&out)
    } else {
        crate::stdout::print(&out)?;
        Err(CliError::Simulation {
            scenario: entry.name().to_string(),
            message: "its check failed (see above)".into(),
        })
    }
}

/// A run as `simulate` did it: the outcome on the log kept in memory, how
/// many samples the run had and every how many of them the log keeps.
struct Run {
    outcome: Outcome,
    samples: usize,
    stride: usize,
}

/// The CSV file, created (with its directory) before the run so that a bad
/// path fails at once.
fn create_file(path: &Path) -> Result<BufWriter<File>, CliError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| CliError::io(dir, e))?;
    }
    let file = File::create(path).map_err(|e| CliError::io(path, e))?;
    Ok(BufWriter::new(file))
}

fn create_csv(path: &Path) -> Result<CsvWriter<BufWriter<File>>, CliError> {
    create_file(path).map(CsvWriter::new)
}

fn finish_csv(path: &Path, csv: CsvWriter<BufWriter<File>>) -> Result<(), CliError> {
    csv.finish()
        .and_then(|mut w| w.flush())
        .map_err(|e| CliError::io(path, e))
}

/// What the command line changes in a scenario's set-up.
#[derive(Clone, Debug, PartialEq)]
pub struct Overrides {
    /// Simulated duration \[s\].
    pub duration: Option<f64>,
    /// Controller rate \[Hz\].
    pub rate: Option<f64>,
    /// Proportional gains, per joint.
    pub kp: Option<V3>,
    /// Derivative gains, per joint.
    pub kd: Option<V3>,
    /// Joint target.
    pub target: Option<V3>,
    /// The most samples kept in memory for the check and the plots.
    pub max_samples: usize,
}

impl Default for Overrides {
    fn default() -> Self {
        Overrides {
            duration: None,
            rate: None,
            kp: None,
            kd: None,
            target: None,
            max_samples: DEFAULT_MAX_SAMPLES,
        }
    }
}

/// The longest simulated duration accepted \[s\]: beyond it a run would take
/// minutes and its log gigabytes.
const MAX_DURATION: f64 = 600.0;
/// Controller rates accepted \[Hz\].
const RATE_RANGE: (f64, f64) = (10.0, 100_000.0);
/// Samples kept in memory by default: ≈ 224 MB for the study's arm (28
/// values of 8 bytes per sample), a 10 s run at the highest rate.
pub const DEFAULT_MAX_SAMPLES: usize = 1_000_000;
/// The fewest samples `--max-samples` accepts (a plot needs a few).
const MIN_MAX_SAMPLES: usize = 100;

impl Overrides {
    fn from_args(args: &SimulateArgs) -> Result<Overrides, CliError> {
        if let Some(d) = args.duration
            && (d <= 0.0 || d > MAX_DURATION)
        {
            return Err(CliError::invalid(
                "--duration",
                format!(
                    "{} s is out of range; give a duration in (0, {MAX_DURATION}] s",
                    compact(d)
                ),
            ));
        }
        if let Some(r) = args.rate
            && !(RATE_RANGE.0..=RATE_RANGE.1).contains(&r)
        {
            return Err(CliError::invalid(
                "--rate",
                format!(
                    "{} Hz is out of range; give a rate in [{}, {}] Hz",
                    compact(r),
                    RATE_RANGE.0,
                    RATE_RANGE.1
                ),
            ));
        }
        let rate = args
            .rate
            .unwrap_or(1.0 / Sampling::default().control_period);
        if let Some(d) = args.duration
            && d * rate < 2.0
        {
            return Err(CliError::invalid(
                "--duration",
                format!(
                    "{} s at {} Hz is less than two control samples",
                    compact(d),
                    compact(rate)
                ),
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
        if args.max_samples < MIN_MAX_SAMPLES {
            return Err(CliError::invalid(
                "--max-samples",
                format!(
                    "{} is too few; give at least {MIN_MAX_SAMPLES}",
                    args.max_samples
                ),
            ));
        }
        Ok(Overrides {
            duration: args.duration,
            rate: args.rate,
            kp: gains("--kp", &args.kp)?,
            kd: gains("--kd", &args.kd)?,
            target,
            max_samples: args.max_samples,
        })
    }

    fn is_empty(&self) -> bool {
        Overrides {
            max_samples: DEFAULT_MAX_SAMPLES,
            ..self.clone()
        } == Overrides::default()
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
            changes.push(format!("duration {} s", compact(d)));
        }
        if let Some(r) = self.rate {
            changes.push(format!("controller rate {} Hz", compact(r)));
        }
        let v = |v: &V3| format!("({}, {}, {})", compact(v[0]), compact(v[1]), compact(v[2]));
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

/// The inverse-dynamics scenarios' set-up: (settling time \[s\], model
/// factor, duration \[s\]) at 1 kHz.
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

/// The duration \[s\] a scenario that takes `--duration` runs by default.
fn own_duration(name: &str) -> Option<f64> {
    if pd_gravity(name).is_some() {
        Some(pd_defaults().3)
    } else {
        inverse_dynamics_defaults(name).map(|(_, _, duration)| duration)
    }
}

/// The inverse-dynamics scenarios' joint target (report section 7).
fn id_target() -> V3 {
    V3::new(PI / 6.0, 0.1, -PI / 3.0)
}

/// Runs `entry` with `overrides` applied, streaming every sample to `csv`.
fn run_with(entry: &Scenario, o: &Overrides, csv: Option<&Path>) -> Result<Run, CliError> {
    let name = entry.name();
    let sim_error = |e: SimError| match (e, csv) {
        (SimError::Record { message, .. }, Some(path)) => {
            CliError::io(path, std::io::Error::other(message))
        }
        (e, _) => CliError::Simulation {
            scenario: name.to_string(),
            message: e.to_string(),
        },
    };
    let mut sampling = Sampling::default();
    if let Some(rate) = o.rate {
        sampling.control_period = 1.0 / rate;
    }
    let rebuilt = o.duration.is_some() || o.changes_set_up();
    if !rebuilt {
        // The registry's run keeps its whole (fixed-length) log.
        let log = entry.run_with(&sampling).map_err(sim_error)?;
        if let Some(path) = csv {
            let mut out = create_file(path)?;
            log.write_csv(&mut out)
                .and_then(|()| out.flush())
                .map_err(|e| CliError::io(path, e))?;
        }
        return Ok(finish(entry, log, 1));
    }
    let plant =
        NumericModel::<3>::new(&Spec::study_rpr()).map_err(|e| CliError::Model(e.to_string()))?;
    let streamed = |controller: &mut dyn Controller<3>, duration: f64| -> Result<Run, CliError> {
        let mut kept = Decimated::new(o.max_samples);
        let mut writer = csv.map(create_csv).transpose()?;
        let samples = sampling
            .simulator(&plant)
            .run_recorded(
                controller,
                V3::zeros(),
                V3::zeros(),
                duration,
                &mut (&mut writer, &mut kept),
            )
            .map_err(sim_error)?;
        if let (Some(path), Some(writer)) = (csv, writer) {
            finish_csv(path, writer)?;
        }
        let stride = kept.stride();
        let mut run = finish(entry, kept.finish(), stride);
        run.samples = samples;
        Ok(run)
    };
    if let Some(gravity) = pd_gravity(name) {
        let (target, kp, kd, duration) = pd_defaults();
        let mut controller = JointPd::new(
            &Rpr,
            Constant {
                position: o.target.unwrap_or(target),
            },
            o.kp.unwrap_or(kp),
            o.kd.unwrap_or(kd),
            gravity,
        );
        streamed(&mut controller, o.duration.unwrap_or(duration))
    } else if let Some((t_settle, factor, duration)) = inverse_dynamics_defaults(name) {
        if o.changes_set_up() {
            return Err(CliError::invalid(
                "--kp/--kd/--target",
                format!(
                    "'{name}' takes --duration and --rate only (its gains follow from its settling time)"
                ),
            ));
        }
        let model = PerturbedModel {
            inner: &Rpr,
            inertia: factor,
            coriolis: factor,
            gravity: factor,
        };
        let mut controller = InverseDynamics::critically_damped(
            &model,
            Constant {
                position: id_target(),
            },
            t_settle,
        );
        streamed(&mut controller, o.duration.unwrap_or(duration))
    } else {
        Err(CliError::invalid(
            "--duration/--kp/--kd/--target",
            format!(
                "'{name}' takes --rate only; the scenarios with more overrides are: {}",
                overridable().join(", ")
            ),
        ))
    }
}

fn finish(entry: &Scenario, log: Log, stride: usize) -> Run {
    let check = if stride == 1 {
        entry.check(&log)
    } else {
        Default::default()
    };
    let kinds = scenario::joint_kinds(log.q.width());
    let samples = log.len();
    Run {
        outcome: Outcome { log, check, kinds },
        samples,
        stride,
    }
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
        for name in [
            "joint-pd-gravity",
            "joint-pd-no-gravity",
            "joint-inverse-dynamics-fast",
            "joint-inverse-dynamics-perturbed",
        ] {
            let entry = scenario::find(name).expect("registered");
            let registry = entry.run_with(&sampling).expect("runs");
            // A duration equal to the default takes the rebuilt path.
            let o = Overrides {
                duration: Some(registry.t[registry.len() - 1]),
                rate: Some(100.0),
                ..Overrides::default()
            };
            let rebuilt = run_with(entry, &o, None).expect("runs");
            assert_eq!(rebuilt.stride, 1);
            assert_eq!(rebuilt.outcome.log, registry, "{name}");
            assert_eq!(rebuilt.outcome.check, entry.check(&registry), "{name}");
        }
        assert_eq!(overridable().len(), 6, "{:?}", overridable());
    }

    /// A run longer than the memory bound streams every sample to the CSV
    /// (the registry's full log, line for line), keeps a decimated copy
    /// within the bound, and does not run the check on it.
    #[test]
    fn a_run_beyond_the_bound_streams_the_csv_and_keeps_a_decimated_copy() {
        let entry = scenario::find("joint-pd-gravity").expect("registered");
        let registry = entry
            .run_with(&Sampling {
                control_period: 0.01,
                ..Sampling::default()
            })
            .expect("runs");
        let dir = std::env::temp_dir().join(format!("symdyn-simulate-{}", std::process::id()));
        let path = dir.join("run.csv");
        let o = Overrides {
            duration: Some(5.0),
            rate: Some(100.0),
            max_samples: 100,
            ..Overrides::default()
        };
        let run = run_with(entry, &o, Some(&path)).expect("runs");
        let csv = std::fs::read_to_string(&path).expect("written");
        std::fs::remove_dir_all(&dir).ok();
        assert_eq!(csv, registry.to_csv());
        assert_eq!(run.samples, 501);
        assert_eq!(run.stride, 8, "501 samples in 100 rows");
        let log = &run.outcome.log;
        assert!(log.len() <= 101);
        assert_eq!(log.t[log.len() - 1], registry.t[500]);
        assert!(run.outcome.check.quantities.is_empty());
    }
}

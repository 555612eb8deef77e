//! The study's experiments (report sections 6–14), one named scenario per
//! report figure, each with the physical claim it demonstrates
//! (`ERRATA.md`, "What the control studies must show") and a check that
//! measures it.
//!
//! A [`Scenario`] is plain data: `name()`, `claim()`, `parameters()` (the
//! values chosen, with the report's where it gives them), `run()` and
//! `check(&log)`. The CLI runs [`all`] for the report. Tolerances in the
//! checks are computed from the set-up (closed-loop decay rates, sampling
//! period, the linear error dynamics), never tuned to the result.
//!
//! The plant is the numeric model of the study's arm (`Spec::study_rpr`,
//! ERRATA parameters), or of the 1-DoF pendulum of `robots/pendulum.toml`
//! for adaptive control; the controllers use the generated code
//! (`symdyn_robots::Rpr`), so every scenario also checks the generated model
//! against an independent plant. The checks' predictions use the numeric
//! model.

mod adaptive;
mod interaction;
mod joint;
mod lqr;
mod operational;
mod text;

use nalgebra::{DMatrix, DVector, SMatrix, SVector};
use std::fmt;
use symdyn_model::{Angle, Joint, JointKind, Link, NumericModel, RobotModel, Spec, Transform};

use crate::log::Log;
use crate::simulator::{RobotState, SimError, Simulator};

pub use adaptive::ONE_LINK_PARAMETERS;
pub use interaction::{ContactSetup, contact_setup};
pub use joint::{exact_inverse_dynamics_error, inverse_dynamics_with_settling_time};

/// How a measured number must relate to its prediction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Relation {
    /// |measured − expected| ≤ tolerance.
    Near {
        /// The predicted value.
        expected: f64,
        /// The allowed deviation.
        tolerance: f64,
    },
    /// measured ≤ bound.
    AtMost(f64),
    /// measured ≥ bound.
    AtLeast(f64),
}

/// One measured quantity of a check.
#[derive(Clone, Debug, PartialEq)]
pub struct Quantity {
    /// What was measured (with units).
    pub name: String,
    /// The measured value.
    pub measured: f64,
    /// What it must satisfy.
    pub relation: Relation,
}

impl Quantity {
    /// Whether the measurement satisfies its relation (NaN never does).
    pub fn holds(&self) -> bool {
        match self.relation {
            Relation::Near {
                expected,
                tolerance,
            } => (self.measured - expected).abs() <= tolerance,
            Relation::AtMost(b) => self.measured <= b,
            Relation::AtLeast(b) => self.measured >= b,
        }
    }
}

impl fmt::Display for Quantity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mark = if self.holds() { "ok  " } else { "FAIL" };
        match self.relation {
            Relation::Near {
                expected,
                tolerance,
            } => write!(
                f,
                "{mark} {}: {:.6e} (expected {:.6e} ± {:.2e})",
                self.name, self.measured, expected, tolerance
            ),
            Relation::AtMost(b) => write!(
                f,
                "{mark} {}: {:.6e} (at most {:.6e})",
                self.name, self.measured, b
            ),
            Relation::AtLeast(b) => write!(
                f,
                "{mark} {}: {:.6e} (at least {:.6e})",
                self.name, self.measured, b
            ),
        }
    }
}

/// The outcome of a scenario's check: every measured quantity.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CheckResult {
    /// The measurements, in the order the claim states them.
    pub quantities: Vec<Quantity>,
}

impl CheckResult {
    /// Whether every quantity holds (and there is at least one).
    pub fn passed(&self) -> bool {
        !self.quantities.is_empty() && self.quantities.iter().all(Quantity::holds)
    }

    fn near(&mut self, name: impl Into<String>, measured: f64, expected: f64, tolerance: f64) {
        self.quantities.push(Quantity {
            name: name.into(),
            measured,
            relation: Relation::Near {
                expected,
                tolerance,
            },
        });
    }

    fn at_most(&mut self, name: impl Into<String>, measured: f64, bound: f64) {
        self.quantities.push(Quantity {
            name: name.into(),
            measured,
            relation: Relation::AtMost(bound),
        });
    }

    fn at_least(&mut self, name: impl Into<String>, measured: f64, bound: f64) {
        self.quantities.push(Quantity {
            name: name.into(),
            measured,
            relation: Relation::AtLeast(bound),
        });
    }
}

impl fmt::Display for CheckResult {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for q in &self.quantities {
            writeln!(f, "{q}")?;
        }
        Ok(())
    }
}

/// How a scenario samples its controller and integrates its plant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Control period \[s\].
    pub control_period: f64,
    /// RK4 steps per control period.
    pub steps_per_sample: usize,
}

impl Default for Sampling {
    /// The study's: 1 kHz control, two RK4 steps per period.
    fn default() -> Self {
        Sampling {
            control_period: 1e-3,
            steps_per_sample: 2,
        }
    }
}

impl Sampling {
    /// A simulator of `plant` with this sampling.
    pub fn simulator<'p, P: RobotModel<N>, const N: usize>(
        &self,
        plant: &'p P,
    ) -> Simulator<'p, P, N> {
        let mut sim = Simulator::new(plant);
        sim.control_period = self.control_period;
        sim.integrator = crate::simulator::Integrator::Rk4 {
            steps_per_sample: self.steps_per_sample,
        };
        sim
    }
}

/// One experiment of the study.
#[derive(Clone, Copy, Debug)]
pub struct Scenario {
    name: &'static str,
    figure: &'static str,
    claim: &'static str,
    parameters: &'static str,
    run: fn(&Sampling) -> Result<Log, SimError>,
    check: fn(&Log) -> CheckResult,
}

impl Scenario {
    /// Unique name (kebab-case).
    pub fn name(&self) -> &'static str {
        self.name
    }
    /// The report figure(s) it reproduces.
    pub fn figure(&self) -> &'static str {
        self.figure
    }
    /// The physical claim, in one sentence, as plain Unicode text.
    pub fn claim(&self) -> String {
        text::plain(self.claim)
    }
    /// The parameters used (the report's where it gives them, ours
    /// otherwise), as plain Unicode text.
    pub fn parameters(&self) -> String {
        text::plain(self.parameters)
    }
    /// The claim as text with LaTeX math between `$` (for the report).
    pub fn claim_latex(&self) -> &'static str {
        self.claim
    }
    /// The parameters as text with LaTeX math between `$` (for the report).
    pub fn parameters_latex(&self) -> &'static str {
        self.parameters
    }
    /// Runs the simulation at the study's sampling (1 kHz).
    pub fn run(&self) -> Result<Log, SimError> {
        (self.run)(&Sampling::default())
    }
    /// Runs the simulation with another sampling (a test at a modest rate).
    pub fn run_with(&self, sampling: &Sampling) -> Result<Log, SimError> {
        (self.run)(sampling)
    }
    /// Measures the claim on a log of [`Scenario::run`].
    pub fn check(&self, log: &Log) -> CheckResult {
        if log.is_empty() {
            return CheckResult::default();
        }
        (self.check)(log)
    }
}

/// Every scenario, in report order.
pub fn all() -> &'static [Scenario] {
    &SCENARIOS
}

/// The scenario called `name`.
pub fn find(name: &str) -> Option<&'static Scenario> {
    SCENARIOS.iter().find(|s| s.name == name)
}

static SCENARIOS: [Scenario; 23] = [
    joint::PD_GRAVITY,
    joint::PD_NO_GRAVITY,
    joint::PD_DESIRED_GRAVITY,
    joint::PD_SINUSOID,
    joint::ID_EXACT,
    joint::ID_PERTURBED,
    joint::ID_WRONG_LINK,
    joint::ID_FAST,
    adaptive::SINUSOID,
    adaptive::SQUARE_WAVE,
    adaptive::EXCITING,
    operational::PD_GRAVITY,
    operational::PD_NO_GRAVITY,
    operational::INVERSE_DYNAMICS,
    interaction::COMPLIANCE_STIFF,
    interaction::COMPLIANCE_EQUAL,
    interaction::COMPLIANCE_SOFT,
    interaction::ADMITTANCE,
    interaction::FORCE_PI,
    interaction::FORCE_P,
    interaction::PARALLEL_PI,
    interaction::PARALLEL_P,
    lqr::IMPULSE,
];

// ---- shared set-up -------------------------------------------------------

fn setup_error(e: impl fmt::Display) -> SimError {
    SimError::InvalidSetup(e.to_string())
}

/// The study's arm (ERRATA parameters), numeric.
fn rpr() -> Result<NumericModel<3>, SimError> {
    NumericModel::new(&Spec::study_rpr()).map_err(setup_error)
}

/// The 1-DoF link of `robots/pendulum.toml`: a 1 kg, 0.5 m bar on a
/// horizontal axis, hanging at q = 0, g(q) = m g0 (L/2) sin q.
fn pendulum_spec() -> Spec {
    let mut spec = Spec::new("pendulum");
    spec.base = Transform {
        rotation: [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]],
        translation: [0.0, 0.0, 0.0],
    };
    spec.joints = vec![Joint::dh(
        JointKind::Revolute,
        Angle::pi_times(-1, 2),
        0.0,
        0.5,
        Angle::ZERO,
        Link::solid_box(1.0, [-0.25, 0.0, 0.0], [0.5, 0.02, 0.02]),
    )];
    spec
}

fn pendulum() -> Result<NumericModel<1>, SimError> {
    NumericModel::new(&pendulum_spec()).map_err(setup_error)
}

/// Row `i` of a series as a fixed vector.
fn row<const D: usize>(s: &crate::log::Series, i: usize) -> SVector<f64, D> {
    SVector::from_column_slice(&s.row(i)[..D])
}

/// Solves r(x) = 0 by Newton's method with a central-difference Jacobian
/// (the predicted equilibria of the checks).
fn newton<const D: usize>(
    r: impl Fn(&SVector<f64, D>) -> SVector<f64, D>,
    x0: SVector<f64, D>,
) -> Result<SVector<f64, D>, String> {
    let mut x = x0;
    for _ in 0..100 {
        let fx = r(&x);
        if fx.norm() < 1e-13 {
            return Ok(x);
        }
        let h = 1e-7;
        let mut j = DMatrix::<f64>::zeros(D, D);
        for k in 0..D {
            let mut e = SVector::<f64, D>::zeros();
            e[k] = h;
            let column = (r(&(x + e)) - r(&(x - e))) / (2.0 * h);
            j.set_column(k, &DVector::from_column_slice(column.as_slice()));
        }
        let step = j
            .lu()
            .solve(&DVector::from_column_slice((-fx).as_slice()))
            .ok_or_else(|| format!("singular Jacobian of the equilibrium equations at {x:?}"))?;
        let dx = SVector::<f64, D>::from_column_slice(step.as_slice());
        x += dx;
        if dx.norm() < 1e-15 {
            return Ok(x);
        }
    }
    Err(format!("Newton did not converge from {x0:?}"))
}

/// The slowest exponential decay rate σ = min(−Re λ) of the closed loop
/// q̈ = plant(q, q̇, τ(q, q̇)) linearised at the equilibrium (q_eq, 0), by
/// central differences (for static control laws).
fn decay_rate<P: RobotModel<N>, const N: usize>(
    sim: &Simulator<'_, P, N>,
    law: impl Fn(&SVector<f64, N>, &SVector<f64, N>) -> SVector<f64, N>,
    q_eq: &SVector<f64, N>,
) -> Result<f64, String> {
    let f = |x: &DMatrix<f64>| -> Result<DMatrix<f64>, String> {
        let s = RobotState {
            q: SVector::from_fn(|i, _| x[i]),
            qd: SVector::from_fn(|i, _| x[N + i]),
        };
        let tau = law(&s.q, &s.qd);
        let d = sim.dynamics(&s, &tau).map_err(|e| e.to_string())?;
        Ok(DMatrix::from_fn(2 * N, 1, |i, _| {
            if i < N { d.q[i] } else { d.qd[i - N] }
        }))
    };
    let x0 = DMatrix::from_fn(2 * N, 1, |i, _| if i < N { q_eq[i] } else { 0.0 });
    let h = 1e-6;
    let mut a = DMatrix::zeros(2 * N, 2 * N);
    for k in 0..2 * N {
        let mut xp = x0.clone();
        let mut xm = x0.clone();
        xp[k] += h;
        xm[k] -= h;
        let col = (f(&xp)? - f(&xm)?) / (2.0 * h);
        a.set_column(k, &col.column(0));
    }
    let rate = a
        .complex_eigenvalues()
        .iter()
        .map(|l| -l.re)
        .fold(f64::INFINITY, f64::min);
    if rate > 0.0 {
        Ok(rate)
    } else {
        Err(format!(
            "the linearised closed loop is not stable (slowest rate {rate:.3e})"
        ))
    }
}

/// First-order bound on the zero-order-hold error of a loop whose error
/// dynamics are critically damped with natural frequency `omega`: within a
/// period the held torque differs from the continuous law's by at most
/// |τ_{k+1} − τ_k|, an acceleration disturbance S(q) B(q)⁻¹ Δτ in the
/// controlled coordinates (S = I in joint space, J in task space), which the
/// error dynamics pass with gain ∫|h| dt = 1/ω² (h = t e^{−ωt}). Rows
/// `from..to` of the log; per coordinate.
fn hold_error_bound<P: RobotModel<N>, const N: usize, const R: usize>(
    log: &Log,
    model: &P,
    map: impl Fn(&SVector<f64, N>) -> SMatrix<f64, R, N>,
    omega: f64,
    rows: std::ops::Range<usize>,
) -> SVector<f64, R> {
    let mut worst = SVector::<f64, R>::zeros();
    for i in rows.start..rows.end.min(log.len()).saturating_sub(1) {
        let q: SVector<f64, N> = row(&log.q, i);
        let jump: SVector<f64, N> = row::<N>(&log.tau, i + 1) - row::<N>(&log.tau, i);
        let Some(b_inv) = model.mass_matrix(&q).try_inverse() else {
            continue;
        };
        worst = worst.sup(&(map(&q) * b_inv * jump).abs());
    }
    worst / (omega * omega)
}

/// Tolerance on a converged value: the initial deviation decayed at the
/// slowest closed-loop rate over the run, times 10 for transient growth and
/// the coupling of modes, plus a numerical floor.
fn settled_tolerance(initial_deviation: f64, rate: f64, duration: f64) -> f64 {
    10.0 * initial_deviation * (-rate * duration).exp() + 1e-9
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_every_scenario_states_a_claim() {
        let mut names: Vec<_> = all().iter().map(|s| s.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), all().len());
        for s in all() {
            assert!(
                s.claim().ends_with('.') && !s.parameters().is_empty(),
                "{}",
                s.name()
            );
            assert!(find(s.name()).is_some());
        }
        // An empty log fails every check rather than passing vacuously.
        assert!(!all()[0].check(&Log::default()).passed());
    }

    #[test]
    fn pendulum_gravity_is_g_sin_q() {
        let m = pendulum().unwrap();
        let q = SVector::<f64, 1>::new(0.7);
        let g = m.gravity(&q)[0];
        assert!((g - 1.0 * 9.81 * 0.25 * 0.7f64.sin()).abs() < 1e-12);
    }

    #[test]
    fn newton_and_decay_rate_on_a_known_system() {
        // x² = 2.
        let r = newton(
            |x: &SVector<f64, 1>| SVector::<f64, 1>::new(x[0] * x[0] - 2.0),
            SVector::<f64, 1>::new(1.0),
        );
        assert!((r.unwrap()[0] - 2f64.sqrt()).abs() < 1e-12);
        // The pendulum under PD about q = 0: I q̈ + K_D q̇ + (K_P + G) q = 0,
        // slowest rate Re = K_D / (2 I) when underdamped.
        let m = pendulum().unwrap();
        let sim = Simulator::new(&m);
        let (kp, kd) = (10.0, 0.1);
        let rate = decay_rate(&sim, |q, qd| -q * kp - qd * kd, &SVector::zeros()).unwrap();
        let inertia = m.mass_matrix(&SVector::zeros())[(0, 0)];
        assert!((rate - kd / (2.0 * inertia)).abs() < 1e-6, "{rate}");
    }
}

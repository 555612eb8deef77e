//! The sampled-data simulator: a plant (any [`RobotModel`], by default the
//! numeric model, so generated code in a controller is checked against an
//! independent plant), optional extra viscous friction, an optional contact
//! surface, and a controller run at its own rate with zero-order hold.
//!
//! Between two control samples the torque is held and the plant
//! B q̈ + C q̇ + g + τ_f + F_v q̇ = τ − Jᵀ h_e is integrated by fixed-step RK4
//! or adaptive Dormand–Prince 5(4). The contact wrench is physics, so it is
//! evaluated inside the integrator at every stage; the controller sees it
//! only as the force-sensor reading at the sampling instants.

use nalgebra::{SVector, Vector3, Vector6};
use std::fmt;
use symdyn_model::{ModelError, RobotModel, solve_spd};

use crate::controllers::{ControlError, Controller, Measurement};
use crate::environment::PlanarSurface;
use crate::integrate::{Dopri5, Dopri5Options, IntegrateError, OdeState, rk4};
use crate::log::{Log, Recorder, Sample};
use crate::operational::zyz_angles;

/// The plant's state (q, q̇).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotState<const N: usize> {
    /// Joint positions.
    pub q: SVector<f64, N>,
    /// Joint velocities.
    pub qd: SVector<f64, N>,
}

impl<const N: usize> OdeState for RobotState<N> {
    const LEN: usize = 2 * N;
    fn axpy(&self, a: f64, x: &Self) -> Self {
        RobotState {
            q: self.q + x.q * a,
            qd: self.qd + x.qd * a,
        }
    }
    fn scale(&self, a: f64) -> Self {
        RobotState {
            q: self.q * a,
            qd: self.qd * a,
        }
    }
    fn component(&self, i: usize) -> f64 {
        if i < N { self.q[i] } else { self.qd[i - N] }
    }
}

/// How the plant is integrated between control samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical RK4 with this many equal steps per control period.
    Rk4 {
        /// Steps per control period (>= 1).
        steps_per_sample: usize,
    },
    /// Adaptive Dormand–Prince 5(4).
    Dopri5(Dopri5Options),
}

/// Why a simulation stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// The set-up is unusable (what is wrong).
    InvalidSetup(String),
    /// The plant's dynamics failed (singular B).
    Plant {
        /// Time \[s\].
        t: f64,
        /// The model's error.
        error: ModelError,
    },
    /// The controller failed (singular J_A, ...).
    Controller {
        /// Time \[s\].
        t: f64,
        /// The controller's error.
        error: ControlError,
    },
    /// The state, the torque or the contact force became NaN or infinite.
    NonFinite {
        /// Time \[s\].
        t: f64,
        /// Which quantity.
        what: String,
    },
    /// A joint position or velocity exceeded the divergence limit (checked
    /// at every integrator stage, so the run stops before the blown-up state
    /// breaks the plant's dynamics).
    Diverged {
        /// Time \[s\] (of the integrator stage).
        t: f64,
        /// Which joint (1-based).
        joint: usize,
        /// `"q"` or `"qd"`.
        quantity: &'static str,
        /// The offending value.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// The recorder could not take a sample (writing the CSV failed).
    Record {
        /// Time \[s\].
        t: f64,
        /// The I/O error.
        message: String,
    },
    /// The adaptive integrator gave up (step-size underflow, too many steps).
    Integration {
        /// Time \[s\].
        t: f64,
        /// What happened.
        message: String,
    },
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::InvalidSetup(m) => write!(f, "invalid simulation set-up: {m}"),
            SimError::Plant { t, error } => {
                // The model's message may carry a matrix on further lines.
                let error = error.to_string();
                let first = error.lines().next().unwrap_or_default();
                write!(f, "plant failed at t = {t:.6} s: {first}")
            }
            SimError::Controller { t, error } => {
                write!(f, "controller failed at t = {t:.6} s: {error}")
            }
            SimError::NonFinite { t, what } => {
                write!(f, "at t = {t:.6} s {what} became NaN or infinite")
            }
            SimError::Diverged {
                t,
                joint,
                quantity,
                value,
                limit,
            } => write!(
                f,
                "simulation diverged at t = {t:.6} s: {quantity}{joint} = {value:.3e} exceeds the divergence limit {limit:.1e} (unstable gains or too slow a control rate?)"
            ),
            SimError::Record { t, message } => {
                write!(f, "recording the sample at t = {t:.6} s failed: {message}")
            }
            SimError::Integration { t, message } => {
                write!(f, "integration failed at t = {t:.6} s: {message}")
            }
        }
    }
}

impl std::error::Error for SimError {}

/// The simulator's set-up. Build with [`Simulator::new`] and adjust fields.
#[derive(Clone, Debug)]
pub struct Simulator<'p, P, const N: usize> {
    /// The plant.
    pub plant: &'p P,
    /// Extra viscous friction F_v (diagonal) on top of the plant model's own
    /// friction.
    pub viscous_friction: SVector<f64, N>,
    /// The contact surface, if any.
    pub environment: Option<PlanarSurface>,
    /// Plant integrator.
    pub integrator: Integrator,
    /// Control period T \[s\] (default 1 ms).
    pub control_period: f64,
    /// A joint position or velocity magnitude beyond which the run is
    /// stopped as diverged.
    pub divergence_limit: f64,
}

impl<'p, P: RobotModel<N>, const N: usize> Simulator<'p, P, N> {
    /// 1 kHz control, RK4 with 4 steps per period, no friction, no contact.
    pub fn new(plant: &'p P) -> Self {
        Simulator {
            plant,
            viscous_friction: SVector::zeros(),
            environment: None,
            integrator: Integrator::Rk4 {
                steps_per_sample: 4,
            },
            control_period: 1e-3,
            divergence_limit: 1e6,
        }
    }

    /// The contact wrench h_e at a state (zero without a surface).
    pub fn contact_wrench(&self, s: &RobotState<N>) -> Vector6<f64> {
        match &self.environment {
            None => Vector6::zeros(),
            Some(surface) => {
                let t = self.plant.fkine(&s.q);
                let p = Vector3::new(t[(0, 3)], t[(1, 3)], t[(2, 3)]);
                if surface.penetration(&p) <= 0.0 {
                    return Vector6::zeros();
                }
                let v = (self.plant.jacobian(&s.q) * s.qd)
                    .fixed_rows::<3>(0)
                    .into_owned();
                surface.wrench(&p, &v)
            }
        }
    }

    /// (q̇, q̈) of the plant under the held torque `tau`:
    /// q̈ = B⁻¹ (τ − F_v q̇ − n(q, q̇) − Jᵀ h_e), with n = C q̇ + g + τ_f taken
    /// as the model's inverse dynamics at q̈ = 0 (one RNE pass instead of two).
    pub fn dynamics(
        &self,
        s: &RobotState<N>,
        tau: &SVector<f64, N>,
    ) -> Result<RobotState<N>, ModelError> {
        let n = self.plant.inverse_dynamics(&s.q, &s.qd, &SVector::zeros());
        let mut rhs = tau - self.viscous_friction.component_mul(&s.qd) - n;
        let h = self.contact_wrench(s);
        if h != Vector6::zeros() {
            rhs -= self.plant.jacobian(&s.q).tr_mul(&h);
        }
        let qdd = solve_spd(self.plant.mass_matrix(&s.q), rhs)?;
        Ok(RobotState { q: s.qd, qd: qdd })
    }

    fn validate(
        &self,
        q0: &SVector<f64, N>,
        qd0: &SVector<f64, N>,
        duration: f64,
    ) -> Result<(), SimError> {
        let bad = |m: String| Err(SimError::InvalidSetup(m));
        if !(self.control_period.is_finite() && self.control_period > 0.0) {
            return bad(format!(
                "control period {} s must be finite and > 0",
                self.control_period
            ));
        }
        if !(duration.is_finite() && duration >= 0.0) {
            return bad(format!("duration {duration} s must be finite and >= 0"));
        }
        if !q0.iter().chain(qd0.iter()).all(|v| v.is_finite()) {
            return bad(format!(
                "initial state q0 = {q0:?}, qd0 = {qd0:?} is not finite"
            ));
        }
        if !self
            .viscous_friction
            .iter()
            .all(|v| v.is_finite() && *v >= 0.0)
        {
            return bad(format!(
                "viscous friction {:?} must be finite and >= 0",
                self.viscous_friction
            ));
        }
        if let Some(surface) = &self.environment {
            let fields = [surface.stiffness, surface.damping];
            let mut values = surface
                .point
                .iter()
                .chain(surface.normal.iter())
                .chain(fields.iter());
            if !values.all(|v| v.is_finite()) || surface.stiffness <= 0.0 || surface.damping < 0.0 {
                return bad(format!(
                    "contact surface {surface:?} has non-finite or negative parameters"
                ));
            }
        }
        if let Integrator::Rk4 {
            steps_per_sample: 0,
        } = self.integrator
        {
            return bad("RK4 needs at least one step per control period".into());
        }
        if self.divergence_limit.is_nan() || self.divergence_limit <= 0.0 {
            return bad(format!(
                "divergence limit {} must be > 0",
                self.divergence_limit
            ));
        }
        Ok(())
    }

    /// Runs `controller` from (q0, q̇0) for `duration` seconds and returns the
    /// log, one row per control sample (the last at the multiple of the
    /// control period nearest `duration`). The log grows with the run; see
    /// [`Simulator::run_recorded`] for bounded memory.
    pub fn run<C: Controller<N>>(
        &self,
        controller: &mut C,
        q0: SVector<f64, N>,
        qd0: SVector<f64, N>,
        duration: f64,
    ) -> Result<Log, SimError> {
        let mut log = Log::default();
        self.run_recorded(controller, q0, qd0, duration, &mut log)?;
        Ok(log)
    }

    /// Like [`Simulator::run`], handing each sample to `recorder` (a
    /// [`crate::log::CsvWriter`], a [`crate::log::Decimated`] log, a pair of
    /// both, ...) instead of keeping it; returns the number of samples.
    pub fn run_recorded<C: Controller<N> + ?Sized, R: Recorder>(
        &self,
        controller: &mut C,
        q0: SVector<f64, N>,
        qd0: SVector<f64, N>,
        duration: f64,
        recorder: &mut R,
    ) -> Result<usize, SimError> {
        self.validate(&q0, &qd0, duration)?;
        let period = self.control_period;
        let samples = (duration / period).round() as usize;
        let mut state = RobotState { q: q0, qd: qd0 };
        // Kept across samples so the step size carries over (unused with RK4).
        let mut dopri = Dopri5::new(match self.integrator {
            Integrator::Dopri5(o) => o,
            Integrator::Rk4 { .. } => Dopri5Options::default(),
        });
        for k in 0..=samples {
            let t = k as f64 * period;
            let h_e = self.contact_wrench(&state);
            if !h_e.iter().all(|v| v.is_finite()) {
                return Err(SimError::NonFinite {
                    t,
                    what: "the contact wrench h_e".into(),
                });
            }
            let measurement = Measurement {
                t,
                dt: period,
                q: state.q,
                qd: state.qd,
                h_e,
            };
            let tau = controller
                .step(&measurement)
                .map_err(|error| SimError::Controller { t, error })?;
            if !tau.iter().all(|v| v.is_finite()) {
                return Err(SimError::NonFinite {
                    t,
                    what: format!("the controller's torque {tau:?}"),
                });
            }
            self.record(recorder, t, &state, &tau, &h_e, controller)
                .map_err(|e| SimError::Record {
                    t,
                    message: e.to_string(),
                })?;
            if k == samples {
                break;
            }
            // Every stage state is checked against the divergence limit
            // before the plant sees it: a blown-up state would otherwise
            // surface as a singular inertia matrix or a NaN.
            let mut f = |t: f64, s: &RobotState<N>| {
                if let Some(diverged) = self.diverged(t, s) {
                    return Err(Stage::Diverged(diverged));
                }
                self.dynamics(s, &tau).map_err(Stage::Plant)
            };
            let next = match self.integrator {
                Integrator::Dopri5(_) => dopri.integrate(&mut f, t, &state, t + period),
                Integrator::Rk4 { steps_per_sample } => {
                    rk4(&mut f, t, &state, t + period, steps_per_sample)
                }
            };
            state = next.map_err(|e| match e {
                IntegrateError::Rhs {
                    error: Stage::Diverged(d),
                    ..
                } => d,
                IntegrateError::Rhs {
                    t,
                    error: Stage::Plant(error),
                } => SimError::Plant { t, error },
                IntegrateError::NonFinite { t } => SimError::NonFinite {
                    t,
                    what: "the plant state (q, qd)".into(),
                },
                other => SimError::Integration {
                    t,
                    message: other.to_string(),
                },
            })?;
            if let Some(diverged) = self.diverged(t + period, &state) {
                return Err(diverged);
            }
        }
        Ok(samples + 1)
    }

    /// The largest joint position or velocity beyond the divergence limit
    /// (NaN counts as beyond), if any.
    fn diverged(&self, t: f64, s: &RobotState<N>) -> Option<SimError> {
        let worst = |v: &SVector<f64, N>| {
            v.iter()
                .enumerate()
                .map(|(i, x)| (i, if x.is_nan() { f64::INFINITY } else { x.abs() }, *x))
                .fold((0, 0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a })
        };
        let (q, qd) = (worst(&s.q), worst(&s.qd));
        let (quantity, (joint, magnitude, value)) = if q.1 >= qd.1 { ("q", q) } else { ("qd", qd) };
        (magnitude > self.divergence_limit).then_some(SimError::Diverged {
            t,
            joint: joint + 1,
            quantity,
            value,
            limit: self.divergence_limit,
        })
    }

    fn record<C: Controller<N> + ?Sized, R: Recorder>(
        &self,
        recorder: &mut R,
        t: f64,
        s: &RobotState<N>,
        tau: &SVector<f64, N>,
        h_e: &Vector6<f64>,
        controller: &C,
    ) -> std::io::Result<()> {
        let pose = self.plant.fkine(&s.q);
        let rotation = pose.fixed_view::<3, 3>(0, 0).into_owned();
        let orientation = zyz_angles(&rotation);
        let x_e = [pose[(0, 3)], pose[(1, 3)], pose[(2, 3)]];
        let desired = controller.desired();
        recorder.record(&Sample {
            t,
            q: s.q.as_slice(),
            qd: s.qd.as_slice(),
            q_d: desired.q.as_ref().map(|v| v.as_slice()),
            qd_d: desired.qd.as_ref().map(|v| v.as_slice()),
            tau: tau.as_slice(),
            x_e: &x_e,
            orientation: orientation.as_slice(),
            x_d: desired.position.as_ref().map(|v| v.as_slice()),
            orientation_d: desired.orientation.as_ref().map(|v| v.as_slice()),
            x_t: desired.compliant.as_ref().map(|v| v.as_slice()),
            h_e: h_e.as_slice(),
            f_d: desired.force.as_ref().map(|v| v.as_slice()),
            estimates: controller.estimates(),
        })
    }
}

/// Why the right-hand side refused a stage.
enum Stage {
    Diverged(SimError),
    Plant(ModelError),
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stage::Diverged(e) => write!(f, "{e}"),
            Stage::Plant(e) => write!(f, "{e}"),
        }
    }
}

#[cfg(test)]
mod tests;

//! The study's nine control schemes, each a struct holding its gains and
//! state, written once against [`RobotModel`](symdyn_model::RobotModel) so it
//! runs on the numeric model and on every generated robot.
//!
//! A controller is sampled: the simulator calls [`Controller::step`] once per
//! control period with a [`Measurement`] and holds the returned torque until
//! the next call (zero-order hold). `step` is fixed-size and allocation-free.

pub mod adaptive;
pub mod admittance;
pub mod compliance;
pub mod force;
pub mod inverse_dynamics;
pub mod joint_pd;
pub mod lqr;
pub mod op_space_id;
pub mod op_space_pd;
pub mod parallel;

pub use adaptive::{Adaptive, OneLinkRegressor, PolarizedRegressor, SlotineLiRegressor};
pub use admittance::Admittance;
pub use compliance::Compliance;
pub use force::{ForceControl, ForceLaw};
pub use inverse_dynamics::{InverseDynamics, PerturbedModel};
pub use joint_pd::{GravityCompensation, JointPd};
pub use lqr::{Lqr, LqrWeights};
pub use op_space_id::OpSpaceInverseDynamics;
pub use op_space_pd::OpSpacePd;
pub use parallel::ParallelForcePosition;

use nalgebra::{SVector, Vector3, Vector6};
use std::fmt;
use symdyn_model::ModelError;

use crate::trajectory::Reference;

/// What a controller sees at a sampling instant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurement<const N: usize> {
    /// Sampling time \[s\].
    pub t: f64,
    /// Time since the previous sample (the control period) \[s\].
    pub dt: f64,
    /// Joint positions.
    pub q: SVector<f64, N>,
    /// Joint velocities.
    pub qd: SVector<f64, N>,
    /// Force-sensor reading: the wrench `[f; μ]` the end effector exerts on
    /// the environment, base axes (zero out of contact).
    pub h_e: Vector6<f64>,
}

impl<const N: usize> Measurement<N> {
    /// `Err(NonFinite)` naming the first reading that is NaN or infinite.
    ///
    /// Every controller calls this before using a sample: a generated
    /// function that does not depend on some input (τ of a robot whose
    /// gravity does not involve q₁) would otherwise turn a failed sensor into
    /// a finite, plausible torque.
    pub fn check_finite(&self) -> Result<(), ControlError> {
        check_finite("the sampling time t", &[self.t])?;
        check_finite("the control period dt", &[self.dt])?;
        check_finite("the measured joint positions q", self.q.as_slice())?;
        check_finite("the measured joint velocities qd", self.qd.as_slice())?;
        check_finite("the force-sensor reading h_e", self.h_e.as_slice())
    }
}

/// `Err(NonFinite)` if a component of `values` is NaN or infinite; the
/// message names `what` and the (1-based) component.
pub fn check_finite(what: &str, values: &[f64]) -> Result<(), ControlError> {
    match values.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) if values.len() == 1 => {
            Err(ControlError::NonFinite(format!("{what} is {}", values[i])))
        }
        Some(i) => Err(ControlError::NonFinite(format!(
            "{what}: component {} is {}",
            i + 1,
            values[i]
        ))),
    }
}

/// `Err(NonFinite)` if the reference sample `r` (`what`: joint or
/// end-effector reference) has a NaN or infinite component.
pub fn check_reference<const D: usize>(what: &str, r: &Reference<D>) -> Result<(), ControlError> {
    for (part, v) in [
        ("position", &r.position),
        ("velocity", &r.velocity),
        ("acceleration", &r.acceleration),
    ] {
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(ControlError::NonFinite(format!(
                "the {what} {part}: component {} is {}",
                i + 1,
                v[i]
            )));
        }
    }
    Ok(())
}

/// The references a controller tracked at its last step, for the log.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Desired<const N: usize> {
    /// Joint position reference q_d.
    pub q: Option<SVector<f64, N>>,
    /// Joint velocity reference q̇_d.
    pub qd: Option<SVector<f64, N>>,
    /// End-effector position reference x_d.
    pub position: Option<Vector3<f64>>,
    /// Orientation reference (ZYZ Euler angles).
    pub orientation: Option<Vector3<f64>>,
    /// Compliant reference x_t (admittance control).
    pub compliant: Option<Vector3<f64>>,
    /// Force reference f_d.
    pub force: Option<Vector3<f64>>,
}

/// Why a controller could not compute a torque.
#[derive(Clone, Debug, PartialEq)]
pub enum ControlError {
    /// The model it uses failed (a singular inertia matrix, ...).
    Model(ModelError),
    /// A Jacobian it must invert is singular (`what` says which).
    SingularJacobian(String),
    /// The Euler-angle representation of the orientation is singular.
    RepresentationSingularity(String),
    /// The computed torque is NaN or infinite.
    NonFinite(String),
    /// A gain or parameter is unusable (a singular desired mass, ...).
    InvalidParameter(String),
}

impl fmt::Display for ControlError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ControlError::Model(e) => write!(f, "model: {e}"),
            ControlError::SingularJacobian(w) => write!(f, "singular Jacobian: {w}"),
            ControlError::RepresentationSingularity(w) => {
                write!(f, "Euler-angle representation singularity: {w}")
            }
            ControlError::NonFinite(w) => write!(f, "non-finite value: {w}"),
            ControlError::InvalidParameter(w) => write!(f, "invalid controller parameter: {w}"),
        }
    }
}

impl std::error::Error for ControlError {}

impl From<ModelError> for ControlError {
    fn from(e: ModelError) -> Self {
        ControlError::Model(e)
    }
}

/// A sampled-data controller.
pub trait Controller<const N: usize> {
    /// One control step: the joint torques/forces to hold until the next
    /// sample. Allocation-free.
    fn step(&mut self, m: &Measurement<N>) -> Result<SVector<f64, N>, ControlError>;

    /// The references of the last step (for logging).
    fn desired(&self) -> Desired<N>;

    /// Current parameter estimates (adaptive controllers; empty otherwise).
    fn estimates(&self) -> &[f64] {
        &[]
    }
}

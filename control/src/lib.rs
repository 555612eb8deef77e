//! Simulator and controllers on symdyn robot models.
//!
//! - [`simulator`]: plant (any [`RobotModel`](symdyn_model::RobotModel)) +
//!   friction + contact surface, sampled-data control with zero-order hold;
//! - [`integrate`]: RK4 and Dormand–Prince 5(4);
//! - [`trajectory`]: set points, polynomials, sinusoids, square-wave acceleration;
//! - [`environment`]: the compliant planar surface;
//! - [`operational`]: ZYZ angles, analytic Jacobian, least-squares Jacobian solve;
//! - [`controllers`]: the study's nine schemes;
//! - [`scenarios`]: the study's experiments, each with the physical claim it checks;
//! - [`log`]: the recorded time series and their CSV export.

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod controllers;
pub mod environment;
pub mod integrate;
pub mod log;
pub mod operational;
pub mod scenarios;
pub mod simulator;
pub mod trajectory;

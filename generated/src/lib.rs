//! Robots declared with symdyn's derive: every function is closed-form,
//! straight-line and allocation-free, generated at compile time.
//!
//! | type | robot | DoF | declared with |
//! |------|-------|-----|---------------|
//! | [`Rpr`] | the study's revolute–prismatic–revolute arm (ERRATA parameters) | 3 | `#[dh]`/`#[inertial]` rows |
//! | [`Puma560`] | Unimation Puma 560, Robotics Toolbox parameters with drives | 6 | `robots/puma560.toml` |
//! | [`Puma560Rigid`] | the same without drives (rigid bodies only) | 6 | `robots/puma560_nodrive.toml` |
//! | [`Stanford`] | Stanford arm, Robotics Toolbox parameters | 6 | `robots/stanford.toml` |
//! | [`Panda`] | Franka Emika Panda, modified DH, identified inertial parameters | 7 | `robots/panda.toml` |
//! | [`General6`] | a seeded random 6R arm: general twists, rotated base and tool, full inertias | 6 | `robots/general6.toml` |
//! | [`General7`] | a seeded random 7-DoF arm (joint 3 prismatic), modified DH | 7 | `robots/general7.toml` |
//! | [`Pendulum`] | one link under gravity (adaptive control) | 1 | `#[dh]`/`#[inertial]` rows |

#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod general6;
mod general7;
mod panda;
mod pendulum;
mod puma560;
mod rpr;
mod stanford;

pub use general6::General6;
pub use general7::General7;
pub use panda::Panda;
pub use pendulum::Pendulum;
pub use puma560::{Puma560, Puma560Rigid};
pub use rpr::Rpr;
pub use stanford::Stanford;

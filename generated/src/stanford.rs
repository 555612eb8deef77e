//! The Stanford arm.

use symdyn::Robot;

/// The Stanford arm (R R P R R R) exactly as the Robotics Toolbox for Python
/// 1.5.0 ships it (`models.DH.Stanford()`), armature included. Its published
/// data is not physical (centres of mass metres from their joints, inertias
/// violating the triangle inequality), so the spec opts out of the physical
/// checks. Parameters and sources: `robots/stanford.toml`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(spec = "../robots/stanford.toml")]
pub struct Stanford;

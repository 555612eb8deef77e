//! The Unimation Puma 560.

use symdyn::Robot;

/// The Puma 560 exactly as the Robotics Toolbox for Python 1.5.0 ships it
/// (`models.DH.Puma560()`: Corke and Armstrong-Hélouvry, ICRA 1994), with its
/// drives (armature `G² J_m`, viscous and Coulomb friction on the joint side).
/// The toolbox's link 1 has zero mass and a singular inertia, so the spec
/// opts out of the physical checks (`allow_nonphysical`). Parameters and
/// their sources: `robots/puma560.toml`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(spec = "../robots/puma560.toml")]
pub struct Puma560;

/// [`Puma560`] without drives: the rigid-body model (what Pinocchio's
/// `rnea` computes). Parameters: `robots/puma560_nodrive.toml`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(spec = "../robots/puma560_nodrive.toml", name = "puma560_rigid")]
pub struct Puma560Rigid;

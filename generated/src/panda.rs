//! The Franka Emika Panda.

use symdyn::Robot;

/// The 7-DoF Franka Emika Panda in modified (Craig) DH, Franka's kinematic
/// table with the flange (`d = 0.107 m`) as tool, and the identified
/// inertial parameters of C. Gaz, M. Cognetti, A. Oliva, P. Robuffo Giordano,
/// A. De Luca, "Dynamic Identification of the Franka Emika Panda Robot With
/// Retrieval of Feasible Parameters Using Penalty-Based Optimization",
/// IEEE Robotics and Automation Letters 4(4), 2019. Values and per-number
/// sources: `robots/panda.toml`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(spec = "../robots/panda.toml")]
pub struct Panda;

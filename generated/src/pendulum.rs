//! One link under gravity.

use symdyn::Robot;

/// A 1 kg, 0.5 m solid bar (0.02 m × 0.02 m section) on one horizontal
/// revolute axis, for the study's adaptive control (report section 8; the
/// parameters are this project's, as in `robots/pendulum.toml`). The base is
/// `Rx(π/2)`, so the joint axis is `−y` of the world; `q = 0` hangs straight
/// down. Its one-link model is `I q̈ + G sin q = τ` with
/// `G = m g₀ l_c = 2.4525 N·m` and `I = 0.0833667 kg·m²`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(base = rot_x(PI/2), gravity = [0, 0, -9.81])]
#[dh(theta = -PI/2 + q, d = 0, a = 0.5, alpha = 0)]
#[inertial(mass = 1.0, com = [-0.25, 0, 0], inertia = box(0.5, 0.02, 0.02))]
pub struct Pendulum;

//! The study's arm.

use symdyn::Robot;

/// The 3-DoF revolute–prismatic–revolute arm of the study, with the
/// parameters of `ERRATA.md` ("The robot"): standard DH, base 0.15 m above the
/// world origin, gravity `(0, 0, −9.81)`, links as solid boxes of
/// 0.05 m × 0.05 m cross-section along their length.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(base = translate(0, 0, 0.15), gravity = [0, 0, -9.81])]
#[dh(theta = q1,        d = 0,         a = 0.40, alpha = 0)]
#[dh(theta = 0,         d = 0.30 + q2, a = 0,    alpha = PI/2)]
#[dh(theta = PI/2 + q3, d = 0,         a = 0.24, alpha = 0)]
#[inertial(mass = 3.5186, com = [-0.20, 0, 0], inertia = box(0.40, 0.05, 0.05))]
#[inertial(mass = 2.16,   com = [0, -0.15, 0], inertia = box(0.05, 0.30, 0.05))]
#[inertial(mass = 2.41,   com = [-0.12, 0, 0], inertia = box(0.24, 0.05, 0.05))]
pub struct Rpr;

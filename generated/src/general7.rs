//! A seeded random 7-DoF arm.

use symdyn::Robot;

/// A seeded random 7-DoF arm (joint 3 prismatic, the others revolute) in
/// modified DH with nothing that flatters a closed form: twists 0.25–1.35
/// rad (never a multiple of π/2), non-zero offsets, a rotated base and tool,
/// full, physical inertia tensors. Parameters: `robots/general7.toml`,
/// written by `cargo run -p symdyn-benches --bin make-general-arms`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(spec = "../robots/general7.toml")]
pub struct General7;

//! A seeded random 6-DoF arm.

use symdyn::Robot;

/// A seeded random 6R arm in standard DH with nothing that flatters a
/// closed form: twists 0.25–1.35 rad (never a multiple of π/2), non-zero
/// offsets, a rotated base and tool, full, physical inertia tensors. The
/// benchmarks' general arm (issue 11). Parameters: `robots/general6.toml`,
/// written by `cargo run -p symdyn-benches --bin make-general-arms`.
#[derive(Robot, Clone, Copy, Debug, Default, PartialEq, Eq)]
#[robot(spec = "../robots/general6.toml")]
pub struct General6;

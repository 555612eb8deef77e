use symdyn::Robot;

// Every number is finite; a·a is not.
#[derive(Robot)]
#[robot(allow_nonphysical)]
#[dh(theta = q1, d = 0, a = 1e155, alpha = 0)]
#[inertial(mass = 1.0, com = [0, 0, 0], inertia = [0.1, 0.1, 0.1, 0, 0, 0])]
pub struct Arm;

fn main() {}

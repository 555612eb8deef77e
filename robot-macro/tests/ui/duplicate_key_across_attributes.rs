use symdyn::Robot;

#[derive(Robot)]
#[robot(gravity = [0, 0, -9.81], name = "first")]
#[robot(gravity = [0, 0, 0])]
#[dh(theta = q1, d = 0, a = 0.4, alpha = 0)]
#[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(0.4, 0.05, 0.05))]
pub struct Arm;

fn main() {}

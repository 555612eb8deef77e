use symdyn::Robot;

#[derive(Robot)]
#[dh(theta = q1, d = 0, a = 0.4, alpha = 0)]
#[dh(theta = q2, d = 0, a = 0.3, alpha = 0)]
#[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(-0.4, 0.05, 0.05))]
#[inertial(mass = 1.0, com = [-0.15, 0, 0], inertia = sphere(0))]
pub struct Arm;

fn main() {}

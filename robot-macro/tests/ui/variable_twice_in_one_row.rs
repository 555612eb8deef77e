use symdyn::Robot;

// One error per row, at the second occurrence, not "already used by an
// earlier row".
#[derive(Robot)]
#[dh(theta = q1, d = 0, a = q1, alpha = 0)]
#[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(0.4, 0.05, 0.05))]
pub struct InTwoParameters;

#[derive(Robot)]
#[dh(theta = q1 + q1, d = 0, a = 0.4, alpha = 0)]
#[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(0.4, 0.05, 0.05))]
pub struct InOneSum;

fn main() {}

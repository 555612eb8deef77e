use symdyn::Robot;

// A massless link between two joints is a frame (as a URDF's virtual
// links); a massless last link leaves its joint moving nothing.
#[derive(Robot)]
#[dh(theta = q1, d = 0, a = 0, alpha = PI/2)]
#[dh(theta = q2, d = 0, a = 0.3, alpha = 0)]
#[dh(theta = q3, d = 0, a = 0.2, alpha = 0)]
#[inertial(mass = 0, com = [0, 0, 0], inertia = [0, 0, 0, 0, 0, 0])]
#[inertial(mass = 2, com = [-0.15, 0, 0], inertia = box(0.3, 0.05, 0.05))]
#[inertial(mass = 0, com = [0, 0, 0], inertia = [0, 0, 0, 0, 0, 0])]
pub struct Arm;

fn main() {}

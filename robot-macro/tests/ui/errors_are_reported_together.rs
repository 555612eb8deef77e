use symdyn::Robot;

// Several mistakes at once: each is reported at its own span, and the use of
// the type below adds no error of its own.
#[derive(Robot)]
#[robot(convention = craig)]
#[dh(theta = q1, d = 0, a = 0.4, alpha = 0, offset = 1)]
#[dh(theta = 0, d = 0, a = 0.3, alpha = 0)]
#[inertial(mass = 1.0, com = [-0.2, 0, 0], inertia = box(0.4, 0.05, 0.05))]
#[inertial(mass = 1.0, com = [-0.15, 0], inertia = box(0.3, 0.05, 0.05))]
pub struct Arm;

fn main() {
    let q = symdyn::nalgebra::SVector::<f64, 2>::zeros();
    let _ = Arm::fkine(&q);
}

use symdyn::Robot;

// One wrong mass in a spec file is one error: the stub has the file's two
// joints, so the uses below add none.
#[derive(Robot)]
#[robot(spec = "robots/one_bad_mass.toml")]
pub struct Arm;

fn main() {
    let q = symdyn::nalgebra::SVector::<f64, 2>::zeros();
    let _ = Arm::fkine(&q);
    let _ = Arm::mass_matrix(&q);
    let _: [f64; 2] = [0.0; Arm::DOF];
}

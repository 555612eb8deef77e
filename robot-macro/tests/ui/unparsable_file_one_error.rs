use symdyn::Robot;

// A file that does not parse gives its syntax error only: the stub's
// functions take any joint count.
#[derive(Robot)]
#[robot(spec = "robots/broken.toml")]
pub struct Arm;

fn main() {
    let q = symdyn::nalgebra::SVector::<f64, 3>::zeros();
    let _ = Arm::fkine(&q);
    let _ = Arm::gravity(&q);
}

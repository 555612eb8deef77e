use symdyn::Robot;

#[derive(Robot)]
#[robot(spec = "robots/one_bad_mass.toml", urdf = "robots/arm.urdf")]
pub struct Arm;

fn main() {}

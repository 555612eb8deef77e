use symdyn::Robot;

#[derive(Robot)]
#[robot(spec = "robots/arm.urdf")]
pub struct FromSpec;

#[derive(Robot)]
#[robot(urdf = "robots/one_bad_mass.toml", base_link = "base", tip_link = "upper")]
pub struct FromUrdf;

fn main() {}

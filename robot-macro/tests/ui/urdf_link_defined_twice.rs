use symdyn::Robot;

#[derive(Robot)]
#[robot(urdf = "robots/twice.urdf", base_link = "base", tip_link = "base")]
pub struct Arm;

fn main() {}

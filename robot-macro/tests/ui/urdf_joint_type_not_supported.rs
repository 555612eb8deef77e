use symdyn::Robot;

#[derive(Robot)]
#[robot(urdf = "robots/arm.urdf", base_link = "base", tip_link = "lower")]
pub struct Arm;

fn main() {}

use symdyn::Robot;

#[derive(Robot)]
#[robot(urdf = "robots/arm.urdf", base_link = "upper", tip_link = "base")]
pub struct Arm;

fn main() {}

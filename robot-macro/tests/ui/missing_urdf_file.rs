use symdyn::Robot;

#[derive(Robot)]
#[robot(urdf = "robots/no_such_robot.urdf", base_link = "base", tip_link = "tip")]
pub struct Arm;

fn main() {}

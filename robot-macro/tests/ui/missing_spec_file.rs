use symdyn::Robot;

#[derive(Robot)]
#[robot(spec = "robots/no_such_robot.toml")]
pub struct Arm;

fn main() {}
